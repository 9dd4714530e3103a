// Switching and logic blocks (csmp-language.md §6.3). Pure functions, no memory. LIMIT, INSW,
// FCNSW, QNTZR, DEADSP and COMPAR are inline (inline_blocks.hpp).
#include "stdlib/csmp_blocks.hpp"

#include <cmath>

namespace csmp::stdlib::blocks {

// Y1, Y2 = OUTSW(X1, X2): output switch. X1 < 0: Y1 = X2, Y2 = 0;  X1 >= 0: Y1 = 0, Y2 = X2.
void outsw(const double* a, int, double* out) {
    out[0] = a[0] < 0.0 ? a[1] : 0.0;
    out[1] = a[0] < 0.0 ? 0.0 : a[1];
}

// Logic blocks: an input is "true" when > 0; the result is REAL 0. or 1.
// AND: both true.  NAND: not both.  IOR: either.  NOR: neither.  EOR: exactly one.
// NOT: X <= 0.  EQUIV: both true or both false.
double and_(const double* a, int) {
    return a[0] > 0 && a[1] > 0 ? 1.0 : 0.0;
}
double nand(const double* a, int) {
    return a[0] > 0 && a[1] > 0 ? 0.0 : 1.0;
}
double ior(const double* a, int) {
    return a[0] > 0 || a[1] > 0 ? 1.0 : 0.0;
}
double nor(const double* a, int) {
    return a[0] > 0 || a[1] > 0 ? 0.0 : 1.0;
}
double eor(const double* a, int) {
    return (a[0] > 0) != (a[1] > 0) ? 1.0 : 0.0;
}
double not_(const double* a, int) {
    return a[0] > 0 ? 0.0 : 1.0;
}
double equiv(const double* a, int) {
    return (a[0] > 0) == (a[1] > 0) ? 1.0 : 0.0;
}

// pick(C, A, B) = A if C > 0 else B: the switch dynamic blocks use (MODINT).
double pick(const double* a, int) {
    return a[0] > 0.0 ? a[1] : a[2];
}

} // namespace csmp::stdlib::blocks
