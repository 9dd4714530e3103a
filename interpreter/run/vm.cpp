#include "run/vm.hpp"

#include "output/fortran_format.hpp"

#include <algorithm>
#include <cmath>

namespace csmp::run {

namespace {
using lower::kMaxCallArgs; // the lowering refuses calls with more arguments

// INTEGER ** INTEGER: 1/(b**|e|) truncates to 0 for a negative exponent unless |b| = 1.
// A call's arguments, from the slots `list` names, into one buffer.
inline void gather(double* buf, const double* v, const lower::Slot* list, int n) {
    for (int k = 0; k < n; ++k)
        buf[k] = v[list[k]];
}

double integer_power(double b, double e) {
    if (e >= 0) return std::pow(b, e);
    if (b == 1.0) return 1.0;
    if (b == -1.0) return std::fmod(e, 2.0) == 0.0 ? 1.0 : -1.0;
    return b == 0.0 ? HUGE_VAL : 0.0;
}

double table_lookup(const lower::TableSite& site, double x, Machine& m, bool commit) {
    const RuntimeTable& t = (*m.tables)[site.table];
    int side = 0;
    const double y = site.fn(t.x.data(), t.y.data(), static_cast<int>(t.x.size()), x, side);
    double* v = m.v;
    if (side != 0 && v[site.side] == 0.0 && (commit || m.first_pass)) {
        v[site.side] = side;
        v[site.input] = x;
        m.table_warning = true;
    }
    return y;
}
// A budget spent: the runaway is recorded (its caller is this program until a CallDeck above
// it says otherwise).
[[gnu::noinline]] void out_of_budget(const lower::Program& p, std::size_t pc, Machine& m) {
    m.runaway = m.runaway_caller = &p;
    m.runaway_pc = m.runaway_caller_pc = static_cast<std::uint32_t>(pc);
}

// Jumps from `pc` to instruction `target`: pc becomes the value the loop's ++pc turns into
// target (in size_t: a jump to 0 wraps to SIZE_MAX and back to 0; in the 32-bit operand type it
// left the program). A backward jump repeats the instructions between them and charges them
// to the pass's loop budget; false (the runaway recorded) when that budget is spent.
inline bool jump(const lower::Program& p, std::size_t& pc, std::uint32_t target, Machine& m) {
    if (target <= pc) {
        m.budget -= static_cast<std::int64_t>(pc - target + 1);
        if (m.budget < 0) {
            out_of_budget(p, pc, m);
            return false;
        }
    }
    pc = static_cast<std::size_t>(target) - 1;
    return true;
}

} // namespace

// The rarely run instructions, out of the hot loop's way (its switch stays compact).
// False when the pass must stop (a subscript outside its array).
[[gnu::noinline]] bool execute_rare(const lower::Program& p, const lower::Instr& i, Machine& m) {
    using lower::Op;
    double* v = m.v;
    const lower::Slot* args = p.args.data();
    switch (i.op) {
    case Op::LoadIndexed:
    case Op::StoreIndexed: {
        const lower::ArrayRef& a = p.arrays[i.c];
        const double k = std::trunc(v[i.b]);
        if (!(k >= 1 && k <= a.size)) { // also NaN
            m.bad_array = &a;
            m.bad_index = v[i.b];
            return false;
        }
        const lower::Slot at = a.base + static_cast<lower::Slot>(k) - 1;
        if (i.op == Op::LoadIndexed)
            v[i.a] = v[at];
        else
            v[at] = v[i.a];
        break;
    }
    case Op::Debug: {
        // From TIME >= T on, the next N passes are dumped.
        if (v[lower::kTimeSlot] >= v[i.c] && v[i.a] < v[i.b] && m.debug) {
            v[i.a] += 1;
            m.debug(m.debug_context, static_cast<int>(v[i.a]));
        }
        break;
    }
    case Op::Write: {
        double buf[kMaxCallArgs];
        gather(buf, v, args + i.b, i.n);
        if (m.listing) output::write_formatted(*m.listing, p.formats[i.c], buf, i.n);
        break;
    }

    default: break;
    }
    return true;
}

void execute(const lower::Program& p, Machine& m) {
    using lower::Op;
    double* v = m.v;
    const lower::Slot* args = p.args.data();
    const stdlib::Pass pass{m.first_pass, v[lower::kKeepSlot] == 1.0};
    const std::size_t size = p.code.size();
    for (std::size_t pc = 0; pc < size; ++pc) {
        const lower::Instr& i = p.code[pc];
        switch (i.op) {
        case Op::Mov: v[i.a] = v[i.b]; break;
        case Op::Add: v[i.a] = v[i.b] + v[i.c]; break;
        case Op::Sub: v[i.a] = v[i.b] - v[i.c]; break;
        case Op::Mul: v[i.a] = v[i.b] * v[i.c]; break;
        case Op::Div: v[i.a] = v[i.b] / v[i.c]; break;
        case Op::Pow: v[i.a] = std::pow(v[i.b], v[i.c]); break;
        case Op::IDiv: v[i.a] = std::trunc(v[i.b] / v[i.c]); break;
        case Op::IPow: v[i.a] = integer_power(v[i.b], v[i.c]); break;
        case Op::Lt: v[i.a] = v[i.b] < v[i.c] ? 1.0 : 0.0; break;
        case Op::Le: v[i.a] = v[i.b] <= v[i.c] ? 1.0 : 0.0; break;
        case Op::Eq: v[i.a] = v[i.b] == v[i.c] ? 1.0 : 0.0; break;
        case Op::Ne: v[i.a] = v[i.b] != v[i.c] ? 1.0 : 0.0; break;
        case Op::Gt: v[i.a] = v[i.b] > v[i.c] ? 1.0 : 0.0; break;
        case Op::Ge: v[i.a] = v[i.b] >= v[i.c] ? 1.0 : 0.0; break;
        case Op::And: v[i.a] = v[i.b] != 0.0 && v[i.c] != 0.0 ? 1.0 : 0.0; break;
        case Op::Or: v[i.a] = v[i.b] != 0.0 || v[i.c] != 0.0 ? 1.0 : 0.0; break;
        case Op::Not: v[i.a] = v[i.b] == 0.0 ? 1.0 : 0.0; break;
        case Op::Trunc: v[i.a] = std::trunc(v[i.b]); break;
        case Op::Jump:
            if (!jump(p, pc, i.b, m)) return;
            break;
        case Op::JumpIfFalse:
            if (v[i.a] == 0.0 && !jump(p, pc, i.b, m)) return;
            break;
        case Op::ArithIf: {
            const double x = v[i.a];
            if (!jump(p, pc, p.jumps[i.b + (x < 0.0 ? 0 : x == 0.0 ? 1 : 2)], m)) return;
            break;
        }
        case Op::ComputedGoto: {
            const double k = std::trunc(v[i.a]);
            if (k >= 1 && k <= i.n) {
                if (!jump(p, pc, p.jumps[i.b + static_cast<std::size_t>(k) - 1], m)) return;
            }
            break;
        }
        case Op::CallDeck:
        case Op::CallSub: {
            // No recursion (refused at translation), so each subprogram's slots are its frame.
            // By reference as copy-in/copy-out (lower::Function).
            const lower::Function& f = (*m.functions)[i.c];
            const lower::Slot* list = args + i.b;
            for (std::size_t k = 0; k < i.n; ++k)
                std::copy_n(v + list[k], f.sizes[k], v + f.params[k]);
            execute(f.code, m);
            for (std::size_t k = 0; k < i.n; ++k) {
                if (f.writes[k]) std::copy_n(v + f.params[k], f.sizes[k], v + list[k]);
            }
            if (i.op == Op::CallDeck) v[i.a] = v[f.result];
            if (m.runaway) { // the outermost caller names the statement
                m.runaway_caller = &p;
                m.runaway_caller_pc = static_cast<std::uint32_t>(pc);
                return;
            }
            if (m.bad_array) return;
            break;
        }
        case Op::LoadIndexed:
        case Op::StoreIndexed:
        case Op::Debug:
        case Op::Write:
            if (!execute_rare(p, i, m)) return; // a bad subscript ends the pass
            break;
        case Op::Neg: v[i.a] = -v[i.b]; break;
        case Op::Call: {
            double buf[kMaxCallArgs];
            gather(buf, v, args + i.b, i.n);
            v[i.a] = p.fns[i.c](buf, i.n);
            break;
        }
        case Op::CallMem: {
            double buf[kMaxCallArgs];
            gather(buf, v, args + i.b, i.n);
            v[i.a] = p.memfns[i.c](buf, i.n, v + args[i.b + i.n], pass); // cells follow
            break;
        }
        case Op::CallMulti: {
            double buf[kMaxCallArgs];
            gather(buf, v, args + i.b, i.n);
            p.multifns[i.c](buf, i.n, v + i.a);
            break;
        }
        case Op::CallTable: v[i.a] = table_lookup(p.sites[i.c], v[i.b], m, pass.commit); break;
        case Op::InitState:
            if (m.first_pass) v[i.a] = v[i.b];
            break;
        case Op::ResetState:
            if (pass.commit && v[i.b] > 0.0) v[i.a] = v[i.c];
            break;
        case Op::ImplicitLoop: {
            // Plain substitution Y <- FOFY until |FOFY - Y| <= ERRB * max(|Y|, 1).
            const lower::ImplicitLoopInfo& loop = p.loops[i.c];
            const double y = v[loop.y], f = v[loop.fofy];
            const bool converged = std::fabs(f - y) <= v[loop.errb] * std::max(std::fabs(y), 1.0);
            v[loop.y] = f;
            if (converged) {
                v[loop.counter] = 0;
                if (pass.commit || pass.first) v[loop.guess] = f; // stage passes leave it
            } else if (++v[loop.counter] >= lower::kMaxImplicitIterations) {
                v[loop.counter] = 0;
                m.failed_loop = static_cast<int>(i.c);
                m.failed_program = &p;
            } else {
                if (!jump(p, pc, loop.start, m)) return; // the loop's first statement next
            }
            break;
        }
        }
    }
}

} // namespace csmp::run
