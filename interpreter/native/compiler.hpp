// Compile mode, step 2: the generated source compiled by the system's C++ compiler into a
// shared library, cached, loaded, and every program pointed at its native code
// (lower::Program::native). The simulator, its KEEP rules, sampling, output and diagnostics
// are unchanged: only one pass of a program runs as machine code instead of bytecode.
//
// The cache (native/cache_folder.hpp says which folder, and when it is refused): per distinct
// generated source, compiler and flags, `KEY.so`, its source `KEY.cpp` and `KEY.sum`, the
// library's size and hash (native/cache_files.hpp). A library is compiled in a private work
// folder, checked, and renamed into place, so concurrent runs of the same deck never load a
// half-written file; the side file is written after the rename. A cached library is loaded
// only when its size and hash match the side file, and used only when the stamp it exports
// names this ABI version and this key; otherwise it is removed and compiled again.
//
// The compiler runs without a shell, bounded in time and memory (native/compile_bounds.hpp),
// and is killed when the cancel flag is raised.
#pragma once

#include "lower/lowering.hpp"

#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace csmp::native {

struct CompileOptions {
    std::string cache_dir; // "" = the default (native/cache_folder.hpp)
    std::string compiler;  // "" = $CSMP_CXX, else the first of c++, g++, clang++ on the PATH
    // Raised (SIGINT or SIGTERM in the CLI): the compiler's process group is killed and
    // compile() fails at once ("interrupted").
    const std::atomic<bool>* cancel = nullptr;
};

struct Compiled {
    std::shared_ptr<void> library; // the loaded library (unloaded with the last copy)
    bool cached = false;           // found in the cache: nothing was compiled
    double milliseconds = 0;       // generating, compiling (unless cached) and loading
    std::string library_path;
    std::size_t programs = 0, instructions = 0;
    // What the caller should be told though the deck was compiled: a cached library that was
    // damaged or not this deck's, and so compiled again.
    std::vector<std::string> notes;
};

// Compiles every program of `m` and points each at its native code. On failure `m` is left
// as it was (interpreted) and `why` says what went wrong.
std::optional<Compiled> compile(lower::LoweredModel& m, const CompileOptions& options,
                                std::string& why);

} // namespace csmp::native
