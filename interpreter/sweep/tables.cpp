#include "sweep/tables.hpp"

#include "output/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace csmp::sweep {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per layout variable: its column in the run, or -1 when the run does not print it.
std::vector<int> where(const std::vector<std::string>& variables, const RunData& r) {
    std::vector<int> w(variables.size(), -1);
    for (std::size_t v = 0; v < variables.size(); ++v) {
        auto it = std::find(r.names.begin(), r.names.end(), variables[v]);
        if (it != r.names.end()) w[v] = static_cast<int>(it - r.names.begin());
    }
    return w;
}

std::string quoted(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + '"';
}

std::string cell(double v) {
    return std::isnan(v) ? std::string() : output::exact(v);
}

} // namespace

Layout Layout::of(const Model& model, const Plan& plan) {
    return Layout{plan.names, model.print_variables(), model.range_variables()};
}

std::vector<std::string> Layout::long_columns() const {
    std::vector<std::string> c{"CASE"};
    c.insert(c.end(), swept.begin(), swept.end());
    c.emplace_back("RUN");
    c.emplace_back("TIME");
    c.insert(c.end(), variables.begin(), variables.end());
    return c;
}

std::vector<std::string> Layout::summary_numeric_columns() const {
    std::vector<std::string> c{"CASE"};
    c.insert(c.end(), swept.begin(), swept.end());
    c.emplace_back("RUN");
    c.emplace_back("END_TIME");
    c.insert(c.end(), variables.begin(), variables.end());
    for (const auto& r : ranges) {
        c.push_back(r + "_MIN");
        c.push_back(r + "_MAX");
    }
    return c;
}

std::vector<std::string> Layout::summary_columns() const {
    auto c = summary_numeric_columns();
    const auto end_time = c.begin() + static_cast<std::ptrdiff_t>(1 + swept.size() + 1);
    c.insert(end_time, {"STATUS", "FINISH"});
    c.emplace_back("MESSAGE");
    return c;
}

std::vector<double> SummaryRow::numeric() const {
    std::vector<double> v{static_cast<double>(case_number)};
    v.insert(v.end(), values.begin(), values.end());
    v.push_back(run ? static_cast<double>(run) : kNaN);
    v.push_back(run ? end_time : kNaN);
    v.insert(v.end(), finals.begin(), finals.end());
    for (std::size_t i = 0; i < mins.size(); ++i) {
        v.push_back(mins[i]);
        v.push_back(maxs[i]);
    }
    return v;
}

const char* status_name(CaseStatus s) {
    return s == CaseStatus::Ok ? "ok" : s == CaseStatus::Failed ? "failed" : "cancelled";
}

std::string csv_line(const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i)
        out += (i ? "," : "") + quoted(cells[i]);
    return out + '\n';
}

std::string long_csv(const CaseOutcome& c) {
    std::string lead = std::to_string(c.index + 1);
    for (double v : c.values)
        lead += ',' + output::exact(v);
    lead += ',';
    std::string out;
    out.reserve(c.csv.size() + c.csv.size() / 8);
    for (std::size_t at = 0; at < c.csv.size();) {
        const std::size_t end = std::min(c.csv.find('\n', at), c.csv.size() - 1) + 1;
        out += lead;
        out.append(c.csv, at, end - at);
        at = end;
    }
    return out;
}

std::size_t long_rows(const Layout& layout, const CaseOutcome& c, std::vector<double>& out) {
    std::size_t rows = 0;
    for (const auto& r : c.runs) {
        const auto w = where(layout.variables, r);
        for (std::size_t k = 0; k < r.time.size(); ++k, ++rows) {
            out.push_back(static_cast<double>(c.index + 1));
            out.insert(out.end(), c.values.begin(), c.values.end());
            out.push_back(r.number);
            out.push_back(r.time[k]);
            for (int i : w)
                out.push_back(i >= 0 ? r.columns[static_cast<std::size_t>(i)][k] : kNaN);
        }
    }
    return rows;
}

std::vector<SummaryRow> summarise(const Layout& layout, const CaseOutcome& c) {
    std::vector<SummaryRow> rows;
    auto base = [&] {
        SummaryRow s;
        s.case_number = c.index + 1;
        s.values = c.values;
        s.finals.assign(layout.variables.size(), kNaN);
        s.mins.assign(layout.ranges.size(), kNaN);
        s.maxs.assign(layout.ranges.size(), kNaN);
        return s;
    };
    for (std::size_t k = 0; k < c.runs.size(); ++k) {
        const auto& r = c.runs[k];
        SummaryRow s = base();
        s.run = r.number;
        // The failure belongs to the last run recorded; the earlier runs finished.
        const bool last = k + 1 == c.runs.size();
        s.status = last ? c.status : CaseStatus::Ok;
        if (last) s.message = c.failure;
        s.finish = r.finish_variable;
        s.end_time = r.end_time;
        const auto w = where(layout.variables, r);
        for (std::size_t v = 0; v < w.size(); ++v) {
            const auto i = w[v];
            if (i >= 0 && !r.columns[static_cast<std::size_t>(i)].empty())
                s.finals[v] = r.columns[static_cast<std::size_t>(i)].back();
        }
        for (const auto& x : r.ranges) {
            auto it = std::find(layout.ranges.begin(), layout.ranges.end(), x.name);
            if (it == layout.ranges.end() || !(x.min <= x.max)) continue; // no step taken
            s.mins[static_cast<std::size_t>(it - layout.ranges.begin())] = x.min;
            s.maxs[static_cast<std::size_t>(it - layout.ranges.begin())] = x.max;
        }
        rows.push_back(std::move(s));
    }
    if (rows.empty()) {
        SummaryRow s = base();
        s.status = c.status;
        s.message = c.failure;
        rows.push_back(std::move(s));
    }
    return rows;
}

std::string summary_csv(const Layout&, const SummaryRow& s) {
    std::vector<std::string> cells{std::to_string(s.case_number)};
    for (double v : s.values)
        cells.push_back(output::exact(v));
    cells.push_back(s.run ? std::to_string(s.run) : "");
    cells.emplace_back(status_name(s.status));
    cells.push_back(s.finish);
    cells.push_back(s.run ? output::exact(s.end_time) : "");
    for (double v : s.finals)
        cells.push_back(cell(v));
    for (std::size_t i = 0; i < s.mins.size(); ++i) {
        cells.push_back(cell(s.mins[i]));
        cells.push_back(cell(s.maxs[i]));
    }
    cells.push_back(s.message);
    return csv_line(cells);
}

std::string table_header(const Layout& layout, const std::vector<std::string>& shown) {
    std::string out = fmt::format("{:>6}", "CASE");
    for (const auto& n : layout.swept)
        out += fmt::format("  {:<12}", n.substr(0, 12));
    out += fmt::format("  {:>3}  {:<9}  {:<12}", "RUN", "STATUS", "END TIME");
    for (const auto& n : shown)
        out += fmt::format("  {:<12}", n.substr(0, 12));
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out + '\n';
}

std::string table_line(const Layout& layout, const std::vector<std::string>& shown,
                       const SummaryRow& s) {
    auto value = [](double v) { return std::isnan(v) ? std::string() : output::csmp_value(v); };
    std::string out = fmt::format("{:>6}", s.case_number);
    for (double v : s.values)
        out += fmt::format("  {:<12}", value(v));
    out += fmt::format("  {:>3}  {:<9}  {:<12}", s.run ? std::to_string(s.run) : "",
                       status_name(s.status), s.run ? output::csmp_time(s.end_time) : "");
    for (const auto& n : shown) {
        auto it = std::find(layout.variables.begin(), layout.variables.end(), n);
        out += fmt::format(
            "  {:<12}",
            it == layout.variables.end()
                ? std::string()
                : value(s.finals[static_cast<std::size_t>(it - layout.variables.begin())]));
    }
    while (!out.empty() && out.back() == ' ')
        out.pop_back();
    return out + '\n';
}

} // namespace csmp::sweep
