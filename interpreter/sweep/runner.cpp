#include "sweep/runner.hpp"

#include "output/number_format.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <thread>

namespace csmp::sweep {

namespace {

// A run kept at its print rows and PRINT variables (names[0..printed)): what the sweep's
// tables hold, a fraction of every output row of every recorded variable.
void keep_printed(RunData& r) {
    const std::size_t rows = r.time.size();
    r.names.resize(r.printed);
    r.columns.resize(r.printed);
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < rows; ++k) {
        if (k < r.print_row.size() && r.print_row[k]) keep.push_back(k);
    }
    if (keep.size() != rows) {
        auto pick = [&](std::vector<double>& v) {
            std::vector<double> out;
            out.reserve(keep.size());
            for (auto k : keep)
                if (k < v.size()) out.push_back(v[k]);
            v = std::move(out);
        };
        pick(r.time);
        for (auto& c : r.columns)
            pick(c);
    }
    r.print_row.assign(r.time.size(), true);
    r.output_row.clear();
    std::vector<std::string> stairs;
    for (const auto& s : r.stairs)
        if (std::find(r.names.begin(), r.names.end(), s) != r.names.end()) stairs.push_back(s);
    r.stairs = std::move(stairs);
}

std::string first_line(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

} // namespace

std::string describe(const Plan& plan, const std::vector<double>& values) {
    std::string out;
    for (std::size_t j = 0; j < plan.names.size() && j < values.size(); ++j)
        out += (j ? ", " : "") + plan.names[j] + "=" + output::exact(values[j]);
    return out;
}

std::vector<Message> refusal(const Model& model, const Plan& plan) {
    std::vector<Message> first;
    for (std::size_t i = 0; i < plan.cases.size(); ++i) {
        std::map<std::string, double> set;
        for (std::size_t j = 0; j < plan.names.size(); ++j)
            set[plan.names[j]] = plan.cases[i][j];
        auto errors = model.check_overrides(set);
        if (errors.empty()) return {};
        if (i == 0) first = std::move(errors);
    }
    return first;
}

CaseOutcome run_case(const Model& model, const Plan& plan, std::size_t index,
                     const RunnerOptions& o) {
    CaseOutcome c;
    c.index = index;
    c.values = plan.cases[index];
    if (o.cancel && o.cancel->load()) {
        c.status = CaseStatus::Cancelled;
        return c;
    }
    RunOptions ro;
    for (std::size_t j = 0; j < plan.names.size(); ++j)
        ro.set[plan.names[j]] = c.values[j];
    ro.listing_text = false;
    ro.csv_text = o.csv;
    ro.cancel = o.cancel;
    ro.loop_budget = o.loop_budget;
    ro.locate_finish = o.locate_finish;
    Result r = model.run(ro);
    c.runs = std::move(r.runs);
    if (o.csv) c.csv = r.csv.substr(std::min(r.csv.size(), r.csv.find('\n') + 1));
    for (auto& run : c.runs)
        keep_printed(run);
    switch (r.status) {
    case RunStatus::Ok: break;
    case RunStatus::Interrupted: c.status = CaseStatus::Cancelled; break;
    default:
        c.status = CaseStatus::Failed;
        if (r.failure) {
            c.failure = first_line(r.failure->formatted);
        } else {
            for (const auto& m : r.messages) {
                if (m.severity == Severity::Error) {
                    c.failure = first_line(m.formatted);
                    break;
                }
            }
        }
        if (c.failure.empty())
            c.failure = "the case failed (exit " + std::to_string(r.exit_code) + ")";
    }
    return c;
}

void run_cases(const Model& model, const Plan& plan, const RunnerOptions& o) {
    const std::size_t first = std::min(o.first, plan.cases.size());
    const std::size_t last = std::clamp(o.last, first, plan.cases.size());
    unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
    jobs =
        static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, last - first)));

    std::atomic<std::size_t> next{first};
    std::mutex lock;
    std::size_t due = first;                  // the next case to deliver
    std::map<std::size_t, CaseOutcome> early; // finished before their turn
    auto work = [&] {
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= last) return;
            CaseOutcome c = run_case(model, plan, i, o);
            if (o.prepare) o.prepare(c);
            std::lock_guard<std::mutex> hold(lock);
            early.emplace(i, std::move(c));
            for (auto it = early.find(due); it != early.end(); it = early.find(due)) {
                CaseOutcome ready = std::move(it->second);
                early.erase(it);
                ++due;
                if (o.deliver) o.deliver(std::move(ready));
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < jobs; ++t)
        pool.emplace_back(work);
    work();
    for (auto& t : pool)
        t.join();
}

} // namespace csmp::sweep
