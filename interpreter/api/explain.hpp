// The teaching views of a Model (interpreter/explain/): why the sort put each statement where
// it is, the dependency graph, and the evaluation cycle pass by pass.
#pragma once

#include "api/csmp.hpp"
#include "explain/explain.hpp"
#include "explain/trace.hpp"

#include <string>

namespace csmp {

using TraceOptions = explain::TraceOptions;
using Trace = explain::Trace;
using PassRecord = explain::PassRecord;

// `csmp explain`: also for a deck whose translation failed on an algebraic loop.
inline std::string explain_text(const Model& m) {
    return explain::explain_text(m.translation());
}
// `csmp explain --dot`: Graphviz DOT.
inline std::string explain_dot(const Model& m) {
    return explain::dependency_dot(m.translation());
}
// `csmp trace`: the first run's passes from `options.from`.
inline Trace trace(const Model& m, const TraceOptions& options = {}) {
    return explain::trace_run(m.translation(), options);
}
inline std::string trace_text(const Trace& t) {
    return explain::trace_text(t);
}

} // namespace csmp
