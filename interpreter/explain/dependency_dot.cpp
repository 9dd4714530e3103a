// dependency_dot: the sort's graph for Graphviz (explain.hpp), e.g. `dot -Tsvg`.
#include "explain/dependency_graph.hpp"
#include "explain/explain.hpp"
#include "explain/statement_text.hpp"

#include <fmt/format.h>

namespace csmp::explain {

namespace {

// A DOT string's body: quotes and backslashes escaped, a non-printing byte as \xHH text.
std::string escaped(const std::string& s) {
    std::string out;
    for (char c : diag::printable(s)) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}
std::string quoted(const std::string& s) {
    return "\"" + escaped(s) + "\"";
}

// Its place and output names (the first four of a long procedural list), then its card.
std::string label(const pipeline::Translation& t, int n, const Node& nd) {
    constexpr std::size_t kShown = 4;
    const auto& outs = nd.st->outputs;
    std::string names;
    for (std::size_t k = 0; k < outs.size() && k < kShown; ++k)
        names += (k ? ", " : "") + outs[k];
    if (outs.size() > kShown) names += fmt::format(", ... ({} in all)", outs.size());
    return "\"" + escaped(fmt::format("#{} {}", n + 1, names)) + "\\n" +
           escaped(where(t, nd.st->loc)) + "\"";
}

} // namespace

std::string dependency_dot(const pipeline::Translation& t) {
    const Graph g = build_graph(t);
    std::string out = "digraph csmp_sort {\n"
                      "  rankdir=TB;\n"
                      "  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n"
                      "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    for (std::size_t n = 0; n < g.nodes.size(); ++n) {
        const Node& nd = g.nodes[n];
        if (n == 0 || g.nodes[n - 1].section != nd.section) {
            if (n > 0) out += "  }\n";
            const std::string name = sema::section_name(nd.section);
            out += fmt::format("  subgraph cluster_{} {{\n    label={};\n", name, quoted(name));
        }
        std::string style;
        if (nd.st->outputs_are_states()) style += ", style=rounded";
        if (nd.loop >= 0) style += ", color=red, fontcolor=red";
        out +=
            fmt::format("    n{} [label={}{}];\n", n + 1, label(t, static_cast<int>(n), nd), style);
    }
    if (!g.nodes.empty()) out += "  }\n";
    for (const auto& e : g.edges) {
        std::string attrs = "label=" + quoted(e.name);
        if (e.start_known) attrs += ", style=dashed";
        if (e.loop) attrs += ", color=red, fontcolor=red, penwidth=2";
        out += fmt::format("  n{} -> n{} [{}];\n", e.from + 1, e.to + 1, attrs);
    }
    return out + "}\n";
}

} // namespace csmp::explain
