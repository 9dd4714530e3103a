// CSMP's line-printer plots and RANGE table, printed after a run from the values saved at
// every output time (csmp-language.md §5.3, §5.4):
//
//   OUTPUT (CSMP III), 1-5 variables: one scale line per variable (last first),
//       "lower  'sym'=NAME  upper", then one row per output time: TIME, the first variable's
//       value, a 49-position field bounded by I marks at 0, 1/4, 1/2, 3/4 and 1 (every 10th row a
//       line of '-'), the symbols + * X 0 # of the variables, then the other variables' values.
//       One variable is drawn as a bar (I---+) as in Penning de Vries' Fig. 17. Scales: the
//       card's NAME(lower,upper), else the smallest "nice" division d in {1,1.5,2,2.5,3,4,5,6,8}
//       x 10^n with floor(min/d)*d + 4d >= max (reproduces all six of Stenstrom's ex.7 scales);
//       PAGE GROUP puts every variable on one scale.
//   OUTPUT with 6 or more variables: printed as a table (columns up to 9, by rows from 10).
//   PAGE XYPLOT: the first variable is the abscissa; with TIME first it is the plot above,
//       otherwise a 61 x 31 character grid of the others against it.
//   PRTPLT (S/360): one plot per variable, "MINIMUM lower VERSUS TIME MAXIMUM upper", a
//       51-position bar field, and the variables listed in its parentheses printed beside it.
//   RANGE: "PROBLEM DURATION", then per variable its minimum and maximum and their times.
#pragma once

#include "output/listing_stream.hpp"
#include "output/writer.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace csmp::output {

class PrinterPlots final : public Writer {
  public:
    explicit PrinterPlots(std::FILE* out) : out_(out) {}
    explicit PrinterPlots(const ListingStream& out) : out_(out) {}
    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override;
    void end_run(const RunEnd& e) override;
    [[nodiscard]] bool failed() const override { return out_.failed(); }
    [[nodiscard]] std::string error() const override { return out_.error(); }
    bool close() override { return out_.flush(); }

    // The "nice" 4-division scale for data in [lo, hi].
    static std::pair<double, double> nice_scale(double lo, double hi);

  private:
    [[nodiscard]] std::vector<double> series(const std::string& name) const;
    void plot_against_time(const PlotRequest& p, std::vector<std::string> names);
    void plot_xy(const PlotRequest& p);
    void prtplt(const PlotVariable& v);
    void table(const std::vector<std::string>& names);
    void put(const std::string& s) { out_.put(s); }

    ListingStream out_;
    RunHeader head_;
    std::vector<double> times_;
    std::vector<std::vector<double>> rows_;
};

} // namespace csmp::output
