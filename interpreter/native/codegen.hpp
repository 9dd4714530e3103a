// Compile mode, step 1: a lowered model as C++ source (interpreter/native/abi.hpp says how the
// generated functions and csmp call each other).
//
// Each program becomes one function, `extern "C" void csmp_program_K(Context*)`, with one C++
// statement per instruction, in the same order, over the same slots: v[a] = v[b] * v[c]; a
// jump is a goto (a backward one charges the loop budget as the VM does). The floating-point
// operations are the VM's, one for one, and the source is compiled without contraction or
// fast-math, so a compiled run prints the same digits as an interpreted one.
#pragma once

#include "lower/lowering.hpp"

#include <string>
#include <vector>

namespace csmp::native {

struct GeneratedSource {
    std::string text;
    // The programs compiled, in order: programs[k] is csmp_program_K.
    std::vector<lower::Program*> programs;
    std::size_t instructions = 0; // of all of them
};

// The name of program k's function in the generated source.
std::string entry_name(std::size_t k);

// The name of the stamp every library exports (native/abi.hpp): a C string, not a function,
// so checking a library of unknown origin calls none of its code.
const char* stamp_symbol();

// The definition of that stamp, appended to a generated source (after its key is computed
// from the rest): `extern "C" const char csmp_library_stamp[] = "...";`.
std::string stamp_definition(const std::string& stamp);

// The C++ source of every non-empty program of `m` (its sections, the prologue and the deck's
// subprograms).
GeneratedSource generate_source(lower::LoweredModel& m);

} // namespace csmp::native
