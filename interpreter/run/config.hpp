// Run configuration: the data and control cards in force for each run (decisions.md D9), with
// the TIMER rules of D5 applied. Everything here is checked before the first run starts.
#pragma once

#include "diag/diagnostics.hpp"
#include "diag/limits.hpp"
#include "run/methods.hpp"
#include "sema/model.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace csmp::run {

struct Timing {
    double fintim = 0, delt = 0, prdel = 0, outdel = 0, delmin = 0, delmax = 0;
    double first_step = 0; // DELT when the deck gives it (CVODE's first step), else 0
};

struct FinishTest {
    std::string variable;
    std::optional<double> value;
    std::optional<std::string> other;
};

struct RunConfig {
    int number = 1; // RUN column of the CSV
    std::map<std::string, double> data;
    Timing timing;
    const Method* method = nullptr;
    std::vector<std::string> print;
    std::string title;
    std::vector<FinishTest> finish;
    bool locate_finish = false; // FINISH ..., LOCATE: the run ends at the located crossing
    bool exact_samples = false; // sema::Model::exact_samples: fixed steps land on every instant
    std::map<std::string, double> relerr, abserr;
    std::string family; // "K=0.5" when this run is one value of a multi-valued PARAMETER
    std::map<std::string, sema::FunctionTable> tables; // FUNCTION tables in force
    std::vector<output::PlotRequest> plots;            // OUTPUT / PRTPLT
    std::vector<std::string> range;                    // RANGE
    std::vector<std::string> prepar;                   // PREPAR
    // CONTINUE: this run goes on from the final state of the run before it (TIME, integrators,
    // memory blocks), without INITIAL; timing.fintim is its absolute end time.
    bool continues = false;
};

// Applies the TIMER rules (csmp-language.md §4.1 rules 1-7). Returns an error text, or "".
std::string resolve_timing(const std::map<std::string, double>& cards, const Method& m, Timing& t);

// One RunConfig per run of the deck, or nothing (with errors in `sink`) when a run's data is
// incomplete (no FINTIM, unknown METHOD, ...).
// `overrides` (--set NAME=VALUE) replace data and TIMER values in every run.
// `limits.steps` bounds each run's steps and output rows (refused here, with the number).
std::vector<RunConfig> plan_runs(const sema::Model& model, diag::Sink& sink,
                                 const std::map<std::string, double>& overrides = {},
                                 const diag::Limits& limits = {});

} // namespace csmp::run
