#include "output/renamed_writer.hpp"

namespace csmp::output {

std::string renamed(const NameMap& names, const std::string& name) {
    auto it = names.find(name);
    return it == names.end() ? name : it->second;
}

std::vector<std::string> renamed(const NameMap& names, std::vector<std::string> list) {
    for (auto& n : list)
        n = renamed(names, n);
    return list;
}

RenamedWriter::RenamedWriter(Writer* inner, NameMap names)
    : inner_(inner), names_(std::move(names)) {
    wants_steps_ = inner_->wants_steps();
}

void RenamedWriter::begin_run(const RunHeader& h) {
    RunHeader r = h;
    r.names = renamed(names_, h.names);
    r.recorded = renamed(names_, h.recorded);
    r.prepar = renamed(names_, h.prepar);
    r.time_name = renamed(names_, h.time_name);
    r.timer_names = renamed(names_, h.timer_names);
    // TIME in a plot request is the time axis, which the plot writers find by that name.
    for (auto& p : r.plots) {
        for (auto& v : p.vars) {
            if (v.name != "TIME") v.name = renamed(names_, v.name);
        }
    }
    inner_->begin_run(r);
    wants_steps_ = inner_->wants_steps();
}

void RenamedWriter::end_run(const RunEnd& e) {
    RunEnd r = e;
    r.finish_variable = renamed(names_, e.finish_variable);
    for (auto& range : r.ranges)
        range.name = renamed(names_, range.name);
    inner_->end_run(r);
}

} // namespace csmp::output
