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

// Its place and name, then its card's place. A procedural block is named by what it is and
// every output (statement_name), four names a line: no one output stands for it.
std::string label(const pipeline::Translation& t, int n, const Node& nd) {
    constexpr std::size_t kPerLine = 4;
    const auto& st = *nd.st;
    std::string text;
    if (!st.procedural) {
        std::string names;
        for (std::size_t k = 0; k < st.outputs.size(); ++k)
            names += (k ? ", " : "") + st.outputs[k];
        text = escaped(fmt::format("#{} {}", n + 1, names));
    } else {
        text = escaped(fmt::format("#{} {}", n + 1, procedural_kind(st)));
        for (std::size_t k = 0; k < st.outputs.size(); k += kPerLine) {
            std::string names;
            for (std::size_t j = k; j < st.outputs.size() && j < k + kPerLine; ++j)
                names += (j > k ? ", " : "") + st.outputs[j];
            text += "\\n" + escaped(names + (k + kPerLine < st.outputs.size() ? "," : ""));
        }
    }
    return "\"" + text + "\\n" + escaped(where(t, st.loc)) + "\"";
}

// What the shapes, colours and line styles mean, drawn with them: a cluster of sample nodes
// and edges between points. Its names start with "legend_", which no statement's node has.
const char* const kLegend =
    "  subgraph cluster_legend {\n"
    "    label=\"legend\";\n"
    "    color=gray50;\n"
    "    fontsize=9;\n"
    "    node [fontsize=9];\n"
    "    legend_statement [label=\"#n OUTPUTS\\nline L: the nth statement of the sequence,\\n"
    "its outputs and its card\"];\n"
    "    legend_state [label=\"an integrator or memory block (ZHOLD, DELAY):\\n"
    "its output is known at the start of a pass\", style=rounded];\n"
    "    legend_loop [label=\"a statement in an algebraic loop\", color=red, fontcolor=red];\n"
    "    legend_a1 [shape=point, width=0.05];\n"
    "    legend_b1 [shape=point, width=0.05];\n"
    "    legend_a2 [shape=point, width=0.05];\n"
    "    legend_b2 [shape=point, width=0.05];\n"
    "    legend_a3 [shape=point, width=0.05];\n"
    "    legend_b3 [shape=point, width=0.05];\n"
    "    legend_a1 -> legend_b1 [label=\"NAME: computed above,\\nread below: waits for it\"];\n"
    "    legend_a2 -> legend_b2 [label=\"NAME: a state or memory output,\\nread below: does not "
    "wait\", style=dashed];\n"
    "    legend_a3 -> legend_b3 [label=\"NAME: a link of an\\nalgebraic loop\", color=red, "
    "fontcolor=red, penwidth=2];\n"
    "  }\n";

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
    if (!g.nodes.empty()) out += kLegend;
    return out + "}\n";
}

} // namespace csmp::explain
