#include "lower/specialise.hpp"

namespace csmp::lower {

namespace {

// The inline block a pure function is, for a call with `n` arguments; Op::Call when none.
// Compared by address: a native function or a deck FUNCTION of the same name is another
// function and stays a Call.
Op block_op(stdlib::PureFn fn, int n) {
#define CSMP_BLOCK_MATCH(name, function, arity)                                                    \
    if (fn == &stdlib::blocks::function && n == (arity)) return Op::name;
    CSMP_INLINE_BLOCKS(CSMP_BLOCK_MATCH)
#undef CSMP_BLOCK_MATCH
    return Op::Call;
}

} // namespace

void specialise(Program& p) {
    for (auto& i : p.code) {
        if (i.op == Op::Call) {
            i.op = block_op(p.fns[i.c], i.n);
        } else if (i.op == Op::CallMem && i.n == 2 && p.memfns[i.c] == &stdlib::blocks::zhold) {
            i.op = Op::Zhold;
        }
    }
}

void specialise(LoweredModel& m) {
    for (Program* p : {&m.initial, &m.ic, &m.dynamic, &m.terminal, &m.prologue})
        specialise(*p);
    for (auto& f : m.functions)
        specialise(f.code);
}

} // namespace csmp::lower
