// Control-law analysis through the library API (issue 26; docs/analysis.md): linearize a
// continuous deck at an operating point, the stability margins of a loop opened at a variable,
// and python-control's step metrics of recorded runs.
#pragma once

#include "analysis/linearize.hpp"
#include "analysis/margins.hpp"
#include "analysis/step_info.hpp"
#include "api/csmp.hpp"

#include <optional>
#include <string>
#include <vector>

namespace csmp {

struct LinearizeRequest {
    std::vector<std::string> inputs, outputs; // deck variables (any case)
    std::vector<std::string> opens;           // loops broken (margins: one)
    double at = 0;                            // the operating point's TIME (0: after TIME 0)
};

// What an analysis gives: the answer, or why there is none (`error`; nothing else is set).
struct LinearizeAnswer {
    std::string error;
    analysis::Linearization lin;
};
struct MarginsAnswer {
    std::string error;
    analysis::Linearization lin; // 1 input (the injection), 1 output (the computed value)
    analysis::Margins margins;
};

// Linearizes the deck's first run at TIME `at` (a model that is not ok() is an error).
LinearizeAnswer linearize(const Model& model, const LinearizeRequest& request);
// The margins of the loop opened at `open` (see analysis/margins.hpp for the sign).
MarginsAnswer margins(const Model& model, const std::string& open, double at);

// The JSON documents of `csmp linearize --json` and `csmp margins --json` (docs/analysis.md).
std::string linearization_json(const analysis::Linearization& lin);
std::string margins_json(const MarginsAnswer& answer);

// python-control's step_info of every PRINT variable of every run, from TIME `from` on (rows
// at or after it; times measured from the first of them). Runs need their columns
// (RunOptions::columns).
struct StepInfoRow {
    int run = 1;
    std::string variable;
    analysis::StepInfo info;
};
std::vector<StepInfoRow> step_info(const Result& result, double from);
// A table of them: one line per run and variable.
std::string step_info_text(const std::vector<StepInfoRow>& rows);

} // namespace csmp
