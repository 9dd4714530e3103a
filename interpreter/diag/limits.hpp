// Budgets: whatever the deck, csmp answers in bounded time and memory. Each limit, when a deck
// goes past it, ends translation (exit 65) or the run (exit 70) with a diagnostic naming the
// card and the limit, never a hang or an exhausted machine. The defaults sit far above what any
// historical deck needs (CSMP III itself allowed 1900 statements and 600 per sort section) and
// well inside what this machine does in a few seconds.
#pragma once

#include <cstddef>
#include <cstdint>

namespace csmp::diag {

struct Limits {
    // Structure statements made by expanding MACRO calls, over the whole deck (a macro calling
    // another twice, 30 deep, would otherwise make 2^30 statements).
    std::size_t macro_statements = 25'000;
    // Cards of a deck with its INCLUDEd files spliced in (a file that INCLUDEs another four
    // times, 8 deep, would otherwise make 65,536 copies).
    std::size_t included_cards = 1'000'000;
    // Elements of one array (STORAGE, the array integrator, DIMENSION in a subprogram), and of
    // all of a deck's arrays together: every element is a named variable of the sort.
    std::size_t array_elements = 100'000;
    std::size_t total_array_elements = 1'000'000;
    // Slots of the lowered program (variables, constants, temporaries, subprogram frames).
    std::size_t slots = 16'000'000;
    // Steps of one run (FINTIM/DELT for the fixed-step methods, and the output rows
    // FINTIM/min(PRDEL, OUTDEL) for every method): refused at translation above this.
    double steps = 1.0e9;
    // Instructions one pass may spend in loops (backward jumps of procedural and FORTRAN code
    // count the instructions they repeat): about 2.5 s on this project's 2-core machine. A pass
    // past it is taken for an endless loop (GO TO 10 back to itself) and ends the run.
    std::int64_t loop_instructions = 2'000'000'000;
    // Diagnostics kept (and shown) in full; past them only counted ("... and 9,970 more").
    std::size_t diagnostics = 200;
};

} // namespace csmp::diag
