#include "explain/trace.hpp"
#include "explain/statement_text.hpp"
#include "run/methods.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fmt/format.h>

namespace csmp::explain {

namespace {

using lower::Slot;

// A memory-function call of DYNAMIC, watched through its cells: they change only when the
// block commits (decisions.md D2), so a change between two evaluations is a commit.
struct MemoryWatch {
    Slot cells = 0;
    std::size_t count = 0;
    std::string label; // "ZHOLD H"
    std::vector<double> last;
};

// A switching source of DYNAMIC (lower::SwitchSite): its value is computed again from its
// arguments, which the lowering keeps in slots of their own.
struct SourceWatch {
    const lower::SwitchSite* site = nullptr;
    std::string label; // "STEP X2"
    bool on = false;
};

bool time_like(const stdlib::Builtin& b) {
    return b.name == "STEP" || b.name == "RAMP" || b.name == "SINE";
}

class Recorder {
  public:
    Recorder(const pipeline::Translation& t, const TraceOptions& o, Trace& out)
        : lm_(t.lowered), model_(t.model), o_(o), out_(out) {
        for (const auto& name : out.variables)
            slots_.push_back(lm_.slot(name));
        watch_memory();
        for (const auto& site : lm_.switches) {
            if (!site.block) continue;
            sources_.push_back(
                {&site, std::string(site.block->name) + " " + name_of(site.statement)});
        }
    }

    bool observe(const run::PassInfo& info, const double* v) {
        // The simulator counts a rejected step after the attempt's last pass, so the first
        // pass of the retry is the first to see the count grow.
        if (info.rejected > rejected_) {
            rejected_ = info.rejected;
            if (out_.rejections_marked) mark_rejected();
        }
        PassRecord r;
        const bool section =
            info.kind == run::PassKind::Initial || info.kind == run::PassKind::Terminal;
        // Every evaluation updates what was seen, recorded or not, so a change is always
        // against the evaluation just before.
        if (!section) {
            commits(v, r.committed);
            fired(info, v, r.fired);
        } else if (info.kind == run::PassKind::Initial) {
            for (auto& m : memory_)
                m.last.assign(v + m.cells, v + m.cells + m.count);
        }
        if (out_.passes.size() >= o_.passes) return false;
        if (info.kind == run::PassKind::Accepted) step_from_ = info.time;
        // Whole steps: from the first point (not a stage) at or after `from`.
        if (!started_) {
            const bool stage =
                info.kind != run::PassKind::Initial && info.kind != run::PassKind::First &&
                info.kind != run::PassKind::Accepted && info.kind != run::PassKind::Terminal;
            if (stage || !(info.time >= o_.from - 1e-12 * std::max(1.0, std::fabs(o_.from))))
                return true;
            started_ = true;
        }
        // A step's attempt is the passes after the point it starts from (and after its
        // right-limit pass, which a retry reuses as its stage 1).
        const bool starts_attempt =
            info.kind != run::PassKind::Stage && info.kind != run::PassKind::Corrector;
        r.kind = info.kind;
        r.pass = section ? 0 : info.pass;
        r.step = info.step;
        r.time = info.time;
        r.keep = info.keep;
        r.stage = info.stage;
        r.what = pass_description(info, out_.method);
        for (Slot s : slots_)
            r.values.push_back(v[s]);
        out_.passes.push_back(std::move(r));
        if (starts_attempt) attempt_start_ = out_.passes.size();
        return out_.passes.size() < o_.passes;
    }

  private:
    // The recorded passes since the attempt began were a rejected step's.
    void mark_rejected() {
        for (std::size_t k = attempt_start_; k < out_.passes.size(); ++k)
            out_.passes[k].rejected = true;
        if (attempt_start_ < out_.passes.size()) {
            out_.passes.back().last_of_rejected = true;
            out_.passes.back().retried_from = step_from_;
        }
        attempt_start_ = out_.passes.size();
    }

    // A statement by its first output; a procedural block by what it is and all its outputs
    // (statement_name), found by its card's place.
    std::string name_of(std::uint32_t statement) const {
        if (statement >= lm_.statements.size()) return "?";
        const auto& info = lm_.statements[statement];
        for (const auto& sec : model_.sections) {
            for (const auto& st : sec.statements) {
                if (st.procedural && st.loc.line == info.loc.line && st.loc.col == info.loc.col)
                    return "in " + statement_name(st);
            }
        }
        return info.name;
    }

    void watch_memory() {
        const lower::Program& p = lm_.dynamic;
        for (std::size_t pc = 0; pc < p.code.size(); ++pc) {
            const lower::Instr& i = p.code[pc];
            if (i.op != lower::Op::CallMem && i.op != lower::Op::Zhold) continue;
            const stdlib::MemoryFn fn = p.memfns[i.c];
            for (const auto& b : stdlib::all()) {
                if (!b.memory || b.memory->fn != fn) continue;
                // DELAY's samples follow its header; the header changes with every sample.
                memory_.push_back({p.args[i.b + i.n],
                                   static_cast<std::size_t>(b.memory->cells),
                                   std::string(b.name) + " " + name_of(p.origin[pc]),
                                   {}});
                break;
            }
        }
        for (const auto& loop : p.loops)
            memory_.push_back({loop.guess, 1, "IMPL " + name_of(loop.statement), {}});
    }

    void commits(const double* v, std::vector<std::string>& into) {
        for (auto& m : memory_) {
            // NaN != NaN: a cell that stays NaN is unchanged.
            const bool same =
                m.last.size() == m.count &&
                std::equal(m.last.begin(), m.last.end(), v + m.cells, [](double a, double b) {
                    return a == b || (std::isnan(a) && std::isnan(b));
                });
            if (same) continue;
            into.push_back(m.label);
            m.last.assign(v + m.cells, v + m.cells + m.count);
        }
    }

    // The source's value in this evaluation, from its kept arguments and the system slots.
    static double value(const lower::SwitchSite& s, const run::PassInfo& info, const double* v) {
        const stdlib::Builtin& b = *s.block;
        double args[lower::kMaxCallArgs];
        int n = 0;
        for (Slot a : s.args)
            args[n++] = v[a];
        if (b.implicit & stdlib::kTime) args[n++] = v[lower::kTimeSlot];
        if (b.implicit & stdlib::kDelt) args[n++] = v[lower::kDeltSlot];
        if (b.implicit & stdlib::kKeep) args[n++] = v[lower::kKeepSlot];
        if (b.fn) return b.fn(args, n);
        if (b.memory && s.cells != ~0u) {
            // On a copy of its cells, as a stage pass would: nothing changes.
            double cells[16] = {};
            const auto count = std::min<std::size_t>(16, static_cast<std::size_t>(b.memory->cells));
            std::copy(v + s.cells, v + s.cells + count, cells);
            const stdlib::Pass pass{info.kind == run::PassKind::First, false};
            return b.memory->fn(args, n, cells, pass);
        }
        return 0.0;
    }

    void fired(const run::PassInfo& info, const double* v, std::vector<std::string>& into) {
        for (auto& src : sources_) {
            const auto& s = *src.site;
            const double y = value(s, info, v);
            if (s.block->name == "IMPULS") {
                if (y == 1.0) into.push_back(src.label + " fired");
                continue;
            }
            // STEP, RAMP and SINE are on from TIME = P1 (their first argument).
            const bool on = time_like(*s.block) && !s.args.empty()
                                ? v[lower::kTimeSlot] >= v[s.args.front()]
                                : y > 0.0;
            if (on != src.on) into.push_back(src.label + (on ? " on" : " off"));
            src.on = on;
        }
    }

    const lower::LoweredModel& lm_;
    const sema::Model& model_;
    const TraceOptions& o_;
    Trace& out_;
    std::vector<Slot> slots_;
    std::vector<MemoryWatch> memory_;
    std::vector<SourceWatch> sources_;
    bool started_ = false;
    long rejected_ = 0;             // steps rejected so far, as the last pass said
    std::size_t attempt_start_ = 0; // the first record of the step being attempted
    double step_from_ = 0;          // TIME of the last accepted point
};

std::string upper(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string number(double x) {
    return fmt::format("{:.6g}", x + 0.0); // + 0.0: a negative zero reads "0", not "-0"
}

constexpr std::size_t kTableWidth = 120; // a row's events beyond this go under it

} // namespace

std::string pass_description(const run::PassInfo& info, const std::string& method) {
    switch (info.kind) {
    case run::PassKind::Initial: return "INITIAL";
    case run::PassKind::First: return "first pass";
    case run::PassKind::Accepted: return "accepted point";
    case run::PassKind::Stage: return fmt::format("{} stage {}", method, info.stage);
    case run::PassKind::Corrector: return method + " corrector";
    case run::PassKind::Solver: return method + " evaluation";
    case run::PassKind::LeftLimit: return "left limit";
    case run::PassKind::RightLimit: return "right limit";
    case run::PassKind::Resumed: return "CONTINUE start";
    case run::PassKind::Terminal: return "TERMINAL";
    }
    return {};
}

std::string pass_kind_meaning(run::PassKind kind, const std::string& method) {
    const bool cvode = method == "STIFF" || method == "CVADAMS";
    const std::string probe = number(run::kLimitProbe);
    switch (kind) {
    case run::PassKind::Initial:
        return "the INITIAL section, once, before the first pass (not a DYNAMIC pass).";
    case run::PassKind::First:
        return "TIME 0, KEEP=0: gives the memory blocks their first values and computes what "
               "the initial conditions need.";
    case run::PassKind::Accepted:
        return std::string("KEEP=1, at a point the method accepted (TIME 0, then the end of each "
                           "step): only its pass prints, is tested by FINISH and may store "
                           "memory.") +
               (cvode || method == "MILNE" ? ""
                                           : " It is stage 1 of the next step: its derivatives "
                                             "start that step.");
    case run::PassKind::Stage: {
        const std::string stage = "KEEP=0: stage n of a Runge-Kutta step from t0 of length h, at "
                                  "TIME t0 + c_n h with the states of that stage.";
        const run::Method* m = run::find_method(method);
        if (m && m->kind == run::StepKind::Fixed)
            return stage + " A fixed step does not probe switching instants: a stage at one "
                           "sees the inputs after the switch (STEP is on from TIME = P1).";
        return stage + " A step that ends on a switching instant runs its last stage " + probe +
               " h before it, so that it sees the inputs just before the switch (their left "
               "limit).";
    }
    case run::PassKind::Corrector:
        return "KEEP=0: the evaluation at the point Milne's predictor gives, which the corrector "
               "uses.";
    case run::PassKind::Solver:
        return "KEEP=0: an evaluation CVODE asked for (its steps, Newton iterations and "
               "Jacobians, and those of steps it rejected: CVODE does not say which).";
    case run::PassKind::LeftLimit:
        return "KEEP=0: just before a switching instant a step landed on (" + probe +
               " of the step before it): the derivatives before the switch.";
    case run::PassKind::RightLimit:
        if (cvode)
            return "KEEP=0: the pass just after a switching instant, at the instant itself after "
                   "its accepted pass: the sources have switched, so these are the derivatives "
                   "after the switch (their right limit); CVODE starts again from them when they "
                   "jumped.";
        return "KEEP=0: the pass just after a switching instant t0, at TIME t0 + " + probe +
               " h (h the next step), so that stage 1 of the step from t0 sees the inputs after "
               "the switch (their right limit) instead of the accepted point's, computed before "
               "it.";
    case run::PassKind::Resumed:
        return "KEEP=0: where a CONTINUE run starts (the TIME the run before ended), with the new "
               "data: no INITIAL, no initial conditions; the run before took this instant's "
               "samples.";
    case run::PassKind::Terminal: return "the TERMINAL section, once, after the last pass.";
    }
    return {};
}

Trace trace_run(const pipeline::Translation& t, const TraceOptions& options) {
    Trace out;
    out.file = t.sink.file();
    out.from = options.from;
    if (!t.ok) {
        out.error = "the deck did not translate, so nothing runs (see its diagnostics)";
        return out;
    }
    if (t.runs.empty()) {
        out.error = "the deck has no run (no END card with data)";
        return out;
    }
    // A trace is held whole (its columns are as wide as their widest value), so its length is
    // bounded: about 100 bytes a variable a pass. A later window is reached with `from`.
    if (!std::isfinite(options.from)) {
        out.error = fmt::format("--from must be a finite TIME, not {}", options.from);
        return out;
    }
    if (options.passes > kMaxTracePasses) {
        out.error = fmt::format("a trace shows at most {} passes, not {}; start it later with "
                                "--from T to see a later window",
                                kMaxTracePasses, options.passes);
        return out;
    }
    const run::RunConfig& rc = t.runs.front();
    out.run = rc.number;
    out.rejections_marked = !rc.method->cvode();
    out.method = std::string(rc.method->name);
    out.delt = rc.timing.delt;
    for (const auto& name : options.variables.empty() ? rc.print : options.variables) {
        const std::string n = upper(name);
        if (!t.lowered.has(n)) {
            out.error = n + " is not a variable of this model";
            return out;
        }
        out.variables.push_back(n);
    }

    run::Simulator sim(t.lowered);
    // WRITE and CALL DEBUG output is not part of a trace.
    sim.set_listing(output::ListingStream());
    sim.set_loop_budget(options.loop_budget);
    sim.set_cancel(options.cancel);
    Recorder recorder(t, options, out);
    sim.set_pass_observer([&recorder](const run::PassInfo& info, const double* v) {
        return recorder.observe(info, v);
    });
    const run::Outcome outcome = sim.run(rc, {});
    out.cut = outcome.interrupted && out.passes.size() >= options.passes;
    if (outcome.failure) out.failure = outcome.failure->message;
    out.ok = true;
    return out;
}

namespace {

// "stored: ZHOLD H, DELAY D; IMPULS Z fired, STEP U on", or "".
std::string events_of(const PassRecord& r) {
    std::string e;
    for (const auto& c : r.committed)
        e += (e.empty() ? "stored: " : ", ") + c;
    for (std::size_t k = 0; k < r.fired.size(); ++k)
        e += (k == 0 ? (e.empty() ? "" : "; ") : ", ") + r.fired[k];
    return e;
}

// `text` in lines of at most `width` columns (broken after commas), each starting with
// `indent` blanks.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t width) {
    std::string out, line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t cut = text.find(' ', start);
        const std::string word = text.substr(start, cut == std::string::npos ? cut : cut - start);
        if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
            out += std::string(indent, ' ') + line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = cut == std::string::npos ? text.size() : cut + 1;
    }
    if (!line.empty()) out += std::string(indent, ' ') + line + "\n";
    return out;
}

// The legend: each kind of evaluation the trace shows, once, in the order of the cycle.
std::string legend(const Trace& trace) {
    constexpr run::PassKind kOrder[] = {
        run::PassKind::Initial,   run::PassKind::First,      run::PassKind::Accepted,
        run::PassKind::Stage,     run::PassKind::Corrector,  run::PassKind::Solver,
        run::PassKind::LeftLimit, run::PassKind::RightLimit, run::PassKind::Terminal};
    constexpr std::size_t kName = 18; // the descriptions start here
    std::string out;
    bool rejected = false;
    for (run::PassKind kind : kOrder) {
        const PassRecord* seen = nullptr;
        for (const auto& r : trace.passes) {
            rejected = rejected || r.rejected;
            if (r.kind == kind && !seen) seen = &r;
        }
        if (!seen) continue;
        const std::string name =
            kind == run::PassKind::Stage ? trace.method + " stage n" : seen->what;
        const std::string text = wrapped(pass_kind_meaning(kind, trace.method), kName + 2, 100);
        out += fmt::format("  {:<{}}{}", name, kName, text.substr(kName + 2));
    }
    if (rejected)
        out += fmt::format("  {:<{}}{}", "rejected", kName,
                           wrapped("the passes of a step whose error estimate was above ABSERR + "
                                   "RELERR*|Y| for some integrator: its results are thrown away "
                                   "and the step is retried from the same point with half the "
                                   "length (reusing its stage 1).",
                                   kName + 2, 100)
                               .substr(kName + 2));
    if (!trace.rejections_marked)
        out += "  (CVODE rejects steps inside its solver: no pass is marked rejected; `csmp run "
               "--stats` counts them.)\n";
    return out;
}

} // namespace

std::string trace_text(const Trace& trace) {
    if (!trace.ok) return "no trace: " + trace.error + "\n";
    std::string out =
        fmt::format("TRACE of {}: run {}, METHOD {}, DELT {}\n"
                    "{} evaluations from TIME {}, each shown after it ran (its values are those it "
                    "computed):\n",
                    trace.file, trace.run, trace.method, number(trace.delt), trace.passes.size(),
                    number(trace.from));
    out += legend(trace);
    out += "\"stored\" names the memory blocks whose stored values changed in the pass; "
           "\"fired\", \"on\"\nand \"off\" the switching sources that fired or switched in "
           "it.\n\n";
    std::vector<std::size_t> widths;
    std::string head =
        fmt::format("{:>5}  {:<11} {:<17} {:>4}", "pass", "TIME", "evaluation", "KEEP");
    for (const auto& name : trace.variables) {
        widths.push_back(std::max<std::size_t>(12, name.size()));
        head += fmt::format("  {:<{}}", name, widths.back());
    }
    out += head + "  memory and sources\n";
    for (const auto& r : trace.passes) {
        std::string line = fmt::format("{:>5}  {:<11} {:<17} {:>4}",
                                       r.pass > 0 ? std::to_string(r.pass) : std::string("-"),
                                       number(r.time), r.what, r.keep ? 1 : 0);
        for (std::size_t k = 0; k < r.values.size(); ++k)
            line += fmt::format("  {:<{}}", number(r.values[k]), widths[k]);
        // The pass's events after its values when they fit, else on lines of their own.
        const std::string events =
            (r.rejected ? std::string("rejected step") +
                              (r.committed.empty() && r.fired.empty() ? "" : "; ")
                        : std::string()) +
            events_of(r);
        const bool beside = line.size() + 2 + events.size() <= kTableWidth;
        if (beside && !events.empty()) line += "  " + events;
        line.erase(line.find_last_not_of(' ') + 1);
        out += line + "\n";
        if (!beside) out += wrapped(events, 8, 100);
        if (r.last_of_rejected)
            out += fmt::format("        the step from TIME {} was rejected: it is retried from "
                               "there with half the length\n",
                               number(r.retried_from));
    }
    if (trace.cut) out += "(the trace is full: the run was stopped there)\n";
    if (!trace.failure.empty()) out += "the run failed: " + trace.failure + "\n";
    return out;
}

} // namespace csmp::explain
