// Step-response metrics of a recorded signal, with python-control's step_info definitions for
// time-series data (control/timeresp.py), the final value yf being the last sample:
//
//   RiseTime     t(first y >= 0.9 yf) - t(first y >= 0.1 yf)   (>= in the sign of yf)
//   SettlingTime t just after the last sample with |y/yf - 1| >= 0.02
//   Overshoot    100 (max(sgn(yf) y) - |yf|) / |yf| when positive, else 0
//   Undershoot   -100 y_min / yf when y_min (by sgn(yf) y) has the other sign, else 0
//   Peak, PeakTime  max |y| and the first time it occurs
// Times are measured from the first sample (python-control's T[0] = 0). The metrics have the
// resolution of the samples: a time is a sample's time, so at most one sample spacing off the
// continuous response's.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace csmp::analysis {

struct StepInfo {
    // NaN where undefined (a final value of 0 or not finite), as in python-control.
    double rise_time = 0, settling_time = 0, settling_min = 0, settling_max = 0;
    double overshoot = 0, undershoot = 0, peak = 0, peak_time = 0, steady_state_value = 0;
};

// `t` and `y` of equal length, at least one sample.
StepInfo step_info(const std::vector<double>& t, const std::vector<double>& y);

} // namespace csmp::analysis
