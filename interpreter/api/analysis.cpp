#include "api/analysis.hpp"

#include "pipeline/pipeline.hpp"

#include <cctype>
#include <cmath>
#include <fmt/format.h>

namespace csmp {

namespace {

std::vector<std::string> upper(std::vector<std::string> names) {
    for (auto& n : names)
        for (auto& c : n)
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return names;
}

// A frame of the deck's first run at TIME `at`, with the request's points.
std::unique_ptr<analysis::Frame> frame_at(const Model& model, const std::vector<std::string>& in,
                                          const std::vector<std::string>& open, double at) {
    if (!model.ok()) throw analysis::AnalysisError("the deck has errors: nothing is analysed");
    const auto& t = model.translation();
    if (t.runs.empty()) throw analysis::AnalysisError("the deck has no run");
    if (auto card = analysis::sampled_card(t.lowered); !card.empty())
        throw analysis::AnalysisError(fmt::format(
            "the deck is sampled (card: {}): the discrete frame map is not implemented yet; "
            "only continuous models are linearized",
            card));
    auto f = std::make_unique<analysis::Frame>(t.lowered, in, open);
    f->operating_point(t.runs.front(), at);
    return f;
}

std::string number(double x) {
    return std::isfinite(x) ? fmt::format("{}", x == 0 ? 0.0 : x) : "null";
}
std::string number(const std::optional<double>& x) {
    return x ? number(*x) : "null";
}
std::string names(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
        s += fmt::format("{}\"{}\"", i ? ", " : "", v[i]); // deck names need no escapes
    return s + "]";
}
std::string matrix(const analysis::Matrix& m) {
    std::string s = "[";
    for (std::size_t i = 0; i < m.size(); ++i) {
        s += i ? ", [" : "[";
        for (std::size_t j = 0; j < m[i].size(); ++j)
            s += (j ? ", " : "") + number(m[i][j]);
        s += "]";
    }
    return s + "]";
}

} // namespace

LinearizeAnswer linearize(const Model& model, const LinearizeRequest& r) {
    LinearizeAnswer a;
    try {
        if (r.inputs.empty() && r.opens.empty())
            throw analysis::AnalysisError("name at least one --input");
        if (r.outputs.empty()) throw analysis::AnalysisError("name at least one --output");
        const auto in = upper(r.inputs), open = upper(r.opens), out = upper(r.outputs);
        auto f = frame_at(model, in, open, r.at);
        std::vector<std::string> points = in;
        points.insert(points.end(), open.begin(), open.end());
        a.lin = analysis::linearize(*f, points, out);
    } catch (const analysis::AnalysisError& e) {
        a = {};
        a.error = e.what();
    }
    return a;
}

MarginsAnswer margins(const Model& model, const std::string& open, double at) {
    MarginsAnswer a;
    try {
        const auto name = upper({open});
        auto f = frame_at(model, {}, name, at);
        a.lin = analysis::linearize(*f, name, name);
        a.margins = analysis::margins(a.lin);
    } catch (const analysis::AnalysisError& e) {
        a = {};
        a.error = e.what();
    }
    return a;
}

std::string linearization_json(const analysis::Linearization& lin) {
    std::string ev = "[";
    for (std::size_t i = 0; i < lin.eigenvalues.size(); ++i)
        ev += fmt::format("{}[{}, {}]", i ? ", " : "", number(lin.eigenvalues[i].re),
                          number(lin.eigenvalues[i].im));
    ev += "]";
    return fmt::format("{{\"domain\": \"continuous\", \"sample_time\": 0, \"time\": {}, "
                       "\"states\": {}, \"inputs\": {}, \"outputs\": {},\n \"A\": {},\n \"B\": "
                       "{},\n \"C\": {},\n \"D\": {},\n \"eigenvalues\": {}}}\n",
                       number(lin.time), names(lin.states), names(lin.inputs), names(lin.outputs),
                       matrix(lin.A), matrix(lin.B), matrix(lin.C), matrix(lin.D), ev);
}

std::string margins_json(const MarginsAnswer& a) {
    const auto& m = a.margins;
    return fmt::format("{{\"open\": \"{}\", \"time\": {}, \"gain_margin\": {}, "
                       "\"gain_margin_db\": {}, \"phase_crossover\": {}, \"phase_margin_deg\": "
                       "{}, \"gain_crossover\": {}, \"delay_margin\": {}, \"stability_margin\": "
                       "{}, \"stability_margin_frequency\": {}}}\n",
                       a.lin.inputs.empty() ? "" : a.lin.inputs[0], number(a.lin.time),
                       number(m.gain_margin), number(m.gain_margin_db), number(m.phase_crossover),
                       number(m.phase_margin_deg), number(m.gain_crossover), number(m.delay_margin),
                       number(m.stability_margin), number(m.stability_margin_frequency));
}

std::vector<StepInfoRow> step_info(const Result& result, double from) {
    std::vector<StepInfoRow> rows;
    for (const auto& run : result.runs) {
        std::size_t first = 0;
        while (first < run.time.size() && run.time[first] < from)
            ++first;
        if (first == run.time.size()) continue;
        const std::vector<double> t(run.time.begin() + first, run.time.end());
        for (std::size_t i = 0; i < run.printed && i < run.columns.size(); ++i) {
            const auto& c = run.columns[i];
            const std::vector<double> y(c.begin() + first, c.end());
            rows.push_back({run.number, run.names[i], analysis::step_info(t, y)});
        }
    }
    return rows;
}

std::string step_info_text(const std::vector<StepInfoRow>& rows) {
    std::string s = fmt::format("{:>4} {:<8} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n",
                                "RUN", "VARIABLE", "RiseTime", "SettlingTime", "Overshoot",
                                "Undershoot", "Peak", "PeakTime", "SteadyState");
    auto g = [](double x) { return fmt::format("{:>12.6g}", x); };
    for (const auto& r : rows) {
        const auto& i = r.info;
        s += fmt::format("{:>4} {:<8} {} {} {} {} {} {} {}\n", r.run, r.variable, g(i.rise_time),
                         g(i.settling_time), g(i.overshoot), g(i.undershoot), g(i.peak),
                         g(i.peak_time), g(i.steady_state_value));
    }
    return s;
}

} // namespace csmp
