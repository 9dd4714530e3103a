// Runs a sweep's cases on J threads of this process. Each case is one Model::run with the
// case's values as overrides (the model is translated once and shared: runs are independent
// machines, docs/api.md "Threads and state"). Outcomes are handed to the host in case order,
// one at a time, as soon as every earlier case is done, so a writer streams them and memory
// holds only the cases finished out of turn.
#pragma once

#include "api/csmp.hpp"
#include "sweep/plan.hpp"

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace csmp::sweep {

enum class CaseStatus { Ok, Failed, Cancelled };

// One case's result: its runs at the print times (the rows `csmp run --csv` writes), the
// PRINT variables only.
struct CaseOutcome {
    std::size_t index = 0; // 0-based; shown as case index+1
    std::vector<double> values;
    CaseStatus status = CaseStatus::Ok;
    std::string failure;       // why it failed: the message as the CLI prints it (no newline)
    std::vector<RunData> runs; // each: names = its PRINT list, time and columns at print rows
    // With RunnerOptions::csv: the rows `csmp run --csv` writes for the case's values (made by
    // the run's own CSV writer; its header line dropped).
    std::string csv;
    // The case's rows as the host writes them, made by RunnerOptions::prepare on the worker
    // thread that ran it (formatting the 15 million numbers of a 1000-case F/A-18 sweep is
    // work to share, not to do in the one thread that writes), or by an MPI rank before it
    // sends them.
    struct Rendered {
        bool done = false;
        std::string csv, summary, table;
    } rendered;
};

struct RunnerOptions {
    unsigned jobs = 1; // threads; 0: one per core
    std::size_t first = 0, last = std::numeric_limits<std::size_t>::max(); // cases [first,last)
    const std::atomic<bool>* cancel = nullptr; // set: cases not started are Cancelled
    std::optional<std::int64_t> loop_budget;
    bool locate_finish = false;
    bool csv = false; // keep each case's CSV rows (CaseOutcome::csv)
    // Called on the worker thread that ran the case, as soon as it is done (in any order, on
    // several threads at once): what can be done before its turn (rendering its rows).
    std::function<void(CaseOutcome&)> prepare;
    // Called in case order, never two at once (from whichever worker finished the case that
    // was next due).
    std::function<void(CaseOutcome&&)> deliver;
};

// The runs of one case (also what a Dask worker or an MPI rank does per case).
CaseOutcome run_case(const Model& model, const Plan& plan, std::size_t index,
                     const RunnerOptions& options);

void run_cases(const Model& model, const Plan& plan, const RunnerOptions& options);

// Why no case of the plan can run: case 1's errors when every case's overrides are refused
// (a name the deck does not have); empty when some case can run. A value bad in some cases
// only fails those cases when they run.
std::vector<Message> refusal(const Model& model, const Plan& plan);

// "K=0.5, M=2": a case's values as its table and messages show them.
std::string describe(const Plan& plan, const std::vector<double>& values);

} // namespace csmp::sweep
