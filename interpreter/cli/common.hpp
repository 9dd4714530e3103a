// What every csmp command shares: exit codes, how a deck is read and translated from the
// command line, and the stop signals.
#pragma once

#include "api/csmp.hpp"

#include <atomic>
#include <csignal>
#include <map>
#include <optional>
#include <string>

namespace csmp::cli {

// sysexits (decisions.md D11).
enum Exit {
    kOk = 0,
    kUsage = 64,
    kModelError = 65,
    kRuntimeFailure = 70,
    kIoError = 74,
    kInterrupted = 128 // + the signal: 130 for SIGINT, 143 for SIGTERM
};

// How decks are translated, from the command line.
struct Loading {
    bool fortran = false;              // --fortran: the deck's own FUNCTIONs under *CSMP NATIVE
    bool exact_samples = false;        // --exact-samples: fixed steps land on every sample
    bool show_notes = false;           // `csmp check` prints notes too
    bool quiet = false;                // print no diagnostics (an MPI rank other than 0)
    std::map<std::string, double> set; // --set NAME=VALUE
    csmp::diag::Limits limits;         // --max-steps, --loop-budget
    bool compile = false;              // --compile: run as native code
};

// SIGINT and SIGTERM stop a run at the end of its current step (a sweep: no case is started
// after it); its output is then finished and renamed as after any run. A second signal ends
// csmp at once (SA_RESETHAND).
extern std::atomic<bool> g_stop;
extern volatile std::sig_atomic_t g_signal;
void install_signal_handlers();

// Reads and translates a deck (INCLUDEs from the disk); nothing (exit 74 in `code`) when the
// deck cannot be read.
std::optional<Model> translate(const std::string& path, const Loading& how, int& code);

// Translates a deck, printing every diagnostic; nothing (with `code` set) unless it can run.
std::optional<Model> load(const std::string& path, const Loading& how, int& code);

} // namespace csmp::cli
