#include "analysis/frame.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace csmp::analysis {

namespace {

// The statement named `name` (its first output), if any.
std::optional<std::size_t> statement_of(const lower::LoweredModel& m, const std::string& name) {
    for (std::size_t i = 0; i < m.statements.size(); ++i) {
        if (m.statements[i].name == name) return i;
    }
    return std::nullopt;
}

// One past the last instruction of statement `s` in `p`, or 0 when `p` has none of it.
std::size_t end_of_statement(const lower::Program& p, std::size_t s) {
    std::size_t end = 0;
    for (std::size_t pc = 0; pc < p.origin.size(); ++pc) {
        if (p.origin[pc] == s) end = pc + 1;
    }
    return end;
}

// Inserts `code` before instruction `pos` of `p`, keeping every jump on its instruction: a
// target past `pos` moves with it; a target at `pos` (the end of the statement just before)
// now lands on the inserted code, so a procedural block that jumps to its own end still
// passes through the override.
void insert_code(lower::Program& p, std::size_t pos, const std::vector<lower::Instr>& code,
                 std::uint32_t statement) {
    const auto k = static_cast<std::uint32_t>(code.size());
    for (auto& in : p.code) {
        if ((in.op == lower::Op::Jump || in.op == lower::Op::JumpIfFalse) && in.b > pos) in.b += k;
    }
    for (auto& j : p.jumps) {
        if (j > pos) j += k;
    }
    for (auto& l : p.loops) { // an IMPL loop starting right after the statement excludes it
        if (l.start >= pos) l.start += k;
    }
    p.code.insert(p.code.begin() + static_cast<std::ptrdiff_t>(pos), code.begin(), code.end());
    p.origin.insert(p.origin.begin() + static_cast<std::ptrdiff_t>(pos), k, statement);
}

} // namespace

Frame::Frame(const lower::LoweredModel& model, const std::vector<std::string>& inputs,
             const std::vector<std::string>& opens)
    : model_(std::make_unique<lower::LoweredModel>(model)) {
    auto& m = *model_;
    // The analysis runs interpreted: the inserted instructions are not in any native code.
    for (lower::Program* p : {&m.initial, &m.ic, &m.dynamic, &m.terminal, &m.prologue})
        p->native = nullptr;
    auto fresh = [&m] {
        m.initial_values.push_back(0.0);
        return static_cast<lower::Slot>(m.slot_count++);
    };
    auto add = [&](const std::string& name, PointKind kind) {
        if (!m.has(name))
            throw AnalysisError(fmt::format("{} is not a variable of the deck", name));
        for (const auto& s : m.states) {
            if (s.name == name)
                throw AnalysisError(fmt::format(
                    "{} is an integrator's state (card: {}): an analysis point must be a "
                    "computed variable or a PARAMETER, e.g. the integrator's input",
                    name, m.statements[s.statement].card));
        }
        for (const auto& p : points_) {
            if (p.name == name)
                throw AnalysisError(fmt::format("{} is named twice as an analysis point", name));
        }
        Point p{name, kind, m.slot(name)};
        p.du = fresh();
        if (kind == PointKind::Open) {
            p.held = fresh();
            p.computed = fresh();
        }
        if (auto s = statement_of(m, name))
            p.in_program =
                end_of_statement(m.dynamic, *s) > 0 || end_of_statement(m.prologue, *s) > 0;
        if (kind == PointKind::Open && !p.in_program)
            throw AnalysisError(fmt::format(
                "--open {}: {} is not computed in DYNAMIC, so no loop passes through it", name,
                name));
        points_.push_back(p);
    };
    for (const auto& n : inputs)
        add(n, PointKind::Input);
    for (const auto& n : opens)
        add(n, PointKind::Open);
    sim_ = std::make_unique<run::Simulator>(m);
}

std::vector<std::string> Frame::state_names() const {
    std::vector<std::string> names;
    for (const auto& s : model_->states)
        names.push_back(s.name);
    return names;
}

void Frame::operating_point(const run::RunConfig& rc, double at) {
    if (!std::isfinite(at) || at < 0)
        throw AnalysisError(fmt::format("--at {}: the operating point's TIME must be >= 0", at));
    // A variable that is data (PARAMETER, CONSTANT, INCON) or INITIAL is held: it must be one.
    for (const auto& p : points_) {
        if (p.in_program || rc.data.count(p.name) || statement_of(*model_, p.name)) continue;
        throw AnalysisError(fmt::format(
            "{} is not data (PARAMETER, CONSTANT, INCON) nor computed by a statement of its "
            "own (a system variable, or a later output of a multi-output block): it cannot be "
            "an analysis point yet",
            p.name));
    }
    auto& s = *sim_;
    if (at == 0) { // the run's own start (Simulator::run): INITIAL, IC, the two TIME-0 passes
        s.start(rc);
        s.execute_section(model_->initial, true);
        s.execute_section(model_->ic, true);
        s.pass(0.0, false, run::PassKind::First);
        s.execute_section(model_->ic, true);
        s.pass(0.0, true, run::PassKind::Accepted);
        if (s.mach_.runaway)
            throw AnalysisError("the passes at TIME 0 stopped: a loop spent its budget");
    } else {
        run::RunConfig to = rc;
        to.timing.fintim = at;
        to.finish.clear(); // the deck's FINISH would end the run before the point
        const run::Outcome out = s.run(to, {});
        if (out.failure)
            throw AnalysisError(fmt::format("the run to TIME {} failed: {} (card: {})", at,
                                            out.failure->message, out.failure->card));
        const double reached = s.v_[lower::kTimeSlot];
        if (std::fabs(reached - at) > 1e-9 * std::fmax(1.0, at))
            throw AnalysisError(
                fmt::format("the run to TIME {} ended at TIME {} instead", at, reached));
    }
    base_ = s.v_;
    x0_.resize(model_->states.size());
    s.read_states(x0_);
    time_ = base_[lower::kTimeSlot];
    for (const auto& p : points_) {
        if (p.kind == PointKind::Open) base_[p.held] = base_[p.slot];
    }
    insert_overrides();
}

void Frame::insert_overrides() {
    auto& m = *model_;
    for (const auto& p : points_) {
        if (!p.in_program) continue;
        const std::size_t s = *statement_of(m, p.name);
        lower::Program& prog = end_of_statement(m.dynamic, s) > 0 ? m.dynamic : m.prologue;
        std::vector<lower::Instr> code;
        if (p.kind == PointKind::Input) { // NAME = NAME + du
            code.push_back({lower::Op::Add, 0, p.slot, p.slot, p.du});
        } else { // computed = NAME; NAME = NAME0 + du
            code.push_back({lower::Op::Mov, 0, p.computed, p.slot, 0});
            code.push_back({lower::Op::Add, 0, p.slot, p.held, p.du});
        }
        insert_code(prog, end_of_statement(prog, s), code, static_cast<std::uint32_t>(s));
    }
}

lower::Slot Frame::output_slot(const std::string& name) const {
    if (!model_->has(name))
        throw AnalysisError(fmt::format("--output {}: not a variable of the deck", name));
    for (const auto& p : points_) {
        if (p.kind == PointKind::Open && p.name == name) return p.computed;
    }
    return model_->slot(name);
}

lower::Slot Frame::open_output_slot(std::size_t k) const {
    for (const auto& p : points_) {
        if (p.kind == PointKind::Open && k-- == 0) return p.computed;
    }
    throw AnalysisError("no such opening");
}

void Frame::evaluate(const std::vector<double>& x, const std::vector<double>& du,
                     std::vector<double>& derivs, const std::vector<lower::Slot>& outputs,
                     std::vector<double>& values) {
    auto& s = *sim_;
    std::copy(base_.begin(), base_.end(), s.v_.begin()); // the slot array's buffer stays put
    s.load_states(x);
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const auto& p = points_[k];
        if (p.in_program)
            s.v_[p.du] = du[k];
        else
            s.v_[p.slot] = base_[p.slot] + du[k];
    }
    s.pass(time_, false, run::PassKind::Solver);
    if (s.mach_.runaway)
        throw AnalysisError(
            fmt::format("a pass at TIME {} stopped: a loop spent its budget", time_));
    derivs.resize(x.size());
    s.read_derivs(derivs);
    values.resize(outputs.size());
    for (std::size_t i = 0; i < outputs.size(); ++i)
        values[i] = s.v_[outputs[i]];
}

} // namespace csmp::analysis
