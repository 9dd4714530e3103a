// `csmp explain` (interpreter/explain): the sort's reasons as text and as a Graphviz graph.
// Golden files (tests/golden/explain/<deck>.txt and .dot) hold the exact output for every deck
// there and for the F/A-18 listing; the facts below hold what the explanation must say.
#include "golden.hpp"

#include "explain/dependency_graph.hpp"
#include "explain/explain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace {

using csmp::explain::build_graph;
using csmp::explain::dependency_dot;
using csmp::explain::explain_text;
using csmp::explain::Source;

std::vector<std::string> golden_decks() {
    std::vector<std::string> decks;
    const auto dir = std::filesystem::path(csmp::test::repo_root()) / "tests/golden/explain";
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.path().extension() == ".csmp") decks.push_back(e.path().stem().string());
    }
    std::sort(decks.begin(), decks.end());
    return decks;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Graphviz's `dot` (tools/setup installs it) must accept the graph: valid DOT.
bool dot_accepts(const std::string& graph) {
    if (std::system("command -v dot > /dev/null 2>&1") != 0) {
        ADD_FAILURE() << "no Graphviz `dot` on this machine (tools/setup installs graphviz)";
        return false;
    }
    const auto path =
        std::filesystem::temp_directory_path() / ("explain_" + std::to_string(::getpid()) + ".dot");
    std::ofstream(path) << graph;
    const std::string cmd = "dot -Tsvg '" + path.string() + "' > /dev/null 2>&1";
    const bool ok = std::system(cmd.c_str()) == 0;
    std::filesystem::remove(path);
    return ok;
}

TEST(ExplainGolden, EveryDeckOfTestsGoldenExplain) {
    const auto decks = golden_decks();
    ASSERT_GE(decks.size(), 4u);
    for (const auto& d : decks) {
        SCOPED_TRACE(d);
        auto t = csmp::test::translate_file("tests/golden/explain/" + d + ".csmp");
        csmp::test::expect_golden("explain/" + d + ".txt", explain_text(*t));
        const std::string dot = dependency_dot(*t);
        csmp::test::expect_golden("explain/" + d + ".dot", dot);
        EXPECT_TRUE(dot_accepts(dot));
    }
}

TEST(ExplainGolden, TheFa18Listing) {
    auto t = csmp::test::translate_file("examples/fa18/fig4_01.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    csmp::test::expect_golden("explain/fa18_fig4_01.txt", explain_text(*t));
    const std::string dot = dependency_dot(*t);
    csmp::test::expect_golden("explain/fa18_fig4_01.dot", dot);
    EXPECT_TRUE(dot_accepts(dot));
}

// Every statement of the OUTPUT VARIABLE SEQUENCE is explained once, in its order.
TEST(Explain, FollowsTheOutputVariableSequence) {
    for (const char* deck :
         {"tests/golden/explain/oscillator.csmp", "examples/fa18/fig4_01.csmp"}) {
        SCOPED_TRACE(deck);
        auto t = csmp::test::translate_file(deck);
        ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
        const auto g = build_graph(*t);
        std::vector<std::string> names;
        for (const auto& n : g.nodes)
            names.push_back(n.st->outputs.front());
        std::vector<std::string> sequence = t->lowered.sequence[0];
        sequence.insert(sequence.end(), t->lowered.sequence[1].begin(),
                        t->lowered.sequence[1].end());
        EXPECT_EQ(names, sequence);
        // A statement waits only for statements before it (the sort's promise).
        for (const auto& e : g.edges) {
            if (!e.start_known) {
                EXPECT_LT(e.from, e.to) << e.name;
            }
        }
    }
}

TEST(Explain, SaysWhereEachInputComesFrom) {
    auto t = csmp::test::translate_file("tests/golden/explain/oscillator.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    const auto g = build_graph(*t);
    auto node = [&](const std::string& name) {
        for (const auto& n : g.nodes)
            if (n.st->outputs.front() == name) return &n;
        return static_cast<const csmp::explain::Node*>(nullptr);
    };
    auto source = [&](const std::string& reader, const std::string& input) {
        for (const auto& in : node(reader)->inputs)
            if (in.name == input) return in.source;
        ADD_FAILURE() << reader << " does not read " << input;
        return Source::Undefined;
    };
    EXPECT_EQ(source("X2DOT", "K2"), Source::Initial);
    EXPECT_EQ(source("X2DOT", "X1"), Source::State);
    EXPECT_EQ(source("X2DOT", "F"), Source::Computed);
    EXPECT_EQ(source("X2DOT", "M"), Source::Data);
    EXPECT_EQ(source("X1", "X10"), Source::Data);
    EXPECT_EQ(source("W", "TIME"), Source::System);
    EXPECT_EQ(source("W", "DRAG"), Source::Undefined);
    EXPECT_EQ(source("W", "ZZ1000"), Source::State);

    const std::string text = explain_text(*t);
    EXPECT_TRUE(contains(text, "X1  state of INTGRL #3 (line 12): known at the start")) << text;
    EXPECT_TRUE(contains(text, "K2  computed in INITIAL by #2 (line 9)")) << text;
    EXPECT_TRUE(contains(text, "F   computed by #4 (line 14)")) << text;
    EXPECT_TRUE(contains(text, "M   PARAMETER (line 18)")) << text;
    EXPECT_TRUE(contains(text, "X10  INCON (line 19)")) << text;
    EXPECT_TRUE(contains(text, "DRAG    defined nowhere: CSMP sets it to zero")) << text;
    EXPECT_TRUE(contains(text, "X1  memory: ZHOLD") == false) << text;
    EXPECT_TRUE(contains(text, "S is memory, known at the start of every pass")) << text;
    // The hoisted INTGRL is named by its card.
    EXPECT_TRUE(contains(text, "ZZ1000 = INTGRL(0.0, E)")) << text;
    EXPECT_TRUE(
        contains(text, "the INTGRL call inside\n         W = 2.0*INTGRL(0.0, E) + DRAG*TIME"))
        << text;
}

TEST(Explain, ShowsAnAlgebraicLoopCardByCardWithTheRemedies) {
    auto t = csmp::test::translate_file("tests/golden/explain/loop.csmp");
    ASSERT_FALSE(t->ok); // the sort reported the loops; explain still works
    const auto g = build_graph(*t);
    ASSERT_EQ(g.loops.size(), 2u);
    std::vector<std::string> cycle;
    for (int n : g.loops[0].nodes)
        cycle.push_back(g.nodes[static_cast<std::size_t>(n)].st->outputs.front());
    // A waits for B, B for C, C for A (in some rotation).
    auto at = std::find(cycle.begin(), cycle.end(), "A");
    ASSERT_NE(at, cycle.end());
    std::rotate(cycle.begin(), at, cycle.end());
    EXPECT_EQ(cycle, (std::vector<std::string>{"A", "B", "C"}));
    EXPECT_EQ(g.loops[1].nodes.size(), 1u); // D = 0.5*D + Y
    EXPECT_EQ(g.loops[1].links, (std::vector<std::string>{"D"}));

    const std::string text = explain_text(*t);
    for (const char* part :
         {"ALGEBRAIC LOOP 1 in DYNAMIC", "A = B + 1.0", "B = 2.0*C", "C = A - Y",
          "waits for D: itself", "IMPL", "ZHOLD or DELAY", "NOSORT (or a PROCEDURE)"})
        EXPECT_TRUE(contains(text, part)) << part << "\n" << text;
    // Y reads A but is no part of the loop.
    for (const auto& n : g.nodes)
        if (n.st->outputs.front() == "Y") {
            EXPECT_EQ(n.loop, -1);
        }

    const std::string dot = dependency_dot(*t);
    EXPECT_EQ(std::count_if(g.edges.begin(), g.edges.end(), [](auto& e) { return e.loop; }), 4);
    EXPECT_TRUE(contains(dot, "color=red")) << dot;
}

TEST(Explain, MapsEveryGeneratedNameToItsCardAndMacroCall) {
    auto t = csmp::test::translate_file("tests/golden/explain/macro.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    const std::string text = explain_text(*t);
    // Every ZZnnnn of the sequence has a line in GENERATED NAMES.
    const auto table = text.substr(text.find("GENERATED NAMES"));
    std::vector<std::string> sequence = t->lowered.sequence[1];
    for (const auto& name : sequence) {
        if (name.rfind("ZZ", 0) == 0) {
            EXPECT_TRUE(contains(table, "\n  " + name + " ")) << name;
        }
    }
    EXPECT_TRUE(contains(table, "ZZ1000  #2   line 6   XJDOT of MACRO CSTR called at line 20"))
        << table;
    EXPECT_TRUE(contains(table, "ZZ1005  #6   line 10  MUJ of MACRO CSTR called at line 21"))
        << table;
    EXPECT_TRUE(contains(table, "Z of MACRO AREA called at line 22")) << table;
    EXPECT_TRUE(contains(table, "the INTGRL call inside\n"
                                "                        Y=0.5*INTGRL(0.0,Z)\n"
                                "                        from MACRO AREA called at line 22"))
        << table;
    // The expanded statement shows the call's names, and the nested call its chain.
    EXPECT_TRUE(contains(text, "from MACRO TWICE called at line 16, inside MACRO AREA called at "
                               "line 22"))
        << text;
    EXPECT_TRUE(contains(text, "ZZ1000 = (F*0.0 - X1*F)/10.0 + ZZ1002*X1")) << text;
}

TEST(Explain, ProceduralBlocksImplLoopsAndMemory) {
    auto t = csmp::test::translate_file("tests/golden/explain/procedural.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    const std::string text = explain_text(*t);
    for (const char* part :
         {"IMPL: from here to the statement computing FY", "in the IMPL loop of Y",
          "D is memory, known at the start", "memory: DELAY #2 (line 8), known at the start",
          "order only: the NOSORT section #7 (line 13) is written above",
          "order only: computed by #5 (line 4), written above",
          "NOSORT section: its statements run as written",
          "its own output: the value from the last pass (memory)", "the NOSORT section",
          "computes P, Q"})
        EXPECT_TRUE(contains(text, part)) << part << "\n" << text;
}

TEST(Explain, DotMarksStateEdgesDashed) {
    auto t = csmp::test::translate_file("tests/golden/explain/oscillator.csmp");
    const std::string dot = dependency_dot(*t);
    EXPECT_EQ(dot.rfind("digraph csmp_sort {\n", 0), 0u);
    EXPECT_TRUE(contains(dot, "subgraph cluster_INITIAL")) << dot;
    EXPECT_TRUE(contains(dot, "[label=\"X1\", style=dashed]")) << dot;
    EXPECT_FALSE(contains(dot.substr(0, dot.find("subgraph cluster_legend")), "color=red")) << dot;
}

TEST(Explain, ADeckWithoutStatements) {
    auto t = csmp::pipeline::translate("TIMER FINTIM=1.0\nEND\n", "empty.csmp");
    EXPECT_TRUE(contains(explain_text(*t), "no INITIAL or DYNAMIC statements")) << explain_text(*t);
    EXPECT_TRUE(dot_accepts(dependency_dot(*t)));
}

} // namespace
