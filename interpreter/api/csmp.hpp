// csmp's library API: the one way in for every host (the command line, the browser build, the
// Python module). Translate a deck's text, look at what translation found, run it as often as
// you like with other values, get every run's columns and the listing the CLI prints.
//
//   csmp::TranslateOptions opt;
//   opt.files["models/plant.csmp"] = plant_text;         // INCLUDE finds it here
//   csmp::Model m = csmp::Model::translate(deck_text, "decks/step.csmp", opt);
//   if (!m.ok()) { std::cerr << m.messages_text(); return; }
//   csmp::RunOptions ro;
//   ro.set["K"] = 0.5;                                    // like `--set K=0.5`
//   csmp::Result r = m.run(ro);
//   r.runs[0].column("X");                                // X at every output row
//
// A Model is immutable after translate(): copies share it, and any number of threads may run
// one Model (or several) at once; each run has its own machine. There is no global state but
// the table of built-in functions, which bundled native modules (*CSMP NATIVE) join once,
// under a lock, the first time a deck asks for them.
#pragma once

#include "diag/limits.hpp"

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace csmp {

namespace pipeline {
struct Translation;
}

using Limits = diag::Limits;

enum class Severity { Note, Warning, Error };

// One diagnostic (decisions.md D11). `file` and `line` are where the card is written (an
// INCLUDEd file's own line); `column` is 1-based, 0 when the message is about no column.
struct Message {
    Severity severity = Severity::Error;
    std::string file;
    int line = 0, column = 0;
    std::string message;
    std::string card;      // the card as written (columns 1-72)
    std::string formatted; // "file:line:col: error: message", the card, a caret; ends in \n
};

struct TranslateOptions {
    // A virtual file system for INCLUDE: path -> text. Paths are compared after lexical
    // normalisation ("a/../b.csmp" is "b.csmp"); an INCLUDE's path is relative to the
    // including file's own path.
    std::map<std::string, std::string> files;
    bool read_disk = false; // INCLUDE files missing from `files` are read from the disk
    bool fortran = false;   // the deck's own FUNCTIONs even under *CSMP NATIVE (--fortran)
    // Fixed-step methods land a step on every sampling and switching instant between their
    // steps (--exact-samples, or the deck's `*CSMP SAMPLES EXACT`): the law as designed rather
    // than as CSMP's fixed grid ran it (docs/semantics.md, "Sampled data").
    bool exact_samples = false;
    std::map<std::string, double> set; // NAME=VALUE for every run (names in any case)
    Limits limits;                     // budgets of translation and of every run
    // Compile mode (`csmp run --compile`): the lowered programs are translated to C++,
    // compiled by the system's compiler (CSMP_CXX, else c++), cached and loaded; runs then
    // give the same output, faster. When that cannot be done a warning says why and the deck
    // runs interpreted. `compile_cache`: the cache folder ("" = CSMP_CACHE_DIR, else
    // $XDG_CACHE_HOME/csmp/native, else ~/.cache/csmp/native).
    bool compile = false;
    std::string compile_cache;
    // Raised while the compiler runs (the CLI's SIGINT/SIGTERM flag): it is killed and the
    // deck is left interpreted, with a warning. Its bounds: docs/security.md, "Compile mode".
    const std::atomic<bool>* compile_cancel = nullptr;
};

// What compile mode did for a model (Model::compiled()).
struct CompileReport {
    bool compiled = false;   // the model runs as native code
    bool cached = false;     // its library was in the cache: nothing was compiled
    double milliseconds = 0; // generating, compiling and loading
    std::string library;     // the shared library's path
    std::size_t programs = 0, instructions = 0;
};

// A PARAMETER, CONSTANT or INCON value of the deck's first run, where it is written.
struct DataValue {
    std::string name;
    std::string kind; // "PARAMETER", "CONSTANT" or "INCON"
    double value = 0; // the first of a multi-valued PARAMETER's list
    std::vector<double> values;
    std::string file;
    int line = 0, column = 0;
};

// RANGE: a variable's extremes over every accepted step of a run, and when they occurred.
struct RangeValue {
    std::string name;
    double min = 0, min_time = 0, max = 0, max_time = 0;
};

// One run's recorded values: a column per variable, a value per output row.
struct RunData {
    int number = 1;
    std::string title, family, method; // family: "K=0.5" in a multi-valued PARAMETER run
    std::vector<std::string> names;    // PRINT variables, then those only plotted or prepared
    std::size_t printed = 0;           // names[0..printed) are the PRINT variables
    std::vector<std::string> stairs;   // held between samples (ZHOLD, QNTZR, ...): draw as steps
    std::vector<double> time;
    std::vector<std::vector<double>> columns; // columns[i][row] is names[i] at time[row]
    std::vector<bool> print_row;              // the row is a print time (PRDEL)
    std::vector<bool> output_row;             // the row is an output time (OUTDEL)
    std::string finish_variable;              // "TIME" when FINTIM ended the run
    double finish_value = 0;
    double end_time = 0;            // TIME when the run ended (FINTIM, FINISH, a failure)
    std::vector<RangeValue> ranges; // the RANGE card's variables, in its order
    long steps = 0, rejected = 0, passes = 0;
    double milliseconds = 0;
    // METHOD STIFF / CVADAMS: CVODE's own counts.
    bool cvode = false;
    long rhs = 0, rhs_for_jacobian = 0, jacobians = 0, nonlinear_iterations = 0, restarts = 0,
         root_evaluations = 0;

    // The values of `name` (empty when the run did not record it).
    [[nodiscard]] const std::vector<double>* column(const std::string& name) const;
};

enum class RunStatus {
    Ok,
    ModelError,  // an override named nothing the deck has: nothing ran (exit 65)
    Failed,      // a run failed (a runtime error); the output so far is kept (exit 70)
    Interrupted, // stopped by RunOptions::cancel; the output so far is kept
    OutputError  // a result could not be written (exit 74)
};

struct RunOptions {
    std::map<std::string, double> set;         // more overrides, after the translation's own
    const std::atomic<bool>* cancel = nullptr; // set it (from any thread) to stop the run
    std::optional<std::int64_t> loop_budget;   // default: Limits::loop_instructions
    std::optional<int> max_reruns;             // CALL RERUN's budget; default: Limits::reruns
    // Called at output rows, at most about ten times a second: run, TIME, FINTIM.
    std::function<void(int run, double time, double fintim)> progress;
    // Runtime warnings as they happen (they are also in Result::messages).
    std::function<void(const Message&)> on_message;

    // Where the listing (print tables, printer plots, WRITE, CALL DEBUG) goes: as it is made
    // to `listing_stream` when one is given (the CLI's stdout), else into Result::listing when
    // `listing_text`, else nowhere.
    bool listing_text = true;
    std::FILE* listing_stream = nullptr;
    bool csv_text = true; // Result::csv: the bytes `csmp run --csv` writes
    bool columns = true;  // Result::runs[].columns (else runs[] has names and counts only)
    std::string csv_file; // result files written as by the CLI (each whole or absent)
    std::string tsv_file;
    std::string mat_file;
    std::string plot_dir; // OUTPUT/PRTPLT requests drawn as SVG with gnuplot
    // PREPAR's data set, when a run has a PREPAR card: `prepar_file`, else `prepar_default`
    // (the CLI's DECK.prepar.csv); neither: not written.
    std::string prepar_file;
    std::string prepar_default;
    std::FILE* progress_tty = nullptr; // a terminal for the CLI's one-line progress display
    // FINISH ends a run at the end of the step that meets it, as CSMP did; with this, the
    // crossing is located within DELMIN by cutting the step back (every method), the run ends
    // there and a note gives its time.
    bool locate_finish = false;
};

struct Result {
    RunStatus status = RunStatus::Ok;
    int exit_code = 0; // as the CLI: 0, 65, 70, 74
    std::vector<RunData> runs;
    std::vector<Message> messages; // warnings of the runs, notes, and the failure last
    std::optional<Message> failure;
    bool loop_budget_spent = false;         // the failure is a pass that spent its loop budget
    std::string interrupted_at;             // "run 1 stopped at TIME=2.5" when interrupted
    std::vector<std::string> files_written; // plots drawn
    std::string listing, csv;
};

// What Model::evaluate gives: the value, or why there is none.
struct Evaluation {
    std::optional<double> value;
    std::string why;
    bool runtime_failure = false; // it ran and failed (an endless loop, a bad subscript), as
                                  // opposed to a call that is wrong (no such function, arity)
};

class Model {
  public:
    // Translates a deck; never throws for a bad deck (see ok() and messages()).
    static Model translate(const std::string& text, const std::string& file = "deck.csmp",
                           const TranslateOptions& options = {});
    // Reads the deck from the disk (INCLUDE from the disk too). A file that cannot be read is a
    // model with one error.
    static Model load(const std::string& path, TranslateOptions options = {});

    [[nodiscard]] bool ok() const;
    [[nodiscard]] const std::string& file() const;
    [[nodiscard]] const std::vector<Message>& messages() const;
    [[nodiscard]] std::size_t error_count() const;
    // Every message formatted (notes only when `notes`), and the line counting any dropped.
    [[nodiscard]] std::string messages_text(bool notes = true) const;

    [[nodiscard]] std::size_t run_count() const;
    [[nodiscard]] std::vector<DataValue> parameters() const;
    [[nodiscard]] std::string sort_listing() const; // OUTPUT VARIABLE SEQUENCE (`csmp sort`)
    // The PRINT variables of every run, each once in order of first use (the CSV's columns),
    // and the RANGE card's likewise.
    [[nodiscard]] std::vector<std::string> print_variables() const;
    [[nodiscard]] std::vector<std::string> range_variables() const;
    // The errors overrides would give (a name the deck does not have, a bad TIMER value), as
    // run() would report them; empty when they are good. Nothing runs.
    [[nodiscard]] std::vector<Message>
    check_overrides(const std::map<std::string, double>& set) const;
    // Compile mode's result (TranslateOptions::compile); compiled is false when interpreted.
    [[nodiscard]] CompileReport compiled() const;

    // Runs every run of the deck. Thread-safe; a Model that is not ok() gives ModelError.
    [[nodiscard]] Result run(const RunOptions& options = {}) const;

    // The value of a FUNCTION of the deck, or a pure built-in, at `args` (`csmp fn`).
    [[nodiscard]] Evaluation evaluate(const std::string& name,
                                      const std::vector<double>& args) const;

    // The stages' own view, for tools inside this repository (explain, trace, tests).
    [[nodiscard]] const pipeline::Translation& translation() const { return *t_; }

  private:
    explicit Model(std::shared_ptr<const pipeline::Translation> t) : t_(std::move(t)) {}
    std::shared_ptr<const pipeline::Translation> t_;
    std::vector<Message> messages_;
};

// Loads a native-function module (.so, `--load`): its functions join the registry for every
// model translated after. "" or why it failed. Not to be called while another thread
// translates.
std::string load_native_module(const std::string& path);

} // namespace csmp
