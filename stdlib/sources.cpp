// Signal sources (csmp-language.md §6.4). The lowering appends TIME as the last argument.
// STEP, RAMP and IMPULS are inline (inline_blocks.hpp).
#include "stdlib/csmp_blocks.hpp"

#include <cmath>

namespace csmp::stdlib::blocks {

// Y = SINE(P1,P2,P3):  Y = 0 for TIME < P1;  Y = sin(P2*(TIME-P1) + P3) for TIME >= P1.
// P1 delay, P2 angular frequency (rad per unit time), P3 phase (rad).
double sine(const double* a, int) {
    const double t = a[3];
    return t >= a[0] ? std::sin(a[1] * (t - a[0]) + a[2]) : 0.0;
}

} // namespace csmp::stdlib::blocks

// Switching instants (registry.hpp NextSwitchFn), so variable-step methods land on them.
namespace csmp::stdlib::blocks {

namespace {
constexpr double kNever = HUGE_VAL;
double first_after(double at, double after) {
    return at > after ? at : kNever;
}
} // namespace

// STEP(P) and RAMP(P) switch at P; SINE(P1,P2,P3) starts at P1.
double step_switch(const double* a, const double*, double after) {
    return first_after(a[0], after);
}

// IMPULS(P1,P2): P1, P1+P2, P1+2*P2, ... (only P1 when P2 <= 0).
double impuls_switch(const double* a, const double*, double after) {
    const double p1 = a[0], p2 = a[1];
    if (after < p1) return p1;
    if (p2 <= 0.0) return kNever;
    double k = std::floor((after - p1) / p2) + 1.0;
    double t = p1 + k * p2;
    if (t <= after) t = p1 + (k + 1.0) * p2; // rounding put us on `after` itself
    return t;
}

// PULSE(P,X): off again at T_trigger + P (cells[0] is T_trigger).
double pulse_switch(const double* a, const double* cells, double after) {
    return cells ? first_after(cells[0] + a[0], after) : kNever;
}

} // namespace csmp::stdlib::blocks
