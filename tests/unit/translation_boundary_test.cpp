// Nothing escapes translation (issue 24 part I): decks the fuzzer found aborting csmp with an
// uncaught std::out_of_range (two array-integrator cards for one target, one of them malformed)
// give a diagnostic at the malformed card through the API, and exit 65 from every CLI command
// that translates, never an abort (134) or a crash (139).
#include "api/csmp.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using csmp::test::run_cli;

// Y=INTGRL(IC,X,N) declares C with 5 elements; a second card for C is malformed (N=0, or IC
// not an array name); `line` is the malformed card's line, `message` the diagnostic expected.
struct Case {
    const char* name;
    const char* deck;
    int line;
    const char* message;
};

const Case kCases[] = {
    {"bad_n_after", "C = INTGRL(IC, X, 5)\nC = INTGRL(IC, Y, 0)\nTIMER FINTIM=1\nPRINT C\nEND\n", 2,
     "the array integrator reads Y=INTGRL(IC,X,N)"},
    {"bad_n_before", "C = INTGRL(IC, Y, 0)\nC = INTGRL(IC, X, 5)\nTIMER FINTIM=1\nPRINT C\nEND\n",
     1, "the array integrator reads Y=INTGRL(IC,X,N)"},
    // IC+1 is no array name: the old builder dereferenced a null name here.
    {"ic_not_a_name",
     "C = INTGRL(IC, X, 5)\nC = INTGRL(IC+1, X, 5)\nTIMER FINTIM=1\nPRINT C\nEND\n", 2,
     "the array integrator reads Y=INTGRL(IC,X,N)"},
    // The same names with another N: the sizes disagree, said at the second card.
    {"sizes_disagree", "C = INTGRL(IC, X, 5)\nC = INTGRL(IC, X, 3)\nTIMER FINTIM=1\nPRINT C\nEND\n",
     2, "array C has 5 elements elsewhere; here 3"},
};

class ArrayIntegratorPair : public ::testing::TestWithParam<Case> {};

TEST_P(ArrayIntegratorPair, IsAnErrorAtTheMalformedCard) {
    const Case& c = GetParam();
    ASSERT_NO_THROW((void)csmp::Model::translate(c.deck, "d.csmp"));
    const auto m = csmp::Model::translate(c.deck, "d.csmp");
    EXPECT_FALSE(m.ok());
    bool found = false;
    for (const auto& msg : m.messages()) {
        EXPECT_EQ(msg.message.find("internal error"), std::string::npos) << msg.formatted;
        if (msg.severity == csmp::Severity::Error &&
            msg.message.find(c.message) != std::string::npos) {
            found = true;
            EXPECT_EQ(msg.line, c.line) << msg.formatted;
        }
    }
    EXPECT_TRUE(found) << m.messages_text();
    // A run of the failed translation is refused as a model error, not attempted.
    const auto r = m.run();
    EXPECT_EQ(r.exit_code, 65);
}

TEST_P(ArrayIntegratorPair, EveryCommandExits65) {
    const Case& c = GetParam();
    for (const char* command : {"check", "run", "sort"}) {
        const auto r = run_cli(command, c.deck);
        EXPECT_EQ(r.code, 65) << command << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << command << ": " << r.err;
        EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << command << ": " << r.err;
    }
}

INSTANTIATE_TEST_SUITE_P(Decks, ArrayIntegratorPair, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

// The fix drops only malformed cards: a well-formed array integrator still runs
// (C(k) = IC(k) + X(k)*TIME with IC=0, X=1: C(5) = 1 at TIME 1; RECT sums 8 steps of 0.125
// (DELT = PRDEL, else DELT is cut to PRDEL = FINTIM/100),
// exact in binary, so compared exactly).
TEST(ArrayIntegrator, SingleCardRuns) {
    const char* deck =
        "STORAGE IC(5), X(5)\nTABLE X(1-5)=5*1.0\n"
        "C = INTGRL(IC, X, 5)\nTIMER FINTIM=1, DELT=0.125, PRDEL=0.125\nMETHOD RECT\n"
        "PRINT C(5)\nEND\n";
    const auto m = csmp::Model::translate(deck, "d.csmp");
    ASSERT_TRUE(m.ok()) << m.messages_text();
    csmp::RunOptions o;
    o.columns = true;
    const auto r = m.run(o);
    ASSERT_EQ(r.exit_code, 0);
    ASSERT_EQ(r.runs.size(), 1u);
    const auto* c5 = r.runs[0].column("C(5)");
    ASSERT_NE(c5, nullptr);
    EXPECT_EQ(c5->back(), 1.0);
}

} // namespace
