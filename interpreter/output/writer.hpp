// Output writers: everything a run produces goes through this one interface (the print table
// on stdout, CSV files, and later plots and MAT files), so a run that fails midway has written
// what it had.
#pragma once

#include "output/plot_request.hpp"

#include <string>
#include <vector>

namespace csmp::output {

struct RunHeader {
    int run = 1;
    std::string method;
    double delt = 0, delmin = 0, fintim = 0, prdel = 0, outdel = 0, delmax = 0;
    double start_time = 0; // a CONTINUE run starts where the run before ended
    std::string title;
    std::string family;             // "K=0.5" in a multi-valued PARAMETER family, else empty
    std::vector<std::string> names; // PRINT variables, in PRINT order
    // Recorded for the plots too (after the PRINT values in each row), and the plots.
    std::vector<std::string> recorded;
    std::vector<PlotRequest> plots;
    std::vector<std::string> prepar; // PREPAR variables (in the row with the others)
    std::string time_name = "TIME";  // the TIME column's heading (RENAME TIME=T: "T")
    // The timer heading's names, in the order of the values above (RENAME DELT=H: "H" first).
    std::vector<std::string> timer_names = {"DELT",  "DELMIN", "FINTIM",
                                            "PRDEL", "OUTDEL", "DELMAX"};
};

// What an output row is for. Rows come at every multiple of min(PRDEL, OUTDEL) (the larger is a
// whole multiple of the smaller, D5): a print time k*PRDEL feeds the print table and the CSV; an
// output time k*OUTDEL feeds the plots (OUTPUT, PRTPLT) and PREPAR. A run's last row (FINTIM,
// or the moment FINISH ends it) is both.
struct RowKind {
    bool printed = true;
    bool output = true;
};

// RANGE: the extremes of a variable over every accepted step.
struct RangeEntry {
    std::string name;
    double min = 0, min_time = 0, max = 0, max_time = 0;
};

struct RunEnd {
    bool failed = false;
    bool interrupted = false;    // cancelled (SIGINT, a host's stop): the rows so far are the run
    std::string finish_variable; // TIME when FINTIM was reached
    double finish_value = 0;
    double start_time = 0, end_time = 0;
    std::vector<RangeEntry> ranges;
};

class Writer {
  public:
    virtual ~Writer() = default;
    virtual void begin_run(const RunHeader& h) = 0;
    // One output row: TIME, the PRINT variables' values in PRINT order, then the recorded ones.

    virtual void row(double time, const std::vector<double>& values, RowKind kind) = 0;

    // Every other accepted integration step (between output rows), with the same values as a
    // row, for a writer that asked for them by setting `wants_steps_` (--plot draws a STEP as
    // a step, not as a ramp from the output time before it). The simulator asks
    // wants_steps() below once per run; runs whose writers did not ask pay nothing per step.
    virtual void step(double /*time*/, const std::vector<double>& /*values*/) {}
    [[nodiscard]] bool wants_steps() const { return wants_steps_; }

    virtual void end_run(const RunEnd& e) = 0;

    // Output that cannot be written ends the run (D11's exit 74): a writer that failed says so
    // here, with what and why ("cannot write 'o.csv': No space left on device"). The run
    // loop asks after every row it sends.
    [[nodiscard]] virtual bool failed() const { return false; }
    [[nodiscard]] virtual std::string error() const { return ""; }
    // After the last run (also after a failed or interrupted one): completes the output, so a
    // file is whole under its final name. False when that failed (error() says why).
    virtual bool close() { return !failed(); }

  protected:
    bool wants_steps_ = false; // set by a writer that takes step() calls
};

// Whether any writer takes every accepted step, and those steps sent to them.
inline bool wants_steps(const std::vector<Writer*>& writers) {
    for (const auto* w : writers)
        if (w->wants_steps()) return true;
    return false;
}
inline void send_step(const std::vector<Writer*>& writers, double time,
                      const std::vector<double>& values) {
    for (auto* w : writers)
        if (w->wants_steps()) w->step(time, values);
}

} // namespace csmp::output
