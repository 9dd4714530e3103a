#include "lower/program.hpp"

namespace csmp::lower {

const char* op_name(Op op) {
    switch (op) {
#define CSMP_OP_NAME(name, doc)                                                                    \
    case Op::name: return #name;
        CSMP_OPCODES(CSMP_OP_NAME)
#undef CSMP_OP_NAME
#define CSMP_BLOCK_NAME(name, fn, n)                                                               \
    case Op::name: return #name;
        CSMP_INLINE_BLOCKS(CSMP_BLOCK_NAME)
#undef CSMP_BLOCK_NAME
    }
    return "?";
}

std::string disassemble(const Program& p) {
    std::string out;
    for (const auto& i : p.code) {
        out += op_name(i.op);
        out += ' ' + std::to_string(i.a) + ' ' + std::to_string(i.b);
        if (i.op != Op::Mov && i.op != Op::Neg && i.op != Op::InitState)
            out += ' ' + std::to_string(i.c);
        if (i.op == Op::Call || i.op == Op::Zhold || is_inline_block(i.op))
            out += " n=" + std::to_string(i.n);
        out += '\n';
    }
    return out;
}

} // namespace csmp::lower
