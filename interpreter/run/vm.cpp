#include "run/vm.hpp"

#include "output/fortran_format.hpp"

#include <algorithm>
#include <cmath>

namespace csmp::run {

namespace {
using lower::kMaxCallArgs; // the lowering refuses calls with more arguments

// A call's arguments, from the slots `list` names, into one buffer.
inline void gather(double* buf, const double* v, const lower::Slot* list, int n) {
    for (int k = 0; k < n; ++k)
        buf[k] = v[list[k]];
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

// The rarely run instructions, out of the hot loop's way. False when the pass must stop (a
// subscript outside its array).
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

// CALL of a SUBROUTINE, or a reference to a FUNCTION, of the deck. No recursion (refused at
// translation), so each subprogram's slots are its frame; arguments by reference as
// copy-in/copy-out (lower::Function). False when the pass must stop.
[[gnu::noinline]] bool call_subprogram(const lower::Program& p, std::size_t pc,
                                       const lower::Instr& i, Machine& m) {
    double* v = m.v;
    const lower::Function& f = (*m.functions)[i.c];
    const lower::Slot* list = p.args.data() + i.b;
    for (std::size_t k = 0; k < i.n; ++k)
        std::copy_n(v + list[k], f.sizes[k], v + f.params[k]);
    execute(f.code, m);
    for (std::size_t k = 0; k < i.n; ++k) {
        if (f.writes[k]) std::copy_n(v + f.params[k], f.sizes[k], v + list[k]);
    }
    if (i.op == lower::Op::CallDeck) v[i.a] = v[f.result];
    if (m.runaway) { // the outermost caller names the statement
        m.runaway_caller = &p;
        m.runaway_caller_pc = static_cast<std::uint32_t>(pc);
        return false;
    }
    return !m.bad_array;
}

// IMPLSC's next iterate: the secant through the last two iterates of the residual
// g(Y) = FOFY - Y,  Y' = Y - g(Y) (Y - Y0) / (g(Y) - g(Y0)),  which converges near a simple root
// whatever dFOFY/dY is (not 1). The first iteration of a pass, a flat secant or a non-finite
// value takes the plain substitution step Y' = FOFY instead.
double secant_next(const lower::ImplicitLoopInfo& loop, double* v, double y, double f, bool first) {
    const double gap = f - y, before_y = v[loop.before_y], before_gap = v[loop.before_gap];
    v[loop.before_y] = y;
    v[loop.before_gap] = gap;
    if (first || gap == before_gap) return f;
    const double next = y - gap * (y - before_y) / (gap - before_gap);
    return std::isfinite(next) ? next : f;
}

// The end of an IMPL loop's statements: unless |FOFY - Y| <= ERRB * max(|Y|, 1), the next Y
// (plain substitution Y <- FOFY, or the secant step for IMPLSC) and back to the loop's first
// statement; at the limit the pass goes on with Y = FOFY and the run ends (m.failed_loop).
bool implicit_loop(const lower::Program& p, std::size_t& pc, const lower::Instr& i, Machine& m,
                   const stdlib::Pass& pass) {
    double* v = m.v;
    const lower::ImplicitLoopInfo& loop = p.loops[i.c];
    const double y = v[loop.y], f = v[loop.fofy];
    const bool converged = std::fabs(f - y) <= v[loop.errb] * std::max(std::fabs(y), 1.0);
    const double n = v[loop.counter] + 1; // this pass's iterations, this one included
    if (converged) {
        v[loop.y] = f;
        v[loop.counter] = 0;
        v[loop.iterations] = n;
        if (pass.commit || pass.first) v[loop.guess] = f; // stage passes leave it
        return true;
    }
    constexpr int limit = lower::kMaxImplicitIterations;
    if (const int k = static_cast<int>(n) - (limit - Machine::kLoopTrail) - 1; k >= 0) {
        m.trail_y[k] = y;
        m.trail_fofy[k] = f;
    }
    if (n >= limit) {
        v[loop.y] = f;
        v[loop.counter] = 0;
        v[loop.iterations] = n;
        m.failed_loop = static_cast<int>(i.c);
        m.failed_program = &p;
        return true;
    }
    v[loop.counter] = n;
    v[loop.y] = loop.secant ? secant_next(loop, v, y, f, n == 1) : f;
    return jump(p, pc, loop.start, m); // the loop's first statement next
}

// One instruction of `p` at `pc`, for compiled code: the next instruction, or -1 when the pass
// stops.
long execute_one(const lower::Program& p, std::size_t pc, Machine& m) {
    using lower::Op;
    double* v = m.v;
    const lower::Slot* args = p.args.data();
    const stdlib::Pass pass{m.first_pass, v[lower::kKeepSlot] == 1.0};
    const lower::Instr* i = &p.code[pc];
    switch (i->op) {
#define CASE(name) case Op::name:
#define NEXT return static_cast<long>(pc) + 1
#define STOP return -1
#include "run/vm_instructions.inc"
#undef CASE
#undef NEXT
#undef STOP
    }
    return static_cast<long>(pc) + 1;
}

// Compiled code's way back into the VM (native/abi.hpp).
long native_slow(native::Context* cx, unsigned pc) {
    return execute_one(*static_cast<const lower::Program*>(cx->program), pc,
                       *static_cast<Machine*>(cx->machine));
}
void native_out_of_budget(native::Context* cx, unsigned pc) {
    out_of_budget(*static_cast<const lower::Program*>(cx->program), pc,
                  *static_cast<Machine*>(cx->machine));
}

static_assert(std::is_same_v<native::PureFn, stdlib::PureFn>);
static_assert(std::is_same_v<native::MemoryFn, stdlib::MemoryFn>);
static_assert(std::is_same_v<native::MultiFn, stdlib::MultiFn>);

void run_native(const lower::Program& p, Machine& m) {
    native::Context cx;
    cx.v = m.v;
    cx.fns = p.fns.data();
    cx.memfns = p.memfns.data();
    cx.multifns = p.multifns.data();
    cx.budget = &m.budget;
    cx.first = m.first_pass;
    cx.commit = m.v[lower::kKeepSlot] == 1.0;
    cx.slow = &native_slow;
    cx.out_of_budget = &native_out_of_budget;
    cx.program = &p;
    cx.machine = &m;
    p.native(&cx);
}

} // namespace

void execute(const lower::Program& p, Machine& m) {
    using lower::Op;
    if (p.native) {
        run_native(p, m);
        return;
    }
    double* v = m.v;
    const lower::Slot* args = p.args.data();
    const stdlib::Pass pass{m.first_pass, v[lower::kKeepSlot] == 1.0};
    const lower::Instr* const code = p.code.data();
    const std::size_t size = p.code.size();
    std::size_t pc = 0;
    const lower::Instr* i = nullptr;            // the instruction being run
#if defined(__GNUC__) && !defined(__cppcheck__) // cppcheck reads the portable loop
    // Threaded dispatch (GCC's labels as values): every handler ends in its own indirect jump
    // to the next one, which the branch predictor learns per handler, and there is no bounds
    // check of the opcode.
    static const void* const handlers[] = {
#define CSMP_OP_LABEL(name, doc) &&L_##name,
        CSMP_OPCODES(CSMP_OP_LABEL)
#undef CSMP_OP_LABEL
#define CSMP_BLOCK_LABEL(name, fn, n) &&L_##name,
            CSMP_INLINE_BLOCKS(CSMP_BLOCK_LABEL)
#undef CSMP_BLOCK_LABEL
    };
#define DISPATCH()                                                                                 \
    do {                                                                                           \
        if (pc >= size) return;                                                                    \
        i = code + pc;                                                                             \
        goto* handlers[static_cast<std::size_t>(i->op)];                                           \
    } while (0)
#define CASE(name) L_##name:
#define NEXT                                                                                       \
    ++pc;                                                                                          \
    DISPATCH()
#define STOP return
    DISPATCH();
#include "run/vm_instructions.inc"
#undef DISPATCH
#else
    for (; pc < size; ++pc) {
        i = code + pc;
        switch (i->op) {
#define CASE(name) case Op::name:
#define NEXT break
#define STOP return
#include "run/vm_instructions.inc"
        }
    }
#endif
#undef CASE
#undef NEXT
#undef STOP
}

} // namespace csmp::run
