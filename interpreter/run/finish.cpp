// FINISH (docs/language.md 5.4, docs/semantics.md "FINISH: where a run ends"): the conditions
// are tested after every accepted step; the run ends at the first step where a variable reaches
// or crosses its limit. By default (as CSMP did) that is the end of the step, past the crossing,
// and a note says by how much; with `FINISH ..., LOCATE` or --locate-finish the step is cut back
// by bisection until the crossing is bracketed within DELMIN. CVODE's methods end at the root
// its root finding locates (run/cvode_run.cpp).
#include "output/number_format.hpp"
#include "run/simulation.hpp"

#include <cmath>
#include <fmt/format.h>

namespace csmp::run {

// FINISH: stop when a variable reaches or crosses its limit from the side it started on.
bool Simulator::finish_reached() {
    if (forced_finish_ >= 0) { // CVODE's root finding found the crossing: this is the moment
        const auto& f = finish_[static_cast<std::size_t>(forced_finish_)];
        finish_name_ = f.name;
        finish_value_ = v_[f.var];
        forced_finish_ = -1;
        return true;
    }
    const double time = v_[lower::kTimeSlot];
    for (auto& f : finish_) {
        const double limit = f.other ? v_[*f.other] : f.value;
        const int side = side_of(f);
        if (f.side == 2) { // first check, at TIME 0
            f.side = side;
            if (side == 0 && warn_)
                warn_({diag::Severity::Note,
                       {},
                       fmt::format("FINISH {}={} is met already at TIME 0 ({} = {}): the run ends "
                                   "there",
                                   f.name, f.other ? f.other_name : output::exact(limit), f.name,
                                   output::exact(v_[f.var])),
                       ""});
        }
        if (side == 0 || side != f.side) {
            finish_name_ = f.name;
            finish_value_ = v_[f.var];
            if (side != 0 && !located_) overshoot_note(f, limit, time);
            return true;
        }
        f.before_gap = v_[f.var] - limit;
        f.before_time = time;
    }
    return false;
}

// The run ends at the end of the step that crossed the limit, past it. The gap g = variable -
// limit changed sign over the step [t0, t1]; the straight line through (t0, g0) and (t1, g1) is
// zero at t0 + (t1 - t0) * g0 / (g0 - g1): an estimate of the crossing, for the note only.
void Simulator::overshoot_note(const Finish& f, double limit, double time) const {
    if (!warn_) return;
    const double gap = v_[f.var] - limit;
    const double crossing =
        f.before_time + (time - f.before_time) * f.before_gap / (f.before_gap - gap);
    const std::string limit_text = f.other ? f.other_name : output::exact(limit);
    warn_({diag::Severity::Note,
           {},
           fmt::format("run {}: FINISH {}={} ended the run at TIME={}, the end of the step that "
                       "met it, with {} = {}: past its limit by {:.3g} (the crossing is near "
                       "TIME={:.6g}); the last row and TERMINAL show that state. To end at the "
                       "crossing, write LOCATE on the card (FINISH {}={}, LOCATE) or run with "
                       "--locate-finish",
                       run_number_, f.name, limit_text, output::exact(time), f.name,
                       output::exact(v_[f.var]), std::fabs(gap), crossing, f.name, limit_text),
           ""});
}

int Simulator::side_of(const Finish& f) const {
    const double d = v_[f.var] - (f.other ? v_[*f.other] : f.value);
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

bool Simulator::finish_met() const {
    for (const auto& f : finish_) {
        const int side = side_of(f);
        if (f.side != 2 && (side == 0 || side != f.side)) return true;
    }
    return false;
}

// Bisection on the length of one step from t0: [lo, hi] always has FINISH unmet at lo and met
// at hi. Each trial restores the accepted point (states, memory cells, everything) and takes
// one step of `tab` to the middle, with its KEEP=1 pass, as an ordinary step would. The trial
// steps are counted as steps and passes; RANGE sees only the final one.
double Simulator::locate_crossing(const Tableau& tab, double t0, double t1, double delmin) {
    double lo = t0, hi = t1;
    auto step_to = [&](double t) {
        v_ = snapshot_;
        ranges_ = ranges_saved_;
        k1_saved_ = false;
        read_states(y0_);
        rk_stages(tab, t0, t - t0, k_);
        accept_step(t, t - t0);
    };
    while (hi - lo > delmin) {
        const double mid = lo + (hi - lo) / 2;
        if (!(mid > lo && mid < hi)) break; // the spacing of doubles
        step_to(mid);
        (finish_met() ? hi : lo) = mid;
    }
    if (hi != t1) step_to(hi);
    located_ = true;
    return hi;
}

} // namespace csmp::run
