// Compile mode's bounds on the system compiler, each overridable by an environment variable
// (docs/security.md, "Compile mode"):
//
//   CSMP_COMPILE_TIMEOUT           seconds the compiler may take (default 120); then its
//                                  process group is killed and the deck runs interpreted
//   CSMP_COMPILE_MEMORY            megabytes of address space (RLIMIT_AS) for the compiler
//                                  and its children (default 4096)
//   CSMP_COMPILE_MAX_INSTRUCTIONS  decks with more lowered instructions are not compiled at
//                                  all (default 50000)
//
// The defaults, from `-O2` compiles of a straight-line deck here: 6,000 instructions took 2 s
// and 180 MB, 30,000 took 16 s and 860 MB; time and memory grow faster than the size, so a
// deck above 50,000 (about 17,000 statements) would spend longer compiling than a run saves.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace csmp::native {

struct CompileBounds {
    double seconds = 120;
    std::size_t megabytes = 4096;
    std::size_t instructions = 50000;
};

// The bounds from the environment over the defaults; nothing, with `why`, when a variable is
// set to something other than a positive number.
std::optional<CompileBounds> compile_bounds(std::string& why);

} // namespace csmp::native
