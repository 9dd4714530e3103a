// The hot blocks, inline: the cheap switching, limiting and source blocks a control law calls
// in every pass (LIMIT, QNTZR, INSW, FCNSW, DEADSP, COMPAR, STEP, RAMP, IMPULS, ZHOLD).
//
// One definition serves three callers, so their results cannot drift apart:
//   - the registry (registry.cpp) lists them like every other block;
//   - the VM runs each as an instruction of its own (lower/program.hpp, CSMP_INLINE_BLOCKS)
//     instead of an indirect call through a pointer;
//   - compiled decks (interpreter/native) call them directly: this file is pasted verbatim
//     into the generated source, so it must stay self-contained (only <cmath>, no other csmp
//     header).
#pragma once

#include <cmath>

namespace csmp::stdlib {

// What a memory function learns about the pass it runs in.
struct Pass {
    bool first = false;  // the initialisation pass at TIME 0: cells may be seeded
    bool commit = false; // a KEEP=1 pass: cells may change (never in stage passes, D2)
};

} // namespace csmp::stdlib

namespace csmp::stdlib::blocks {

// Y = LIMIT(P1,P2,X):  Y = P1 for X <= P1;  Y = X for P1 < X < P2;  Y = P2 for X >= P2.
inline double limit(const double* a, int) {
    const double lo = a[0], hi = a[1], x = a[2];
    if (x <= lo) return lo;
    if (x >= hi) return hi;
    return x;
}

// Y = INSW(X1,X2,X3):  Y = X2 for X1 < 0;  Y = X3 for X1 >= 0.
inline double insw(const double* a, int) {
    return a[0] < 0.0 ? a[1] : a[2];
}

// Y = FCNSW(X1,X2,X3,X4):  Y = X2 for X1 < 0;  X3 for X1 = 0;  X4 for X1 > 0.
inline double fcnsw(const double* a, int) {
    if (a[0] < 0.0) return a[1];
    if (a[0] == 0.0) return a[2];
    return a[3];
}

// Y = QNTZR(P, X): quantizer, Y = k*P for (k - 1/2)*P < X <= (k + 1/2)*P. P = 0 passes X.
inline double qntzr(const double* a, int) {
    const double p = a[0], x = a[1];
    if (p == 0.0) return x;
    return p * std::ceil(x / p - 0.5);
}

// Y = DEADSP(P1, P2, X): dead space. X < P1: X - P1;  P1 <= X <= P2: 0;  X > P2: X - P2.
inline double deadsp(const double* a, int) {
    const double lo = a[0], hi = a[1], x = a[2];
    if (x < lo) return x - lo;
    if (x > hi) return x - hi;
    return 0.0;
}

// Y = COMPAR(X1, X2): 0 for X1 < X2, 1 for X1 >= X2.
inline double compar(const double* a, int) {
    return a[0] < a[1] ? 0.0 : 1.0;
}

// Y = STEP(P):  Y = 0 for TIME < P;  Y = 1 for TIME >= P.   Args: P, TIME.
inline double step(const double* a, int) {
    return a[1] >= a[0] ? 1.0 : 0.0;
}

// Y = RAMP(P):  Y = 0 for TIME < P;  Y = TIME - P for TIME >= P.   Args: P, TIME.
inline double ramp(const double* a, int) {
    return a[1] >= a[0] ? a[1] - a[0] : 0.0;
}

// Y = IMPULS(P1, P2): an impulse train starting at P1 with period P2 (a single impulse when
// P2 <= 0): Y = 1 in a KEEP=1 pass whose TIME is within 1e-6*DELT of P1 + k*P2, else 0
// (decisions.md D3, read as "one evaluation point per instant": see docs/semantics.md, "The
// passes at TIME 0"). Neither stage passes nor the TIME-0 initialisation pass (KEEP=0) see it,
// so a sampler triggered by it fires exactly once per instant whatever the method, TIME 0
// included. Args: P1, P2, TIME, DELT, KEEP.
inline double impuls(const double* a, int) {
    const double p1 = a[0], p2 = a[1], t = a[2], delt = a[3], keep = a[4];
    if (keep != 1.0) return 0.0;
    const double tol = 1e-6 * delt;
    if (t < p1 - tol) return 0.0;
    if (p2 <= 0.0) return std::fabs(t - p1) <= tol ? 1.0 : 0.0;
    const double k = std::round((t - p1) / p2);
    return std::fabs(t - (p1 + k * p2)) <= tol ? 1.0 : 0.0;
}

// Y = ZHOLD(X1, X2): zero-order hold. In a KEEP=1 pass with X1 > 0, X2 is sampled: Y = X2 and
// X2 is held; in every other pass Y is the value held (so the TIME-0 initialisation pass, KEEP=0,
// samples nothing even when X1 > 0 there). Y(0) = 0 until the first sample.  cells: [held]
inline double zhold(const double* a, int, double* c, const Pass& p) {
    if (a[0] > 0.0 && p.commit) c[0] = a[1];
    return c[0];
}

// INTEGER ** INTEGER (the IPow instruction): b**e, except that a negative exponent gives
// 1/(b**|e|) truncated toward zero: 0 unless |b| = 1 (and a division by zero for b = 0).
inline double integer_power(double b, double e) {
    if (e >= 0) return std::pow(b, e);
    if (b == 1.0) return 1.0;
    if (b == -1.0) return std::fmod(e, 2.0) == 0.0 ? 1.0 : -1.0;
    return b == 0.0 ? HUGE_VAL : 0.0;
}

} // namespace csmp::stdlib::blocks

// The pure blocks above that run as instructions of their own: X(instruction, function,
// arguments the call passes, implicit inputs included). A call with another argument count (a
// native function of the same name replaces the block and is not this function) stays a Call.
#define CSMP_INLINE_BLOCKS(X)                                                                      \
    X(Limit, limit, 3)                                                                             \
    X(Insw, insw, 3)                                                                               \
    X(Fcnsw, fcnsw, 4)                                                                             \
    X(Qntzr, qntzr, 2)                                                                             \
    X(Deadsp, deadsp, 3)                                                                           \
    X(Compar, compar, 2)                                                                           \
    X(Step, step, 2)                                                                               \
    X(Ramp, ramp, 2)                                                                               \
    X(Impuls, impuls, 5)
