#include "api/recorder.hpp"

namespace csmp::api {

void Recorder::begin_run(const output::RunHeader& h) {
    RunData r;
    r.number = h.run;
    r.title = h.title;
    r.family = h.family;
    r.method = h.method;
    r.names = h.names;
    r.printed = h.names.size();
    r.names.insert(r.names.end(), h.recorded.begin(), h.recorded.end());
    for (const auto& n : r.names) {
        if (stairs_.count(n)) r.stairs.push_back(n);
    }
    r.columns.assign(r.names.size(), {});
    runs_.push_back(std::move(r));
}

void Recorder::row(double time, const std::vector<double>& values, output::RowKind kind) {
    if (!keep_) return;
    auto& r = runs_.back();
    r.time.push_back(time);
    r.print_row.push_back(kind.printed);
    r.output_row.push_back(kind.output);
    for (std::size_t i = 0; i < r.columns.size() && i < values.size(); ++i)
        r.columns[i].push_back(values[i]);
}

void Recorder::end_run(const output::RunEnd& e) {
    auto& r = runs_.back();
    r.finish_variable = e.finish_variable;
    r.finish_value = e.finish_value;
    r.end_time = e.end_time;
    for (const auto& x : e.ranges)
        r.ranges.push_back({x.name, x.min, x.min_time, x.max, x.max_time});
}

void ProgressCallback::begin_run(const output::RunHeader& h) {
    run_ = h.run;
    fintim_ = h.fintim;
    last_ = Clock::now();
    f_(run_, 0.0, fintim_);
}

void ProgressCallback::row(double time, const std::vector<double>&, output::RowKind) {
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    f_(run_, time, fintim_);
}

void ProgressCallback::end_run(const output::RunEnd& e) {
    f_(run_, e.end_time, fintim_);
}

} // namespace csmp::api
