// Compile mode, step 2: the generated source compiled by the system's C++ compiler into a
// shared library, cached, loaded, and every program pointed at its native code
// (lower::Program::native). The simulator, its KEEP rules, sampling, output and diagnostics
// are unchanged: only one pass of a program runs as machine code instead of bytecode.
//
// The cache: one `HASH.so` (and its `HASH.cpp`) per distinct generated source, compiler and
// flags, in CSMP_CACHE_DIR, else $XDG_CACHE_HOME/csmp/native, else ~/.cache/csmp/native. A
// library is compiled under a name of its own and renamed into place, so concurrent runs of
// the same deck never load a half-written file.
#pragma once

#include "lower/lowering.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace csmp::native {

struct CompileOptions {
    std::string cache_dir; // "" = the default above
    std::string compiler;  // "" = $CSMP_CXX, else the first of c++, g++, clang++ on the PATH
};

struct Compiled {
    std::shared_ptr<void> library; // the loaded library (unloaded with the last copy)
    bool cached = false;           // found in the cache: nothing was compiled
    double milliseconds = 0;       // generating, compiling (unless cached) and loading
    std::string library_path;
    std::size_t programs = 0, instructions = 0;
};

// Decks larger than this stay interpreted: the compiler would take longer than the run.
constexpr std::size_t kMaxCompiledInstructions = 400000;

// Compiles every program of `m` and points each at its native code. On failure `m` is left
// as it was (interpreted) and `why` says what went wrong.
std::optional<Compiled> compile(lower::LoweredModel& m, const CompileOptions& options,
                                std::string& why);

} // namespace csmp::native
