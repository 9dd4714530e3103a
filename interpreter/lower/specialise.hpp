// After lowering: calls of the inline blocks (stdlib/inline_blocks.hpp) become instructions of
// their own, so the VM runs LIMIT or ZHOLD without gathering arguments into a buffer and
// calling through a pointer. The instruction keeps its operands (a: result, b: argument list,
// n: count, c: the function's index), so anything that reads a Call still finds its function.
#pragma once

#include "lower/lowering.hpp"

namespace csmp::lower {

// Rewrites the calls of one program.
void specialise(Program& p);

// Every program of the model: the sections, the prologue and the deck's subprograms.
void specialise(LoweredModel& m);

} // namespace csmp::lower
