// The lowered program: register bytecode over one slot array (style-perf-ecosystem.md §2a).
//
// Every model variable, constant and temporary is a slot (a double). An instruction names its
// operands by slot number; one pass of a section is one walk over its instructions. Nothing
// on that walk allocates or looks a name up.
#pragma once

#include "fortran/subprogram.hpp"
#include "native/abi.hpp"
#include "stdlib/inline_blocks.hpp"
#include "stdlib/registry.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace csmp::lower {

using Slot = std::uint32_t;

// The instruction set, one line each: OP(name, meaning).
#define CSMP_OPCODES(OP)                                                                           \
    OP(Mov, "v[a] = v[b]")                                                                         \
    OP(Add, "v[a] = v[b] + v[c]")                                                                  \
    OP(Sub, "v[a] = v[b] - v[c]")                                                                  \
    OP(Mul, "v[a] = v[b] * v[c]")                                                                  \
    OP(Div, "v[a] = v[b] / v[c]")                                                                  \
    OP(Pow, "v[a] = v[b] ** v[c]")                                                                 \
    OP(IDiv, "v[a] = INTEGER v[b] / v[c], truncated toward zero (Fortran, D8)")                    \
    OP(IPow, "v[a] = INTEGER v[b] ** v[c]; a negative exponent gives 0 unless |v[b]| = 1")         \
    OP(Lt, "v[a] = v[b] .LT. v[c] (1 or 0)")                                                       \
    OP(Le, "v[a] = v[b] .LE. v[c]")                                                                \
    OP(Eq, "v[a] = v[b] .EQ. v[c]")                                                                \
    OP(Ne, "v[a] = v[b] .NE. v[c]")                                                                \
    OP(Gt, "v[a] = v[b] .GT. v[c]")                                                                \
    OP(Ge, "v[a] = v[b] .GE. v[c]")                                                                \
    OP(And, "v[a] = v[b] .AND. v[c] (true is nonzero)")                                            \
    OP(Or, "v[a] = v[b] .OR. v[c]")                                                                \
    OP(Not, "v[a] = .NOT. v[b]")                                                                   \
    OP(Trunc, "v[a] = INTEGER part of v[b] (a store into an INTEGER variable)")                    \
    OP(Jump, "go to instruction b")                                                                \
    OP(JumpIfFalse, "go to instruction b when v[a] is 0 (logical IF)")                             \
    OP(ArithIf, "go to jumps[b], jumps[b+1] or jumps[b+2] as v[a] < 0, = 0, > 0")                  \
    OP(ComputedGoto, "go to jumps[b + v[a] - 1] when 1 <= v[a] <= n")                              \
    OP(CallDeck, "v[a] = FORTRAN FUNCTION c of the deck (v[args[b..b+n-1]])")                      \
    OP(Neg, "v[a] = -v[b]")                                                                        \
    OP(Call, "v[a] = fn[c](v[args[b]], ..., v[args[b+n-1]])")                                      \
    OP(InitState, "in the first pass at TIME 0 only: v[a] = v[b]")                                 \
    OP(ResetState, "in KEEP=1 passes where v[b] > 0: v[a] = v[c]")                                 \
    OP(CallMem, "v[a] = mem[c](v[args[b..b+n-1]], cells at v[args[b+n]], pass)")                   \
    OP(CallTable, "v[a] = interpolation in table site c at x = v[b]")                              \
    OP(CallMulti, "v[a..] = multi[c](v[args[b..b+n-1]])")                                          \
    OP(ImplicitLoop, "IMPL loop c: unless converged, Y = FOFY and jump back to the loop's start")  \
    OP(LoadIndexed, "v[a] = element INT(v[b]) of array c (1-based, checked)")                      \
    OP(StoreIndexed, "element INT(v[b]) of array c = v[a]")                                        \
    OP(CallSub, "CALL SUBROUTINE c of the deck (v[args[b..b+n-1]], by reference)")                 \
    OP(Debug, "CALL DEBUG(N=v[b], T=v[c]): dump the variables; its count is in v[a]")              \
    OP(Write, "WRITE v[args[b..b+n-1]] with FORMAT c")                                             \
    OP(Zhold, "v[a] = ZHOLD(v[args[b]], v[args[b+1]]), its held value in cell v[args[b+2]]")

// Then one instruction per inline block (stdlib/inline_blocks.hpp): v[a] = block(v[args[b..]]),
// n arguments; a Call of that block is rewritten to it after lowering (lower/specialise.hpp).
enum class Op : std::uint8_t {
#define CSMP_OP_ENUM(name, doc) name,
    CSMP_OPCODES(CSMP_OP_ENUM)
#undef CSMP_OP_ENUM
#define CSMP_BLOCK_ENUM(name, fn, n) name,
        CSMP_INLINE_BLOCKS(CSMP_BLOCK_ENUM)
#undef CSMP_BLOCK_ENUM
};

// Whether `op` is one of the inline blocks' instructions.
[[nodiscard]] constexpr bool is_inline_block(Op op) {
    return op > Op::Zhold;
}

const char* op_name(Op op);

struct Instr {
    Op op = Op::Mov;
    std::uint8_t n = 0; // argument count of the calls
    Slot a = 0, b = 0, c = 0;
};

// One AFGEN/NLFGEN call: which table, how, and the two cells recording its first excursion
// outside the table (side -1/+1, and the input), so the warning is printed once.
struct TableSite {
    std::uint32_t table = 0; // index into the run's tables (LoweredModel::table_ids)
    stdlib::TableFn fn = nullptr;
    Slot side = 0, input = 0;
    std::uint32_t statement = 0;
    std::string generator; // the FUNCTION name, for the message
};

// One IMPL loop: Y = IMPL(IC, ERRB, FOFY) and its statements, from instruction `start` to the
// ImplicitLoop instruction. `counter` is a slot counting this pass's iterations.
struct ImplicitLoopInfo {
    Slot y = 0, fofy = 0, errb = 0, counter = 0;
    Slot guess = 0; // the last accepted solution: the next first guess (memory, D2)
    // The iterations the loop took in its last pass (for csmp trace); and, for the secant
    // method, the previous iterate and its residual FOFY - Y in this pass.
    Slot iterations = 0, before_y = 0, before_gap = 0;
    bool secant = false; // IMPLSC: the secant method instead of plain substitution
    std::uint32_t start = 0;
    std::uint32_t statement = 0;
    std::string fofy_name; // for the message when the loop does not converge
};

// At most this many iterations of an IMPL loop (EXCEEDED MAXIMUM ITERATIONS ON IMPLICIT LOOP).
constexpr int kMaxImplicitIterations = 100;

// A call's argument list fits one small buffer in the VM: at most this many slots (the
// arguments, the implicit system inputs and, for memory functions, the cells).
constexpr int kMaxCallArgs = 64;

// An array as the program indexes it: `size` consecutive slots from `base`.
struct ArrayRef {
    Slot base = 0;
    std::uint32_t size = 0;
    std::uint32_t statement = 0; // where it is indexed (for a bad subscript's message)
    std::string name;
};

struct Program {
    std::vector<ArrayRef> arrays; // arrays named by LoadIndexed/StoreIndexed
    std::vector<std::vector<fortran::FormatItem>> formats; // FORMATs named by Write
    std::vector<Instr> code;
    std::vector<Slot> args;                // argument slot lists of Call instructions
    std::vector<stdlib::PureFn> fns;       // functions named by Call (index c)
    std::vector<stdlib::MemoryFn> memfns;  // functions named by CallMem
    std::vector<stdlib::MultiFn> multifns; // functions named by CallMulti
    std::vector<TableSite> sites;          // table lookups named by CallTable
    std::vector<ImplicitLoopInfo> loops;   // IMPL loops named by ImplicitLoop
    std::vector<std::uint32_t> jumps;      // targets of ArithIf and ComputedGoto

    std::vector<std::uint32_t> origin; // per instruction: index of the statement it came from

    // Compile mode (interpreter/native): the same program as native code, which the VM then
    // runs instead of its instructions; null when interpreted.
    native::Entry native = nullptr;
};

// A FORTRAN FUNCTION or SUBROUTINE of the deck: its own program over its own (static, Fortran
// IV) slots. Arguments are passed by reference as copy-in/copy-out: each actual is copied into
// `params[k]` (`sizes[k]` slots: an array dummy takes that many), and copied back after the call
// when the subprogram may assign it (`writes[k]`). A FUNCTION's value is read from `result`.
struct Function {
    std::string name;
    Program code;
    std::vector<Slot> params;
    std::vector<std::uint32_t> sizes;
    std::vector<bool> writes;
    Slot result = 0;
    bool integer_result = false;
    bool subroutine = false;
};

// Fixed slots of the system variables.
enum SystemSlot : Slot {
    kTimeSlot = 0,
    kKeepSlot,
    kFintimSlot,
    kDeltSlot,
    kPrdelSlot,
    kOutdelSlot,
    kDelminSlot,
    kDelmaxSlot,
    kFirstFreeSlot
};

// The slot CALL RERUN sets to 1 in TERMINAL (a name no deck can write): the run loop reads it
// after TERMINAL (api/run.cpp).
inline constexpr const char* kRerunFlag = "RERUN#REQUESTED";

// Disassembly, for `csmp sort --code` and tests.
std::string disassemble(const Program& p);

} // namespace csmp::lower
