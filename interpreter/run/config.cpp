#include "run/config.hpp"
#include "run/grid_time.hpp"

#include "output/number_format.hpp"
#include <cmath>

#include <fmt/format.h>

namespace csmp::run {

namespace {

std::optional<double> get(const std::map<std::string, double>& m, const char* k) {
    auto it = m.find(k);
    if (it == m.end()) return std::nullopt;
    return it->second;
}

// The state of the data and control cards, carried from one END to the next.
struct Accumulated {
    std::map<std::string, double> data;
    std::map<std::string, double> timer;
    std::optional<std::pair<std::string, sema::Located>> method;
    std::vector<std::string> print;
    std::string title;
    std::vector<FinishTest> finish;
    bool locate_finish = false; // the FINISH card in force says LOCATE
    std::map<std::string, double> relerr, abserr;
    std::map<std::string, sema::FunctionTable> tables;
    std::vector<output::PlotRequest> plots;
    std::vector<std::string> range;
    std::vector<std::string> prepar;
};

// RESET: the named requests are dropped for this run and the following ones.
void apply_reset(const std::vector<std::string>& names, Accumulated& acc) {
    for (const auto& n : names) {
        if (n == "PRINT") acc.print.clear();
        if (n == "OUTPUT" || n == "PRTPLT" || n == "LABEL") acc.plots.clear();
        if (n == "FINISH") acc.finish.clear(), acc.locate_finish = false;
        if (n == "RANGE") acc.range.clear();
        if (n == "PREPAR") acc.prepar.clear();
    }
}

} // namespace

std::string resolve_timing(const std::map<std::string, double>& cards, const Method& m, Timing& t) {
    for (const auto& [name, value] : cards) {
        if (!std::isfinite(value)) return name + " must be a finite number";
    }
    auto fintim = get(cards, "FINTIM");
    if (!fintim || *fintim == 0)
        return "FINTIM IS ZERO. THIS CASE CANNOT BE EXECUTED (give TIMER FINTIM=...)";
    if (*fintim < 0) return "FINTIM must be positive";
    t.fintim = *fintim;
    auto prdel = get(cards, "PRDEL"), outdel = get(cards, "OUTDEL");
    for (auto* v : {&prdel, &outdel}) {
        if (*v && **v <= 0) return "PRDEL and OUTDEL must be positive";
    }
    // Rule 1: missing intervals default to FINTIM/100, or to each other.
    if (!prdel && !outdel) prdel = outdel = t.fintim / 100.0;
    if (!prdel) prdel = outdel;
    if (!outdel) outdel = prdel;
    // Rule 2: the smaller interval is made a submultiple of the larger.
    double& small = *prdel <= *outdel ? *prdel : *outdel;
    double large = std::max(*prdel, *outdel);
    if (small != large) small = large / std::trunc(large / small + 0.5);
    const double h = std::min(*prdel, *outdel);
    // Rule 7: FINTIM becomes a whole number of intervals h (an interval longer than FINTIM is
    // cut to FINTIM).
    if (h > t.fintim) {
        auto shorter = cards;
        shorter["PRDEL"] = std::min(*prdel, t.fintim);
        shorter["OUTDEL"] = std::min(*outdel, t.fintim);
        return resolve_timing(shorter, m, t);
    }
    // FINTIM is the last tick's time, k*h read as the deck's decimals (run/grid_time.hpp).
    const double ticks = std::trunc(t.fintim / h + 1e-4);
    t.fintim =
        ticks < 9.0e15
            ? GridTime(large, std::max(1L, std::lround(large / h))).at(static_cast<long>(ticks))
            : h * ticks; // refused below as too many rows
    t.prdel = *prdel;
    t.outdel = *outdel;
    // Rules 3 and 4: DELT divides h (fixed step); without DELT the first step is h/16.
    auto delt = get(cards, "DELT");
    if (delt && *delt <= 0) return "DELT must be positive";
    if (!delt) {
        t.delt = h / 16.0;
    } else if (*delt >= h) {
        t.delt = h;
    } else {
        t.delt = m.kind == StepKind::Fixed ? h / std::trunc(h / *delt + 0.9) : *delt;
    }
    t.first_step = delt ? t.delt : 0.0;
    // Rules 5 and 6. CVODE's methods take DELMIN only from the deck: FINTIM*1e-7 would forbid
    // the short steps a stiff start needs (Robertson to 1e11: 1e4 against ~1e-6).
    const double delmin_default = m.cvode() ? 0.0 : t.fintim * 1.0e-7;
    t.delmin = get(cards, "DELMIN").value_or(delmin_default);
    t.delmax = get(cards, "DELMAX").value_or(h);
    if (t.delmin < 0 || (t.delmin == 0 && !m.cvode()) || t.delmax <= 0)
        return "DELMIN and DELMAX must be positive";
    return "";
}

namespace {
// "" or why a run with this timing is refused: more output rows, or fixed steps, than `limit`.
std::string check_budget(const Timing& t, const Method& m, double limit) {
    // Computed in double: FINTIM/DELT of 1e300 must not overflow an integer step count.
    const double rows = t.fintim / std::min(t.prdel, t.outdel);
    if (!(rows <= limit))
        return fmt::format("the run would make {:.4g} output rows (FINTIM/min(PRDEL,OUTDEL) = "
                           "{}/{}); csmp allows at most {:.4g} per run",
                           rows, t.fintim, std::min(t.prdel, t.outdel), limit);
    const double steps = t.fintim / t.delt;
    if (m.kind == StepKind::Fixed && !(steps <= limit))
        return fmt::format("the run would take {:.4g} steps (FINTIM/DELT = {}/{}); csmp allows at "
                           "most {:.4g} per run",
                           steps, t.fintim, t.delt, limit);
    return "";
}
} // namespace

std::vector<RunConfig> plan_runs(const sema::Model& model, diag::Sink& sink,
                                 const std::map<std::string, double>& overrides,
                                 const diag::Limits& limits) {
    std::vector<RunConfig> runs;
    for (const auto& [name, value] : overrides) {
        if (!std::isfinite(value))
            sink.error({}, "--set " + name + ": the value must be a finite number, not " +
                               output::exact(value));
    }
    // --set names: a TIMER variable, or a name some data card of the deck gives.
    for (const auto& [name, value] : overrides) {
        bool known = sema::is_timer_variable(name);
        for (const auto& block : model.runs) {
            for (const auto& d : block.data)
                known = known || d.name == name;
        }
        if (!known)
            sink.error({},
                       "--set " + name +
                           ": not a PARAMETER, CONSTANT, INCON, TABLE or TIMER name of the deck");
    }
    Accumulated acc;
    int number = 1;
    // The output rows of the runs so far, against limits.output_rows; the TIMER cards in force
    // (FINTIM's, PRDEL's, OUTDEL's) are where a refusal points.
    double total_rows = 0;
    bool rows_refused = false;
    std::map<std::string, sema::Located> timer_at;
    for (const auto& block : model.runs) {
        const sema::DataAssignment* family = nullptr;
        for (const auto& d : block.data) {
            acc.data[d.name] = d.values.front();
            if (d.multi && !family && !overrides.count(d.name)) family = &d;
        }
        // A continued run is one run: a multi-valued PARAMETER gives it its last value.
        if (block.continues && family) {
            sink.warning(family->loc,
                         "CONTINUE makes one run: " + family->name + " takes the last of its " +
                             std::to_string(family->values.size()) +
                             " values (ONLY LAST VALUE OF FAMILY USED FOR CONTIN RUN)",
                         family->card);
            acc.data[family->name] = family->values.back();
            family = nullptr;
        }
        for (const auto& [name, value] : overrides) {
            if (acc.data.count(name)) acc.data[name] = value;
        }
        for (const auto& v : block.timer) {
            acc.timer[v.name] = v.value;
            timer_at[v.name] = v;
        }
        for (const auto& [name, value] : overrides) {
            if (sema::is_timer_variable(name)) acc.timer[name] = value;
        }

        if (block.method) acc.method = block.method;
        if (block.print) {
            acc.print.clear();
            for (const auto& p : *block.print)
                acc.print.push_back(p.first);
        }
        apply_reset(block.reset, acc);
        if (!block.plots.empty()) {
            acc.plots = block.plots; // a run's OUTPUT cards replace the earlier runs'
            for (auto& p : acc.plots)
                p.labels.insert(p.labels.begin(), block.labels_for_all.begin(),
                                block.labels_for_all.end());
        } else if (!block.labels_for_all.empty()) {
            for (auto& p : acc.plots)
                p.labels = block.labels_for_all;
        }
        if (block.range) acc.range = *block.range;
        if (block.prepar) acc.prepar = *block.prepar;
        if (block.title) acc.title = *block.title;
        if (block.finish) {
            acc.finish.clear();
            for (const auto& f : *block.finish)
                acc.finish.push_back({f.variable, f.value, f.other});
            acc.locate_finish = block.finish_locate;
        }
        for (const auto& v : block.relerr)
            acc.relerr[v.name] = v.value;
        for (const auto& v : block.abserr)
            acc.abserr[v.name] = v.value;
        for (const auto& [name, table] : block.tables)
            acc.tables[name] = table;
        bool tables_ok = true;
        for (const auto& [name, where] : model.table_refs) {
            if (acc.tables.count(name)) continue;
            tables_ok = false;
            sink.error(where.loc,
                       "no FUNCTION table " + name + " is given for run " + std::to_string(number) +
                           " (DATA HAS NOT BEEN SPECIFIED FOR AN AFGEN (NLFGEN) FUNCTION)",
                       where.card);
        }
        if (!tables_ok) {
            ++number;
            continue;
        }

        const Method* method = &default_method();
        if (acc.method) {
            const auto& [name, where] = *acc.method;
            method = find_method(name);
            if (!method) {
                sink.error(where.loc,
                           is_unsupported_method(name)
                               ? "METHOD " + name +
                                     " is not supported yet by this version of csmp (use RKS, "
                                     "RKSFX, MILNE, SIMP, TRAPZ, ADAMS, RECT, STIFF or CVADAMS)"
                               : "unknown integration method '" + name +
                                     "' (RKS, RKSFX, MILNE, SIMP, TRAPZ, ADAMS, RECT, STIFF, "
                                     "CVADAMS)",

                           where.card);
                continue;
            }
        }
        Timing timing;
        std::string problem = resolve_timing(acc.timer, *method, timing);
        if (problem.empty()) problem = check_budget(timing, *method, limits.steps);
        const bool follow_on = !acc.timer.count("FINTIM") && model.unparsed_cards > 0;
        if (!problem.empty() && !follow_on) {
            sink.error(block.end.loc, problem + " (run " + std::to_string(number) + ")",
                       block.end.card);
            ++number;
            continue;
        }
        if (follow_on) continue;
        // CONTINUE: FINTIM is where the continued run ends, after where the last one ended.
        if (block.continues && !runs.empty() && !(timing.fintim > runs.back().timing.fintim)) {
            sink.error(block.end.loc,
                       "CONTINUE: FINTIM=" + output::exact(timing.fintim) +
                           " is not after the end of the run it continues (FINTIM=" +
                           output::exact(runs.back().timing.fintim) +
                           "); FINTIM is the absolute TIME at which the continued run ends",
                       block.end.card);
            ++number;
            continue;
        }
        // A fixed-step continuation of a run that ends at its FINTIM (no FINISH) must start on
        // its own grid n*DELT; a FINISH end is checked when the run gets there (Simulator::run).
        if (block.continues && !runs.empty() && runs.back().finish.empty() &&
            method->kind == StepKind::Fixed && !method->cvode()) {
            const double start = runs.back().timing.fintim;
            const double n = std::round(start / timing.delt);
            if (std::fabs(n * timing.delt - start) > 1e-9 * timing.delt) {
                sink.error(block.end.loc,
                           "CONTINUE: the run before ends at TIME=" + output::exact(start) +
                               ", which is not a step of DELT=" + output::exact(timing.delt) +
                               " (METHOD " + std::string(method->name) +
                               " takes fixed steps n*DELT); give a DELT that divides it, or "
                               "use a variable-step method",
                           block.end.card);
                ++number;
                continue;
            }
        }

        const std::size_t values = family ? family->values.size() : 1;
        const double rows = diag::output_rows(timing.fintim, std::min(timing.prdel, timing.outdel));
        total_rows += rows * static_cast<double>(values);
        if (!rows_refused && !(total_rows <= limits.output_rows)) {
            rows_refused = true;
            // The TIMER card that sets the interval (else FINTIM); a --set value has no card.
            const sema::Located* at = &block.end;
            for (const char* name : {"FINTIM", "OUTDEL", "PRDEL"}) {
                if (auto it = timer_at.find(name); it != timer_at.end() && !overrides.count(name))
                    at = &it->second;
            }
            // Whole counts in full below 2^53 (10000001 is not 1e+07), else with an exponent.
            auto count = [](double n) {
                return n < 9.0e15 ? fmt::format("{:.0f}", n) : fmt::format("{:.4g}", n);
            };
            sink.error(at->loc,
                       fmt::format("the runs would write {} output rows in all (run {}: {} "
                                   "rows, FINTIM/min(PRDEL,OUTDEL)+1 = {}/{}+1{}); csmp allows at "
                                   "most {} over all runs (--max-rows N raises the limit)",
                                   count(total_rows), number, count(rows),
                                   output::exact(timing.fintim),
                                   output::exact(std::min(timing.prdel, timing.outdel)),
                                   values > 1 ? fmt::format(", {} runs of the family", values)
                                              : std::string(),
                                   count(limits.output_rows)),
                       at->card);
        }
        for (std::size_t k = 0; k < values; ++k) {
            RunConfig rc;
            rc.number = number++;
            rc.data = acc.data;
            rc.timing = timing;
            rc.method = method;
            rc.print = acc.print;
            rc.title = acc.title;
            rc.finish = acc.finish;
            rc.locate_finish = acc.locate_finish;
            rc.exact_samples = model.exact_samples;
            rc.relerr = acc.relerr;
            rc.abserr = acc.abserr;
            rc.tables = acc.tables;
            rc.plots = acc.plots;
            rc.range = acc.range;
            rc.prepar = acc.prepar;
            rc.continues = block.continues;

            if (family) {
                rc.data[family->name] = family->values[k];
                rc.family = family->name + " = " + output::csmp_value(family->values[k]);
            }
            // FIXED (INTEGER) variables take their data truncated, as an assignment would.
            for (auto& [name, value] : rc.data) {
                const auto open = name.find('(');
                if (model.fixed.count(open == std::string::npos ? name : name.substr(0, open)))
                    value = std::trunc(value);
            }

            runs.push_back(std::move(rc));
        }
        if (family) acc.data[family->name] = family->values.back();
    }
    return runs;
}

} // namespace csmp::run
