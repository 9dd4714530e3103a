#include "analysis/step_info.hpp"

#include <algorithm>
#include <cmath>

namespace csmp::analysis {

StepInfo step_info(const std::vector<double>& t, const std::vector<double>& y) {
    StepInfo s;
    const std::size_t n = y.size();
    const double yf = y.back(), t0 = t.front();
    const double nan = std::nan("");
    s.steady_state_value = yf;
    if (!std::isfinite(yf) || yf == 0) {
        s.rise_time = s.settling_time = s.settling_min = s.settling_max = nan;
        s.overshoot = s.undershoot = nan;
        s.peak = s.peak_time = HUGE_VAL;
        s.steady_state_value = nan;
        return s;
    }
    const double sg = yf > 0 ? 1.0 : -1.0;
    auto first_reaching = [&](double fraction) {
        for (std::size_t i = 0; i < n; ++i) {
            if (sg * (y[i] - fraction * yf) >= 0) return i;
        }
        return n - 1; // the last sample is yf itself, which reaches any fraction <= 1
    };
    const std::size_t lo = first_reaching(0.1), up = first_reaching(0.9);
    s.rise_time = t[up] - t[lo];
    std::size_t settled = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (std::fabs(y[i] / yf - 1) >= 0.02) settled = i + 1;
    }
    s.settling_time = settled < n ? t[settled] - t0 : nan;
    s.settling_min = std::min(*std::min_element(y.begin() + up, y.end()), yf);
    s.settling_max = std::max(*std::max_element(y.begin() + up, y.end()), yf);
    double y_os = -HUGE_VAL, us_key = HUGE_VAL, y_us = 0;
    for (double v : y) {
        y_os = std::max(y_os, sg * v);
        if (sg * v < us_key) us_key = sg * v, y_us = v;
    }
    const double dy = std::fabs(y_os) - std::fabs(yf);
    s.overshoot = dy > 0 ? std::fabs(100 * dy / yf) : 0.0;
    s.undershoot = sg * y_us < 0 ? -100 * y_us / yf : 0.0;
    std::size_t peak = 0;
    for (std::size_t i = 1; i < n; ++i) {
        if (std::fabs(y[i]) > std::fabs(y[peak])) peak = i;
    }
    s.peak = std::fabs(y[peak]);
    s.peak_time = t[peak] - t0;
    return s;
}

} // namespace csmp::analysis
