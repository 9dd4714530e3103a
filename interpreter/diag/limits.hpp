// Budgets: whatever the deck, csmp answers in bounded time and memory. Each limit, when a deck
// goes past it, ends translation (exit 65) or the run (exit 70) with a diagnostic naming the
// card and the limit, never a hang or an exhausted machine. The defaults sit far above what any
// historical deck needs (CSMP III itself allowed 1900 statements and 600 per sort section) and
// well inside what this machine does in a few seconds.
#pragma once

#include <cmath>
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
    // Output rows of all the runs of a deck together (output_rows below, summed; a PARAMETER
    // family counts each of its runs): a legal deck may ask for 1e9 rows per run, about 100 GB
    // of CSV or MAT, so csmp refuses at translation, before any file is written, above this.
    // Ten million rows of RUN,TIME and four PRINT variables are at most 1.3 GB of CSV (a number
    // is at most 24 characters, -2.2250738585072014e-308: 2 + 24 + 4*25 + 1 bytes a row).
    double output_rows = 1.0e7;
    // Instructions one pass may spend in loops (backward jumps of procedural and FORTRAN code
    // count the instructions they repeat): about 2.5 s on this project's 2-core machine. A pass
    // past it is taken for an endless loop (GO TO 10 back to itself) and ends the run.
    std::int64_t loop_instructions = 2'000'000'000;
    // Reruns CALL RERUN may ask for in one `csmp run` (all its runs together): a search in
    // TERMINAL that never converges ends at this with an error naming the CALL RERUN card.
    int reruns = 1000;
    // Diagnostics kept (and shown) in full; past them only counted ("... and 9,970 more").
    std::size_t diagnostics = 200;
};

// The rows a run writes at every `interval` from TIME 0 to FINTIM (both included), as the
// output clock makes them: FINTIM is a whole number of intervals (run/config.cpp, rule 7), so
// FINTIM/interval + 1, truncated after the same 1e-4 allowance for rounding. In double: a
// FINTIM/interval of 1e300 must not overflow an integer.
inline double output_rows(double fintim, double interval) {
    return std::trunc(fintim / interval + 1e-4) + 1.0;
}

} // namespace csmp::diag
