#include "pipeline/pipeline.hpp"

#include <algorithm>

#include "parse/card_parser.hpp"
#include "run/sample_timing.hpp"
#include "sema/builder.hpp"

#include <fmt/format.h>

namespace csmp::pipeline {

namespace {
// `*CSMP NATIVE name`: the module's functions replace the deck's FORTRAN FUNCTIONs of the
// same names (unless --fortran); the FUNCTIONs are still read and checked.
void native_directive(Translation& t, const cards::Directive& d, const std::string& card,
                      const Options& options) {
    auto names = options.native ? options.native(d.argument) : std::nullopt;
    if (!names) {
        t.sink.error(d.loc, "csmp has no bundled native module '" + d.argument + "'", card);
        return;
    }
    if (options.fortran) {
        t.sink.note(d.loc, "--fortran: the deck's own FUNCTIONs run, not module " + d.argument,
                    card);
        return;
    }
    std::vector<std::string> replaced;
    std::erase_if(t.functions, [&](const fortran::Subprogram& s) {
        const bool hit = std::find(names->begin(), names->end(), s.name) != names->end();
        if (hit) replaced.push_back(s.name);
        return hit;
    });
    t.sink.note(d.loc,
                "the native functions of module " + d.argument + " replace " +
                    std::to_string(replaced.size()) +
                    " FORTRAN FUNCTIONs of the deck (run with --fortran to use the deck's)",
                card);
}

// `*CSMP SAMPLES EXACT`: fixed-step methods land a step on every switching instant between
// their steps (as --exact-samples).
void samples_directive(Translation& t, const cards::Directive& d, const std::string& card,
                       const Options&) {
    if (d.argument != "EXACT") {
        t.sink.error(d.loc,
                     "*CSMP SAMPLES takes EXACT (land fixed steps on every sample), not '" +
                         d.argument + "'",
                     card);
        return;
    }
    t.exact_samples = true;
}

struct DirectiveEntry {
    std::string_view word;
    void (*apply)(Translation&, const cards::Directive&, const std::string&, const Options&);
};
constexpr DirectiveEntry kDirectives[] = {{"NATIVE", native_directive},
                                          {"SAMPLES", samples_directive}};

// The deck's `*CSMP word argument` cards (comments to a real CSMP), by the table above.
void apply_directives(Translation& t, const std::vector<cards::Directive>& directives,
                      const Options& options) {
    for (const auto& d : directives) {
        const std::string card = t.deck.card(d.loc.line);
        const auto* e = std::find_if(std::begin(kDirectives), std::end(kDirectives),
                                     [&](const DirectiveEntry& x) { return x.word == d.word; });
        if (e == std::end(kDirectives)) {
            t.sink.warning(
                d.loc, "unknown *CSMP directive '" + d.word + "' (known: NATIVE, SAMPLES)", card);
            continue;
        }
        e->apply(t, d, card, options);
    }
}
} // namespace

namespace {
// The stages, in order; `stage` names the one under way, for the internal-error diagnostic.
void run_stages(Translation* t, const std::string& source, const std::string& file,
                const Options& options, const char*& stage) {
    stage = "reading the cards";
    t->limits = options.limits;
    t->set = options.set;
    const auto expanded =
        cards::expand_includes(source, file, options.read, t->sink, options.limits.included_cards);
    t->deck = cards::read_cards(expanded.text, file, t->sink);
    t->renames = cards::apply_renames(t->deck, t->sink);
    stage = "parsing the statements";
    auto cards = parse::parse_cards(t->deck, t->sink);
    stage = "reading the FORTRAN subprograms";
    t->functions = fortran::read_subprograms(t->deck, t->sink);
    fortran::check_subprograms(t->functions, t->sink);
    t->exact_samples = options.exact_samples;
    stage = "the *CSMP directives";
    apply_directives(*t, expanded.directives, options);

    stage = "building the model";
    sema::DeckSubprograms subs;
    for (const auto& f : t->functions) {
        if (f.subroutine)
            subs.subroutines[f.name] = fortran::assigned_parameters(f, t->functions);
        else
            subs.functions[f.name] = static_cast<int>(f.params.size());
    }
    t->model = sema::build_model(t->deck, cards, options.limits, subs, t->sink);

    t->model.unparsed_cards = t->deck.statements.size() - cards.size();
    t->model.exact_samples = t->exact_samples;
    if (t->model.over_budget) return;

    // Name checks and the sort still run after parse errors, so one run reports every problem
    // of the deck; lowering and run planning need a clean model.
    stage = "checking and sorting the model";
    t->sorted = sema::check_model(t->model, t->symbols, t->sink);
    stage = "planning the runs";
    t->runs = run::plan_runs(t->model, t->sink, options.set,
                             options.limits); // reported even after others
    if (t->sink.has_errors()) return;
    stage = "lowering the model";
    t->lowered =
        lower::lower_model(t->model, t->sorted, t->symbols, t->sink, &t->functions, options.limits);
    if (!t->sink.has_errors()) run::check_sample_timing(t->lowered, t->runs, t->sink);
    t->ok = !t->sink.has_errors();
    stage = "compile mode";
    if (t->ok && options.compile) {
        std::string why;
        t->native = native::compile(t->lowered, options.compile_options, why);
        if (!t->native) t->sink.warning({}, "compile mode: " + why + "; the deck runs interpreted");
        for (const auto& note : t->native ? t->native->notes : std::vector<std::string>{})
            t->sink.warning({}, "compile mode: " + note);
    }
}
} // namespace

// Model::translate promises a diagnostic, never an exception, for any deck: whatever escapes a
// stage (a bug; the fuzzer found one in the array integrator) becomes an error naming the stage,
// and the translation fails (exit 65) instead of aborting the CLI, the Python module or the page.
std::unique_ptr<Translation> translate(const std::string& source, const std::string& file,
                                       const Options& options) {
    auto t = std::make_unique<Translation>(file, options.limits.diagnostics);
    const char* stage = "translation";
    std::string what;
    try {
        run_stages(t.get(), source, file, options, stage);
        return t;
    } catch (const std::exception& e) {
        what = e.what();
    } catch (...) {
        what = "an unknown exception";
    }
    t->ok = false;
    t->sink.error({}, "internal error: " + what + ", while " + stage + " (please report)");
    return t;
}

std::string output_variable_sequence(const Translation& t) {
    std::string out = "OUTPUT VARIABLE SEQUENCE\n";
    int on_line = 0;
    std::string line;
    // INITIAL then DYNAMIC, as one list, 10 names a line (TERMINAL is not sorted).
    for (const auto* sec : {&t.lowered.sequence[0], &t.lowered.sequence[1]}) {
        for (const auto& name : *sec) {
            line += fmt::format("{:<7}", name);
            if (++on_line == 10) {
                out += line.substr(0, line.find_last_not_of(' ') + 1) + '\n';
                line.clear();
                on_line = 0;
            }
        }
    }
    if (on_line) out += line.substr(0, line.find_last_not_of(' ') + 1) + '\n';
    return out;
}

} // namespace csmp::pipeline
