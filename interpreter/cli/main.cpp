// csmp: the command line. Exit codes follow sysexits (decisions.md D11):
//   0 ok, 64 usage, 65 model error (nothing ran), 70 runtime failure (output so far kept),
//   74 I/O error.
#include "cli/bundled_modules.hpp"
#include "diag/diagnostics.hpp"
#include "io/files.hpp"
#include "output/csv_writer.hpp"
#include "output/gnuplot_writer.hpp"
#include "output/mat_writer.hpp"
#include "output/number_format.hpp"
#include "output/print_table.hpp"
#include "output/printer_plot.hpp"
#include "output/progress.hpp"
#include "pipeline/pipeline.hpp"
#include "run/simulation.hpp"
#include "run/vm.hpp"
#include "stdlib/native_loader.hpp"
#include "stdlib/registry.hpp"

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
#include <unistd.h>

namespace {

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
    bool show_notes = false;           // `csmp check` prints notes too
    std::map<std::string, double> set; // --set NAME=VALUE
    csmp::diag::Limits limits;         // --max-steps, --loop-budget
};

// SIGINT and SIGTERM stop a run at the end of its current step; its output is then finished
// and renamed as after any run. A second signal ends csmp at once (SA_RESETHAND).
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
    g_stop.store(true, std::memory_order_relaxed);
}
void install_signal_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // A closed pipe is an error to report (EPIPE, exit 74), not a silent death.
    std::signal(SIGPIPE, SIG_IGN);
}

// Reads and translates a deck, printing every diagnostic; nullptr (with `code` set) on failure.
std::unique_ptr<csmp::pipeline::Translation> load(const std::string& path, const Loading& how,
                                                  int& code) {
    std::string why;
    const auto text = csmp::io::read_text_file(path, why);
    if (!text) {
        std::fprintf(stderr, "csmp: error: cannot read deck '%s': %s\n", path.c_str(), why.c_str());
        code = kIoError;
        return nullptr;
    }
    csmp::pipeline::Options options;
    options.read = csmp::io::read_text_file;
    options.fortran = how.fortran;
    options.set = how.set;
    options.limits = how.limits;
    options.native = csmp::cli::bundled_module;
    auto t = csmp::pipeline::translate(*text, path, options);
    // Notes (which FUNCTION is used, ...) are for `csmp check`; runs show warnings and errors.
    for (const auto& d : t->sink.all()) {
        if (d.severity == csmp::diag::Severity::Note && !how.show_notes && t->ok) continue;
        std::fputs(csmp::diag::format(d, t->sink.origin(d.loc.line)).c_str(), stderr);
    }
    std::fputs(csmp::diag::dropped_line(t->sink).c_str(), stderr);
    if (!t->ok) {
        std::fprintf(stderr,
                     "csmp: %zu error%s; the deck was not run (PROBLEM CANNOT BE EXECUTED)\n",
                     t->sink.error_count(), t->sink.error_count() == 1 ? "" : "s");
        code = kModelError;
        return nullptr;
    }
    return t;
}

// What `csmp run` writes besides the listing.
struct RunFiles {
    std::string csv, tsv, plot_dir, mat;
    std::string prepar; // PREPAR's data set; "" = DECK's stem + ".prepar.csv"
    bool stats = false;
};

// A result file's writer, its AtomicFile opened; nullptr (reported) when it cannot be made.
std::unique_ptr<csmp::io::AtomicFile> result_file(const std::string& path) {
    auto f = std::make_unique<csmp::io::AtomicFile>(path);
    if (!f->open()) {
        std::fprintf(stderr, "csmp: error: %s\n", f->error().c_str());
        return nullptr;
    }
    return f;
}

std::string stats_line(const csmp::run::RunConfig& rc, const csmp::run::Outcome& outcome,
                       double ms) {
    std::string solver;
    if (const auto& c = outcome.stats.cvode) {
        solver = fmt::format("; CVODE: {} RHS evaluations, {} for Jacobians, {} "
                             "Jacobians, {} nonlinear iterations",
                             c->rhs, c->rhs_for_jacobian, c->jacobians, c->nonlinear_iterations);
        if (c->restarts > 0)
            solver += fmt::format(", {} restarts at switching instants", c->restarts);
        if (c->root_evaluations > 0)
            solver += fmt::format(", {} FINISH evaluations", c->root_evaluations);
    }
    return fmt::format("csmp: run {}: METHOD {}, {} steps ({} rejected), {} passes, {:.3f} ms{}\n",
                       rc.number, rc.method->name, outcome.stats.steps, outcome.stats.rejected,
                       outcome.stats.passes, ms, solver);
}

int run_command(const std::string& path, const Loading& how, const RunFiles& files) {
    int code = kOk;
    auto t = load(path, how, code);
    if (!t) return code;

    std::vector<std::unique_ptr<csmp::output::Writer>> owned;
    // The plots end a run before the print table's closing line, as CSMP III printed them.
    owned.push_back(std::make_unique<csmp::output::PrinterPlots>(stdout));
    owned.push_back(std::make_unique<csmp::output::PrintTable>(stdout));

    for (const auto& [file, sep] : {std::pair{files.csv, ','}, std::pair{files.tsv, '\t'}}) {
        if (file.empty()) continue;
        auto f = result_file(file);
        if (!f) return kIoError;
        std::vector<std::vector<std::string>> lists;
        for (const auto& rc : t->runs)
            lists.push_back(rc.print);
        owned.push_back(std::make_unique<csmp::output::CsvWriter>(
            std::move(f), csmp::output::CsvWriter::union_of(lists), sep));
    }

    // PREPAR's data set (S/360: a data set for an external plotting program): written when a
    // run of the deck has a PREPAR card.
    std::vector<std::vector<std::string>> prepared;
    for (const auto& rc : t->runs) {
        if (!rc.prepar.empty()) prepared.push_back(rc.prepar);
    }
    if (!prepared.empty()) {
        const std::string file = files.prepar.empty()
                                     ? std::filesystem::path(path).stem().string() + ".prepar.csv"
                                     : files.prepar;
        auto f = result_file(file);
        if (!f) return kIoError;
        std::fprintf(stderr, "csmp: note: PREPAR: the data set is '%s'\n", file.c_str());
        owned.push_back(std::make_unique<csmp::output::CsvWriter>(
            std::move(f), csmp::output::CsvWriter::union_of(prepared), ',',
            csmp::output::CsvWriter::Source::Prepar));
    } else if (!files.prepar.empty()) {
        std::fprintf(stderr, "csmp: note: --prepar: the deck has no PREPAR card; nothing "
                             "written\n");
    }

    csmp::output::GnuplotWriter* plots = nullptr;
    if (!files.plot_dir.empty()) {
        if (auto why = csmp::output::GnuplotWriter::check_available(); !why.empty()) {
            std::fprintf(stderr, "csmp: error: --plot: %s\n", why.c_str());
            return kIoError;
        }
        std::error_code ec;
        std::filesystem::create_directories(files.plot_dir, ec);
        if (ec) {
            std::fprintf(stderr, "csmp: error: cannot make '%s': %s\n", files.plot_dir.c_str(),
                         ec.message().c_str());
            return kIoError;
        }
        auto g = std::make_unique<csmp::output::GnuplotWriter>(files.plot_dir);
        plots = g.get();
        owned.push_back(std::move(g));
    }
    if (isatty(fileno(stderr))) owned.push_back(std::make_unique<csmp::output::Progress>(stderr));
    if (!files.mat.empty()) {
        auto m = std::make_unique<csmp::output::MatWriter>(files.mat);
        if (!m->open()) {
            std::fprintf(stderr, "csmp: error: %s\n", m->error().c_str());
            return kIoError;
        }
        owned.push_back(std::move(m));
    }
    std::vector<csmp::output::Writer*> writers;
    for (auto& w : owned)
        writers.push_back(w.get());

    csmp::run::Simulator sim(t->lowered);
    const auto& sink = t->sink;
    sim.on_warning([&](const csmp::diag::Diagnostic& d) {
        std::fputs(csmp::diag::format(d, sink.origin(d.loc.line)).c_str(), stderr);
    });
    sim.set_cancel(&g_stop);
    sim.set_loop_budget(how.limits.loop_instructions);

    for (const auto& rc : t->runs) {
        if (g_stop.load()) break;
        const auto started = std::chrono::steady_clock::now();
        auto outcome = sim.run(rc, writers);
        if (files.stats) {
            const std::chrono::duration<double, std::milli> ms =
                std::chrono::steady_clock::now() - started;
            std::fputs(stats_line(rc, outcome, ms.count()).c_str(), stderr);
        }
        if (outcome.output_error) {
            std::fprintf(stderr, "csmp: error: run %d: %s; the run was stopped\n", rc.number,
                         outcome.output_error->c_str());
            code = kIoError;
            break;
        }
        if (outcome.interrupted) {
            std::fprintf(stderr,
                         "csmp: interrupted: run %d stopped at TIME=%s; the output so far is "
                         "written\n",
                         rc.number, csmp::output::exact(sim.value("TIME")).c_str());
            break;
        }
        if (outcome.failure) {
            csmp::diag::Diagnostic d{csmp::diag::Severity::Error, outcome.failure->loc,
                                     "run " + std::to_string(rc.number) + ": " +
                                         outcome.failure->message,
                                     outcome.failure->card};
            std::fputs(csmp::diag::format(d, sink.origin(d.loc.line)).c_str(), stderr);
            if (outcome.failure->loop_budget)
                std::fputs("csmp: note: a loop that needs more may be given it with "
                           "--loop-budget N\n",
                           stderr);
            code = kRuntimeFailure;
            break;
        }
    }
    // Every result file is completed and renamed, after a failed or interrupted run too: what
    // it holds is the output so far, whole.
    for (auto& w : owned) {
        if (w->close()) continue;
        std::fprintf(stderr, "csmp: error: %s\n", w->error().c_str());
        code = kIoError;
    }
    if (plots) {
        for (const auto& p : plots->problems()) {
            std::fprintf(stderr, "csmp: error: %s\n", p.c_str());
            code = kIoError;
        }
        if (plots->written().empty() && plots->problems().empty())
            std::fprintf(stderr, "csmp: note: --plot: the deck has no OUTPUT or PRTPLT "
                                 "request; nothing plotted\n");
    }
    if (auto why = csmp::io::stream_error(stdout, "standard output"); !why.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        code = kIoError;
    }
    if (g_stop.load() && code != kIoError) return kInterrupted + g_signal;
    return code;
}

int check_command(const std::string& path, const Loading& how) {
    int code = kOk;
    auto t = load(path, how, code);
    if (!t) return code;
    std::printf("%s: ok: %zu run%s\n", path.c_str(), t->runs.size(),
                t->runs.size() == 1 ? "" : "s");
    return kOk;
}

// `csmp fn DECK NAME ARG...`: the value of a deck FUNCTION or a pure built-in, so a gain
// schedule can be tabulated from the shell.
int fn_command(const std::string& path, const Loading& how, const std::string& name_in,
               const std::vector<double>& args) {
    int code = kOk;
    auto t = load(path, how, code);
    if (!t) return code;
    std::string name = name_in;
    for (auto& ch : name)
        ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    std::vector<double> v = t->lowered.initial_values;
    if (auto it = t->lowered.function_ids.find(name); it != t->lowered.function_ids.end()) {
        const auto& f = t->lowered.functions[it->second];
        if (args.size() != f.params.size()) {
            std::fprintf(stderr, "csmp: error: FUNCTION %s takes %zu arguments, %zu given\n",
                         name.c_str(), f.params.size(), args.size());
            return kUsage;
        }
        for (std::size_t k = 0; k < args.size(); ++k)
            v[f.params[k]] = args[k];
        std::vector<csmp::run::RuntimeTable> tables;
        csmp::run::Machine m{v.data(), &tables, &t->lowered.functions, false, false};
        m.budget = how.limits.loop_instructions;
        csmp::run::execute(f.code, m);
        if (m.runaway) {
            std::fprintf(stderr,
                         "csmp: error: FUNCTION %s ran past %lld instructions in loops; it looks "
                         "endless (a loop that needs more may be given it with --loop-budget "
                         "N)\n",
                         name.c_str(), static_cast<long long>(how.limits.loop_instructions));
            return kRuntimeFailure;
        }
        if (m.bad_array) {
            std::fprintf(stderr, "csmp: error: FUNCTION %s: subscript %s is outside %s(1-%u)\n",
                         name.c_str(), csmp::output::exact(m.bad_index).c_str(),
                         m.bad_array->name.c_str(), m.bad_array->size);
            return kRuntimeFailure;
        }
        std::printf("%s\n", csmp::output::exact(v[f.result]).c_str());
        return kOk;
    }
    const csmp::stdlib::Builtin* b = csmp::stdlib::find(name);
    const int n = static_cast<int>(args.size());
    if (!b || !b->fn || b->implicit != csmp::stdlib::kNone) {
        std::fprintf(stderr,
                     "csmp: error: '%s' is not a FUNCTION of the deck nor a pure built-in\n",
                     name.c_str());
        return kUsage;
    }
    if (n < b->min_args || (b->max_args >= 0 && n > b->max_args)) {
        std::fprintf(stderr, "csmp: error: %s: wrong number of arguments (%d)\n", name.c_str(), n);
        return kUsage;
    }
    std::printf("%s\n", csmp::output::exact(b->fn(args.data(), n)).c_str());
    return kOk;
}

int sort_command(const std::string& path, const Loading& how) {
    int code = kOk;
    auto t = load(path, how, code);
    if (!t) return code;
    std::fputs(csmp::pipeline::output_variable_sequence(*t).c_str(), stdout);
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

                    "draw every OUTPUT/PRTPLT request as an SVG in DIR (with gnuplot)")
        ->type_name("DIR");

    run->add_option("--prepar", files.prepar,
                    "write PREPAR's data set (RUN,TIME,<PREPAR variables> every OUTDEL) to "
                    "FILE instead of DECK.prepar.csv");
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

    std::vector<std::string> modules;
    for (auto* sub : {run, fn}) {
        sub->add_option("--loop-budget", how.limits.loop_instructions,
                        "instructions one pass may spend in procedural and FORTRAN loops before "
                        "it is stopped as an endless loop")
            ->type_name("N")
            ->check(CLI::PositiveNumber);
    }
    for (auto* sub : {run, check, sort, fn}) {
        sub->add_option("--max-steps", how.limits.steps,
                        "steps (and output rows) a run may take; a deck asking for more is "
                        "refused")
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
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? kOk : kUsage;
    }
    for (const auto& m : modules) {
        if (auto why = csmp::stdlib::load_module(m); !why.empty()) {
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
    if (*run) return run_command(deck, how, files);

    how.show_notes = static_cast<bool>(*check);
    int code = *check ? check_command(deck, how)
               : *fn  ? fn_command(deck, how, fn_name, fn_args)
                      : sort_command(deck, how);
    if (auto why = csmp::io::stream_error(stdout, "standard output"); !why.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        code = kIoError;
    }
    return code;
}
