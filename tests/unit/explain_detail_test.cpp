// `csmp explain` tells apart what a reader could confuse: the ZZnnnn names of nested MACRO
// expansions (each with its chain of calls), a PROCEDURE (named by its card and all its
// outputs, not its first one), and the dependency graph's drawing (its legend).
#include "golden.hpp"

#include "explain/explain.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

namespace {

using csmp::explain::dependency_dot;
using csmp::explain::explain_text;

// The GENERATED NAMES table: each name's row with its continuation lines, without the name's
// own columns (name, node, place), which differ anyway.
std::map<std::string, std::string> generated_rows(const std::string& text) {
    std::map<std::string, std::string> rows;
    const auto table = text.find("\nGENERATED NAMES");
    EXPECT_NE(table, std::string::npos);
    std::istringstream in(text.substr(table + 1));
    std::string line, current;
    std::getline(in, line); // the title
    while (std::getline(in, line)) {
        if (line.rfind("  ZZ", 0) == 0) {
            current = line.substr(2, line.find(' ', 2) - 2);
            // "  ZZ1000  #2   line 6   XJDOT of ...": the text after the place.
            const std::string after = line.substr(line.find("line ", 2));
            const std::string rest = after.substr(after.find("  "));
            rows[current] = rest.substr(rest.find_first_not_of(' '));
        } else if (!current.empty()) {
            rows[current] += "\n" + line.substr(line.find_first_not_of(' '));
        }
    }
    return rows;
}

// LAG2 calls LAG twice and the deck calls LAG2 twice: four DY names computed by the same body
// line 9, two M names by line 10. Each row must tell its expansion apart from the others.
TEST(ExplainNestedMacros, EveryGeneratedNameHasItsOwnChainOfCalls) {
    auto t = csmp::test::translate_file("tests/golden/explain/nested_macro.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    const auto rows = generated_rows(explain_text(*t));
    ASSERT_EQ(rows.size(), 6u);
    std::set<std::string> distinct;
    for (const auto& [name, row] : rows)
        distinct.insert(row);
    EXPECT_EQ(distinct.size(), rows.size()) << "two generated names read alike";
    // The first LAG of the second LAG2: the deck's card, LAG2's line, then LAG's body line and
    // what it became.
    bool found = false;
    for (const auto& [name, row] : rows) {
        if (row.find("line 18  B=LAG2(A,0.2)  calls MACRO LAG2\n"
                     "line 13  M=LAG(X,T)     calls MACRO LAG\n"
                     "line 9   DY=(X-Y)/T     gives ") == std::string::npos)
            continue;
        found = true;
        EXPECT_EQ(row.rfind("DY of MACRO LAG called at line 13, by the expansion", 0), 0u) << row;
    }
    EXPECT_TRUE(found);
}

// A single expansion needs no chain: the call named is the deck's own card.
TEST(ExplainNestedMacros, ASingleExpansionNamesItsCall) {
    auto t = csmp::test::translate_file("tests/golden/explain/macro.csmp");
    const auto rows = generated_rows(explain_text(*t));
    EXPECT_EQ(rows.at("ZZ1000"), "XJDOT of MACRO CSTR called at line 20");
    // AREA's Z is computed by TWICE's body: the chain shows both calls.
    EXPECT_EQ(rows.at("ZZ1006"), "Z of MACRO AREA called at line 22, by the expansion\n"
                                 "line 22  A=AREA(S2)  calls MACRO AREA\n"
                                 "line 16  Z=TWICE(X)  calls MACRO TWICE\n"
                                 "line 13  Y=2.0*X     gives ZZ1006 = 2.0*S2");
}

// Wherever a list names a statement, a PROCEDURE is "PROCEDURE <its name> (<every output>)";
// the DOT node shows the same.
TEST(ExplainProcedures, AreNamedByTheirCardAndAllTheirOutputs) {
    auto t = csmp::test::translate_file("tests/golden/explain/procedural.csmp");
    const std::string text = explain_text(*t);
    EXPECT_NE(text.find("needed by #6 PROCEDURE SPLIT (P, Q), #7 NOSORT (ZZ1000, N)"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("#6 P,"), std::string::npos);
    EXPECT_EQ(text.find("#7 ZZ1000"), std::string::npos);
    const std::string dot = dependency_dot(*t);
    EXPECT_NE(dot.find("n6 [label=\"#6 PROCEDURE SPLIT\\nP, Q\\nline 9\"]"), std::string::npos)
        << dot;
}

// A procedural block with many outputs lists all of them in its node, four a line.
TEST(ExplainProcedures, TheGraphListsEveryOutput) {
    auto t = csmp::pipeline::translate("      X = INTGRL(0.0, A)\n      Y = 2.0*X\n"
                                       "PROCEDURE A, B, C, D, E, F = SIX(Y)\n"
                                       "      A = Y\n      B = A\n      C = B\n"
                                       "      D = C\n      E = D\n      F = E\nENDPRO\n"
                                       "      R = F\n"
                                       "TIMER FINTIM=1.0, PRDEL=0.5\nPRINT R\nEND\n",
                                       "t.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    const std::string dot = dependency_dot(*t);
    EXPECT_NE(dot.find("\"#2 PROCEDURE SIX\\nA, B, C, D,\\nE, F\\nline 3\""), std::string::npos)
        << dot;
    const std::string text = explain_text(*t);
    EXPECT_NE(text.find("needed by #2 PROCEDURE SIX (A, B, C, D, E, F)"), std::string::npos)
        << text;
}

// The legend draws each node style and edge style the graph uses, with what it means; it is
// valid DOT (explain_test runs `dot -Tsvg` on every golden graph, legend included).
TEST(ExplainDot, HasALegendOfEveryStyleItUses) {
    auto t = csmp::test::translate_file("tests/golden/explain/loop.csmp");
    const std::string dot = dependency_dot(*t);
    const auto legend = dot.find("  subgraph cluster_legend {");
    ASSERT_NE(legend, std::string::npos);
    const std::string l = dot.substr(legend);
    EXPECT_NE(l.find("label=\"legend\""), std::string::npos);
    EXPECT_NE(l.find("style=rounded"), std::string::npos); // states and memory
    EXPECT_NE(l.find("its output is known at the start of a pass"), std::string::npos);
    EXPECT_NE(l.find("legend_loop [label=\"a statement in an algebraic loop\", color=red"),
              std::string::npos);
    EXPECT_NE(l.find("style=dashed]"), std::string::npos); // an edge from a state: no wait
    EXPECT_NE(l.find("penwidth=2]"), std::string::npos);   // a loop's link
    // The statements' graphs use those styles (these two decks between them): the legend
    // explains what is drawn.
    std::string graphs = dot.substr(0, legend);
    auto osc = csmp::test::translate_file("tests/golden/explain/oscillator.csmp");
    const std::string other = dependency_dot(*osc);
    graphs += other.substr(0, other.find("  subgraph cluster_legend {"));
    for (const char* style : {"style=rounded", "color=red", "style=dashed", "penwidth=2"})
        EXPECT_NE(graphs.find(style), std::string::npos) << style;
}

} // namespace
