// What a fixed step does to the timing of sampled-data blocks (registry.hpp FixedStepCheck).
// Under a fixed-step method TIME takes only the values n*DELT, and IMPULS fires only in a
// KEEP=1 pass within 1e-6*DELT of one of its instants (decisions.md D3); so an instant that
// falls between two steps is skipped, silently, and a PULSE ends at the first step after its
// end. Each check returns "" when the block's timing is represented exactly, else what the run
// will do instead and how to get the law as designed.
#include "stdlib/csmp_blocks.hpp"

#include <cmath>
#include <fmt/format.h>
#include <vector>

namespace csmp::stdlib::blocks {

namespace {

constexpr double kOnGrid = 1e-6; // of DELT: IMPULS's own tolerance (D3)
constexpr long kInstantsChecked = 200000;

// Whether `x` is a step time n*DELT (n >= 0).
bool on_grid(double x, double delt) {
    return x >= -kOnGrid * delt && std::fabs(x - std::round(x / delt) * delt) <= kOnGrid * delt;
}

std::string num(double v) {
    return fmt::format("{}", v + 0.0);
}

const char* kRemedy = "make DELT divide it, or land a step on every instant with the card "
                      "*CSMP SAMPLES EXACT (or --exact-samples)";

} // namespace

// IMPULS(P1, P2): the instants P1 + k*P2 up to FINTIM that a step lands on are the ones it
// fires at. With P2/DELT = p/q in lowest terms and P1 on the grid, that is every q-th instant,
// so the train runs at period q*P2 (0.03 at DELT 0.004: 0.03/0.004 = 15/2, every 0.06).
std::string impuls_fixed_step(const double* a, double delt, double fintim) {
    const double p1 = a[0], p2 = a[1];
    if (!(delt > 0.0) || !(p1 <= fintim) || std::isnan(p2)) return ""; // NaN: not known yet
    std::vector<double> fired;
    long instants = 0;
    for (long k = 0; k < kInstantsChecked; ++k) {
        const double at = p2 > 0.0 ? p1 + static_cast<double>(k) * p2 : p1;
        if (at > fintim * (1 + 1e-12) || (p2 <= 0.0 && k > 0)) break;
        ++instants;
        if (on_grid(at, delt)) fired.push_back(at);
    }
    if (static_cast<long>(fired.size()) == instants) return "";
    const std::string what =
        p2 > 0.0 && !on_grid(p2, delt)
            ? fmt::format("IMPULS period {} is not a multiple of DELT {}", num(p2), num(delt))
            : fmt::format("IMPULS start {} is not a multiple of DELT {}", num(p1), num(delt));
    if (fired.empty())
        return fmt::format("{}: it never fires (none of its {} instants up to FINTIM={} is a "
                           "step time); {}",
                           what, instants, num(fintim), kRemedy);
    if (fired.size() >= 2) {
        const double every = fired[1] - fired[0];
        bool regular = true;
        for (std::size_t i = 2; i < fired.size() && regular; ++i)
            regular = std::fabs(fired[i] - fired[i - 1] - every) <= kOnGrid * delt;
        if (regular)
            return fmt::format("{}: it fires every {} (first at {}), {} of its {} instants up to "
                               "FINTIM={}; {}",
                               what, num(std::round(every / delt) * delt), num(fired[0]),
                               fired.size(), instants, num(fintim), kRemedy);
    }
    return fmt::format("{}: it fires at only {} of its {} instants up to FINTIM={} (first at {}); "
                       "{}",
                       what, fired.size(), instants, num(fintim), num(fired[0]), kRemedy);
}

// PULSE(P, X): on while TIME - T <= P (T the trigger's time, itself a step time), so under
// fixed steps it is on at T, T+DELT, ..., T+m*DELT with m = floor(P/DELT), and off from
// T+(m+1)*DELT: longer than P when P is not a multiple of DELT.
std::string pulse_fixed_step(const double* a, double delt, double) {
    const double width = a[0];
    if (!(delt > 0.0) || !(width > 0.0) || on_grid(width, delt)) return "";
    const double m = std::floor(width / delt + kOnGrid);
    return fmt::format("PULSE width {} is not a multiple of DELT {}: each pulse is on at its "
                       "trigger and {} steps after it, and off {} after the trigger; {}",
                       num(width), num(delt), num(m), num((m + 1) * delt), kRemedy);
}

// DELAY(N, P, X) keeps samples at least P/N apart taken at accepted steps; a fixed step longer
// than P/N keeps one sample a step, P/DELT over the delay instead of N.
std::string delay_fixed_step(const double* a, double delt, double) {
    const double n = a[0], p = a[1];
    if (!(delt > 0.0) || !(n > 0.0) || !(p > 0.0) || delt <= p / n * (1 + 1e-9)) return "";
    return fmt::format("DELAY({}, {}, ...) needs steps of at most P/N = {} to hold {} samples over "
                       "its delay; steps of DELT {} hold {} (X is interpolated between samples {} "
                       "apart); make DELT at most {}",
                       num(n), num(p), num(p / n), num(n), num(delt), num(std::floor(p / delt)),
                       num(delt), num(p / n));
}

} // namespace csmp::stdlib::blocks
