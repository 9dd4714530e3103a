// Model::run: the deck's runs under one Simulator, with the writers the host asked for (the
// listing, CSV/TSV/MAT/PREPAR files, gnuplot pictures, columns kept in memory, progress).
#include "api/csmp.hpp"
#include "api/messages.hpp"
#include "api/recorder.hpp"
#include "io/files.hpp"
#include "output/csv_writer.hpp"
#include "output/gnuplot_writer.hpp"
#include "output/listing.hpp"
#include "output/mat_writer.hpp"
#include "output/number_format.hpp"
#include "output/progress.hpp"
#include "output/renamed_writer.hpp"
#include "pipeline/pipeline.hpp"
#include "run/simulation.hpp"
#include "sema/expr_walk.hpp"
#include "stdlib/registry.hpp"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <set>
#include <tuple>

namespace csmp {

const std::vector<double>* RunData::column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return &columns[i];
    }
    return nullptr;
}

namespace {

// The variables whose values are piecewise constant, changing only at sampling or switching
// instants (the registry's piecewise_constant blocks: ZHOLD, STEP, PULSE, ...): a plot draws
// them as steps. `Y = STEP(P)` is such a variable; `Y = 2*STEP(P)` is not recognised.
std::set<std::string> stairs_of(const sema::Model& model, const lower::LoweredModel& lowered) {
    std::set<std::string> out;
    for (const auto& sec : model.sections) {
        for (const auto& st : sec.statements) {
            const ast::Call* call = st.call;
            if (!call && st.expr && !st.procedural) call = sema::as_single_call(*st.expr);
            if (!call) continue;
            const stdlib::Builtin* b = st.block ? st.block : stdlib::find(call->function.id);
            // (a deck FUNCTION of the same name replaces the built-in)
            if (b && b->piecewise_constant && !lowered.function_ids.count(call->function.id))
                out.insert(st.outputs.begin(), st.outputs.end());
        }
    }
    return out;
}

// A rerun's heading (RunConfig::family, RunHeader::family): what differs from the run before
// it, "TS = .75000, METHOD RKS"; a PARAMETER family's run keeps its value first ("K = .50000").
std::string differences(const run::RunConfig& before, const run::RunConfig& now) {
    const std::string family_name =
        now.family.empty() ? "" : now.family.substr(0, now.family.find(" = "));
    std::vector<std::string> what;
    for (const auto& [name, value] : now.data) {
        if (name == family_name) continue;
        auto it = before.data.find(name);
        if (it == before.data.end() || !(it->second == value))
            what.push_back(name + " = " + output::csmp_value(value));
    }
    const run::Timing &a = before.timing, &b = now.timing;
    for (const auto& [name, x, y] :
         {std::tuple{"FINTIM", a.fintim, b.fintim}, std::tuple{"DELT", a.delt, b.delt},
          std::tuple{"PRDEL", a.prdel, b.prdel}, std::tuple{"OUTDEL", a.outdel, b.outdel},
          std::tuple{"DELMIN", a.delmin, b.delmin}, std::tuple{"DELMAX", a.delmax, b.delmax}}) {
        if (!(x == y)) what.push_back(std::string(name) + " = " + output::csmp_value(y));
    }
    if (before.method && now.method && before.method->name != now.method->name)
        what.push_back("METHOD " + std::string(now.method->name));
    for (const auto& [name, table] : now.tables) {
        auto it = before.tables.find(name);
        if (it == before.tables.end() || it->second.x != table.x || it->second.y != table.y)
            what.push_back("FUNCTION " + name);
    }
    constexpr std::size_t kShown = 6;
    std::string text = now.family;
    for (std::size_t i = 0; i < what.size() && i < kShown; ++i)
        text += (text.empty() ? "" : ", ") + what[i];
    if (what.size() > kShown) text += fmt::format(", and {} more", what.size() - kShown);
    return text;
}

// CALL RERUN: the run after `rc`, with the PARAMETER, CONSTANT and INCON values TERMINAL left
// (read back from the run's slots), labelled "RERUN of run 2, K = .69315" by what changed.
run::RunConfig rerun_of(const run::RunConfig& rc, const run::Simulator& sim,
                        const lower::LoweredModel& m) {
    run::RunConfig next = rc;
    for (auto& [name, value] : next.data) {
        if (m.slots.count(name)) value = sim.value(name);
    }
    next.family = "RERUN of run " + std::to_string(rc.number);
    next.family = differences(rc, next);
    return next;
}

// Where the deck says CALL RERUN (its first such card), for the budget's error.
diag::Diagnostic at_rerun_card(const cards::Deck& deck, std::string message) {
    for (const auto& st : deck.statements) {
        std::string squeezed;
        for (char c : st.text) {
            if (!std::isspace(static_cast<unsigned char>(c)))
                squeezed += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
        if (squeezed.rfind("CALLRERUN", 0) == 0) {
            const auto at = st.loc(st.text.find_first_not_of(" \t"));
            return {diag::Severity::Error, at, std::move(message), deck.card(at.line)};
        }
    }
    return {diag::Severity::Error, {}, std::move(message), ""};
}

std::string upper(std::string s) {
    for (auto& c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

void fail(Result& r, RunStatus status, int code, const std::string& text) {
    if (r.status == RunStatus::Ok || status == RunStatus::OutputError) {
        r.status = status;
        r.exit_code = code;
    }
    Message m;
    m.message = text;
    m.formatted = "csmp: error: " + text + "\n";
    r.messages.push_back(m);
}

// The files the host asked for, opened; false (reported in `r`) when one cannot be made.
// `runs` are the runs as planned for this call; `columns` the CSV's (every PRINT name once).
bool open_files(const std::vector<run::RunConfig>& runs, const std::vector<std::string>& columns,
                const RunOptions& o, Result& r, std::vector<std::unique_ptr<output::Writer>>& owned,
                output::GnuplotWriter*& plots, const std::set<std::string>& stairs,
                const output::NameMap& renames) {
    const std::string time_name = output::renamed(renames, "TIME");
    auto file = [&](const std::string& path) -> std::unique_ptr<io::AtomicFile> {
        auto f = std::make_unique<io::AtomicFile>(path);
        if (!f->open()) {
            fail(r, RunStatus::OutputError, 74, f->error());
            return nullptr;
        }
        return f;
    };
    for (const auto& [path, sep] : {std::pair{o.csv_file, ','}, std::pair{o.tsv_file, '\t'}}) {
        if (path.empty()) continue;
        auto f = file(path);
        if (!f) return false;
        owned.push_back(std::make_unique<output::CsvWriter>(
            std::move(f), columns, sep, output::CsvWriter::Source::Print, time_name));
    }
    // PREPAR's data set (S/360: for an external plotting program): when a run asks for it.
    std::vector<std::vector<std::string>> prepared;
    for (const auto& rc : runs) {
        if (!rc.prepar.empty()) prepared.push_back(rc.prepar);
    }
    const bool prepar_wanted = !o.prepar_file.empty() || !o.prepar_default.empty();
    if (!prepared.empty() && prepar_wanted) {
        const std::string path = o.prepar_file.empty() ? o.prepar_default : o.prepar_file;
        auto f = file(path);
        if (!f) return false;
        r.messages.push_back({Severity::Note, "", 0, 0, "PREPAR: the data set is '" + path + "'",
                              "", "csmp: note: PREPAR: the data set is '" + path + "'\n"});
        owned.push_back(std::make_unique<output::CsvWriter>(
            std::move(f), output::renamed(renames, output::CsvWriter::union_of(prepared)), ',',
            output::CsvWriter::Source::Prepar, time_name));
    } else if (prepared.empty() && !o.prepar_file.empty()) {
        r.messages.push_back({Severity::Note, "", 0, 0,
                              "--prepar: the deck has no PREPAR card; nothing written", "",
                              "csmp: note: --prepar: the deck has no PREPAR card; nothing "
                              "written\n"});
    }
    if (!o.plot_dir.empty()) {
        if (auto why = output::GnuplotWriter::check_available(); !why.empty()) {
            fail(r, RunStatus::OutputError, 74, "--plot: " + why);
            return false;
        }
        std::error_code ec;
        std::filesystem::create_directories(o.plot_dir, ec);
        if (ec) {
            fail(r, RunStatus::OutputError, 74,
                 "cannot make '" + o.plot_dir + "': " + ec.message());
            return false;
        }
        auto g = std::make_unique<output::GnuplotWriter>(o.plot_dir, stairs);
        plots = g.get();
        owned.push_back(std::move(g));
    }
    if (o.progress_tty) owned.push_back(std::make_unique<output::Progress>(o.progress_tty));
    if (!o.mat_file.empty()) {
        auto m = std::make_unique<output::MatWriter>(o.mat_file);
        if (!m->open()) {
            fail(r, RunStatus::OutputError, 74, m->error());
            return false;
        }
        owned.push_back(std::move(m));
    }
    return true;
}

// Model::run's work; Model::run is the boundary that no exception crosses.
Result run_translation(const pipeline::Translation& t, const RunOptions& o) {
    Result r;
    if (!t.ok) {
        r.status = RunStatus::ModelError;
        r.exit_code = 65;
        return r;
    }
    // Overrides given to the run plan the runs again (a slider, a sweep): the model itself,
    // sorted and lowered, is shared.
    std::vector<run::RunConfig> replanned;
    const std::vector<run::RunConfig>* runs = &t.runs;
    if (!o.set.empty()) {
        diag::Sink sink(t.model.file, t.limits.diagnostics);
        std::map<std::string, double> set = t.set;
        for (const auto& [name, value] : o.set)
            set[upper(name)] = value;
        // The translation's own overrides, then the run's (which win).
        replanned = run::plan_runs(t.model, sink, set, t.limits);
        if (sink.has_errors()) {
            for (const auto& d : sink.all())
                r.messages.push_back(api::to_message(d, t.sink));
            r.status = RunStatus::ModelError;
            r.exit_code = 65;
            return r;
        }
        runs = &replanned;
    }
    // Several runs: each is labelled with what differs in it (its print table's heading, its
    // legend in --plot's figures, RunData::family).
    std::vector<run::RunConfig> labelled;
    if (runs->size() > 1) {
        labelled = *runs;
        for (std::size_t k = 1; k < labelled.size(); ++k) {
            labelled[k].family = differences((*runs)[k - 1], (*runs)[k]);
            if (labelled[k].continues) // "CONTINUE, K = 2.0000": it goes on from the run before
                labelled[k].family =
                    "CONTINUE" + (labelled[k].family.empty() ? "" : ", " + labelled[k].family);
        }
        runs = &labelled;
    }

    std::vector<std::unique_ptr<output::Writer>> owned;
    // The print table and the printer plots, in CSMP III's order (output/listing.hpp).
    if (o.listing_stream || o.listing_text) {
        const output::ListingStream to = o.listing_stream ? output::ListingStream(o.listing_stream)
                                                          : output::ListingStream(&r.listing);
        auto listing = std::make_unique<output::Listing>(to);
        listing->label_runs(runs->size() > 1 || t.lowered.slots.count(lower::kRerunFlag));
        owned.push_back(std::move(listing));
    }
    std::vector<std::vector<std::string>> lists;
    for (const auto& rc : *runs)
        lists.push_back(rc.print);
    const auto columns = output::renamed(t.renames, output::CsvWriter::union_of(lists));
    io::StringOutput* csv_text = nullptr;
    if (o.csv_text) {
        auto s = std::make_unique<io::StringOutput>();
        csv_text = s.get();
        owned.push_back(std::make_unique<output::CsvWriter>(std::move(s), columns, ',',
                                                            output::CsvWriter::Source::Print,
                                                            output::renamed(t.renames, "TIME")));
    }
    output::GnuplotWriter* plots = nullptr;
    const std::set<std::string> stairs = stairs_of(t.model, t.lowered);
    if (!open_files(*runs, columns, o, r, owned, plots, stairs, t.renames)) return r;
    owned.push_back(std::make_unique<api::Recorder>(r.runs, stairs, o.columns));
    if (o.progress) owned.push_back(std::make_unique<api::ProgressCallback>(o.progress));
    // RENAME: every writer shows the deck's names for the renamed system variables.
    std::vector<std::unique_ptr<output::Writer>> renaming;
    std::vector<output::Writer*> writers;
    for (auto& w : owned) {
        if (!t.renames.empty())
            renaming.push_back(std::make_unique<output::RenamedWriter>(w.get(), t.renames));
        writers.push_back(t.renames.empty() ? w.get() : renaming.back().get());
    }

    run::Simulator sim(t.lowered);
    // WRITE and CALL DEBUG print into the listing, between the rows of the print table.
    sim.set_listing(o.listing_stream ? output::ListingStream(o.listing_stream)
                    : o.listing_text ? output::ListingStream(&r.listing)
                                     : output::ListingStream());
    sim.on_warning([&](const diag::Diagnostic& d) {
        auto m = api::to_message(d, t.sink);
        if (o.on_message) o.on_message(m);
        r.messages.push_back(std::move(m));
    });
    sim.set_cancel(o.cancel);
    sim.set_loop_budget(o.loop_budget.value_or(t.limits.loop_instructions));
    sim.set_locate_finish(o.locate_finish);

    // CALL RERUN: a run whose TERMINAL asked for another is followed by its rerun, and the runs
    // planned after it are numbered after the rerun (RUN column, listing, Result::runs).
    const bool can_rerun = t.lowered.slots.count(lower::kRerunFlag) > 0;
    const int max_reruns = o.max_reruns.value_or(t.limits.reruns);
    int reruns = 0;
    std::vector<run::RunConfig> queue(runs->begin(), runs->end());
    for (std::size_t k = 0; k < queue.size(); ++k) {
        queue[k].number = static_cast<int>(k) + 1;
        const run::RunConfig rc = queue[k]; // a copy: a rerun is inserted after it
        if (o.cancel && o.cancel->load()) {
            r.status = RunStatus::Interrupted;
            break;
        }
        const auto started = std::chrono::steady_clock::now();
        const std::size_t recorded_before = r.runs.size();
        // An exception escaping a run (a bug) fails that run as an internal error (exit 70);
        // the writers are still closed below, so the output so far is kept, as for any failure.
        run::Outcome outcome;
        try {
            outcome = sim.run(rc, writers);
        } catch (const std::exception& e) {
            fail(r, RunStatus::Failed, 70,
                 "run " + std::to_string(rc.number) + ": internal error: " + e.what() +
                     " (please report)");
            r.failure = r.messages.back();
            break;
        }
        const std::chrono::duration<double, std::milli> ms =
            std::chrono::steady_clock::now() - started;
        if (r.runs.size() > recorded_before) {
            auto& rd = r.runs.back();
            rd.steps = outcome.stats.steps;
            rd.rejected = outcome.stats.rejected;
            rd.passes = outcome.stats.passes;
            rd.milliseconds = ms.count();
            if (const auto& c = outcome.stats.cvode) {
                rd.cvode = true;
                rd.rhs = c->rhs;
                rd.rhs_for_jacobian = c->rhs_for_jacobian;
                rd.jacobians = c->jacobians;
                rd.nonlinear_iterations = c->nonlinear_iterations;
                rd.restarts = c->restarts;
                rd.root_evaluations = c->root_evaluations;
            }
        }
        if (outcome.finish_located) {
            const diag::Diagnostic d{
                diag::Severity::Note,
                {},
                "run " + std::to_string(rc.number) +
                    ": the FINISH crossing is at TIME=" + output::exact(sim.value("TIME")) +
                    " (located within DELMIN=" + output::exact(rc.timing.delmin) + ")",
                ""};
            r.messages.push_back(api::to_message(d, t.sink));
        }
        if (outcome.output_error) {
            fail(r, RunStatus::OutputError, 74,
                 "run " + std::to_string(rc.number) + ": " + *outcome.output_error +
                     "; the run was stopped");
            break;
        }
        if (outcome.interrupted) {
            r.status = RunStatus::Interrupted;
            r.interrupted_at = "run " + std::to_string(rc.number) +
                               " stopped at TIME=" + output::exact(sim.value("TIME"));
            break;
        }
        if (outcome.failure) {
            diag::Diagnostic d{diag::Severity::Error, outcome.failure->loc,
                               "run " + std::to_string(rc.number) + ": " + outcome.failure->message,
                               outcome.failure->card};
            r.failure = api::to_message(d, t.sink);
            r.messages.push_back(*r.failure);
            r.loop_budget_spent = outcome.failure->loop_budget;
            r.status = RunStatus::Failed;
            r.exit_code = 70;
            break;
        }
        if (can_rerun && rc.continues && sim.value(lower::kRerunFlag) != 0.0) {
            // A continued run cannot be run again from TIME 0: CSMP cancels the request.
            const auto d = at_rerun_card(
                t.deck, "run " + std::to_string(rc.number) +
                            ": CALL RERUN is ignored in a run that CONTINUE started (RERUN FROM "
                            "TERMIN CANCELED FOR CONTIN RUN)");
            r.messages.push_back(
                api::to_message({diag::Severity::Warning, d.loc, d.message, d.card}, t.sink));
        } else if (can_rerun && sim.value(lower::kRerunFlag) != 0.0) {
            if (reruns == max_reruns) {
                const auto d = at_rerun_card(
                    t.deck, "run " + std::to_string(rc.number) + ": CALL RERUN asked for rerun " +
                                std::to_string(reruns + 1) + ", past the budget of " +
                                std::to_string(max_reruns) +
                                " reruns (--max-reruns N): the search in TERMINAL did not end; "
                                "test for convergence before CALL RERUN");
                r.failure = api::to_message(d, t.sink);
                r.messages.push_back(*r.failure);
                r.status = RunStatus::Failed;
                r.exit_code = 70;
                break;
            }
            ++reruns;
            queue.insert(queue.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                         rerun_of(rc, sim, t.lowered));
        }
    }
    // Every result is completed (a file renamed onto its name), after a failed or interrupted
    // run too: what it holds is the output so far, whole.
    for (auto& w : owned) {
        if (!w->close()) fail(r, RunStatus::OutputError, 74, w->error());
    }
    if (plots) {
        for (const auto& p : plots->problems())
            fail(r, RunStatus::OutputError, 74, p);
        r.files_written = plots->written();
        if (plots->written().empty() && plots->problems().empty())
            r.messages.push_back({Severity::Note, "", 0, 0,
                                  "--plot: the deck has no PRINT, OUTPUT or PRTPLT variable; "
                                  "nothing plotted",
                                  "",
                                  "csmp: note: --plot: the deck has no PRINT, OUTPUT or PRTPLT "
                                  "variable; nothing plotted\n"});
    }
    if (csv_text) r.csv = csv_text->text();
    return r;
}

} // namespace

// Outside a run (writers, planning): the same internal error, exit 70, what was kept unknown.
Result Model::run(const RunOptions& o) const {
    try {
        return run_translation(*t_, o);
    } catch (const std::exception& e) {
        Result r;
        fail(r, RunStatus::Failed, 70,
             std::string("internal error: ") + e.what() + " (please report)");
        r.failure = r.messages.back();
        return r;
    }
}

} // namespace csmp
