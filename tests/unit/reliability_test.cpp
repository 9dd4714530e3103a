// Whatever the deck, csmp answers with a result or a clear diagnostic, in bounded time and
// memory (issue 12): each hostile input found by fuzzing or by hand, with its exit code and
// message. Budgets are lowered with the CLI's flags where the default would cost seconds.
#include "diag/limits.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

using csmp::test::run_cli;

const std::string kRun =
    "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT X\nEND\nSTOP\n";

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// ---- crashes ------------------------------------------------------------------------------

TEST(Reliability, AListStartingWithNTimesDIsAnErrorNotACrash) {
    auto r = run_cli("run", "PARAMETER K=(3*1.0)\n" + kRun);
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:1:14: error: a list may not start with n*d")) << r.err;
}

TEST(Reliability, NosortAfterTheFirstEndIsAnErrorNotUndefinedBehaviour) {
    auto r = run_cli("run", "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0\nEND\nNOSORT\n"
                            "      Y = 2.0\nEND\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:4:1: error: the model structure cannot change after the "
                           "first END card"))
        << r.err;
}

TEST(Reliability, ANonAsciiByteInANameIsNamedEscapedWithItsColumn) {
    auto r = run_cli("run", "PARAMETER \xC3\xA9=1.0\n" + kRun);
    EXPECT_EQ(r.code, 65);
    // The card is echoed with the bytes escaped (never half a UTF-8 character), the caret under
    // the first of them.
    EXPECT_TRUE(has(r.err, "d.csmp:1:11: error: byte \\xC3 is not a character of a CSMP card"))
        << r.err;
    EXPECT_TRUE(has(r.err, "\nPARAMETER \\xC3\\xA9=1.0\n          ^\n")) << r.err;
    for (unsigned char c : r.err)
        EXPECT_LT(c, 0x80) << r.err;
}

TEST(Reliability, AControlByteInAStatementIsAnError) {
    auto r = run_cli("run", "      Y = 1.0\x01+2.0\n" + kRun);
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:1:14: error: byte \\x01 is not a character")) << r.err;
}

TEST(Reliability, ANonAsciiByteInACommentIsOnlyAWarning) {
    auto r = run_cli("run --csv o.csv",
                     "* pedal input \xC2\xB1"
                     "20 lb\n" +
                         kRun,
                     {"o.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(has(r.err, "d.csmp:1:15: warning: byte \\xC2 is not a character")) << r.err;
    EXPECT_TRUE(has(r.files["o.csv"], "RUN,TIME,X\n1,0,1\n"));
}

// ---- hangs and blow-ups: the budgets -------------------------------------------------------

TEST(Reliability, AMacroCallingItselfTwiceStopsAtOnce) {
    auto r = run_cli("run", "MACRO Y=M(X)\n      A = M(X)\n      B = M(X)\n      Y = A + B\n"
                            "ENDMAC\n      Z = M(1.0)\n" +
                                kRun);
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:2:11: error: MACRO M is called inside its own expansion "
                           "(M -> M)"))
        << r.err;
}

TEST(Reliability, MacrosDoublingThirtyDeepSpendTheExpansionBudget) {
    std::string deck = "MACRO Y=M0(X)\n      Y = X\nENDMAC\n";
    for (int i = 1; i <= 30; ++i) {
        const std::string prev = "M" + std::to_string(i - 1);
        deck += "MACRO Y=M" + std::to_string(i) + "(X)\n      A = " + prev +
                "(X)\n      B = " + prev + "(X)\n      Y = A + B\nENDMAC\n";
    }
    auto r = run_cli("run", deck + "      Z = M30(1.0)\n" + kRun);
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "passes 25000 statements made by macro calls in this deck")) << r.err;
    // One error, not the consequences of a model cut short.
    EXPECT_TRUE(has(r.err, "csmp: 1 error;")) << r.err;
}

TEST(Reliability, AHugeArrayIsRefusedWithItsSize) {
    auto r = run_cli("run", "STORAGE K(2000000000)\n" + kRun);
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:1:9: error: array K has 2000000000 elements; csmp allows at "
                           "most 100000 in one array"))
        << r.err;
    auto many = run_cli("run", "STORAGE A(90000),B(90000),C(90000),D(90000),E(90000),F(90000)\n"
                               "STORAGE G(90000),H(90000),I(90000),J(90000),K(90000),L(90000)\n" +
                                   kRun);
    EXPECT_EQ(many.code, 65);
    EXPECT_TRUE(has(many.err, "the deck's arrays have more than 1000000 elements together "
                              "(array L passes the limit)"))
        << many.err;
}

const std::string kEndlessProcedure = "PROCEDURE Y=P(X)\n   10 Y = X\n      GO TO 10\nENDPRO\n"
                                      "      X = INTGRL(1.0, -Y)\nTIMER FINTIM=1.0, PRDEL=0.5\n"
                                      "PRINT X\nEND\nSTOP\n";

TEST(Reliability, AnEndlessGoToLoopInAProcedureSpendsTheLoopBudget) {
    auto r = run_cli("run --loop-budget 1000000 --csv o.csv", kEndlessProcedure, {"o.csv"});
    EXPECT_EQ(r.code, 70);
    EXPECT_TRUE(has(r.err, "d.csmp:1:1: error: run 1: at TIME=0, a loop in the procedural code "
                           "of Y ran past 1000000 instructions in one pass; it looks endless"))
        << r.err;
    EXPECT_TRUE(has(r.err, "--loop-budget N")) << r.err;
    EXPECT_EQ(r.files["o.csv"], "RUN,TIME,X\n"); // whole: the header, no half row
}

const std::string kEndlessFunction = "      Y = F(X)\n      X = INTGRL(1.0, -Y)\n"
                                     "TIMER FINTIM=1.0, PRDEL=0.5\nPRINT X\nEND\nSTOP\n"
                                     "      FUNCTION F(X)\n   10 F = X\n      GO TO 10\n"
                                     "      END\nENDJOB\n";

TEST(Reliability, AnEndlessLoopInAFortranFunctionEndsTheRunAndFn) {
    auto r = run_cli("run --loop-budget 1000000", kEndlessFunction);
    EXPECT_EQ(r.code, 70);
    EXPECT_TRUE(has(r.err, "d.csmp:1:7: error: run 1: at TIME=0, a loop in FUNCTION F (called "
                           "for Y) ran past 1000000 instructions in one pass"))
        << r.err;
    // `fn DECK NAME ARGS`: the deck's name comes before the function's.
    auto f =
        csmp::test::run_shell("\"$CSMP\" fn --loop-budget 1000000 d.csmp F 2.0", kEndlessFunction);
    EXPECT_EQ(f.code, 70);
    EXPECT_TRUE(has(f.err, "csmp: error: FUNCTION F ran past 1000000 instructions in loops"))
        << f.err;
}

TEST(Reliability, TheDefaultLoopBudgetIsFinite) {
    // Under the default budget the endless loop still ends (about 2.5 s here; far longer under
    // the sanitizers, so the budget is checked, not timed).
    csmp::diag::Limits limits;
    EXPECT_GT(limits.loop_instructions, 100'000'000);
    EXPECT_LT(limits.loop_instructions, 10'000'000'000);
}

TEST(Reliability, AJumpBackToTheFirstInstructionLoops) {
    // GO TO the first statement of a block used to leave the block (a 32-bit pc wrapped): the
    // loop below ran once and N was 1.
    auto r = run_cli("run --csv o.csv",
                     "FIXED N\nPROCEDURE N=COUNT(X)\n   10 N = N + 1\n"
                     "      IF (N .LT. 5) GO TO 10\nENDPRO\n      X = INTGRL(0.0, 1.0)\n"
                     "TIMER FINTIM=1.0, PRDEL=1.0\nMETHOD RECT\nPRINT N\nEND\nSTOP\n",
                     {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    // N counts to 5 in the first pass and then adds one a pass (6 at the KEEP=1 pass at 0).
    EXPECT_TRUE(has(r.files["o.csv"], "RUN,TIME,N\n1,0,6\n")) << r.files["o.csv"];
}

// ---- silent wrong results -----------------------------------------------------------------

TEST(Reliability, AStepCountPastTheLimitIsRefusedWithTheNumber) {
    auto r = run_cli("run", "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5, "
                            "DELT=1.0E-300\nMETHOD RKSFX\nPRINT X\nEND\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:5:1: error: the run would take 1e+300 steps (FINTIM/DELT = "
                           "1/1e-300); csmp allows at most 1e+09 per run (run 1)"))
        << r.err;
    auto rows = run_cli("run", "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0E20, PRDEL=1.0\n"
                               "PRINT X\nEND\nSTOP\n");
    EXPECT_EQ(rows.code, 65);
    EXPECT_TRUE(has(rows.err, "the run would make 1e+20 output rows")) << rows.err;
    // The limit is a flag.
    auto lower = run_cli("run --max-steps 10", "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, "
                                               "PRDEL=0.5, DELT=0.01\nMETHOD RECT\nEND\nSTOP\n");
    EXPECT_EQ(lower.code, 65);
    EXPECT_TRUE(has(lower.err, "the run would take 100 steps")) << lower.err;
}

TEST(Reliability, SetValuesMustBeFinite) {
    for (const char* bad : {"FINTIM=nan", "FINTIM=inf", "DELT=nan", "FINTIM=-inf"}) {
        auto r = run_cli(std::string("run --set ") + bad, kRun);
        EXPECT_EQ(r.code, 64) << bad;
        EXPECT_TRUE(has(r.err, "--set wants NAME=VALUE with a finite number, not '" +
                                   std::string(bad) + "'"))
            << r.err;
    }
}

TEST(Reliability, ANumberBeyondDoubleIsNamedOutOfRange) {
    auto r = run_cli("run", "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0E400, PRDEL=0.5\nEND\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "d.csmp:2:14: error: number out of range: 1.0E400 is beyond the "
                           "largest REAL"))
        << r.err;
    auto e = run_cli("run", "      Y = 2.0D999*X\n" + kRun);
    EXPECT_EQ(e.code, 65);
    EXPECT_TRUE(has(e.err, "d.csmp:1:11: error: number out of range: 2.0D999")) << e.err;
}

// ---- messages -----------------------------------------------------------------------------

TEST(Reliability, ADirectoryAsDeckOrIncludeIsNamed) {
    auto dir = csmp::test::run_shell("mkdir sub && \"$CSMP\" run sub", kRun);
    EXPECT_EQ(dir.code, 74);
    EXPECT_TRUE(has(dir.err, "csmp: error: cannot read deck 'sub': it is a directory")) << dir.err;
    auto inc = csmp::test::run_shell("mkdir sub && \"$CSMP\" run d.csmp", "INCLUDE sub\n" + kRun);
    EXPECT_EQ(inc.code, 65);
    EXPECT_TRUE(has(inc.err, "d.csmp:1:1: error: cannot read INCLUDE file 'sub': it is a "
                             "directory"))
        << inc.err;
}

TEST(Reliability, LoadNamesWhatIsWrongWithAFileThatExists) {
    auto r = csmp::test::run_shell("echo 'not a library' > notlib.so && \"$CSMP\" run --load "
                                   "notlib.so d.csmp",
                                   kRun);
    EXPECT_EQ(r.code, 74);
    EXPECT_TRUE(has(r.err, "cannot load module 'notlib.so'")) << r.err;
    EXPECT_FALSE(has(r.err, "No such file")) << r.err;
    // A bare name is the file in this folder, as for every other file argument.
    auto ok = csmp::test::run_shell("cp '" CSMP_EXAMPLE_MODULE "' ex.so && \"$CSMP\" check "
                                    "--load ex.so d.csmp",
                                    kRun);
    EXPECT_EQ(ok.code, 0) << ok.err;
}

int lines(const std::string& s) {
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Reliability, ALongAlgebraicLoopIsSummarised) {
    std::string deck = "      X1 = X10000 + 1.0\n";
    for (int k = 2; k <= 10000; ++k)
        deck += "      X" + std::to_string(k) + " = X" + std::to_string(k - 1) + " + 1.0\n";
    auto r = run_cli("check", deck + "TIMER FINTIM=1.0\nEND\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "algebraic loop in DYNAMIC")) << r.err.substr(0, 2000);
    EXPECT_TRUE(has(r.err, "and 9990 more")) << r.err.substr(0, 2000);
    EXPECT_LT(lines(r.err), 100) << r.err.substr(0, 2000);
}

TEST(Reliability, ManyBadCardsAreCountedPastTheLimit) {
    std::string deck;
    for (int k = 0; k < 10000; ++k)
        deck += "      Y" + std::to_string(k) + " = (1.0\n";
    auto r = run_cli("check", deck + "TIMER FINTIM=1.0\nEND\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_TRUE(has(r.err, "... and 9,800 more diagnostics not shown\n")) << r.err.substr(0, 300);
    EXPECT_TRUE(has(r.err, "csmp: 10000 errors;")) << r.err.substr(r.err.size() - 300);
    EXPECT_LT(lines(r.err), 700);
}

} // namespace
