// The calling convention between csmp and a compiled deck (compile mode, interpreter/native).
//
// A compiled program is one function `void f(Context*)` per lowered program: the same
// instructions over the same slot array, written out as C++ statements. The cheap
// instructions are inline; the inline blocks (stdlib/inline_blocks.hpp) are called directly;
// other built-ins through the program's own function tables, as the VM calls them; and the
// rare instructions (FORTRAN subprogram calls, indexed loads and stores, WRITE, CALL DEBUG,
// table lookups, the IMPL loop test) go back to the VM for that one instruction (`slow`), so
// their checks and messages are the VM's own.
//
// This header is pasted verbatim into every generated source (after inline_blocks.hpp), so it
// includes nothing of csmp's: the types below must stay those of stdlib/registry.hpp (the
// runtime checks that they are).
#pragma once

#include "stdlib/inline_blocks.hpp" // Pass (the generated source has it already)

#include <cstdint>

namespace csmp::native {

struct Context;

using PureFn = double (*)(const double* args, int n);
using MemoryFn = double (*)(const double* args, int n, double* cells,
                            const csmp::stdlib::Pass& pass);
using MultiFn = void (*)(const double* args, int n, double* out);
// Runs instruction `pc` of the program in the VM: the instruction to go on with, or -1 when the
// pass stops there (a bad subscript, an endless loop, a failed subprogram).
using SlowFn = long (*)(Context* cx, unsigned pc);
// A backward jump at `pc` spent the pass's loop budget: the VM records where.
using BudgetFn = void (*)(Context* cx, unsigned pc);

struct Context {
    double* v = nullptr; // the slot array
    const PureFn* fns = nullptr;
    const MemoryFn* memfns = nullptr;
    const MultiFn* multifns = nullptr;
    std::int64_t* budget = nullptr; // the pass's loop budget (the VM's own counter)
    bool first = false;             // the initialisation pass at TIME 0
    bool commit = false;            // a KEEP=1 pass
    SlowFn slow = nullptr;
    BudgetFn out_of_budget = nullptr;
    const void* program = nullptr; // for slow and out_of_budget: the lowered program
    void* machine = nullptr;       // and the run's machine
};

// One compiled program.
using Entry = void (*)(Context* cx);

// The version of this convention: raised whenever Context or the function types above change,
// so a library compiled for another csmp is refused after loading (its embedded stamp, below,
// names the version it was compiled for).
constexpr int kAbiVersion = 2;

// Every library also exports `extern "C" const char* csmp_library_stamp()`, returning
// "csmp-native abi V key K": the ABI version and the cache key it was compiled under
// (native/compiler.cpp checks both before calling any program).

} // namespace csmp::native
