// What `csmp run` and `csmp sweep` read and write, checked before anything is written: no
// result file is the deck, an INCLUDEd file, a --load module or another result
// (io/output_paths.hpp); a clash is a usage error (exit 64) and nothing is run.
#pragma once

#include "api/csmp.hpp"
#include "io/output_paths.hpp"

#include <string>
#include <vector>

namespace csmp::cli {

struct ResultPaths {
    std::vector<io::NamedPath> inputs;  // the deck, --load modules, then INCLUDE files
    std::vector<io::NamedPath> outputs; // --csv, --tsv, --mat, --prepar, --summary, ...
    std::string plot_dir;               // --plot DIR: the files GnuplotWriter makes there

    // Adds the files a translated deck was read from (its INCLUDEs) and, when a run has a
    // PREPAR card and --prepar named no file, the default data set `prepar_default`.
    void add_translated(const Model& model, const std::string& prepar_default = "");
    // "" or the clash, as a message.
    [[nodiscard]] std::string clash() const;
};

// Prints the clash (unless `quiet`) and gives kUsage; kOk when there is none.
int refuse_clashes(const ResultPaths& paths, bool quiet = false);

} // namespace csmp::cli
