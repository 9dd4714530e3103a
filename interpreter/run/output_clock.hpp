// The output times of a run (decisions.md D3, D5). After the TIMER rules the larger of PRDEL
// and OUTDEL is a whole multiple of the smaller, h = min(PRDEL, OUTDEL), and FINTIM a whole
// number of h. Output tick k is at TIME k*h: a print time when k*h is a multiple of PRDEL (the
// print table, CSV), an output time when it is a multiple of OUTDEL (plots, PREPAR). Each
// time is the decimal the deck wrote times k (run/grid_time.hpp), never a sum of intervals,
// so rows never drift and read 0.15, not 0.15000000000000002; the last tick is FINTIM itself.
#pragma once

#include "output/writer.hpp"
#include "run/config.hpp"
#include "run/grid_time.hpp"

namespace csmp::run {

class OutputClock {
  public:
    explicit OutputClock(const Timing& t);

    [[nodiscard]] double interval() const { return h_; }
    [[nodiscard]] long last_tick() const { return last_; }
    // TIME of tick k (k <= last_tick()).
    [[nodiscard]] double time(long k) const;
    // The first tick after `start` (a continued run's start TIME): ticks within 1e-9 of an
    // interval of it are behind it (it printed there).
    [[nodiscard]] long first_tick_after(double start) const;
    // What the row at tick k is for; the last tick is both.
    [[nodiscard]] output::RowKind kind(long k) const;
    // kind(k) when a step has landed on tick k, else no row.
    [[nodiscard]] output::RowKind kind_if(bool landed, long k) const {
        return landed ? kind(k) : output::RowKind{false, false};
    }

  private:
    const Timing& t_;
    double h_;
    long print_every_, output_every_, last_;
    GridTime grid_; // ticks of the larger of PRDEL and OUTDEL, as the deck gave it
};

} // namespace csmp::run
