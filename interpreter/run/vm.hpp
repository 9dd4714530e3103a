// The bytecode machine: one pass of a lowered section over the slot array.
#pragma once

#include "lower/program.hpp"
#include "output/listing_stream.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

namespace csmp::run {

// A FUNCTION table as a run holds it.
struct RuntimeTable {
    std::vector<double> x, y;
};

// What a pass runs over: the slot array, the run's tables, and the pass's kind.
struct Machine {
    double* v = nullptr;
    const std::vector<RuntimeTable>* tables = nullptr;
    const std::vector<lower::Function>* functions = nullptr; // the deck's FORTRAN FUNCTIONs
    bool first_pass = false;    // the initialisation pass at TIME 0 (decisions.md D2)
    bool table_warning = false; // set when a function generator first leaves its table
    int failed_loop = -1;       // an IMPL loop that did not converge (index), sticky
    const lower::Program* failed_program = nullptr;
    // The last kLoopTrail iterates (Y, FOFY) of the loop that did not converge, oldest first.
    static constexpr int kLoopTrail = 4;
    double trail_y[kLoopTrail] = {}, trail_fofy[kLoopTrail] = {};
    // A subscript outside its array: the pass stops there and the run ends (sticky).
    const lower::ArrayRef* bad_array = nullptr;
    double bad_index = 0;
    // CALL DEBUG's dump (csmp-language.md §5.6), provided by the run; `count` is this dump's
    // number (1, 2, ...).
    void (*debug)(void* context, int count) = nullptr;
    void* debug_context = nullptr;
    output::ListingStream* listing = nullptr; // where WRITE prints (the run's listing)
    // The loop budget of this pass (diag::Limits::loop_instructions): every backward jump
    // charges the instructions it repeats. When it runs out the pass stops there (sticky):
    // `runaway` is the innermost program and instruction, `runaway_caller` the outermost (the
    // model statement, when the loop is in a FORTRAN subprogram it calls).
    std::int64_t budget = 0;
    const lower::Program* runaway = nullptr;
    std::uint32_t runaway_pc = 0;
    const lower::Program* runaway_caller = nullptr;
    std::uint32_t runaway_caller_pc = 0;
};

// Executes `p` once. Memory cells change only when v[KEEP] is 1 (or seed in the first pass).
void execute(const lower::Program& p, Machine& m);

} // namespace csmp::run
