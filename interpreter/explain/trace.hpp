// `csmp trace`: the evaluation cycle of decisions.md D2 made visible. The deck's first run is
// run with a pass observer (run::Simulator::set_pass_observer) that records each evaluation:
// its number, TIME, what it is in the method (a Runge-Kutta stage, an accepted point, the
// TIME-0 first pass, INITIAL, TERMINAL), KEEP, which memory blocks changed their memory in it
// (only KEEP=1 passes may: ZHOLD sampling, DELAY recording, PULSE triggering, IMPL keeping its
// solution ...), which switching sources fired or switched (IMPULS, STEP, PULSE, ...), and the
// values of chosen variables after it. The run stops as soon as the trace is full.
//
// trace_run gives the data (for a web page); trace_text the table the CLI prints.
#pragma once

#include "pipeline/pipeline.hpp"
#include "run/simulation.hpp"

#include <atomic>
#include <string>
#include <vector>

namespace csmp::explain {

// The longest trace: a million passes, about 100 MB of text with ten variables.
constexpr std::size_t kMaxTracePasses = 1000000;

struct TraceOptions {
    double from = 0.0;       // record from the first point (not a stage) at or after this TIME
    std::size_t passes = 20; // at most this many records
    std::vector<std::string> variables; // names to show (any case); none: the run's PRINT list
    std::int64_t loop_budget = diag::Limits{}.loop_instructions; // run::Simulator's
    const std::atomic<bool>* cancel = nullptr;                   // a host's stop button
};

// One evaluation: a DYNAMIC pass, or the INITIAL or TERMINAL section.
struct PassRecord {
    run::PassKind kind = run::PassKind::Initial;
    long pass = 0; // DYNAMIC passes of the run so far, this one included (0: INITIAL, TERMINAL)
    long step = 0; // steps accepted before it
    double time = 0;
    bool keep = false;
    int stage = 0;
    std::string what;                   // "RKSFX stage 2", "accepted point", "first pass", ...
    std::vector<double> values;         // of Trace::variables, after the evaluation
    std::vector<std::string> committed; // memory that changed: "ZHOLD H", "DELAY D", "IMPL Y"
    std::vector<std::string> fired;     // "IMPULS Z1 fired", "STEP X2 on", "PULSE P off"
    // A pass of a step the method rejected (RKS, MILNE: its error estimate was above the
    // bounds): its results were thrown away and the step retried from `retried_from` with half
    // the length. `last_of_rejected` marks the attempt's last pass.
    bool rejected = false;
    bool last_of_rejected = false;
    double retried_from = 0;
};

struct Trace {
    bool ok = false;
    std::string error; // why there is no trace: the translation failed, an unknown variable
    std::string file;
    int run = 1;
    std::string method;
    double delt = 0;
    double from = 0;
    std::vector<std::string> variables;
    std::vector<PassRecord> passes;
    // CVODE (STIFF, CVADAMS) rejects steps inside its solver without telling which of its
    // evaluations belonged to them: no pass is marked rejected.
    bool rejections_marked = true;
    bool cut = false;    // the trace is full: the run was stopped there
    std::string failure; // the run failed (a NaN, an unconverged IMPL, ...): the message
};

Trace trace_run(const pipeline::Translation& t, const TraceOptions& options = {});
std::string trace_text(const Trace& trace);

// "RKSFX stage 2", "accepted point", ...: what an evaluation is under `method`.
std::string pass_description(const run::PassInfo& info, const std::string& method);

// What an evaluation of `kind` is and why it runs, under `method`, for the trace's legend
// (one sentence or two, no line breaks).
std::string pass_kind_meaning(run::PassKind kind, const std::string& method);

} // namespace csmp::explain
