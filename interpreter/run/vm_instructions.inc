// The VM's instructions, one handler each (lower/program.hpp says what each means). Included by
// vm.cpp twice: into the pass loop, and into execute_one, which runs one instruction for
// compiled code (interpreter/native). The includer defines
//   CASE(name)  the handler's label        NEXT  go on with instruction pc + 1
//   STOP        the pass stops here        and `i` (the instruction), `pc`, `p`, `m`, `v`,
//                                              `args` and `pass` in scope.
// A jump sets pc to its target - 1 (jump()), so NEXT lands on the target.

CASE(Mov) v[i->a] = v[i->b];
NEXT;
CASE(Add) v[i->a] = v[i->b] + v[i->c];
NEXT;
CASE(Sub) v[i->a] = v[i->b] - v[i->c];
NEXT;
CASE(Mul) v[i->a] = v[i->b] * v[i->c];
NEXT;
CASE(Div) v[i->a] = v[i->b] / v[i->c];
NEXT;
CASE(Pow) v[i->a] = std::pow(v[i->b], v[i->c]);
NEXT;
CASE(IDiv) v[i->a] = std::trunc(v[i->b] / v[i->c]);
NEXT;
CASE(IPow) v[i->a] = stdlib::blocks::integer_power(v[i->b], v[i->c]);
NEXT;
CASE(Lt) v[i->a] = v[i->b] < v[i->c] ? 1.0 : 0.0;
NEXT;
CASE(Le) v[i->a] = v[i->b] <= v[i->c] ? 1.0 : 0.0;
NEXT;
CASE(Eq) v[i->a] = v[i->b] == v[i->c] ? 1.0 : 0.0;
NEXT;
CASE(Ne) v[i->a] = v[i->b] != v[i->c] ? 1.0 : 0.0;
NEXT;
CASE(Gt) v[i->a] = v[i->b] > v[i->c] ? 1.0 : 0.0;
NEXT;
CASE(Ge) v[i->a] = v[i->b] >= v[i->c] ? 1.0 : 0.0;
NEXT;
CASE(And) v[i->a] = v[i->b] != 0.0 && v[i->c] != 0.0 ? 1.0 : 0.0;
NEXT;
CASE(Or) v[i->a] = v[i->b] != 0.0 || v[i->c] != 0.0 ? 1.0 : 0.0;
NEXT;
CASE(Not) v[i->a] = v[i->b] == 0.0 ? 1.0 : 0.0;
NEXT;
CASE(Trunc) v[i->a] = std::trunc(v[i->b]);
NEXT;
CASE(Neg) v[i->a] = -v[i->b];
NEXT;
CASE(Jump) if (!jump(p, pc, i->b, m)) STOP;
NEXT;
CASE(JumpIfFalse) if (v[i->a] == 0.0 && !jump(p, pc, i->b, m)) STOP;
NEXT;
CASE(ArithIf) {
    const double x = v[i->a];
    if (!jump(p, pc, p.jumps[i->b + (x < 0.0 ? 0 : x == 0.0 ? 1 : 2)], m)) STOP;
}
NEXT;
CASE(ComputedGoto) {
    const double k = std::trunc(v[i->a]);
    if (k >= 1 && k <= i->n) {
        if (!jump(p, pc, p.jumps[i->b + static_cast<std::size_t>(k) - 1], m)) STOP;
    }
}
NEXT;
CASE(CallDeck)
CASE(CallSub) if (!call_subprogram(p, pc, *i, m)) STOP;
NEXT;
CASE(LoadIndexed)
CASE(StoreIndexed)
CASE(Debug)
CASE(Write) if (!execute_rare(p, *i, m)) STOP; // a bad subscript ends the pass
NEXT;
CASE(Call) {
    double buf[kMaxCallArgs];
    gather(buf, v, args + i->b, i->n);
    v[i->a] = p.fns[i->c](buf, i->n);
}
NEXT;
CASE(CallMem) {
    double buf[kMaxCallArgs];
    gather(buf, v, args + i->b, i->n);
    v[i->a] = p.memfns[i->c](buf, i->n, v + args[i->b + i->n], pass); // cells follow
}
NEXT;
CASE(CallMulti) {
    double buf[kMaxCallArgs];
    gather(buf, v, args + i->b, i->n);
    p.multifns[i->c](buf, i->n, v + i->a);
}
NEXT;
CASE(CallTable) v[i->a] = table_lookup(p.sites[i->c], v[i->b], m, pass.commit);
NEXT;
CASE(InitState) if (m.first_pass) v[i->a] = v[i->b];
NEXT;
CASE(ResetState) if (pass.commit && v[i->b] > 0.0) v[i->a] = v[i->c];
NEXT;
CASE(ImplicitLoop) if (!implicit_loop(p, pc, *i, m, pass)) STOP;
NEXT;
CASE(Zhold) {
    const lower::Slot* list = args + i->b;
    const double a[2] = {v[list[0]], v[list[1]]};
    v[i->a] = stdlib::blocks::zhold(a, 2, v + list[2], pass);
}
NEXT;
// The inline blocks: their arguments gathered by a loop of known length (unrolled).
#define CSMP_BLOCK_HANDLER(name, function, arity)                                                  \
    CASE(name) {                                                                                   \
        double a[arity];                                                                           \
        gather(a, v, args + i->b, arity);                                                          \
        v[i->a] = stdlib::blocks::function(a, arity);                                              \
    }                                                                                              \
    NEXT;
CSMP_INLINE_BLOCKS(CSMP_BLOCK_HANDLER)
#undef CSMP_BLOCK_HANDLER
