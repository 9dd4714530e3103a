// csmp: the command line. Exit codes follow sysexits (decisions.md D11):
//   0 ok, 64 usage, 65 model error (nothing ran), 70 runtime failure (output so far kept),
//   74 I/O error.
#include "api/csmp.hpp"
#include "api/explain.hpp"
#include "api/output_volume.hpp"
#include "cli/analysis_command.hpp"
#include "cli/common.hpp"
#include "cli/output_checks.hpp"
#include "cli/sweep_command.hpp"
#include "io/files.hpp"
#include "output/number_format.hpp"

#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <unistd.h>

namespace {

using namespace csmp::cli;

// What `csmp run` writes besides the listing.
struct RunFiles {
    std::string csv, tsv, plot_dir, mat;
    std::string prepar; // PREPAR's data set; "" = DECK's stem + ".prepar.csv"
    bool stats = false;
    bool locate_finish = false;
    bool stepinfo = false;    // --stepinfo: step metrics after the listing
    double stepinfo_from = 0; // --from T0
};

std::string stats_line(const csmp::RunData& r) {
    std::string solver;
    if (r.cvode) {
        solver = fmt::format("; CVODE: {} RHS evaluations, {} for Jacobians, {} "
                             "Jacobians, {} nonlinear iterations",
                             r.rhs, r.rhs_for_jacobian, r.jacobians, r.nonlinear_iterations);
        if (r.restarts > 0)
            solver += fmt::format(", {} restarts at switching instants", r.restarts);
        if (r.root_evaluations > 0)
            solver += fmt::format(", {} FINISH evaluations", r.root_evaluations);
    }
    return fmt::format("csmp: run {}: METHOD {}, {} steps ({} rejected), {} passes, {:.3f} ms{}\n",
                       r.number, r.method, r.steps, r.rejected, r.passes, r.milliseconds, solver);
}

int run_command(const std::string& path, const Loading& how, const RunFiles& files,
                ResultPaths paths) {
    int code = kOk;
    auto model = load(path, how, code);
    if (!model) return code;
    const std::string prepar_default = std::filesystem::path(path).stem().string() + ".prepar.csv";
    // The INCLUDEd files and PREPAR's default data set are known now.
    paths.add_translated(*model, files.prepar.empty() ? prepar_default : "");
    if (int refused = refuse_clashes(paths); refused != kOk) return refused;

    csmp::RunOptions options;
    options.listing_text = false;
    options.listing_stream = stdout; // the listing as it is made
    options.csv_text = false;
    options.columns = files.stepinfo;
    options.csv_file = files.csv;
    options.tsv_file = files.tsv;
    options.mat_file = files.mat;
    options.plot_dir = files.plot_dir;
    options.prepar_file = files.prepar;
    options.prepar_default = prepar_default;
    if (isatty(fileno(stderr))) options.progress_tty = stderr;
    options.cancel = &g_stop;
    options.loop_budget = how.limits.loop_instructions;
    options.max_reruns = how.limits.reruns;
    options.locate_finish = files.locate_finish;
    // A run's warnings as they happen (function generators out of range); the rest after it.
    std::multiset<std::string> shown_live; // printed as they happened: not again after the run
    options.on_message = [&](const csmp::Message& m) {
        std::fputs(m.formatted.c_str(), stderr);
        shown_live.insert(m.formatted);
    };
    const auto result = model->run(options);

    if (files.stats) {
        if (const auto c = model->compiled(); c.compiled) {
            std::fprintf(stderr,
                         "csmp: compiled: %zu programs, %zu instructions, %.1f ms (%s), %s\n",
                         c.programs, c.instructions, c.milliseconds,
                         c.cached ? "from the cache" : "compiled now", c.library.c_str());
        }
        for (const auto& r : result.runs)
            std::fputs(stats_line(r).c_str(), stderr);
    }
    for (const auto& m : result.messages) {
        if (auto it = shown_live.find(m.formatted); it != shown_live.end())
            shown_live.erase(it);
        else
            std::fputs(m.formatted.c_str(), stderr);
    }
    if (result.loop_budget_spent)
        std::fputs("csmp: note: a loop that needs more may be given it with --loop-budget N\n",
                   stderr);
    if (!result.interrupted_at.empty())
        std::fprintf(stderr, "csmp: interrupted: %s; the output so far is written\n",
                     result.interrupted_at.c_str());
    if (files.stepinfo) print_step_info(result, files.stepinfo_from, stdout);
    code = result.exit_code;
    if (auto why = csmp::io::stream_error(stdout, "standard output"); !why.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        code = kIoError;
    }
    if (g_stop.load() && code != kIoError) return kInterrupted + g_signal;
    return code;
}

int check_command(const std::string& path, const Loading& how) {
    int code = kOk;
    auto model = load(path, how, code);
    if (!model) return code;
    std::printf("%s: ok: %zu run%s\n", path.c_str(), model->run_count(),
                model->run_count() == 1 ? "" : "s");
    const auto volume =
        csmp::output_volume_text(csmp::output_volume(*model), how.limits.output_rows);
    if (!volume.empty()) std::fprintf(stderr, "csmp: note: %s\n", volume.c_str());
    return kOk;
}

// `csmp fn DECK NAME ARG...`: the value of a deck FUNCTION or a pure built-in, so a gain
// schedule can be tabulated from the shell.
int fn_command(const std::string& path, const Loading& how, const std::string& name,
               const std::vector<double>& args) {
    int code = kOk;
    auto model = load(path, how, code);
    if (!model) return code;
    const auto e = model->evaluate(name, args);
    if (!e.value) {
        std::fprintf(stderr, "csmp: error: %s\n", e.why.c_str());
        return e.runtime_failure ? kRuntimeFailure : kUsage;
    }
    std::printf("%s\n", csmp::output::exact(*e.value).c_str());
    return kOk;
}

int sort_command(const std::string& path, const Loading& how) {
    int code = kOk;
    auto model = load(path, how, code);
    if (!model) return code;
    std::fputs(model->sort_listing().c_str(), stdout);
    return kOk;
}

// `csmp explain DECK [--dot]`: why each statement stands where the sort put it (also for a
// deck that failed on an algebraic loop: then exit 65 after the explanation).
int explain_command(const std::string& path, const Loading& how, bool dot) {
    int code = kOk;
    const auto model = translate(path, how, code);
    if (!model) return code;
    std::fputs(model->messages_text(false).c_str(), stderr);
    std::fputs((dot ? csmp::explain_dot(*model) : csmp::explain_text(*model)).c_str(), stdout);
    return model->ok() ? kOk : kModelError;
}

// `csmp trace DECK`: the first run's passes, one line each.
int trace_command(const std::string& path, const Loading& how, const csmp::TraceOptions& opt) {
    int code = kOk;
    auto model = load(path, how, code);
    if (!model) return code;
    csmp::TraceOptions options = opt;
    options.loop_budget = how.limits.loop_instructions;
    options.cancel = &g_stop;
    const auto trace = csmp::trace(*model, options);
    if (!trace.error.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", trace.error.c_str());
        return kUsage;
    }
    std::fputs(csmp::trace_text(trace).c_str(), stdout);
    if (!trace.failure.empty()) return kRuntimeFailure;
    return kOk;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"csmp: runs IBM CSMP (S/360 CSMP, CSMP III) simulation decks", "csmp"};
    app.set_version_flag("--version", std::string("csmp ") + CSMP_VERSION);
    app.require_subcommand(1);

    std::string deck;
    Loading how;
    RunFiles files;
    std::vector<std::string> sets;
    auto* run = app.add_subcommand("run", "translate and run a deck; print its output");
    run->add_option("DECK", deck, "the CSMP deck")->required();
    run->add_option("--csv", files.csv, "also write RUN,TIME,<PRINT variables> rows to FILE");
    run->add_option("--tsv", files.tsv, "the same rows, tab-separated, to FILE");
    run->add_option("--mat", files.mat,
                    "write every run's PRINT and OUTPUT variables to a MAT v5 FILE");
    run->add_option("--plot", files.plot_dir,
                    "draw every OUTPUT/PRTPLT request (else every PRINT variable) as an SVG in "
                    "DIR (with gnuplot), from every step, the runs of a family overlaid")
        ->type_name("DIR");

    run->add_option("--prepar", files.prepar,
                    "write PREPAR's data set (RUN,TIME,<PREPAR variables> every OUTDEL) to "
                    "FILE instead of DECK.prepar.csv");
    run->add_flag("--locate-finish", files.locate_finish,
                  "end a run at the FINISH crossing, located within DELMIN, not at the end of "
                  "the step that meets it (as CSMP does); the crossing time is noted");
    run->add_flag("--compile", how.compile,
                  "translate the deck to C++, compile it with the system compiler (CSMP_CXX, "
                  "else c++; cached in CSMP_CACHE_DIR or ~/.cache/csmp/native) and run it as "
                  "native code: the same output, faster; interpreted, with a warning, when it "
                  "cannot be compiled");
    run->add_flag("--stepinfo", files.stepinfo,
                  "after the listing, print python-control's step_info of every PRINT variable "
                  "(docs/analysis.md)");
    run->add_option("--from", files.stepinfo_from, "--stepinfo: measure from TIME T0 on")
        ->type_name("T0");
    run->add_flag("--stats", files.stats,
                  "print per run: method, steps taken and rejected, passes, wall time");
    run->add_option("--set", sets,
                    "NAME=VALUE: override a PARAMETER, CONSTANT, INCON, TABLE element or TIMER "
                    "value in every run; repeatable")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    auto* check = app.add_subcommand("check", "translate a deck and report its diagnostics only");
    check->add_option("DECK", deck, "the CSMP deck")->required();
    auto* sort = app.add_subcommand("sort", "print the OUTPUT VARIABLE SEQUENCE of a deck");
    sort->add_option("DECK", deck, "the CSMP deck")->required();
    std::string fn_name;
    std::vector<double> fn_args;
    auto* fn = app.add_subcommand(
        "fn", "evaluate a FUNCTION of the deck (or a built-in) at the given arguments");
    fn->add_option("DECK", deck, "the CSMP deck")->required();
    fn->add_option("NAME", fn_name, "the function")->required();
    fn->add_option("ARGS", fn_args, "its arguments");

    bool dot = false;
    auto* explain = app.add_subcommand(
        "explain", "say why each statement stands where the sort put it (and name the loops)");
    explain->add_option("DECK", deck, "the CSMP deck")->required();
    explain->add_flag("--dot", dot, "write the dependency graph in Graphviz DOT instead");
    csmp::TraceOptions trace_options;
    std::vector<std::string> trace_vars;
    auto* trace = app.add_subcommand(
        "trace", "show the first run's evaluation cycle pass by pass: TIME, stage, KEEP, "
                 "memory, sources, variables");
    trace->add_option("DECK", deck, "the CSMP deck")->required();
    trace->add_option("--from", trace_options.from, "start at this TIME")->type_name("T");
    trace->add_option("--passes", trace_options.passes, "how many passes to show (default 20)")
        ->type_name("N")
        ->check(CLI::PositiveNumber);
    trace->add_option("--vars", trace_vars, "the variables to show (default: the PRINT list)")
        ->type_name("A,B,...")
        ->delimiter(',');

    csmp::cli::SweepArgs sweep_args;
    auto* sweep = app.add_subcommand(
        "sweep", "run a deck over a grid or a Monte Carlo sample of its values, on threads, "
                 "MPI ranks (mpirun -n P csmp sweep ...) or batch shards");
    sweep->add_option("DECK", sweep_args.deck, "the CSMP deck")->required();
    sweep
        ->add_option("--set", sweep_args.axes,
                     "a swept name: NAME=FIRST:LAST:COUNT, NAME=V1,V2,..., NAME=V, or a "
                     "distribution NAME~U(low,high) / NAME~N(mean,sd) with --sample; "
                     "repeatable: the grid is every combination")
        ->type_name("NAME=VALUES")
        ->required()
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    sweep
        ->add_option("--sample", sweep_args.samples,
                     "draws of the distributions (per grid point when there is a grid)")
        ->type_name("N")
        ->check(CLI::PositiveNumber);
    sweep
        ->add_option("--seed", sweep_args.seed,
                     "the draws' seed (default 1): the same seed gives the same cases")
        ->type_name("S");
    sweep
        ->add_option("--jobs,-j", sweep_args.jobs,
                     "threads running cases (default: one per core; under MPI one per rank)")
        ->type_name("J")
        ->each([&](const std::string&) { sweep_args.jobs_given = true; });
    sweep->add_option("--csv", sweep_args.csv,
                      "write CASE,<swept names>,RUN,TIME,<PRINT variables> rows to FILE");
    sweep->add_option("--summary", sweep_args.summary,
                      "write a row per case and run to FILE: status, FINISH, end TIME, final "
                      "values, RANGE extremes, the failure");
    sweep->add_option("--mat", sweep_args.mat,
                      "write the table and the summary to a MAT v5 FILE (structs sweep, "
                      "summary)");
    sweep
        ->add_option("--shard", sweep_args.shard,
                     "run only the K-th of N slices of the cases (a batch job array's task); "
                     "join the files with csmp merge")
        ->type_name("K/N");
    sweep
        ->add_option("--show", sweep_args.show,
                     "the variables whose final values the table prints (default: the first "
                     "three PRINT variables)")
        ->type_name("A,B,...")
        ->delimiter(',');
    sweep->add_flag("--quiet,-q", sweep_args.quiet, "print no table (failures still are)");
    sweep->add_flag("--locate-finish", sweep_args.locate_finish,
                    "end each run at its FINISH crossing, located within DELMIN");
    sweep
        ->add_option("--max-cases", sweep_args.max_cases,
                     "refuse a sweep of more cases (default 1000000)")
        ->type_name("N")
        ->check(CLI::PositiveNumber);
    sweep->add_flag("--compile", how.compile,
                    "run the deck as native code (as csmp run --compile): compiled once, "
                    "shared by every case");
    std::string merge_output;
    std::vector<std::string> merge_inputs;
    auto* merge = app.add_subcommand(
        "merge", "join the files of a sharded sweep (csmp sweep --shard K/N) in case order");
    merge->add_option("--output,-o", merge_output, "the merged file")->required();
    merge->add_option("FILES", merge_inputs, "the shards' --csv (or --summary) files")->required();

    csmp::cli::AnalysisCommands analysis(app); // linearize, margins
    std::vector<std::string> modules;
    run->add_option("--max-reruns", how.limits.reruns,
                    "reruns CALL RERUN may ask for before the run is stopped (default 1000)")
        ->type_name("N")
        ->check(CLI::NonNegativeNumber);
    for (auto* sub : {run, fn, trace, sweep}) {
        sub->add_option("--loop-budget", how.limits.loop_instructions,
                        "instructions one pass may spend in procedural and FORTRAN loops before "
                        "it is stopped as an endless loop")
            ->type_name("N")
            ->check(CLI::PositiveNumber);
    }
    for (auto* sub : {run, check, sort, fn, explain, trace, sweep}) {
        sub->add_option("--max-steps", how.limits.steps,
                        "steps (and output rows) a run may take; a deck asking for more is "
                        "refused")
            ->type_name("N")
            ->check(CLI::PositiveNumber);
        sub->add_option("--max-rows", how.limits.output_rows,
                        "output rows all the runs together may write (default 1e7); a deck "
                        "asking for more is refused before anything is written")
            ->type_name("N")
            ->check(CLI::PositiveNumber);
        sub->add_option("--load", modules,
                        "a native-function module (.so) to load first; repeatable")
            ->type_name("FILE")
            ->allow_extra_args(false)
            ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
        sub->add_flag("--fortran", how.fortran,
                      "run the deck's own FORTRAN FUNCTIONs where a *CSMP NATIVE card asks for "
                      "native ones");
        sub->add_flag("--exact-samples", how.exact_samples,
                      "fixed-step methods land a step on every IMPULS sample, PULSE end and "
                      "STEP time between their steps (as the deck's *CSMP SAMPLES EXACT)");
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? kOk : kUsage;
    }
    // No result may replace the deck, a module or another result: checked before a module
    // is loaded or a deck translated (compile mode would compile it first).
    ResultPaths paths;
    if (*run || *sweep) {
        paths.inputs.push_back({"the deck", *run ? deck : sweep_args.deck});
        for (const auto& m : modules)
            paths.inputs.push_back({"the --load module", m});
    }
    if (*run) {
        paths.outputs = {{"--csv", files.csv},
                         {"--tsv", files.tsv},
                         {"--mat", files.mat},
                         {"--prepar", files.prepar}};
        paths.plot_dir = files.plot_dir;
    }
    if (*sweep)
        paths.outputs = {{"--csv", sweep_args.csv},
                         {"--summary", sweep_args.summary},
                         {"--mat", sweep_args.mat}};
    if (int refused = refuse_clashes(paths); refused != kOk) return refused;
    for (const auto& m : modules) {
        if (auto why = csmp::load_native_module(m); !why.empty()) {
            std::fprintf(stderr, "csmp: error: cannot load module '%s': %s\n", m.c_str(),
                         why.c_str());
            return kIoError;
        }
    }
    for (const auto& s : sets) {
        const auto eq = s.find('=');
        std::string name = s.substr(0, eq == std::string::npos ? 0 : eq);
        for (auto& ch : name)
            ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        double value = 0;
        const char* first = eq == std::string::npos ? nullptr : s.data() + eq + 1;
        const auto [end, ec] = first ? std::from_chars(first, s.data() + s.size(), value)
                                     : std::from_chars_result{nullptr, std::errc::invalid_argument};
        if (name.empty() || ec != std::errc() || end != s.data() + s.size() ||
            !std::isfinite(value)) {
            std::fprintf(stderr,
                         "csmp: error: --set wants NAME=VALUE with a finite number, not '%s'\n",
                         s.c_str());
            return kUsage;
        }
        how.set[name] = value;
    }
    install_signal_handlers();
    if (*run) return run_command(deck, how, files, paths);
    if (*sweep) return csmp::cli::sweep_command(sweep_args, how, paths);
    if (*merge) return csmp::cli::merge_command(merge_output, merge_inputs);
    if (analysis.chosen()) return analysis.run(how);

    how.show_notes = static_cast<bool>(*check);
    trace_options.variables = trace_vars;
    int code = *check     ? check_command(deck, how)
               : *fn      ? fn_command(deck, how, fn_name, fn_args)
               : *explain ? explain_command(deck, how, dot)
               : *trace   ? trace_command(deck, how, trace_options)
                          : sort_command(deck, how);
    if (auto why = csmp::io::stream_error(stdout, "standard output"); !why.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        code = kIoError;
    }
    return code;
}
