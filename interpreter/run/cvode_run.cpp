// METHOD STIFF (CVODE BDF, dense Newton; decisions.md D4) and the extension CVADAMS (CVODE
// Adams-Moulton, fixed-point iteration) under CSMP's evaluation cycle (D2):
//   - every evaluation CVODE asks for (derivatives, difference-quotient Jacobian columns,
//     FINISH functions) is a stage pass with KEEP=0: it may read memory, never change it;
//   - every internal step CVODE accepts gets one KEEP=1 pass at its end: printed at output
//     times, tested by FINISH, the only pass that commits memory;
//   - no step passes an output time or a switching instant (CVodeSetStopTime, D3); at a
//     switching instant the history is dropped (CVodeReInit): the derivative jumps there;
//   - FINISH is CVODE's root finding on (variable - limit), so the run ends at the
//     interpolated crossing, not at the end of the step that passed it.
// Per-integrator RELERR/ABSERR, scaled by kCvodeBoundScale, are CVODE's error weights; DELMAX
// bounds the step, DELMIN (only when the deck gives it) ends the run when the step must go
// below it.
#include "run/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace csmp::run {

namespace {
// CVODE's bound on a state is this share of CSMP's, s*(RELERR_i*|y_i| + ABSERR_i), so that the
// bounds mean about the accuracy RKS gives at them (docs/semantics.md, "The error bounds under
// STIFF and CVADAMS"). CVODE holds the RMS of its local error estimate to the bound, with
// orders up to 5 (BDF) and 12 (Adams): at s = 1 its global error at the default bounds was 20
// to 200 times RKS's on closed-form decks, and Robertson's kinetics failed. Measured against
// closed forms and scipy references at s = 1, 0.01, 0.003, 0.001: at 0.003 the exponential
// decay is at RKS's error (1.2e-6 and 1.5e-6), the oscillator 11 times below it, the stiff
// kinetics decks far below it and Robertson runs without negative concentrations, for
// 1.5 to 3 times the steps of s = 1.
constexpr double kCvodeBoundScale = 0.003;
} // namespace

class Simulator::CvodeBridge final : public CvodeModel {
  public:
    explicit CvodeBridge(Simulator& s) : s_(s) {}

    int derivatives(double t, const double* y, double* dydt) override {
        evaluate(t, y);
        if (s_.mach_.bad_array || s_.mach_.runaway || s_.mach_.failed_loop >= 0)
            return -1; // reported by the run
        for (std::size_t i = 0; i < s_.m_.states.size(); ++i) {
            dydt[i] = s_.v_[s_.m_.states[i].deriv];
            if (!std::isfinite(dydt[i])) {
                s_.bad_derivative_ = i;
                s_.bad_derivative_time_ = t;
                return 1; // CVODE tries a shorter step; repeated, the run fails naming it
            }
        }
        return 0;
    }

    int roots(double t, const double* y, double* g) override {
        evaluate(t, y);
        for (std::size_t i = 0; i < s_.finish_.size(); ++i) {
            const auto& f = s_.finish_[i];
            g[i] = s_.v_[f.var] - (f.other ? s_.v_[*f.other] : f.value);
            if (!std::isfinite(g[i])) return -1;
        }
        return 0;
    }

    int weights(const double* y, double* w) override {
        for (std::size_t i = 0; i < s_.m_.states.size(); ++i) {
            const double bound =
                kCvodeBoundScale * (s_.relerr_[i] * std::fabs(y[i]) + s_.abserr_[i]);
            if (!(bound > 0)) {
                s_.zero_bound_ = i;
                return -1;
            }
            w[i] = 1.0 / bound;
        }
        return 0;
    }

  private:
    void evaluate(double t, const double* y) {
        for (std::size_t i = 0; i < s_.m_.states.size(); ++i)
            s_.v_[s_.m_.states[i].state] = y[i];
        s_.pass(s_.limit_time(t), false, PassKind::Solver);
    }
    Simulator& s_;
};

void Simulator::run_without_states(const RunConfig& rc, const std::vector<output::Writer*>& w,
                                   Outcome& out, output::RunEnd& end) {
    const Timing& t = rc.timing;
    const OutputClock clock(t);
    long next_tick = first_tick_;
    double time = start_time_;
    while (time < t.fintim) {
        const double tick = clock.time(next_tick);
        const double target = std::min(tick, next_event(time, tick, t.delmax));
        const double step = std::min(target - time, t.delmax);
        const bool at_tick = time + step >= tick;
        time = at_tick ? tick : time + step;
        accept_step(time, step);
        if (!keep_going(time, clock.kind_if(at_tick, next_tick), w, out, end)) return;
        if (at_tick) ++next_tick;
    }
}

void Simulator::run_cvode(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                          output::RunEnd& end) {
    if (m_.states.empty()) {
        run_without_states(rc, w, out, end);
        return;
    }
    const Timing& t = rc.timing;
    const OutputClock clock(t);
    CvodeBridge bridge(*this);
    CvodeSolver solver(rc.method->scheme == Scheme::CvodeBdf ? CvodeSolver::Kind::Bdf
                                                             : CvodeSolver::Kind::Adams,
                       m_.states.size(), bridge);
    read_states(y_);
    // DELAY's P/N caps CVODE's steps as it does RKS's (its value at TIME 0: CVODE takes one
    // maximum for the run).
    // A continued run (CONTINUE) starts CVODE again from its start: a fresh history, order 1.
    if (auto why = solver.start(start_time_, y_.data(), static_cast<int>(finish_.size()), t.delmin,
                                step_cap(t.delmax), t.first_step);
        !why.empty()) {
        const auto& st = m_.statements[m_.states.front().statement];
        out.failure = Failure{st.loc, st.card, why};
        end.failed = true;
        return;
    }
    struct Counters { // CVODE's counts reach --stats however the run ends
        Simulator& s;
        const CvodeSolver& solver;
        ~Counters() {
            s.stats_.cvode = solver.counters();
            s.stats_.rejected =
                s.stats_.cvode->error_test_failures + s.stats_.cvode->convergence_failures;
        }
    } counters{*this, solver};

    long next_tick = first_tick_;
    double time = start_time_;
    while (time < t.fintim) {
        const double tick = clock.time(next_tick);
        const double event = next_event(time, tick, t.delmax);
        const double target = std::min(tick, event);
        const bool to_switch = event <= target;
        left_limit_ = to_switch ? target : HUGE_VAL;
        left_probe_ = kLimitProbe * (target - time);
        double reached = time;
        const auto result = solver.step(target, reached, y_.data());
        if (result == CvodeSolver::Result::Failed) {
            cvode_failure(rc, solver, time, out, end);
            return;
        }
        const bool lands = result == CvodeSolver::Result::Stop;
        if (result == CvodeSolver::Result::Root) forced_finish_ = solver.found_root();
        const double step = reached - time;
        time = reached;
        const bool at_switch = lands && to_switch && time < t.fintim;
        if (at_switch) { // the derivatives just before the instant
            load_states(y_);
            pass(limit_time(time), false, PassKind::LeftLimit);
            read_derivs(k_[0]);
        }
        left_limit_ = HUGE_VAL;
        accept_step(time, step);
        const bool at_tick = lands && target == tick;
        if (!keep_going(time, clock.kind_if(at_tick, next_tick), w, out, end)) return;
        if (at_tick) ++next_tick;
        if (at_switch) {
            // The derivatives just after the instant (left_limit_ is reset: TIME itself).
            load_states(y_);
            pass(limit_time(time), false, PassKind::RightLimit);
            read_derivs(k_[1]);
            // Where the derivatives jump, CVODE's history (a polynomial through the smooth
            // solution before the instant) is wrong after it: start again from this point, at
            // order 1. A switch that moves no derivative (an IMPULS that only drives a
            // printed ZHOLD) keeps the history.
            if (!derivatives_jump(k_[0], k_[1], solver.last_step())) continue;
            if (auto why = solver.restart(time, y_.data()); !why.empty()) {
                cvode_failure(rc, solver, time, out, end);
                return;
            }
        }
    }
}

// A jump in dy_i/dt matters when, over a step h, it moves y_i by more than kJumpShare of
// CVODE's error bound s*(ABSERR_i + RELERR_i*|y_i|); below that CVODE's error test absorbs it.
bool Simulator::derivatives_jump(const std::vector<double>& before,
                                 const std::vector<double>& after, double h) const {
    constexpr double kJumpShare = 1e-3;
    for (std::size_t i = 0; i < before.size(); ++i) {
        const double bound = kCvodeBoundScale * (abserr_[i] + relerr_[i] * std::fabs(y_[i]));
        const double moved = std::fabs(after[i] - before[i]) * std::fabs(h);
        if (!(moved <= kJumpShare * bound)) return true; // NaN counts as a jump
    }
    return false;
}

// A failed CVODE step ends the run with the statement to blame: a bad subscript or an
// unconverged IMPL loop, a derivative that stayed NaN or infinite, the step falling below
// DELMIN, or else CVODE's own message with the integrator whose error estimate is worst.
void Simulator::cvode_failure(const RunConfig& rc, const CvodeSolver& solver, double time,
                              Outcome& out, output::RunEnd& end) {
    end.failed = true;
    if (runtime_fault(time, out)) return;
    if (zero_bound_) {
        const auto& s = m_.states[*zero_bound_];
        const auto& st = m_.statements[s.statement];
        out.failure = Failure{st.loc, st.card,
                              fmt::format("at TIME={}, the error bound of {} is zero (RELERR {} "
                                          "and ABSERR {} are both 0 where {} is 0): no step can "
                                          "meet it; give ABSERR {}=... a positive value",
                                          time, s.name, s.name, s.name, s.name, s.name)};
        return;
    }
    if (bad_derivative_) {
        const auto& s = m_.states[*bad_derivative_];
        const auto& st = m_.statements[s.statement];
        const double d = v_[s.deriv];
        out.failure =
            Failure{st.loc, st.card,
                    fmt::format("at TIME={}, the derivative of {} is {} however short "
                                "the step (check divisions, logarithms and square "
                                "roots feeding it)",
                                bad_derivative_time_, s.name, std::isnan(d) ? "NaN" : "infinite")};
        return;
    }
    const std::size_t worst = solver.worst_state();
    const Timing& t = rc.timing;
    if (t.delmin > 0 && std::fabs(solver.last_step()) <= t.delmin * (1 + 1e-9)) {
        step_too_small(time, t, worst, out, end);
        return;
    }
    const auto& s = m_.states[worst];
    const auto& st = m_.statements[s.statement];
    out.failure = Failure{st.loc, st.card,
                          fmt::format("at TIME={}, METHOD {} (SUNDIALS CVODE) failed; the worst "
                                      "local error is in {}: {}",
                                      time, rc.method->name, s.name, solver.error())};
}

} // namespace csmp::run
