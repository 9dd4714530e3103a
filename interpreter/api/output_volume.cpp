#include "api/output_volume.hpp"

#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace csmp {

namespace {
// The longest text output::exact gives a finite double: shortest round-trip digits, 17 at
// most, with sign, point and exponent (-2.2250738585072014e-308 is 24 characters).
constexpr double kNumberBytes = 24;

std::string bytes_text(double b) {
    if (b < 1e3) return fmt::format("{:.0f} bytes", b);
    if (b < 1e6) return fmt::format("{:.1f} kB", b / 1e3);
    if (b < 1e9) return fmt::format("{:.1f} MB", b / 1e6);
    return fmt::format("{:.1f} GB", b / 1e9);
}
} // namespace

OutputVolume output_volume(const Model& model) {
    OutputVolume v;
    const auto& runs = model.translation().runs;
    if (!model.ok() || runs.empty()) return v;
    const auto columns = model.print_variables();
    v.runs = runs.size();
    v.csv_columns = columns.size();
    // The header: RUN,TIME then every column's name, each after a separator, and a newline.
    v.csv_bytes = 8 + 1;
    for (const auto& c : columns) // A(1,2) is quoted: it holds the separator
        v.csv_bytes += 1 + static_cast<double>(c.size()) + (c.find(',') != c.npos ? 2 : 0);
    v.min_rows_per_run = -1;
    for (const auto& rc : runs) {
        const auto& t = rc.timing;
        const double rows = diag::output_rows(t.fintim, std::min(t.prdel, t.outdel));
        const double csv = diag::output_rows(t.fintim, t.prdel);
        v.rows += rows;
        v.max_rows_per_run = std::max(v.max_rows_per_run, rows);
        v.min_rows_per_run = v.min_rows_per_run < 0 ? rows : std::min(v.min_rows_per_run, rows);
        v.csv_rows += csv;
        // A row: the run's number, then TIME and every column, each after a separator (an
        // empty cell for a column this run does not print counts as a full number: a bound).
        const double row = static_cast<double>(std::to_string(rc.number).size()) + 1 +
                           kNumberBytes * (1 + static_cast<double>(columns.size())) +
                           static_cast<double>(columns.size()) + 1;
        v.csv_bytes += csv * row;
    }
    return v;
}

std::string output_volume_text(const OutputVolume& v, double row_limit) {
    if (v.runs == 0) return "";
    const std::string per_run =
        v.min_rows_per_run == v.max_rows_per_run
            ? fmt::format("{:.0f} rows", v.max_rows_per_run)
            : fmt::format("{:.0f} to {:.0f} rows", v.min_rows_per_run, v.max_rows_per_run);
    return fmt::format("the output: {} run{} of {} each, {:.0f} rows in all (the limit is {:.0f} "
                       "rows, --max-rows N); a --csv file of {:.0f} rows with {} PRINT "
                       "variable{} is at most {}",
                       v.runs, v.runs == 1 ? "" : "s", per_run, v.rows, row_limit, v.csv_rows,
                       v.csv_columns, v.csv_columns == 1 ? "" : "s", bytes_text(v.csv_bytes));
}

} // namespace csmp
