// INCLUDE cards and *CSMP NATIVE directives (cards/include.hpp, pipeline Options).
#include "cards/include.hpp"
#include "pipeline/pipeline.hpp"
#include "run/simulation.hpp"
#include "stdlib/registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {

using csmp::cards::expand_includes;

// An in-memory file system for the reader.
csmp::cards::FileReader files(std::map<std::string, std::string> fs) {
    return [fs](const std::string& p, std::string& why) -> std::optional<std::string> {
        auto it = fs.find(p);
        why = "No such file or directory";
        if (it == fs.end()) return std::nullopt;
        return it->second;
    };
}

const char* kModel = "TITLE BASE\nPARAMETER K=1.0\n      X = INTGRL(1.0, -K*X)\n"
                     "TIMER FINTIM=1.0\nEND\nSTOP\n      FUNCTION G(A)\n      G = 2.0*A\n"
                     "      END\nENDJOB\n";

TEST(Include, SplicesTheModelUpToEndAndTheSubprogramsAfterStop) {
    csmp::diag::Sink sink("top.csmp");
    auto e = expand_includes("INCLUDE lib/model.csmp\nPARAMETER K=2.0\nEND\nSTOP\nENDJOB\n",
                             "top.csmp", files({{"lib/model.csmp", kModel}}), sink);
    EXPECT_EQ(sink.error_count(), 0u);
    EXPECT_EQ(e.text, "*INCLUDE lib/model.csmp\nTITLE BASE\nPARAMETER K=1.0\n"
                      "      X = INTGRL(1.0, -K*X)\nTIMER FINTIM=1.0\nPARAMETER K=2.0\nEND\n"
                      "STOP\n      FUNCTION G(A)\n      G = 2.0*A\n      END\nENDJOB\n");
    // Each line remembers its file and line.
    ASSERT_EQ(e.origins.size(), 12u);
    EXPECT_EQ(e.origins[3].file, "lib/model.csmp");
    EXPECT_EQ(e.origins[3].line, 3);
    EXPECT_EQ(e.origins[5].file, "top.csmp");
    EXPECT_EQ(e.origins[5].line, 2);
    EXPECT_EQ(e.origins[9].line, 8); // G = 2.0*A is line 8 of the model
}

TEST(Include, LaterDataOverridesTheIncludedAndDiagnosticsNameTheIncludedFile) {
    csmp::pipeline::Options o;
    o.read = files({{"lib/model.csmp", kModel}});
    auto t = csmp::pipeline::translate(
        "INCLUDE lib/model.csmp\nPARAMETER K=2.0\n      Y = G(X)\nPRINT X, Y\nEND\nSTOP\nENDJOB\n",
        "top.csmp", o);
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    csmp::run::Simulator sim(t->lowered);
    sim.run(t->runs.front(), {});
    EXPECT_NEAR(sim.value("X"), std::exp(-2.0), 1e-4); // K=2 won; RKS's error bound
    EXPECT_NEAR(sim.value("Y"), 2.0 * sim.value("X"), 1e-15);

    std::string bad = kModel;
    bad.replace(bad.find("-K*X"), 4, "-K*+");
    o.read = files({{"lib/model.csmp", bad}});
    auto u = csmp::pipeline::translate("INCLUDE lib/model.csmp\nEND\n", "top.csmp", o);
    EXPECT_FALSE(u->ok);
    EXPECT_NE(csmp::diag::format_all(u->sink).find("lib/model.csmp:3:"), std::string::npos)
        << csmp::diag::format_all(u->sink);
}

// An included deck whose model is empty still turns its INCLUDE card into a comment.
TEST(Include, AnEmptyModelIncludesNothingAndTheCardIsAComment) {
    csmp::diag::Sink sink("top.csmp");
    auto e = expand_includes("INCLUDE e.csmp\nTITLE X\n", "top.csmp",
                             files({{"e.csmp", "END\nSTOP\nENDJOB\n"}}), sink);
    EXPECT_EQ(sink.error_count(), 0u);
    EXPECT_EQ(e.text, "*INCLUDE e.csmp\nTITLE X\n");
}

TEST(Include, MissingFilesAndCyclesAreErrorsAtTheCard) {

    csmp::diag::Sink sink("top.csmp");
    expand_includes("TITLE X\n  INCLUDE nowhere.csmp\n", "top.csmp", files({}), sink);
    const std::string d = csmp::diag::format_all(sink);
    EXPECT_NE(d.find("top.csmp:2:3: error: cannot read INCLUDE file 'nowhere.csmp'"),
              std::string::npos)
        << d;
    csmp::diag::Sink s2("a.csmp");
    expand_includes("INCLUDE b.csmp\n", "a.csmp",
                    files({{"b.csmp", "INCLUDE a.csmp\n"}, {"a.csmp", "INCLUDE b.csmp\n"}}), s2);
    EXPECT_NE(csmp::diag::format_all(s2).find("includes itself"), std::string::npos)
        << csmp::diag::format_all(s2);
}

TEST(Include, NativeDirectiveReplacesTheDecksFunctionsUnlessFortran) {
    const std::string deck = "*CSMP NATIVE TWICE\n      Y = NATG(3.0)\nTIMER FINTIM=1.0\nPRINT Y\n"
                             "END\nSTOP\n      FUNCTION NATG(A)\n      NATG = 2.0*A\n      END\n"
                             "ENDJOB\n";
    csmp::pipeline::Options o;
    o.native = [](const std::string& name) -> std::optional<std::vector<std::string>> {
        if (name != "TWICE") return std::nullopt;
        static const bool once = [] {
            csmp::stdlib::register_native(
                "NATG", 1, [](const double* a, int) { return 3.0 * a[0]; }, "3*A");
            return true;
        }();
        (void)once;
        return std::vector<std::string>{"NATG"};
    };
    auto t = csmp::pipeline::translate(deck, "d.csmp", o);
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    EXPECT_TRUE(t->functions.empty()); // the deck's NATG is replaced by the native one
    csmp::run::Simulator sim(t->lowered);
    sim.run(t->runs.front(), {});
    EXPECT_DOUBLE_EQ(sim.value("Y"), 9.0);

    o.fortran = true;
    auto f = csmp::pipeline::translate(deck, "d.csmp", o);
    ASSERT_TRUE(f->ok);
    EXPECT_EQ(f->functions.size(), 1u);
    auto g = csmp::pipeline::translate("*CSMP NATIVE NOPE\n" + deck.substr(deck.find('\n') + 1),
                                       "d.csmp", o);
    EXPECT_NE(csmp::diag::format_all(g->sink).find("no bundled native module 'NOPE'"),
              std::string::npos);
}

} // namespace

namespace {

// A file that INCLUDEs the next one four times, eight deep, would splice 4^8 copies: the
// expansion stops at the budget with one error, quickly.
TEST(Include, RepeatedIncludesSpendTheCardBudget) {
    std::map<std::string, std::string> fs;
    for (int level = 0; level < 8; ++level) {
        const std::string next = "l" + std::to_string(level + 1) + ".csmp";
        fs["l" + std::to_string(level) + ".csmp"] = "INCLUDE " + next + "\nINCLUDE " + next +
                                                    "\nINCLUDE " + next + "\nINCLUDE " + next +
                                                    "\n";
    }
    fs["l8.csmp"] = "      Y = 1.0\n";
    csmp::diag::Sink sink("top.csmp");
    expand_includes("INCLUDE l0.csmp\nEND\n", "top.csmp", files(fs), sink, 1'000);
    const std::string all = csmp::diag::format_all(sink);
    // The budget, and the depth limit once for the card that passes it.
    EXPECT_EQ(sink.error_count(), 2u) << all;
    EXPECT_NE(all.find("INCLUDE nested more than 8 deep"), std::string::npos) << all;
    EXPECT_NE(all.find("INCLUDE: the deck with its included files passes 1000 cards"),
              std::string::npos)
        << all;
}

TEST(Include, ACycleIsFoundWhateverThePathsSpelling) {
    csmp::diag::Sink sink("top.csmp");
    expand_includes("INCLUDE lib/a.csmp\nEND\n", "top.csmp",
                    files({{"lib/a.csmp", "INCLUDE ../lib/./a.csmp\n"}}), sink);
    const std::string all = csmp::diag::format_all(sink);
    EXPECT_NE(all.find("INCLUDE ../lib/./a.csmp includes itself"), std::string::npos) << all;
}

} // namespace
