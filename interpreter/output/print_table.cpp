#include "output/print_table.hpp"

#include "output/number_format.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace csmp::output {

namespace {

constexpr std::size_t kTransposeAt = 10; // variables at which the table is printed by rows
constexpr std::size_t kTimesPerBlock = 9;

// A value field: right-aligned in 10 columns, then 4 blanks (the Fortran G edit's exponent
// space), so fixed-point and E-format numbers line up on their first digit.
std::string field(double v) {
    return fmt::format("{:>10}    ", csmp_value(v));
}

} // namespace

void PrintTable::begin_run(const RunHeader& h) {
    names_ = h.names;
    transposed_ = names_.size() >= kTransposeAt;
    times_.clear();
    rows_.clear();
    put(fmt::format("\nTIMER VARIABLES      {:<5} INTEGRATION       START TIME = {:>6}\n", h.method,
                    h.start_time == 0 ? ".0" : csmp_value(h.start_time)));
    // "    DELT         DELMIN     FINTIM      PRDEL      OUTDEL      DELMAX": each name in its
    // field, a longer (renamed) one followed by one blank.
    std::string names = "    ";
    constexpr std::size_t kWidth[] = {13, 11, 12, 11, 12, 0};
    for (std::size_t k = 0; k < h.timer_names.size() && k < 6; ++k)
        names += fmt::format("{:<{}}", h.timer_names[k],
                             k == 5 ? 0 : std::max(kWidth[k], h.timer_names[k].size() + 1));
    put(names + "\n");
    put(fmt::format("  {:<11} {:<10} {:<11} {:<11} {:<11} {:<11}\n", csmp_dformat(h.delt),
                    csmp_dformat(h.delmin), csmp_value(h.fintim), csmp_value(h.prdel),
                    csmp_value(h.outdel), csmp_value(h.delmax)));
    put("\n" + (h.title.empty() ? std::string("CSMP SIMULATION OUTPUT") : h.title) + "\n");
    // Which run this is, when the deck makes several, and what differs in it: the value of a
    // PARAMETER family ("K = .50000"), or a rerun's changed data ("RUN 2   TS = .75000").
    if (label_runs_)
        put(fmt::format("  RUN {}{}\n", h.run, h.family.empty() ? "" : "   " + h.family));
    else if (!h.family.empty())
        put("  " + h.family + "\n");
    begin_rows(h);
}

void PrintTable::begin_rows(const RunHeader& h) {
    names_ = h.names;
    time_name_ = h.time_name;
    transposed_ = names_.size() >= kTransposeAt;
    times_.clear();
    rows_.clear();
    if (transposed_) return;

    std::string head = fmt::format("  {:<12}", time_name_);
    for (const auto& n : names_)
        head += fmt::format("{:>10}    ", n);
    put(head + "\n");
}

void PrintTable::row(double time, const std::vector<double>& values, RowKind kind) {
    if (!kind.printed) return;
    if (transposed_) {
        times_.push_back(time);
        rows_.push_back(values);
        if (times_.size() == kTimesPerBlock) flush_transposed();
        return;
    }
    const std::string t = csmp_time(time); // a blank after it, however long (1.00000E+100)
    std::string line = fmt::format("  {:<{}}", t, std::max<std::size_t>(12, t.size() + 1));
    for (std::size_t k = 0; k < names_.size() && k < values.size(); ++k)
        line += field(values[k]);

    put(line + "\n");
}

void PrintTable::flush_transposed() {
    if (times_.empty()) return;
    std::string line = fmt::format("\n  {:<8}", time_name_);
    for (double t : times_)
        line += field(t);
    put(line + "\n");
    for (std::size_t k = 0; k < names_.size(); ++k) {
        line = fmt::format("  {:<{}}", names_[k], std::max<std::size_t>(8, names_[k].size() + 1));
        for (const auto& r : rows_)
            line += field(r[k]);
        put(line + "\n");
    }
    times_.clear();
    rows_.clear();
}

void PrintTable::end_run(const RunEnd& e) {
    flush_transposed();
    if (!e.failed) {
        put(fmt::format("\n$$$ SIMULATION HALTED FOR FINISH CONDITION {}  {}\n", e.finish_variable,
                        csmp_value(e.finish_value)));
    }
    out_.flush();
}

} // namespace csmp::output
