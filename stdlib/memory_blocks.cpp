// Memory functions (csmp-language.md §6.1, §6.4): their cells keep values between passes and
// change only in KEEP=1 passes (decisions.md D2), so Runge-Kutta stage passes cannot corrupt
// them. Arguments are as written, then the implicit TIME/DELT the registry row asks for.
// ZHOLD is inline (inline_blocks.hpp).
#include "stdlib/csmp_blocks.hpp"

#include <cmath>
#include <cstdint>

namespace csmp::stdlib::blocks {

// Y = DERIV(IC, X): dX/dt by the difference quotient over the last accepted step,
//   Y = (X - X_prev)/(TIME - T_prev),  Y(0) = IC.   cells: [X_prev, T_prev, Y_prev]
double deriv(const double* a, int, double* c, const Pass& p) {
    const double x = a[1], t = a[2];
    if (p.first) {
        c[0] = x;
        c[1] = t;
        c[2] = a[0];
        return a[0];
    }
    if (!(t > c[1])) return c[2];
    const double y = (x - c[0]) / (t - c[1]);
    if (p.commit) {
        c[0] = x;
        c[1] = t;
        c[2] = y;
    }
    return y;
}

// Y = DELAY(N, P, X): pure delay, Y(TIME) = X(TIME - P), by linear interpolation in a ring of
// N+1 samples of X taken at the accepted points at least P/N apart. Y = 0 while TIME < P.
// cells: [count, head, last sample time, unused, (t, x) * (N+1)]
namespace {
constexpr int kDelayHeader = 4;
int delay_points(const double* a) {
    return static_cast<int>(a[0]) + 1;
}
} // namespace

// Samples are taken at accepted points only, so a variable step longer than P/N would leave
// the ring with fewer than N samples over P (DELAY(100, 1.0, X) at DELMAX 0.25 holds 4): the
// step is capped at P/N, which makes N the resolution blocks.md promises. N or P <= 0: no cap.
double delay_max_step(const double* a) {
    const double n = a[0], p = a[1];
    return n > 0.0 && p > 0.0 ? p / n : HUGE_VAL;
}

double delay_output(const double* a, int, double* c, const Pass&) {
    const double p = a[1], t = a[3]; // args: N, P, X, TIME (the prologue passes X as 0)
    const double target = t - p;
    const int count = static_cast<int>(c[0]);
    if (target < 0.0 || count == 0) return 0.0;
    const int cap = delay_points(a);
    const int head = static_cast<int>(c[1]); // index of the oldest sample
    const double* s = c + kDelayHeader;
    auto time_at = [&](int k) { return s[2 * ((head + k) % cap)]; };
    auto value_at = [&](int k) { return s[2 * ((head + k) % cap) + 1]; };
    if (target <= time_at(0)) return value_at(0);
    if (target >= time_at(count - 1)) return value_at(count - 1);
    int lo = 0, hi = count - 1; // time_at(lo) < target < time_at(hi)
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        (time_at(mid) <= target ? lo : hi) = mid;
    }
    const double t0 = time_at(lo), t1 = time_at(hi);
    return value_at(lo) + (value_at(hi) - value_at(lo)) * (target - t0) / (t1 - t0);
}

double delay_record(const double* a, int, double* c, const Pass& p) {
    if (!p.commit) return 0.0;
    const int cap = delay_points(a);
    const double spacing = a[1] / a[0], x = a[2], t = a[3];
    int count = static_cast<int>(c[0]);
    if (count > 0 && t < c[2] + spacing * (1.0 - 1e-9)) return 0.0;
    double* s = c + kDelayHeader;
    const int head = static_cast<int>(c[1]);
    const int slot = (head + count) % cap;
    s[2 * slot] = t;
    s[2 * slot + 1] = x;
    if (count < cap) {
        c[0] = count + 1;
    } else {
        c[1] = (head + 1) % cap; // the oldest sample falls out
    }
    c[2] = t;
    return 0.0;
}

// Y = HSTRSS(IC, P1, P2, X): hysteresis (backlash) with the band [P1, P2]:
//   X rising  and Y_prev <= X - P2:  Y = X - P2   (the upper edge drives Y)
//   X falling and Y_prev >= X - P1:  Y = X - P1   (the lower edge drives Y)
//   otherwise                        Y = Y_prev
// Y(0) = IC, even outside the band: only a moving X takes Y up.  cells: [Y_prev, X_prev]
double hstrss(const double* a, int, double* c, const Pass& p) {
    const double lo = a[1], hi = a[2], x = a[3];
    if (p.first) {
        c[0] = a[0];
        c[1] = x;
        return a[0];
    }
    double y = c[0];
    if (x > c[1] && y <= x - hi) {
        y = x - hi;
    } else if (x < c[1] && y >= x - lo) {
        y = x - lo;
    }
    if (p.commit) {
        c[0] = y;
        c[1] = x;
    }
    return y;
}

// Y = RST(X1, X2, X3): resettable flip-flop. X1 > 0: Y = 0 (reset); else X2 > 0: Y = 1 (set);
// else X3 > 0: Y toggles; else Y holds. Y(0) = 0.   cells: [Y_prev]
double rst(const double* a, int, double* c, const Pass& p) {
    double y = c[0];
    if (a[0] > 0.0)
        y = 0.0;
    else if (a[1] > 0.0)
        y = 1.0;
    else if (a[2] > 0.0)
        y = 1.0 - c[0];
    if (p.commit) c[0] = y;
    return y;
}

// Y = PULSE(P, X): a unit pulse at least P long, started by the trigger X > 0 and kept on while
// X > 0: Y = 1 while TIME <= T_trigger + P (the end instant is still on, S ex.2), else 0.
// cells: [T_trigger (or -1e300 before the first trigger)]
double pulse(const double* a, int, double* c, const Pass& p) {
    const double width = a[0], x = a[1], t = a[2], delt = a[3];
    if (p.first) c[0] = -1.0e300;
    double start = c[0];
    if (x > 0.0) {
        start = t;
        if (p.commit) c[0] = t;
    }
    return t - start <= width + 1e-6 * delt ? 1.0 : 0.0;
}

// Noise. IBM's Scientific Subroutine Package generators, so a seed gives the sequence CSMP users
// knew: RANDU  IX <- IX*65539 mod 2**31, U = IX * 2**-31 (exactly, so U < 1 always);
// GAUSS = (sum of 12 U - 6)*SD + MEAN.
// A new value is drawn at each accepted step (KEEP=1, TIME > the last draw); stage passes see
// the value of the step.   cells: [IX, value, time of the last draw]
namespace {
double randu(double& ix) {
    auto x = static_cast<std::uint64_t>(ix);
    x = (x * 65539u) % 2147483648u;
    ix = static_cast<double>(x);
    return static_cast<double>(x) / 2147483648.0; // SSP's 0.4656613E-9 rounded 2**-31 upward
}
double gauss_draw(double& ix, double mean, double sd) {
    double sum = 0.0;
    for (int i = 0; i < 12; ++i)
        sum += randu(ix);
    return (sum - 6.0) * sd + mean;
}
// An odd positive seed, as RANDU requires.
double seed_of(double p) {
    const double m = std::isfinite(p) ? std::fmod(std::fabs(std::trunc(p)), 2147483648.0) : 1.0;
    return static_cast<double>(static_cast<std::uint64_t>(m) | 1u);
}
} // namespace

// Y = RNDGEN(P): uniform noise on (0,1), seed P (an odd integer).
double rndgen(const double* a, int, double* c, const Pass& p) {
    const double t = a[1];
    if (p.first) {
        c[0] = seed_of(a[0]);
        c[1] = randu(c[0]);
        c[2] = t;
    } else if (p.commit && t > c[2]) {
        c[1] = randu(c[0]);
        c[2] = t;
    }
    return c[1];
}

// Y = GAUSS(P1, P2, P3): normal noise, seed P1, mean P2, standard deviation P3.
double gauss(const double* a, int, double* c, const Pass& p) {
    const double t = a[3];
    if (p.first) {
        c[0] = seed_of(a[0]);
        c[1] = gauss_draw(c[0], a[1], a[2]);
        c[2] = t;
    } else if (p.commit && t > c[2]) {
        c[1] = gauss_draw(c[0], a[1], a[2]);
        c[2] = t;
    }
    return c[1];
}

// ZHOLD and DELAY outputs are known at the start of a pass (decisions.md D6): they break
// algebraic loops. ZHOLD still gives its new sample at once to the statements sorted after it.
const MemoryBlock zhold_block{1, 0, zhold, nullptr, true};
const MemoryBlock deriv_block{3, 0, deriv, nullptr, false};
const MemoryBlock delay_block{kDelayHeader, 2, delay_record, delay_output, true};
const MemoryBlock hstrss_block{2, 0, hstrss, nullptr, false};
const MemoryBlock rst_block{1, 0, rst, nullptr, false};
const MemoryBlock pulse_block{1, 0, pulse, nullptr, false};
const MemoryBlock rndgen_block{3, 0, rndgen, nullptr, false};
const MemoryBlock gauss_block{3, 0, gauss, nullptr, false};

} // namespace csmp::stdlib::blocks
