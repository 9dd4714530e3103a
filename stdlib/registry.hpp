// The block library: every built-in function of a CSMP deck is one entry of one table
// (registry.cpp). Lookup is by name at translation time only; the lowered program holds
// function pointers and slot numbers, never names.
//
// Kinds of entries:
//  - pure functions   y = f(args)         (Fortran intrinsics, switches, limiters, time sources)
//  - multi-output     y1,y2 = f(args)     (OUTSW)
//  - memory functions y = f(args, cells)  (ZHOLD, DELAY, DERIV, HSTRSS, RST, PULSE, noise): their
//    cells keep values between passes and change only in KEEP=1 passes (decisions.md D2)
//  - table functions  y = f(TABLE, x)     (AFGEN, NLFGEN over FUNCTION tables)
//  - dynamic blocks   with integrator states (INTGRL, MODINT, REALPL, LEDLAG, CMPXPL): their
//    math is written once against BlockEmitter, which the lowering stage implements.
#pragma once

#include "stdlib/inline_blocks.hpp" // Pass

#include <deque>
#include <string>
#include <string_view>

namespace csmp::stdlib {

// A pure function: `args` holds the explicit arguments followed by the implicit system
// inputs the entry asks for (in the order TIME, DELT, KEEP).
using PureFn = double (*)(const double* args, int n);

// System inputs appended to a function's arguments by the lowering.
enum Implicit : unsigned { kNone = 0, kTime = 1u << 0, kDelt = 1u << 1, kKeep = 1u << 2 };

// The next instant after `after` where a source switches (STEP's P, IMPULS's next impulse, the
// end of a PULSE), or +infinity. Variable-step methods land exactly on these (decisions.md D3).
// `args` are the call's explicit arguments; `cells` its memory (memory functions) or nullptr.
using NextSwitchFn = double (*)(const double* args, const double* cells, double after);

// The longest step a variable-step method may take while this block runs (DELAY: P/N, the
// spacing its N samples need to span P), or +infinity. `args` are the call's explicit arguments.
using MaxStepFn = double (*)(const double* args);

// What a fixed step of DELT does to a block's timing, given its explicit arguments (NaN where
// an argument is computed, not known before the run): "" when it is represented exactly, else a
// sentence saying what the run will do instead ("IMPULS period 0.03 is not a multiple of DELT
// 0.004: it fires every 0.06 ..."). csmp check and run print it.
using FixedStepCheck = std::string (*)(const double* args, double delt, double fintim);

// Several results at once: out[0..outputs-1].
using MultiFn = void (*)(const double* args, int n, double* out);

// A memory function: args as for PureFn; `cells` are this instance's own memory.
using MemoryFn = double (*)(const double* args, int n, double* cells, const Pass& pass);

struct MemoryBlock {
    int cells = 0;           // memory cells of one instance
    int cells_per_point = 0; // DELAY: plus this many per point of its constant first argument
    MemoryFn fn = nullptr;   // evaluates the block, updating its cells in commit passes
    // Loop-breaking blocks (DELAY): the output from the cells alone. It runs at the start of
    // every DYNAMIC pass, so the block's value is known before anything reads it (D6); `fn`
    // then only records the input, in sorted position.
    MemoryFn output = nullptr;
    // The output counts as known at the start of a pass in the sort (D6: ZHOLD, DELAY).
    bool known_at_start = false;
};

// Linear or quadratic interpolation in a FUNCTION table (x increasing, n points). `side` is
// set to -1 or +1 when `at` lies below or above the table (the end value is returned), else 0.
using TableFn = double (*)(const double* x, const double* y, int n, double at, int& side);

// Handle of a value while a dynamic block's equations are being emitted.
struct Value {
    unsigned slot = 0;
};

// What a dynamic block may say about itself; implemented by the lowering (lower/).
class BlockEmitter {
  public:
    virtual ~BlockEmitter() = default;
    virtual Value arg(int i) = 0;   // i-th argument of the call (evaluated each pass)
    virtual Value state(int i) = 0; // i-th integrator state of this block instance
    virtual Value constant(double c) = 0;
    virtual Value add(Value a, Value b) = 0;
    virtual Value sub(Value a, Value b) = 0;
    virtual Value mul(Value a, Value b) = 0;
    virtual Value div(Value a, Value b) = 0;
    virtual void derivative(int i, Value v) = 0;            // d(state i)/dt = v
    virtual void output(Value v) = 0;                       // the block's value
    virtual void init_state_from_input(int i, Value v) = 0; // state i := v in the TIME=0 first pass
    virtual Value pick(Value cond, Value if_positive, Value otherwise) = 0; // cond > 0 ? a : b
    // In KEEP=1 passes where `when` > 0, state i jumps to `to` (MODINT's reset).
    virtual void reset_state(int i, Value when, Value to) = 0;
};

using EmitFn = void (*)(BlockEmitter& e);

struct DynamicBlock {
    int states = 0;
    int ic_arg[2] = {-1, -1};     // argument giving the initial value of state 0 / 1 (or -1)
    bool output_is_state = false; // output is state 0: known at the start of a pass (D6)
    EmitFn emit = nullptr;
};

struct Builtin {
    std::string_view name;
    int min_args = 0;
    int max_args = 0; // -1: any number (MAX/MIN family)
    unsigned implicit = kNone;
    PureFn fn = nullptr;                   // pure functions
    const DynamicBlock* dynamic = nullptr; // dynamic blocks
    std::string_view math;                 // one line, shown by `csmp check` and in docs
    bool integer_result = false;           // a Fortran INTEGER function (INT, MOD, MIN1, ...): D8
    const MemoryBlock* memory = nullptr;   // memory functions
    TableFn table = nullptr;               // table functions: first argument names the table
    MultiFn multi = nullptr;               // multi-output functions
    int outputs = 1;
    bool implicit_loop = false;          // IMPL: the statements up to FOFY are iterated (§7.4)
    bool native = false;                 // registered at run time by a loaded module (--load)
    NextSwitchFn next_switch = nullptr;  // sources with switching instants known ahead
    MaxStepFn max_step = nullptr;        // blocks that bound a variable step (DELAY)
    FixedStepCheck fixed_step = nullptr; // timing a fixed step may not represent (IMPULS, ...)
    bool piecewise_constant = false;     // the value only jumps (ZHOLD, STEP): plotted as steps

    [[nodiscard]] bool is_dynamic() const { return dynamic != nullptr; }
    [[nodiscard]] bool breaks_loops() const { return memory && memory->known_at_start; }
};

// Looks a built-in up by its upper-case name; nullptr when there is none.
const Builtin* find(std::string_view name);

// The whole registry: the built-in table, then the native functions registered since.
const std::deque<Builtin>& all();

// Adds a native function y = fn(args) of `args` arguments (a module loaded with --load calls
// this through csmp_register_function; the built-ins are entries of the same registry).
// A native function replaces a built-in of the same name; a deck FUNCTION replaces both.
void register_native(std::string_view name, int args, PureFn fn, std::string_view math);

} // namespace csmp::stdlib
