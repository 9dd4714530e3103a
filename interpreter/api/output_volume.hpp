// The output a translated deck will write, known before it runs: rows per run and in all, and
// an upper bound of the --csv file's bytes (`csmp check` says it in a note). The refusal of a
// deck that writes too much is Limits::output_rows, in run planning (run/config.cpp).
#pragma once

#include "api/csmp.hpp"

#include <string>

namespace csmp {

struct OutputVolume {
    std::size_t runs = 0;
    // Rows at every min(PRDEL,OUTDEL) (what Limits::output_rows counts), per run at most and
    // over all runs; a FINISH that ends a run early writes fewer.
    double max_rows_per_run = 0, min_rows_per_run = 0, rows = 0;
    double csv_rows = 0;         // the --csv file's rows: every PRDEL
    std::size_t csv_columns = 0; // PRINT variables of every run, each once
    double csv_bytes = 0;        // at most: the header, then rows of numbers of at most 24 bytes
};

// Nothing for a model that did not translate (no runs planned).
[[nodiscard]] OutputVolume output_volume(const Model& model);

// "the runs write ... rows ..., a --csv file of at most ... MB": a note for `csmp check`.
[[nodiscard]] std::string output_volume_text(const OutputVolume& v, double row_limit);

} // namespace csmp
