#include "analysis/margins.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace csmp::analysis {

std::complex<double> loop_gain(const Linearization& lin, double w) {
    return -transfer(lin, 0, 0, {0.0, w});
}

namespace {

// A root of `f` between a and b (f(a), f(b) of opposite signs or one of them 0), by bisection
// in log w to 1e-13 relative.
template <class F> double bisect(F f, double a, double b) {
    double fa = f(a);
    if (fa == 0) return a;
    for (int k = 0; k < 200 && (b - a) > 1e-13 * b; ++k) {
        const double c = std::sqrt(a * b);
        const double fc = f(c);
        if (fc == 0) return c;
        if ((fc < 0) == (fa < 0))
            a = c, fa = fc;
        else
            b = c;
    }
    return std::sqrt(a * b);
}

// The minimum of `f` in [a, b] by golden sections in log w.
template <class F> double golden(F f, double a, double b) {
    const double r = (std::sqrt(5.0) - 1) / 2;
    double la = std::log(a), lb = std::log(b);
    double l1 = lb - r * (lb - la), l2 = la + r * (lb - la);
    double f1 = f(std::exp(l1)), f2 = f(std::exp(l2));
    for (int k = 0; k < 200 && (lb - la) > 1e-13; ++k) {
        if (f1 < f2)
            lb = l2, l2 = l1, f2 = f1, l1 = lb - r * (lb - la), f1 = f(std::exp(l1));
        else
            la = l1, l1 = l2, f1 = f2, l2 = la + r * (lb - la), f2 = f(std::exp(l2));
    }
    return std::exp((la + lb) / 2);
}

} // namespace

Margins margins(const Linearization& lin) {
    double lo = HUGE_VAL, hi = 0;
    for (const auto& e : lin.eigenvalues) {
        if (e.wn > 0) lo = std::fmin(lo, e.wn), hi = std::fmax(hi, e.wn);
    }
    if (hi == 0) lo = hi = 1.0;
    const double w0 = lo * 1e-4, w1 = hi * 1e4;
    const int n = static_cast<int>(std::ceil(200 * std::log10(w1 / w0)));
    std::vector<double> w(n + 1);
    std::vector<std::complex<double>> l(n + 1);
    for (int k = 0; k <= n; ++k) {
        w[k] = w0 * std::pow(w1 / w0, double(k) / n);
        l[k] = loop_gain(lin, w[k]);
    }
    auto im = [&](double x) { return loop_gain(lin, x).imag(); };
    auto mag1 = [&](double x) { return std::abs(loop_gain(lin, x)) - 1.0; };
    auto dist = [&](double x) { return std::abs(1.0 + loop_gain(lin, x)); };

    Margins out;
    double best_gm = HUGE_VAL, best_pm = HUGE_VAL, best_sm = HUGE_VAL;
    for (int k = 0; k < n; ++k) {
        const auto a = l[k], b = l[k + 1];
        // The Nyquist curve meets the real axis: a sign change of Im L (a grid point exactly on
        // the axis counts once, at its left interval).
        if ((a.imag() < 0) != (b.imag() < 0) || a.imag() == 0) {
            const double wx = bisect(im, w[k], w[k + 1]);
            const auto lx = loop_gain(lin, wx);
            if (lx.real() <= 0 && std::isfinite(lx.real())) {
                const double gm = 1.0 / std::abs(lx);
                if (std::fabs(std::log(gm)) < std::fabs(std::log(best_gm)) || !out.gain_margin) {
                    best_gm = gm;
                    out.gain_margin = gm;
                    out.gain_margin_db = 20 * std::log10(gm);
                    out.phase_crossover = wx;
                }
            }
        }
        if ((std::abs(a) < 1) != (std::abs(b) < 1)) {
            const double wx = bisect(mag1, w[k], w[k + 1]);
            const double deg = std::arg(loop_gain(lin, wx)) * 180 / std::numbers::pi;
            const double pm = std::fmod(std::fmod(deg, 360.0) + 360.0, 360.0) - 180.0;
            if (std::fabs(pm) < std::fabs(best_pm)) {
                best_pm = pm;
                out.phase_margin_deg = pm;
                out.gain_crossover = wx;
                double dm = pm * std::numbers::pi / 180 / wx;
                if (dm < 0) dm += 2 * std::numbers::pi / wx;
                out.delay_margin = dm;
            }
        }
        // A local minimum of |1 + L| inside (w[k-1], w[k+1]).
        if (k > 0 && std::abs(1.0 + a) <= std::abs(1.0 + l[k - 1]) &&
            std::abs(1.0 + a) < std::abs(1.0 + b)) {
            const double wx = golden(dist, w[k - 1], w[k + 1]);
            const double sm = dist(wx);
            if (sm < best_sm) {
                best_sm = sm;
                out.stability_margin = sm;
                out.stability_margin_frequency = wx;
            }
        }
    }
    return out;
}

} // namespace csmp::analysis
