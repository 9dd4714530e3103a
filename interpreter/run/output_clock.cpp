#include "run/output_clock.hpp"

#include <algorithm>
#include <cmath>

namespace csmp::run {

OutputClock::OutputClock(const Timing& t)
    : t_(t), h_(std::min(t.prdel, t.outdel)), print_every_(std::max(1L, std::lround(t.prdel / h_))),
      output_every_(std::max(1L, std::lround(t.outdel / h_))),
      last_(std::max(1L, std::lround(t.fintim / h_))),
      grid_(std::max(t.prdel, t.outdel), std::max(print_every_, output_every_)) {}

double OutputClock::time(long k) const {
    if (k >= last_) return t_.fintim;
    return grid_.at(k);
}

long OutputClock::first_tick_after(double start) const {
    const double slack = 1e-9 * h_;
    long k = std::max(1L, static_cast<long>(std::floor(start / h_)));
    while (k > 1 && time(k - 1) > start + slack)
        --k;
    while (k < last_ && time(k) <= start + slack)
        ++k;
    return k;
}

output::RowKind OutputClock::kind(long k) const {
    if (k >= last_) return {true, true};
    return {k % print_every_ == 0, k % output_every_ == 0};
}

} // namespace csmp::run
