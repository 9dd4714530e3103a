// Multistep methods (decisions.md D4): ADAMS (second-order Adams-Bashforth, fixed step, started
// by one Heun step) and MILNE (Milne's predictor-corrector, variable step, started by RK4).
// Both keep the KEEP=1 discipline of D2: predictor passes run with KEEP=0, and each accepted
// point gets one KEEP=1 pass, which also gives the derivative the next step needs.
#include "run/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace csmp::run {

// ADAMS:  y(n+1) = y(n) + h/2 * (3 f(n) - f(n-1)), the first step by Heun.
// One pass per step once started.
void Simulator::run_adams(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                          output::RunEnd& end) {
    const Timing& t = rc.timing;
    const std::size_t n = y0_.size();
    const OutputClock clock(t);
    const FixedGrid grid(t, clock, start_time_);
    std::vector<double>& f_prev = hist_f_[0];
    // A continued run (CONTINUE) starts the method again: a Heun step from its start.
    for (long s = grid.first + 1; s <= grid.steps; ++s) {
        const double t0 = v_[lower::kTimeSlot];
        remember_point();
        read_states(y0_);
        if (s == grid.first + 1) {
            rk_stages(*rc.method->tableau, t0, t.delt, k_); // leaves f(n) in k_[0]
        } else {
            read_derivs(k_[0]);
            for (std::size_t i = 0; i < n; ++i)
                y_[i] = y0_[i] + t.delt / 2 * (3 * k_[0][i] - f_prev[i]);
        }
        f_prev = k_[0];
        double time = grid.time(s);
        accept_step(time, t.delt);
        // The crossing by single steps of the starter (Heun) from the accepted point.
        if (locate_finish_ && finish_met())
            time = locate_crossing(*rc.method->tableau, t0, time, t.delmin);
        if (!keep_going(time, grid.row(s), w, out, end)) return;
    }
}

// MILNE, with equal steps h (Merson's RK4 starts it, with its own error test):
//   predictor  P = y(n-3) + 4h/3 * (2 f(n) - f(n-1) + 2 f(n-2))
//   corrector  C = y(n-1) + h/3 * (f(n+1, P) + 4 f(n) + f(n-1))      (Simpson's rule)
//   error      (P - C)/29, tested against ABSERR + RELERR*|C| per integrator.
// Three RK4 steps start it, and start it again whenever the step changes: halved on an error
// failure, doubled at a print time after a step whose error was under 1/32 of the bound. Each
// print interval is divided into equal steps, so every print time is hit exactly.
void Simulator::run_milne(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                          output::RunEnd& end) {
    const Timing& t = rc.timing;
    const OutputClock clock(t);
    const std::size_t n = y0_.size();
    // `h` is the step the error control asks for; `step` the equal step the current history
    // was taken with (h fitted to the interval). A short remainder before a print time or a
    // switch shortens `step`, never `h`.
    double h = std::min(t.delt, t.delmax);
    double history_step = 0.0;
    int history = 0; // points in hist_* taken with history_step (the newest last)
    double worst = 0.0;
    // A continued run (CONTINUE) starts with an empty history: RK4 steps start it again.
    long next_print = first_tick_;
    double time = start_time_;
    auto push_point = [&]() {
        std::rotate(hist_y_.begin(), hist_y_.begin() + 1, hist_y_.end());
        std::rotate(hist_f_.begin(), hist_f_.begin() + 1, hist_f_.end());
        read_states(hist_y_.back());
        read_derivs(hist_f_.back());
        history = std::min(history + 1, 4);
    };
    push_point();
    bool after_switch = false;
    while (time < t.fintim) {
        const double print_time = clock.time(next_print); // the next output tick
        // Equal steps up to the next print time or switching instant (a switch also restarts
        // the history: the derivative jumps there).
        const double event = next_event(time, print_time, t.delmax);
        const double target = std::min(print_time, event);
        const double remaining = target - time;
        const double pieces = std::max(1.0, std::ceil(remaining / step_cap(h) - 1e-9));
        const double step = remaining / pieces;
        if (std::fabs(step - history_step) > 1e-12 * step) {
            history_step = step; // a new step: start again from the current point
            history = 1;
        }
        const bool lands = pieces == 1.0;
        const bool at_print = lands && target == print_time;
        const bool at_switch = lands && event <= target;
        if (!k1_saved_) remember_point();
        read_states(y0_);
        const Tableau& starter = *rc.method->tableau;
        const bool starting = history < 4;
        if (starting) {
            // Merson's RK4, error-tested like every other step.
            rk_stages(starter, time, step, k_, at_switch, after_switch);
            embedded_error(starter, step);
        } else {
            const auto& y = hist_y_;
            const auto& f = hist_f_;
            for (std::size_t i = 0; i < n; ++i)
                y_[i] = y[0][i] + 4 * step / 3 * (2 * f[3][i] - f[2][i] + 2 * f[1][i]);
            load_states(y_);
            // The corrector's evaluation at the predicted point (its left limit at a switch).
            pass(at_switch ? time + step - kLimitProbe * step : time + step, false,
                 PassKind::Corrector);
            read_derivs(k_[1]);
            for (std::size_t i = 0; i < n; ++i) {
                const double c = y[2][i] + step / 3 * (k_[1][i] + 4 * f[3][i] + f[2][i]);
                err_[i] = (y_[i] - c) / 29.0;
                y_[i] = c;
            }
        }
        std::size_t worst_state = 0;
        worst = error_ratio(err_, y_, worst_state);
        if (!(worst <= 1.0)) {
            ++stats_.rejected;
            load_states(y0_);
            k1_ = hist_f_.back(); // the retry starts from the accepted point's derivatives
            k1_saved_ = true;
            h = step / 2;
            history = 1;
            if (h < t.delmin) {
                step_too_small(time, t, worst_state, out, end);
                return;
            }
            continue;
        }
        if (starting) worst = HUGE_VAL; // only a Milne step's error may double the step
        if (!(time + step > time)) {    // the step is below the spacing of doubles at TIME
            step_too_small(time, t, worst_state, out, end);
            return;
        }
        const double t0 = time;
        time = lands ? target : time + step;
        accept_step(time, step);
        // The crossing by single steps of the starter (Merson's RK4) from the accepted point.
        if (locate_finish_ && finish_met()) time = locate_crossing(starter, t0, time, t.delmin);
        push_point();
        after_switch = at_switch;
        if (at_switch) history = 1;
        if (!keep_going(time, clock.kind_if(at_print, next_print), w, out, end)) return;
        if (at_print) {
            ++next_print;
            if (history == 4 && worst < 1.0 / 32 && 2 * h <= t.delmax) h *= 2;
        }
    }
}

} // namespace csmp::run
