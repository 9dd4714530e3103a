// Why an IMPL loop failed, with its last iterates. Plain substitution Y <- F(Y) converges
// (locally) exactly when the loop contracts, |F'(Y*)| < 1 at the solution Y*: the error is
// multiplied by about F'(Y*) each iteration. The slope the message gives is the divided
// difference of the last two iterates, (F(y_k) - F(y_k-1)) / (y_k - y_k-1), F' between them.
#include "run/impl_failure.hpp"

#include <cmath>
#include <fmt/format.h>

namespace csmp::run {

namespace {

std::string list(const double* x, int n) {
    std::string s;
    for (int k = 0; k < n; ++k)
        s += fmt::format("{}{:.6g}", k ? ", " : "", x[k]);
    return s;
}

} // namespace

std::string unconverged_loop_message(double time, const std::string& y,
                                     const lower::ImplicitLoopInfo& loop, const Machine& m) {
    constexpr int n = Machine::kLoopTrail;
    const std::string& f = loop.fofy_name;
    std::string text = fmt::format("at TIME={}, the implicit loop of {} did not converge in {} "
                                   "iterations (EXCEEDED MAXIMUM ITERATIONS ON IMPLICIT LOOP). "
                                   "The last iterates: {} = {}; {} = {}",
                                   time, y, lower::kMaxImplicitIterations, y, list(m.trail_y, n), f,
                                   list(m.trail_fofy, n));
    const double dy = m.trail_y[n - 1] - m.trail_y[n - 2];
    const double slope = (m.trail_fofy[n - 1] - m.trail_fofy[n - 2]) / dy;
    if (loop.secant)
        return text + fmt::format(". IMPLSC's secant steps did not settle: check that {} - {} "
                                  "has a root near the first guess (IMPLSC's first argument) "
                                  "and that ERRB is above the rounding error of {}",
                                  f, y, f);
    text += fmt::format(". IMPL iterates {} = {} by plain substitution, which converges only where "
                        "the loop contracts: |d{}/d{}| < 1 at the solution",
                        y, f, f, y);
    if (dy != 0 && std::isfinite(slope))
        text +=
            fmt::format(" (between the last two iterates d{}/d{} is about {:.3g})", f, y, slope);
    return text + fmt::format(". Write {} = IMPLSC(...) with the same arguments to solve the loop "
                              "by the secant method, which does not need it to contract "
                              "(docs/language.md 3.6)",
                              y);
}

} // namespace csmp::run
