// The pipeline, stage by stage: cards -> parse -> model -> checks and sort -> lower -> runs.
// The CLI and the tests both go through here.
#pragma once

#include "cards/card_reader.hpp"
#include "cards/include.hpp"
#include "cards/rename.hpp"
#include "diag/diagnostics.hpp"
#include "diag/limits.hpp"
#include "fortran/subprogram.hpp"
#include "lower/lowering.hpp"
#include "native/compiler.hpp"
#include "run/config.hpp"
#include "sema/checks.hpp"
#include "sema/model.hpp"

#include <functional>
#include <memory>
#include <optional>

#include <string>
#include <vector>

namespace csmp::pipeline {

// Everything translation produces for one deck. `ok` is false when any stage reported an
// error; later stages are then skipped (nothing runs).
struct Translation {
    diag::Sink sink;
    cards::Deck deck;
    sema::Model model;
    sema::Symbols symbols;
    sema::SortedModel sorted;
    lower::LoweredModel lowered;
    std::vector<run::RunConfig> runs;
    std::vector<fortran::Subprogram> functions; // FORTRAN FUNCTIONs after STOP
    diag::Limits limits;                        // the budgets it was translated under
    std::map<std::string, double> set;          // the overrides it was translated with
    // Fixed steps land on every switching instant: --exact-samples or `*CSMP SAMPLES EXACT`.
    bool exact_samples = false;
    cards::Renames renames; // RENAME: system name -> the deck's (cards/rename.hpp)
    // Compile mode: the library the programs' native code lives in (after `lowered`, so it is
    // unloaded first).
    std::optional<native::Compiled> native;
    bool ok = false;

    Translation(std::string file, std::size_t keep) : sink(std::move(file), keep) {}
};

// What a translation may reach outside the deck text.
struct Options {
    cards::FileReader read;     // INCLUDE files (default: none can be read)
    bool fortran = false;       // --fortran: the deck's own FUNCTIONs even under *CSMP NATIVE
    bool exact_samples = false; // --exact-samples (TranslateOptions::exact_samples)
    std::map<std::string, double> set; // --set NAME=VALUE for every run (upper-case names)
    diag::Limits limits;               // budgets of translation and of every run
    // Compile mode (--compile): the lowered programs compiled to native code; when that
    // cannot be done, a warning says why and the deck is interpreted.
    bool compile = false;
    native::CompileOptions compile_options;

    // A bundled native module by name (upper case): registers it (once) and gives the names
    // of its functions, or nothing when csmp has no such module.
    std::function<std::optional<std::vector<std::string>>(const std::string&)> native;
};

std::unique_ptr<Translation> translate(const std::string& source, const std::string& file,
                                       const Options& options = {});

// The OUTPUT VARIABLE SEQUENCE listing of `csmp sort`.
std::string output_variable_sequence(const Translation& t);

} // namespace csmp::pipeline
