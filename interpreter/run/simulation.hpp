// The run loop: the evaluation cycle of decisions.md D2 under one integration method.
//
//   TIME = 0:  data applied, INITIAL, initial conditions, DYNAMIC with KEEP=0 (first pass),
//              DYNAMIC with KEEP=1; FINISH armed; output row.
//   each step: the method's stage passes (KEEP=0) from the accepted point; the step is taken;
//              one pass at the new TIME with KEEP=1 (printed, tested by FINISH).
//   at the end: TERMINAL once.
// Fixed-step TIME is n*DELT (output times k*PRDEL) so sampling never drifts (D3).
#pragma once

#include "diag/limits.hpp"
#include "lower/lowering.hpp"
#include "output/writer.hpp"
#include "run/config.hpp"
#include "run/cvode_solver.hpp"
#include "run/debug_dump.hpp"
#include "run/output_clock.hpp"
#include "run/vm.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>

#include <optional>
#include <string>
#include <unordered_map>

namespace csmp::run {

// A step ends on a print time or switching instant when it comes within this fraction of a
// step of it; switching instants are searched from this fraction of DELMAX past TIME.
constexpr double kLandingTolerance = 1e-9;
// Left and right limits at a switching instant are probed this fraction of a step away:
// beyond the 1e-6*DELT that sources allow TIME.
constexpr double kLimitProbe = 1e-5;
// Two instants this close, relative to their size, are one: a PULSE that ends at 0.2+0.1 =
// 0.30000000000000004 ends at the print time 0.3 (a few ulps; far below any step, DELMIN is
// FINTIM*1e-7).
constexpr double kSameInstant = 1e-12;
[[nodiscard]] inline bool same_instant(double a, double b) {
    // (No switch to come is +infinity: it is no instant, and the same as no tick.)
    return a == b || (std::isfinite(a) && std::isfinite(b) &&
                      std::fabs(a - b) <= kSameInstant * std::fmax(std::fabs(a), std::fabs(b)));
}

} // namespace csmp::run
#include <vector>

namespace csmp::analysis {
class Frame; // control-law analysis evaluates single passes (analysis/frame.hpp)
}

namespace csmp::run {

struct Failure {
    diag::SourceLoc loc;
    std::string card;
    std::string message;
    bool loop_budget = false; // a pass spent its loop budget (a host may say how to raise it)
};

struct Stats {
    long steps = 0;
    long rejected = 0;
    long passes = 0;
    std::optional<CvodeCounters> cvode; // METHOD STIFF / CVADAMS: CVODE's own counts
};

struct Outcome {
    std::optional<Failure> failure;
    // A writer could not write (its message names the file): the run stopped there.
    std::optional<std::string> output_error;
    bool interrupted = false; // stopped by the cancel flag (or the pass observer) after a step
    // FINISH's crossing was located within DELMIN (Simulator::set_locate_finish) at the end
    // time of the run.
    bool finish_located = false;
    Stats stats;
};

// What an evaluation of the model is in the cycle of decisions.md D2, for a pass observer.
enum class PassKind : std::uint8_t {
    Initial,    // the INITIAL section, once per run (not a DYNAMIC pass)
    First,      // the initialisation pass at TIME 0 (KEEP=0)
    Accepted,   // the KEEP=1 pass of an accepted point (TIME 0, then after every step)
    Stage,      // a stage evaluation of a Runge-Kutta step (KEEP=0); PassInfo::stage numbers it
    Corrector,  // MILNE: the evaluation at the predicted point (KEEP=0)
    Solver,     // an evaluation CVODE asked for (KEEP=0)
    LeftLimit,  // just before a switching instant (KEEP=0)
    RightLimit, // just after a switching instant (KEEP=0)
    Resumed,    // CONTINUE: the pass where a continued run starts, with its data (KEEP=0)
    Terminal,   // the TERMINAL section, once per run (not a DYNAMIC pass)
};

// One evaluation, as a pass observer sees it (after it ran).
struct PassInfo {
    PassKind kind = PassKind::Initial;
    long pass = 0; // DYNAMIC passes of the run so far, this one included
    long step = 0; // steps accepted before this pass
    double time = 0;
    bool keep = false;
    int stage = 0; // Stage: 2, 3, ... (stage 1 of a step is the accepted point's KEEP=1 pass)
    // Steps rejected so far (Stats::rejected; RKS and MILNE count each when its last pass has
    // run, CVODE's methods only at the end): a rise means the passes since the last accepted
    // point (or its right-limit pass) were a rejected attempt.
    long rejected = 0;
};

// Called after every evaluation with the slot array (LoweredModel::slots); returning false
// stops the run at the end of the step, as the cancel flag does (Outcome::interrupted).
using PassObserver = std::function<bool(const PassInfo&, const double* slots)>;

class Simulator {
  public:
    // A fixed-step run (public for bench/run_bench.cpp, which drives the same grid): `steps` steps
    // of DELT, an output tick every `stride` of them.
    struct FixedGrid {
        const Timing& t;
        const OutputClock& clock;
        long steps, stride;
        long first = 0; // the step the run starts after: 0, or a continued run's start
        // `start`: a continued run's start TIME, a whole number of DELT (Simulator::run checks).
        FixedGrid(const Timing& timing, const OutputClock& output_clock, double start = 0.0);
        // TIME after step n (D3): n*DELT, the output time at a tick, FINTIM last.
        [[nodiscard]] double time(long n) const;
        // The row kind of the point after step n.
        [[nodiscard]] output::RowKind row(long n) const;
    };

    explicit Simulator(const lower::LoweredModel& model);

    // Runs one run of the deck, sending its output rows to every writer.
    Outcome run(const RunConfig& rc, const std::vector<output::Writer*>& writers);

    // Receives the warnings of a run as they happen (function generators out of range).
    void on_warning(std::function<void(const diag::Diagnostic&)> f) { warn_ = std::move(f); }
    // A run stops at the end of the step in which `*flag` becomes true (SIGINT, a host's
    // stop button), with its rows so far: Outcome::interrupted. The flag may be set from
    // another thread or a signal handler.
    void set_cancel(const std::atomic<bool>* flag) { cancel_ = flag; }
    // Where FORTRAN WRITE and CALL DEBUG print: the run's listing (default: stdout).
    void set_listing(const output::ListingStream& to) { listing_ = to; }
    // The instructions one pass may spend in loops (diag::Limits::loop_instructions).
    void set_loop_budget(std::int64_t budget) { loop_budget_ = budget; }
    // Watches every evaluation (`csmp trace`); without one a pass costs one branch more.
    void set_pass_observer(PassObserver f) { observer_ = std::move(f); }
    // FINISH stops at the end of the step in which its condition is met, as CSMP did. With
    // `on`, the step is instead cut back by bisection until the crossing is bracketed within
    // DELMIN, and the run ends at the first time found where the condition holds
    // (Outcome::finish_located). CVODE's methods locate it by root finding either way. A run
    // whose FINISH card says LOCATE (RunConfig::locate_finish) locates without it.
    void set_locate_finish(bool on) { locate_option_ = on; }

    // The slot array after the last run (for tests).
    [[nodiscard]] double value(const std::string& name) const { return v_[m_.slot(name)]; }

  private:
    friend class analysis::Frame;
    struct Finish {
        lower::Slot var = 0;
        std::optional<lower::Slot> other;
        double value = 0;
        int side = 0; // sign of (var - limit) at the first check
        std::string name;
        std::string other_name;                 // the limit's variable, if any
        double before_gap = 0, before_time = 0; // variable - limit at the last unmet check
    };

    void start(const RunConfig& rc);
    // One DYNAMIC pass; `kind` (and a stage's number) only tells the observer.
    void pass(double time, bool keep, PassKind kind, int stage = 0);
    void observe(PassKind kind, double time, bool keep, int stage);
    void load_states(const std::vector<double>& y);
    void read_states(std::vector<double>& y) const;
    void read_derivs(std::vector<double>& k) const;
    // One explicit Runge-Kutta step from the accepted point. When the step ends on a switching
    // instant, `left_limit` makes its end stages see the inputs just before the switch.
    // After a switching instant, `right_limit` makes the first stage see the inputs just after
    // it (one extra pass) instead of reusing the accepted point's derivatives.
    void rk_stages(const Tableau& tab, double t0, double h, std::vector<std::vector<double>>& k,
                   bool left_limit = false, bool right_limit = false);
    void accept_step(double time, double step);
    // err_ = h * sum_s e_s k_s: the embedded error estimate of the step just taken by `tab`.
    void embedded_error(const Tableau& tab, double h);
    // The next switching instant of any source after `after` (+infinity when none).
    [[nodiscard]] double next_switch(double after) const;
    const double* site_args(const lower::SwitchSite& s, double (&args)[8]) const;
    // The next switching instant after `time` (those within kLandingTolerance*`spacing` of it
    // are behind us), or `tick` itself when the instant is the same instant as `tick`: a step
    // that lands on the tick then lands on the switch too (its limits probed), instead of
    // stepping across a jump one ulp away.
    [[nodiscard]] double next_event(double time, double tick, double spacing) const {
        const double event = next_switch(time + kLandingTolerance * spacing);
        return same_instant(event, tick) ? tick : event;
    }
    // The longest step the model's blocks allow now (DELAY: P/N, so that its N samples span
    // P), no longer than `delmax`.
    [[nodiscard]] double step_cap(double delmax) const;
    bool check_finite(double time, Outcome& out) const;
    bool finish_reached();
    // A note: the run ended at TIME `time`, past the crossing of `f` (run/finish.cpp).
    void overshoot_note(const Finish& f, double limit, double time) const;
    // The sign of (variable - limit) of one FINISH condition now.
    [[nodiscard]] int side_of(const Finish& f) const;
    // Whether a FINISH condition holds now (no side effects; the sides are armed already).
    [[nodiscard]] bool finish_met() const;
    // The step from t0 (the model as in snapshot_) met FINISH at t1: bisects with single steps
    // of `tab` from t0 until the crossing is within `delmin`, and leaves the model at the
    // accepted point just past it; returns that time.
    double locate_crossing(const Tableau& tab, double t0, double t1, double delmin);
    // Before a step: remember the accepted point when FINISH crossings are to be located.
    void remember_point() {
        if (locate_finish_ && !finish_.empty()) {
            snapshot_ = v_;
            ranges_saved_ = ranges_;
        }
    }
    // An IMPL loop that did not converge or a subscript outside its array since the last
    // check: the run's failure.
    bool runtime_fault(double time, Outcome& out);
    // `row` says which output the accepted point is a time of (none between output times).
    bool keep_going(double time, output::RowKind row, const std::vector<output::Writer*>& w,
                    Outcome& out, output::RunEnd& end);
    void emit(double time, output::RowKind row, const std::vector<output::Writer*>& writers);
    void run_fixed(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                   output::RunEnd& end);
    void run_variable(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                      output::RunEnd& end);
    void run_adams(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                   output::RunEnd& end);
    void run_milne(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                   output::RunEnd& end);
    // STIFF and CVADAMS (run/cvode_run.cpp).
    void run_cvode(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                   output::RunEnd& end);
    // A model without integrators under CVODE: the passes at every landing time.
    void run_without_states(const RunConfig& rc, const std::vector<output::Writer*>& w,
                            Outcome& out, output::RunEnd& end);
    [[nodiscard]] bool derivatives_jump(const std::vector<double>& before,
                                        const std::vector<double>& after, double h) const;
    void cvode_failure(const RunConfig& rc, const CvodeSolver& solver, double time, Outcome& out,
                       output::RunEnd& end);
    // The model as CVODE sees it (derivatives, FINISH functions, error weights).
    class CvodeBridge;
    // TIME for a CVODE evaluation at t: just before the switching instant the step lands on
    // (its left limit). After the instant no probe is needed: every source switches with
    // TIME >= instant, so an evaluation at the instant already sees its right limit.
    [[nodiscard]] double limit_time(double t) const {
        return t >= left_limit_ ? left_limit_ - left_probe_ : t;
    }

    // Ends the run when a variable step falls below DELMIN, naming the integrator.

    void step_too_small(double time, const Timing& t, std::size_t state, Outcome& out,
                        output::RunEnd& end);
    // Error ratio max_i |err_i| / (ABSERR_i + RELERR_i |y_i|) and the state where it peaks.
    double error_ratio(const std::vector<double>& err, const std::vector<double>& y,
                       std::size_t& worst) const;

    void execute_section(const lower::Program& p, bool first);
    void report_table_warnings(const lower::Program& p);

    const lower::LoweredModel& m_;
    std::vector<double> v_;
    Machine mach_;
    const std::atomic<bool>* cancel_ = nullptr;
    output::ListingStream listing_{stdout};
    PassObserver observer_;
    bool observer_stop_ = false; // the observer asked to stop
    std::int64_t loop_budget_ = diag::Limits{}.loop_instructions;
    std::unique_ptr<DebugDump> debug_;    // CALL DEBUG's dump, made at a run's first dump
    std::vector<std::string> debug_data_; // the run's data names (its PARAMETERS)

    long rows_emitted_ = 0;
    static void debug_hook(void* self, int count);
    std::vector<RuntimeTable> tables_; // by LoweredModel::table_ids
    std::function<void(const diag::Diagnostic&)> warn_;
    std::vector<lower::Slot> print_;
    std::vector<std::string> print_names_;
    std::unordered_map<lower::Slot, std::size_t> producer_; // slot -> statement computing it
    std::vector<double> row_;
    std::vector<lower::Slot> record_; // plotted, not printed
    std::vector<std::string> record_names_;
    std::vector<output::RangeEntry> ranges_;
    // Where this run starts: TIME 0 and tick 1, or where the run it continues ended (CONTINUE).
    double start_time_ = 0.0;
    long first_tick_ = 1;
    bool locate_option_ = false;   // set_locate_finish
    bool locate_finish_ = false;   // this run locates its FINISH crossing
    int run_number_ = 1;           // RunConfig::number, for notes
    bool steps_wanted_ = false;    // a writer takes every accepted step (--plot)
    bool located_ = false;         // this run's FINISH crossing was located
    std::vector<double> snapshot_; // the accepted point before the step (locate_finish_)
    std::vector<output::RangeEntry> ranges_saved_;
    std::vector<lower::Slot> range_slots_;

    std::vector<Finish> finish_;
    std::vector<lower::Slot> state_slots_, deriv_slots_; // per state, as in m_.states
    std::vector<double> y0_, y_;
    std::vector<std::vector<double>> k_;
    std::vector<std::vector<double>> hist_y_, hist_f_; // multistep history, newest last
    std::vector<double> err_;                          // error estimate of the last step, per state
    std::vector<double> k1_; // the first stage at the current point, kept for a retry
    bool k1_saved_ = false;

    std::vector<double> abserr_, relerr_;
    Stats stats_;
    std::string finish_name_;
    double finish_value_ = 0;

    // CVODE runs: the switching instant the current step lands on, a FINISH condition found
    // by root finding, and the first non-finite derivative seen by an evaluation.
    double left_limit_ = HUGE_VAL, left_probe_ = 0;
    int forced_finish_ = -1;
    std::optional<std::size_t> bad_derivative_;
    std::optional<std::size_t> zero_bound_; // RELERR*|y| + ABSERR = 0 for this state
    double bad_derivative_time_ = 0;
};

} // namespace csmp::run
