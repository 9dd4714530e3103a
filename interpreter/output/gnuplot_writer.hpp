// `--plot DIR`: the runs drawn as SVG by gnuplot (Debian's gnuplot-nox; chosen over a plotting
// library because it is one well-kept package with an SVG terminal, scriptable, and its scripts
// are left beside the images for users to restyle).
//
//   DIR/run<R>.dat           the accepted integration steps of run R (not only the OUTDEL
//                            rows; see below): TIME, the PRINT variables, then the plotted ones
//   DIR/run<R>_plot<K>.svg   one figure per OUTPUT request, and per PRTPLT variable, of the run
//                            R that first asked for it (K: its place among that run's figures),
//                            with .gp, the gnuplot script, beside it (its files named
//                            relative to DIR: `cd DIR && gnuplot run1_plot1.gp` redraws)
// gnuplot is started without a shell, in DIR, and every text in a script (TITLE, LABEL, the
// names) is a single-quoted gnuplot string: no deck text or folder name runs as a command.
// A run without OUTPUT or PRTPLT requests has one figure per PRINT variable. The runs of a
// PARAMETER family and reruns asking for the same figure (same variables, limits, LABELs) are
// drawn in that one figure, a legend entry per run ("run 2: K = .50000", RunHeader::family).
// Title: the request's LABEL cards, else the run's TITLE, else (PRTPLT, PRINT) the variable's
// name; x: TIME, or the first variable with
// PAGE XYPLOT; y: the plot limits given on the card (one scale), else gnuplot's. Piecewise
// constant variables (the outputs of ZHOLD, STEP, PULSE, ...: `stairs`) are drawn `with steps`:
// a value holds until the next step, where it jumps.
//
// Between output rows a step is written when it is at least min(OUTDEL/16, FINTIM/16384) after
// the last one written, or when a piecewise-constant variable changed at it (so every riser is
// at its step): a run of millions of steps draws the same picture from some 16,000 points.
// Cost: a row is written to the run's data file as it comes (no memory grows with the run, no
// allocation per step); gnuplot runs at close(), after the last run.
#pragma once

#include "output/writer.hpp"

#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace csmp::output {

class GnuplotWriter final : public Writer {
  public:
    explicit GnuplotWriter(std::string dir, std::set<std::string> stairs = {});
    ~GnuplotWriter() override;
    GnuplotWriter(const GnuplotWriter&) = delete;
    GnuplotWriter& operator=(const GnuplotWriter&) = delete;

    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override;
    void step(double time, const std::vector<double>& values) override;
    void end_run(const RunEnd& e) override;
    // Draws every figure (once). Failures are in problems(), not here: a picture that cannot
    // be drawn does not stop the other output.
    bool close() override;

    // Whether `name` is a file name this writer makes in its folder (run1.dat,
    // run1_plot2.svg, run1_plot2.gp): the command line keeps other results off them.
    static bool writes_file(const std::string& name);
    // Whether gnuplot can be run; a reason when it cannot.
    static std::string check_available();
    // The images written so far, and any failure to write them.
    [[nodiscard]] const std::vector<std::string>& written() const { return written_; }
    [[nodiscard]] const std::vector<std::string>& problems() const { return problems_; }

  private:
    struct Run {
        int number = 1;
        std::string label; // "run 2: K = .50000"
        std::string title;
        std::string data;                 // the .dat file
        std::vector<std::string> columns; // after TIME
        long rows = 0;
    };
    struct Figure {
        std::string key;            // what makes two runs' requests the same figure
        std::string stem, title, x; // title: the LABEL cards
        std::string name;           // one variable's figure (PRTPLT, PRINT): its name
        std::vector<PlotVariable> ys;
        std::vector<std::size_t> runs; // indices into runs_
    };
    void add_figure(const std::string& stem, const std::string& title, const std::string& x,
                    const std::vector<PlotVariable>& ys, const std::string& name = "");
    void write(double time, const std::vector<double>& values);
    bool held_changed(const std::vector<double>& values); // and remembers them
    void draw(const Figure& f);
    [[nodiscard]] int column(const Run& r, const std::string& name) const; // 1-based, 0: none

    std::string dir_;
    std::set<std::string> stairs_;
    std::vector<Run> runs_;
    std::vector<Figure> figures_;
    std::FILE* data_ = nullptr;     // the current run's data file
    std::string line_;              // one data line, reused
    double gap_ = 0;                // the least time between two steps written
    double written_at_ = 0;         // TIME of the last row written
    std::vector<std::size_t> held_; // the run's piecewise-constant columns (in a row's values)
    std::vector<double> last_held_; // their values at the last step
    bool drawn_ = false;
    std::vector<std::string> written_, problems_;
};

} // namespace csmp::output
