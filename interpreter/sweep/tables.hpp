// A sweep's two tables, in the forms the CLI writes and Python reads:
//
// - the long table, one row per print time of every run of every case:
//     CASE, the swept names, RUN, TIME, the PRINT variables
//   its numbers exactly as `csmp run --set ... --csv` writes that case's rows (shortest
//   round-trip text; a cell empty, or NaN in a matrix, where a run does not print the
//   variable), so a case's rows equal that command's rows after the first columns;
// - the summary, one row per run of every case (one for a case that never ran):
//     CASE, the swept names, RUN, STATUS (ok, failed, cancelled), FINISH (the variable that
//     ended the run: TIME at FINTIM), END_TIME, each PRINT variable's final value, each RANGE
//     variable's NAME_MIN and NAME_MAX, MESSAGE (why a case failed).
#pragma once

#include "sweep/runner.hpp"

#include <string>
#include <vector>

namespace csmp::sweep {

struct Layout {
    std::vector<std::string> swept;     // the plan's names
    std::vector<std::string> variables; // Model::print_variables()
    std::vector<std::string> ranges;    // Model::range_variables()

    static Layout of(const Model& model, const Plan& plan);
    [[nodiscard]] std::vector<std::string> long_columns() const;
    // The summary's numeric columns (no STATUS, FINISH, MESSAGE): CASE, swept, RUN, END_TIME,
    // finals, NAME_MIN/NAME_MAX.
    [[nodiscard]] std::vector<std::string> summary_numeric_columns() const;
    [[nodiscard]] std::vector<std::string> summary_columns() const;
};

// Where TIME stands in the long table, and END_TIME in the summary's numeric columns: after
// CASE, the swept names and RUN.
inline std::size_t time_column(const Layout& l) {
    return 1 + l.swept.size() + 1;
}

struct SummaryRow {
    std::size_t case_number = 0;
    std::vector<double> values;
    int run = 0; // 0: the case never ran
    CaseStatus status = CaseStatus::Ok;
    std::string finish;
    double end_time = 0;
    std::vector<double> finals;     // per Layout::variables; NaN where the run does not print it
    std::vector<double> mins, maxs; // per Layout::ranges
    std::string message;

    // CASE, swept, RUN, END_TIME, finals, min/max pairs (NaN where there is none).
    [[nodiscard]] std::vector<double> numeric() const;
};

const char* status_name(CaseStatus s);

// One CSV header line (a name holding a comma quoted, RFC 4180).
std::string csv_line(const std::vector<std::string>& cells);

// The long table's rows of a case as CSV text: its CaseOutcome::csv (the run's own CSV rows,
// RunnerOptions::csv) behind its CASE and values. And as numbers appended row-major to `out`
// (long_columns().size() per row; NaN where a cell is empty). Rows appended: returned.
std::string long_csv(const CaseOutcome& c);
std::size_t long_rows(const Layout& layout, const CaseOutcome& c, std::vector<double>& out);

std::vector<SummaryRow> summarise(const Layout& layout, const CaseOutcome& c);
std::string summary_csv(const Layout& layout, const SummaryRow& row);

// The summary as the CLI prints it: the header, then a line per row. `shown`: the
// variables whose final values are printed (the rest are in the summary file).
std::string table_header(const Layout& layout, const std::vector<std::string>& shown);
std::string table_line(const Layout& layout, const std::vector<std::string>& shown,
                       const SummaryRow& row);

} // namespace csmp::sweep
