#include "run/simulation.hpp"

#include "output/number_format.hpp"
#include "run/impl_failure.hpp"
#include "run/vm.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace csmp::run {

namespace {
constexpr double kDefaultAbserr = 1.0e-3; // csmp-language.md §4.3 / decisions.md D4
constexpr double kDefaultRelerr = 1.0e-4;
constexpr double kGrowWhenBelow = 1.0 / 32; // error ratio under which RKS doubles its step
} // namespace

Simulator::Simulator(const lower::LoweredModel& model) : m_(model), v_(model.slot_count, 0.0) {
    for (std::size_t i = 0; i < m_.statements.size(); ++i) {
        if (m_.has(m_.statements[i].name)) producer_.emplace(m_.slot(m_.statements[i].name), i);
    }
    const std::size_t n = m_.states.size();
    for (const auto& st : m_.states) {
        state_slots_.push_back(st.state);
        deriv_slots_.push_back(st.deriv);
    }
    y0_.resize(n);
    y_.resize(n);
    k_.assign(5, std::vector<double>(n));
    err_.resize(n);
    k1_.resize(n);
    hist_y_.assign(4, std::vector<double>(n));
    hist_f_.assign(4, std::vector<double>(n));
}

void Simulator::pass(double time, bool keep, PassKind kind, int stage) {
    if (mach_.runaway) return; // an endless loop stopped a pass: the run ends at this step
    v_[lower::kTimeSlot] = time;
    v_[lower::kKeepSlot] = keep ? 1.0 : 0.0;
    mach_.first_pass = kind == PassKind::First;
    mach_.budget = loop_budget_;
    execute(m_.prologue, mach_);
    if (!mach_.runaway) execute(m_.dynamic, mach_);
    ++stats_.passes;
    if (keep) { // RANGE: every accepted point
        for (std::size_t i = 0; i < ranges_.size(); ++i) {
            const double x = v_[range_slots_[i]];
            auto& r = ranges_[i];
            if (x < r.min) r.min = x, r.min_time = time;
            if (x > r.max) r.max = x, r.max_time = time;
        }
    }

    if (mach_.table_warning) report_table_warnings(m_.dynamic);
    if (observer_) [[unlikely]]
        observe(kind, time, keep, stage);
}

void Simulator::observe(PassKind kind, double time, bool keep, int stage) {
    const PassInfo info{kind, stats_.passes, stats_.steps, time, keep, stage, stats_.rejected};
    if (!observer_(info, v_.data())) observer_stop_ = true;
}

void Simulator::execute_section(const lower::Program& p, bool first) {
    if (mach_.runaway) return;
    mach_.first_pass = first;
    mach_.budget = loop_budget_;
    execute(p, mach_);
    if (mach_.table_warning) report_table_warnings(p);
}

// A function generator's first excursion outside its table: one warning per generator.
void Simulator::report_table_warnings(const lower::Program& p) {
    mach_.table_warning = false;
    for (const auto& site : p.sites) {
        double& side = v_[site.side];
        if (side != 1.0 && side != -1.0) continue;
        const auto& st = m_.statements[site.statement];
        if (warn_) {
            warn_({diag::Severity::Warning, st.loc,
                   fmt::format("at TIME={}, the input to function generator {} is {} its table "
                               "(X = {}); the end value is used (INPUT TO FUNCTION GENERATOR {} "
                               "{} SPECIFIED RANGE)",
                               v_[lower::kTimeSlot], site.generator, side < 0 ? "below" : "above",
                               v_[site.input], site.generator, side < 0 ? "BELOW" : "ABOVE"),
                   st.card});
        }
        side *= 2; // reported
    }
}

void Simulator::load_states(const std::vector<double>& y) {
    for (std::size_t i = 0; i < y.size(); ++i)
        v_[state_slots_[i]] = y[i];
}
void Simulator::read_states(std::vector<double>& y) const {
    for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = v_[state_slots_[i]];
}
void Simulator::read_derivs(std::vector<double>& k) const {
    for (std::size_t i = 0; i < k.size(); ++i)
        k[i] = v_[deriv_slots_[i]];
}

void Simulator::start(const RunConfig& rc) {
    // A continued run keeps every slot of the run before (states, memory cells, TIME); the
    // data and TIMER values below are its own.
    if (!rc.continues) std::copy(m_.initial_values.begin(), m_.initial_values.end(), v_.begin());
    start_time_ = rc.continues ? v_[lower::kTimeSlot] : 0.0;
    first_tick_ = rc.continues ? OutputClock(rc.timing).first_tick_after(start_time_) : 1;
    if (rc.continues && m_.has(lower::kRerunFlag)) v_[m_.slot(lower::kRerunFlag)] = 0.0;
    debug_.reset(); // made at the first CALL DEBUG dump of the run (it indexes every name)
    debug_data_.clear();
    for (const auto& [name, value] : rc.data)
        debug_data_.push_back(name);
    rows_emitted_ = 0;

    for (const auto& [name, value] : rc.data) {
        if (m_.has(name)) v_[m_.slot(name)] = value;
    }
    const Timing& t = rc.timing;
    v_[lower::kFintimSlot] = t.fintim;
    v_[lower::kDeltSlot] = t.delt;
    v_[lower::kPrdelSlot] = t.prdel;
    v_[lower::kOutdelSlot] = t.outdel;
    v_[lower::kDelminSlot] = t.delmin;
    v_[lower::kDelmaxSlot] = t.delmax;
    v_[lower::kTimeSlot] = start_time_;
    v_[lower::kKeepSlot] = 0.0;
    stats_ = {};
    observer_stop_ = false;
    k1_saved_ = false;
    located_ = false;
    locate_finish_ = locate_option_ || rc.locate_finish; // --locate-finish, or FINISH ..., LOCATE
    run_number_ = rc.number;
    left_limit_ = HUGE_VAL;
    forced_finish_ = -1;
    bad_derivative_.reset();
    zero_bound_.reset();
    mach_ = Machine{v_.data(), &tables_, &m_.functions, false, false};
    mach_.debug = &Simulator::debug_hook;
    mach_.listing = &listing_;
    mach_.debug_context = this;
    tables_.assign(m_.table_ids.size(), {});
    for (const auto& [name, id] : m_.table_ids) {
        if (auto it = rc.tables.find(name); it != rc.tables.end())
            tables_[id] = {it->second.x, it->second.y};
    }

    print_.clear();
    for (const auto& n : rc.print)
        print_.push_back(m_.slot(n));
    print_names_ = rc.print;
    record_.clear();
    record_names_.clear();
    std::vector<std::string> recorded = output::recorded_names(rc.plots);
    recorded.insert(recorded.end(), rc.prepar.begin(), rc.prepar.end());
    for (const auto& n : recorded) {
        if (std::find(rc.print.begin(), rc.print.end(), n) != rc.print.end() ||
            std::find(record_names_.begin(), record_names_.end(), n) != record_names_.end())
            continue;
        record_.push_back(m_.slot(n));
        record_names_.push_back(n);
    }
    row_.assign(print_.size() + record_.size(), 0.0);
    ranges_.clear();
    range_slots_.clear();
    for (const auto& n : rc.range) {
        ranges_.push_back({n, HUGE_VAL, 0, -HUGE_VAL, 0});
        range_slots_.push_back(m_.slot(n));
    }

    finish_.clear();
    for (const auto& f : rc.finish) {
        Finish x;
        x.var = m_.slot(f.variable);
        if (f.other) {
            x.other = m_.slot(*f.other);
            x.other_name = *f.other;
        }
        x.value = f.value.value_or(0.0);
        x.name = f.variable;
        finish_.push_back(x);
    }
    // A state's bound: its own name on the card, else the name of the block it belongs to (the
    // internal states of LEDLAG, CMPXPL, ... are named "Y#1"), else the card's bare value (the
    // empty name), else CSMP's default.
    auto bound = [&](const std::map<std::string, double>& given, const std::string& state,
                     double fallback) {
        if (auto it = given.find(state); it != given.end()) return it->second;
        if (auto hash = state.find('#'); hash != std::string::npos)
            if (auto it = given.find(state.substr(0, hash)); it != given.end()) return it->second;
        if (auto it = given.find(""); it != given.end()) return it->second;
        return fallback;
    };
    abserr_.resize(m_.states.size());
    relerr_.resize(m_.states.size());
    for (std::size_t i = 0; i < m_.states.size(); ++i) {
        abserr_[i] = bound(rc.abserr, m_.states[i].name, kDefaultAbserr);
        relerr_[i] = bound(rc.relerr, m_.states[i].name, kDefaultRelerr);
    }
}

// A derivative, state or printed value that is NaN or infinite ends the run, naming the
// statement that made it.
bool Simulator::check_finite(double time, Outcome& out) const {
    for (const auto& s : m_.states) {
        const double d = v_[s.deriv], y = v_[s.state];
        if (std::isfinite(d) && std::isfinite(y)) continue;
        const auto& st = m_.statements[s.statement];
        const char* what = std::isfinite(y) ? "derivative" : "value";
        const double bad = std::isfinite(y) ? d : y;
        out.failure =
            Failure{st.loc, st.card,
                    fmt::format("at TIME={}, the {} of {} is {} (check divisions, logarithms "
                                "and square roots feeding it)",
                                time, what, s.name, std::isnan(bad) ? "NaN" : "infinite")};
        return false;
    }
    for (std::size_t i = 0; i < print_.size(); ++i) {
        const double x = v_[print_[i]];
        if (std::isfinite(x)) continue;
        auto it = producer_.find(print_[i]);
        const lower::StatementInfo none;
        const auto& st = it == producer_.end() ? none : m_.statements[it->second];
        out.failure = Failure{st.loc, st.card,
                              fmt::format("at TIME={}, the printed variable {} is {}", time,
                                          print_names_[i], std::isnan(x) ? "NaN" : "infinite")};
        return false;
    }
    return true;
}

// After the KEEP=1 pass of an accepted point: print it when it is a print time or the moment a
// FINISH condition is met, then end the run on a non-finite value or a met condition.
bool Simulator::keep_going(double time, output::RowKind row, const std::vector<output::Writer*>& w,
                           Outcome& out, output::RunEnd& end) {
    // A pass that stopped at a bad subscript is half-evaluated: it is not printed.
    if (runtime_fault(time, out)) {
        end.failed = true;
        return false;
    }
    const bool finished = finish_reached();
    if (finished) row = {true, true}; // the run's last row
    if (row.printed || row.output || steps_wanted_) {
        emit(time, row, w);
        for (const auto* x : w) {
            if (!x->failed()) continue;
            out.output_error = x->error();
            end.failed = true;
            return false;
        }
    }
    if (!check_finite(time, out)) {

        end.failed = true;
        return false;
    }
    if (finished) {
        end.finish_variable = finish_name_;
        end.finish_value = finish_value_;
        return false;
    }
    if (observer_stop_ || (cancel_ && cancel_->load(std::memory_order_relaxed))) {
        out.interrupted = end.interrupted = end.failed = true;
        return false;
    }
    return true;
}

void Simulator::debug_hook(void* self, int count) {
    auto* s = static_cast<Simulator*>(self);
    if (!s->debug_) s->debug_ = std::make_unique<DebugDump>(s->m_, s->debug_data_);

    const std::string text =
        s->debug_->dump(s->v_.data(), count, static_cast<int>(s->rows_emitted_ + 1));
    s->listing_.put(text);
}

// An IMPL loop that did not converge, or a subscript outside its array, in any pass since the
// last accepted point.
bool Simulator::runtime_fault(double time, Outcome& out) {
    if (mach_.runaway) {
        // The model statement the pass was in, and the FORTRAN subprogram the loop is in.
        const auto& caller = *mach_.runaway_caller;
        const auto statement = caller.origin.empty() ? 0 : caller.origin[mach_.runaway_caller_pc];
        const auto& st =
            statement < m_.statements.size() ? m_.statements[statement] : lower::StatementInfo{};
        std::string where = "the procedural code of " + st.name;
        for (const auto& f : m_.functions) {
            if (&f.code == mach_.runaway)
                where = std::string(f.subroutine ? "SUBROUTINE " : "FUNCTION ") + f.name +
                        " (called for " + st.name + ")";
        }
        out.failure = Failure{st.loc, st.card,
                              fmt::format("at TIME={}, a loop in {} ran past {} instructions in "
                                          "one pass; it looks endless (a GO TO back to itself, "
                                          "or an IF that never lets it out)",
                                          time, where, loop_budget_),
                              true};
        mach_.runaway = nullptr;
        return true;
    }
    if (mach_.bad_array) {
        const auto& a = *mach_.bad_array;
        const auto& st = m_.statements[a.statement];
        out.failure = Failure{st.loc, st.card,
                              fmt::format("at TIME={}, subscript {} is outside {}(1-{})", time,
                                          mach_.bad_index, a.name, a.size)};
        mach_.bad_array = nullptr;
        return true;
    }
    if (mach_.failed_loop < 0) return false;
    const auto& loop = mach_.failed_program->loops[static_cast<std::size_t>(mach_.failed_loop)];
    const auto& st = m_.statements[loop.statement];
    out.failure = Failure{st.loc, st.card, unconverged_loop_message(time, st.name, loop, mach_)};
    mach_.failed_loop = -1;
    return true;
}

void Simulator::emit(double time, output::RowKind row,
                     const std::vector<output::Writer*>& writers) {
    // + 0.0 turns a negative zero (-X at X = 0, QNTZR(0.01, 0)) into 0, so every writer, the
    // Python frames and the MAT file alike, says 0 where the CSV does (output::exact).
    for (std::size_t i = 0; i < print_.size(); ++i)
        row_[i] = v_[print_[i]] + 0.0;
    for (std::size_t i = 0; i < record_.size(); ++i)
        row_[print_.size() + i] = v_[record_[i]] + 0.0;
    if (!row.printed && !row.output) { // an accepted step between output rows: for --plot
        output::send_step(writers, time, row_);
        return;
    }
    for (auto* w : writers)
        w->row(time, row_, row);
    ++rows_emitted_;
}

// The step to `time` is taken: the new states, DELT, and the accepted point's KEEP=1 pass.
void Simulator::accept_step(double time, double step) {
    k1_saved_ = false;
    load_states(y_);
    v_[lower::kDeltSlot] = step;
    pass(time, true, PassKind::Accepted);
    ++stats_.steps;
}

void Simulator::embedded_error(const Tableau& tab, double h) {
    for (std::size_t i = 0; i < err_.size(); ++i) {
        double e = 0;
        for (std::size_t s = 0; s < tab.e.size(); ++s)
            e += tab.e[s] * k_[s][i];
        err_[i] = h * e;
    }
}

// A switching or step-bounding site's explicit arguments, read from their slots now.
const double* Simulator::site_args(const lower::SwitchSite& s, double (&args)[8]) const {
    const std::size_t n = std::min<std::size_t>(s.args.size(), 8);
    for (std::size_t k = 0; k < n; ++k)
        args[k] = v_[s.args[k]];
    return args;
}

double Simulator::next_switch(double after) const {
    double best = HUGE_VAL;
    double args[8];
    for (const auto& s : m_.switches) {
        const double* cells = s.cells == ~0u ? nullptr : &v_[s.cells];
        best = std::min(best, s.fn(site_args(s, args), cells, after));
    }
    return best;
}

double Simulator::step_cap(double delmax) const {
    double cap = delmax;
    double args[8];
    for (const auto& s : m_.step_caps)
        cap = std::min(cap, s.cap(site_args(s, args)));
    return cap;
}

void Simulator::rk_stages(const Tableau& tab, double t0, double h,
                          std::vector<std::vector<double>>& k, bool left_limit, bool right_limit) {
    const std::size_t n = y0_.size();
    const double probe = kLimitProbe * h;
    if (k1_saved_) {
        k[0] = k1_; // a retry from the same point: its first stage is known
    } else {
        if (right_limit) pass(t0 + probe, false, PassKind::RightLimit);
        read_derivs(k[0]); // the accepted point's KEEP=1 pass is the first stage (D2)
    }
    for (std::size_t s = 1; s < tab.c.size(); ++s) {
        // The stage's states, straight into the slots (every term, zero coefficients too, in
        // order: the sums round as written).
        const double* a = tab.a[s].data();
        for (std::size_t i = 0; i < n; ++i) {
            double acc = 0;
            for (std::size_t j = 0; j < s; ++j)
                acc += a[j] * k[j][i];
            v_[state_slots_[i]] = y0_[i] + h * acc;
        }
        const double stage_time = t0 + tab.c[s] * h;
        pass(left_limit && tab.c[s] == 1.0 ? stage_time - probe : stage_time, false,
             PassKind::Stage, static_cast<int>(s) + 1);
        read_derivs(k[s]);
    }
    for (std::size_t i = 0; i < n; ++i) {
        double acc = 0;
        for (std::size_t s = 0; s < tab.b.size(); ++s)
            acc += tab.b[s] * k[s][i];
        y_[i] = y0_[i] + h * acc;
    }
}

Simulator::FixedGrid::FixedGrid(const Timing& timing, const OutputClock& output_clock, double start)
    : t(timing), clock(output_clock), steps(std::lround(timing.fintim / timing.delt)),
      stride(std::max(1L, std::lround(output_clock.interval() / timing.delt))),
      first(start > 0 ? std::lround(start / timing.delt) : 0) {}

double Simulator::FixedGrid::time(long n) const {
    if (n == steps) return t.fintim;
    if (n % stride == 0) return clock.time(n / stride);
    return static_cast<double>(n) * t.delt;
}

output::RowKind Simulator::FixedGrid::row(long n) const {
    if (n == steps) return {true, true};
    if (n % stride == 0) return clock.kind(n / stride);
    return {false, false};
}

Outcome Simulator::run(const RunConfig& rc, const std::vector<output::Writer*>& writers) {
    Outcome out;
    start(rc);
    output::RunHeader head;
    head.run = rc.number;
    head.method = std::string(rc.method->name);
    head.delt = rc.timing.delt;
    head.delmin = rc.timing.delmin;
    head.fintim = rc.timing.fintim;
    head.start_time = start_time_;
    head.prdel = rc.timing.prdel;
    head.outdel = rc.timing.outdel;
    head.delmax = rc.timing.delmax;
    head.title = rc.title;
    head.family = rc.family;
    head.names = rc.print;
    head.recorded = record_names_;
    head.plots = rc.plots;
    head.prepar = rc.prepar;
    for (auto* w : writers)
        w->begin_run(head);
    steps_wanted_ = output::wants_steps(writers); // asked once per run, not every step

    output::RunEnd end;
    if (rc.continues) {
        // CONTINUE: no INITIAL, no initial conditions. One KEEP=0 pass at the start TIME gives
        // the derivatives and outputs under the new data (the run before has taken this
        // instant's samples in its last KEEP=1 pass: they are not taken twice).
        pass(start_time_, false, PassKind::Resumed);
        if (rc.method->kind == StepKind::Fixed && rc.method->scheme != Scheme::CvodeBdf &&
            rc.method->scheme != Scheme::CvodeAdams) {
            const double n = std::round(start_time_ / rc.timing.delt);
            if (!same_instant(n * rc.timing.delt, start_time_)) {
                out.failure = Failure{{},
                                      "",
                                      fmt::format("CONTINUE: the run before ended at TIME={}, "
                                                  "which is not a step of DELT={} (METHOD {} "
                                                  "takes fixed steps n*DELT); give a DELT that "
                                                  "divides it, or use a variable-step method",
                                                  start_time_, rc.timing.delt, rc.method->name)};
                end.failed = true;
            }
        }
    } else {
        execute_section(m_.initial, true);
        if (observer_) observe(PassKind::Initial, 0.0, false, 0);
        execute_section(m_.ic, true);
        pass(0.0, false, PassKind::First);
        // Again after the initialisation pass, for initial conditions that DYNAMIC computes
        // (`Y0 = 2.0*A`, `Y = INTGRL(Y0, ...)`); the same values for those from data or INITIAL.
        execute_section(m_.ic, true);
        pass(0.0, true, PassKind::Accepted);
    }
    for (auto& f : finish_)
        f.side = 2;
    if (!end.failed && keep_going(start_time_, {true, true}, writers, out, end)) {
        switch (rc.method->scheme) {
        case Scheme::AdamsBashforth2: run_adams(rc, writers, out, end); break;
        case Scheme::Milne: run_milne(rc, writers, out, end); break;
        case Scheme::CvodeBdf:
        case Scheme::CvodeAdams: run_cvode(rc, writers, out, end); break;
        case Scheme::RungeKutta:
            if (rc.method->kind == StepKind::Fixed)
                run_fixed(rc, writers, out, end);
            else
                run_variable(rc, writers, out, end);
        }
    }
    if (!end.failed && end.finish_variable.empty()) { // the loop reached FINTIM
        end.finish_variable = "TIME";
        end.finish_value = rc.timing.fintim;
    }
    if (!out.failure && !out.interrupted && !out.output_error) {
        execute_section(m_.terminal, false);
        if (observer_) observe(PassKind::Terminal, v_[lower::kTimeSlot], false, 0);
        if (runtime_fault(v_[lower::kTimeSlot], out)) end.failed = true;
    }
    end.start_time = start_time_;
    end.end_time = v_[lower::kTimeSlot];
    end.ranges = ranges_;
    for (auto* w : writers)
        w->end_run(end);

    out.stats = stats_;
    out.finish_located = located_ && !end.failed;
    return out;
}

void Simulator::run_fixed(const RunConfig& rc, const std::vector<output::Writer*>& w, Outcome& out,
                          output::RunEnd& end) {
    const Timing& t = rc.timing;
    const OutputClock clock(t);
    const FixedGrid grid(t, clock, start_time_);
    for (long n = grid.first + 1; n <= grid.steps; ++n) {
        double time = grid.time(n);
        // --exact-samples: a switching instant strictly between two steps gets a step of its
        // own, ending on it (an accepted point, not a row: IMPULS fires, ZHOLD samples there);
        // the step after it ends on the grid again. Instants on the grid (or within
        // kSameInstant of it) change nothing, so a deck whose timing fits DELT runs as without.
        while (rc.exact_samples) {
            const double t0 = v_[lower::kTimeSlot];
            const double event = next_event(t0, time, t.delt);
            if (!(event < time)) break;
            remember_point();
            read_states(y0_);
            rk_stages(*rc.method->tableau, t0, event - t0, k_);
            accept_step(event, event - t0);
            if (!keep_going(event, {false, false}, w, out, end)) return;
        }
        const double t0 = v_[lower::kTimeSlot];
        const double h = rc.exact_samples ? time - t0 : t.delt;
        remember_point();
        read_states(y0_);
        rk_stages(*rc.method->tableau, t0, h, k_);
        accept_step(time, h);
        if (locate_finish_ && finish_met())
            time = locate_crossing(*rc.method->tableau, t0, time, t.delmin);
        if (!keep_going(time, grid.row(n), w, out, end)) return;
    }
}

// RKS: Merson's RK4 (methods.cpp) with its embedded error estimate err_i; a step is accepted
// when err_i <= ABSERR_i + RELERR_i*|y_i| for every integrator, otherwise it is halved and
// repeated. The step doubles after a step whose largest error ratio is below kGrowWhenBelow
// (the estimate scales as h**5), never beyond DELMAX, and is shortened to land exactly on every
// print time and on FINTIM. A step below DELMIN ends the run.
void Simulator::run_variable(const RunConfig& rc, const std::vector<output::Writer*>& w,
                             Outcome& out, output::RunEnd& end) {
    const Timing& t = rc.timing;
    const OutputClock clock(t);
    double h = std::min(t.delt, t.delmax);
    long next_print = first_tick_; // the next output tick
    double time = start_time_;
    bool after_switch = false; // the accepted point is a switching instant
    while (time < t.fintim) {
        const double print_time = clock.time(next_print);
        // The step ends on the next output time or switching instant, whichever comes first.
        const double event = next_event(time, print_time, t.delmax);
        const double target = std::min(print_time, event);
        double step = std::min(h, step_cap(t.delmax));
        bool lands = false;
        if (time + step >= target - kLandingTolerance * step) {
            step = target - time;
            lands = true;
        }
        const bool at_print = lands && target == print_time;
        const bool at_switch = lands && event <= target;
        if (!k1_saved_) remember_point(); // not on a retry: the stage passes changed v_
        read_states(y0_);
        const Tableau& tab = *rc.method->tableau;
        rk_stages(tab, time, step, k_, at_switch, after_switch);
        embedded_error(tab, step);
        std::size_t worst_state = 0;
        const double worst = error_ratio(err_, y_, worst_state);
        if (!(worst <= 1.0)) {
            ++stats_.rejected;
            load_states(y0_);
            h = step / 2;
            if (h < t.delmin) {
                step_too_small(time, t, worst_state, out, end);
                return;
            }
            k1_ = k_[0]; // the retry reuses this point's first stage (copied only now)
            k1_saved_ = true;
            continue;
        }
        after_switch = at_switch;
        if (!(time + step > time)) { // the step is below the spacing of doubles at TIME
            step_too_small(time, t, worst_state, out, end);
            return;
        }
        const double t0 = time;
        time = lands ? target : time + step;
        accept_step(time, step);
        if (locate_finish_ && finish_met()) time = locate_crossing(tab, t0, time, t.delmin);
        if (!keep_going(time, clock.kind_if(at_print, next_print), w, out, end)) return;
        if (at_print) ++next_print;
        if (worst < kGrowWhenBelow && !lands)
            h = std::min(2 * step, t.delmax);
        else if (!lands)
            h = step;
    }
}

double Simulator::error_ratio(const std::vector<double>& err, const std::vector<double>& y,
                              std::size_t& worst) const {
    double ratio_max = 0.0;
    for (std::size_t i = 0; i < err.size(); ++i) {
        const double e = std::fabs(err[i]);
        const double tol = abserr_[i] + relerr_[i] * std::fabs(y[i]);
        const double ratio = tol > 0 ? e / tol : (e > 0 ? HUGE_VAL : 0.0);
        if (!(ratio <= ratio_max)) { // NaN counts as the worst
            ratio_max = ratio;
            worst = i;
        }
    }
    return ratio_max;
}

void Simulator::step_too_small(double time, const Timing& t, std::size_t state, Outcome& out,
                               output::RunEnd& end) {
    const auto& s = m_.states[state];
    const auto& st = m_.statements[s.statement];
    out.failure = Failure{st.loc, st.card,
                          fmt::format("at TIME={}, the step fell below DELMIN={} to meet the error "
                                      "bounds of {} (VARIABLE STEP DELT LESS THAN DELMIN. "
                                      "SIMULATION HALT.)",
                                      time, t.delmin, s.name)};
    end.failed = true;
}

} // namespace csmp::run
