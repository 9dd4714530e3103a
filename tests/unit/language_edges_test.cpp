// The language's edges that historical decks meet (issue 14): FORTRAN output in procedural
// model code, unknown words on output-control cards, bare RELERR/ABSERR and the bounds of
// blocks with internal states, FINISH at the end of the step or located within DELMIN, and
// grid times that read as the decimals the deck wrote.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using csmp::test::read_numeric_csv;
using csmp::test::run_cli;

// ---- FORTRAN statements in TERMINAL, PROCEDURE and NOSORT ---------------------------------

TEST(FortranInModel, WriteAndFormatInTerminalWithLabelsIfGotoAndDo) {
    const std::string deck = "TITLE WRITE IN TERMINAL\n"
                             "PARAMETER K=2.0\n"
                             "X = INTGRL(1.0, -K*X)\n"
                             "PERIOD = 1.0/K\n"
                             "TERMINAL\n"
                             "      IF (X .GT. 0.5) GO TO 10\n"
                             "      WRITE (6,100) TIME, PERIOD\n"
                             "  100 FORMAT (1H ,'TIME=',F8.3,' PERIOD=',E12.4)\n"
                             "   10 CONTINUE\n"
                             "      DO 20 I=1,3\n"
                             "      Y = Y + I\n"
                             "   20 CONTINUE\n"
                             "      WRITE (6,101) Y\n"
                             "  101 FORMAT (' Y=', F6.1)\n"
                             "TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5\n"
                             "PRINT X\n"
                             "END\n"
                             "STOP\n";
    auto r = run_cli("run", deck);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // TERMINAL runs once, after the table: X(1) = exp(-2) < 0.5, so the first WRITE is reached.
    // The first character of a record is FORTRAN's carriage control: ' ' (1H ) prints nothing.
    const auto at = r.out.find("TIME=   1.000 PERIOD=  0.5000E+00\nY=   6.0\n");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_GT(at, r.out.find("1.00000")); // after the table's last row
}

TEST(FortranInModel, WriteAndFormatInProcedureAndNosort) {
    const std::string deck = "X = INTGRL(0.0, 1.0)\n"
                             "PROCEDURE Z=CHK(X)\n"
                             "      Z = 2.0*X\n"
                             "      IF (KEEP .NE. 1) GO TO 5\n"
                             "      WRITE (6,200) TIME, Z\n"
                             "  200 FORMAT (' P ', F5.2, F6.2)\n"
                             "    5 CONTINUE\n"
                             "ENDPRO\n"
                             "NOSORT\n"
                             "      IF (KEEP .NE. 1) GO TO 7\n"
                             "      WRITE (6,300) Z\n"
                             "  300 FORMAT (' N ', F6.2)\n"
                             "    7 CONTINUE\n"
                             "SORT\n"
                             "TIMER FINTIM=0.2, DELT=0.1, PRDEL=0.2\n"
                             "METHOD RECT\n"
                             "PRINT Z\n"
                             "END\n"
                             "STOP\n";
    auto r = run_cli("run", deck);
    ASSERT_EQ(r.code, 0) << r.err;
    // One line from each block in every KEEP=1 pass (TIME 0, 0.1, 0.2), the PROCEDURE first
    // because the NOSORT section reads Z.
    for (const char* line :
         {"P  0.00  0.00\nN   0.00\n", "P  0.10  0.20\nN   0.20\n", "P  0.20  0.40\nN   0.40\n"})
        EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
}

TEST(FortranInModel, AWriteWithoutItsFormatIsAnError) {
    auto r = run_cli("check", "X = INTGRL(0.0, 1.0)\nTERMINAL\n      WRITE (6,100) X\n"
                              "TIMER FINTIM=1.0\nEND\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("no FORMAT statement 100"), std::string::npos) << r.err;
}

// ---- output-control cards with words csmp does not know -----------------------------------

TEST(OutputCards, UnknownPageWordsAreWarningsAndTheRestTakesEffect) {
    const std::string deck = "C = INTGRL(0.0, 1.0)\nCIN = SIN(C)\n"
                             "TIMER FINTIM=1.0, PRDEL=0.5, OUTDEL=0.1\nOUTPUT CIN, C\n"
                             "PAGE XYPLOT,C,CIN\nEND\nSTOP\n";
    auto r = run_cli("run", deck);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("d.csmp:5:13: warning: PAGE option 'C' is not known to csmp and is "
                         "ignored"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("d.csmp:5:15: warning: PAGE option 'CIN' is not known"), std::string::npos)
        << r.err;
    // XYPLOT still took effect: CIN, the first variable, is the abscissa.
    EXPECT_NE(r.out.find("'+'=C VERSUS CIN"), std::string::npos) << r.out;
}

TEST(OutputCards, AWrongDataCardStaysAnError) {
    auto r = run_cli("check", "X = INTGRL(0.0, 1.0)\nPARAMETER K=ABC\nTIMER FINTIM=1.0\nEND\n");
    EXPECT_EQ(r.code, 65) << r.err;
}

// ---- RELERR / ABSERR ----------------------------------------------------------------------

std::string bounded(const std::string& cards) {
    return "X = INTGRL(1.0, -X)\nY = INTGRL(0.0, X)\nZ = LEDLAG(0.2, 1.0, X)\n" + cards +
           "TIMER FINTIM=2.0, PRDEL=0.5\nMETHOD RKS\nPRINT X, Y, Z\nEND\nSTOP\n";
}

long steps_of(const std::string& err) {
    const auto at = err.find(" steps");
    if (at == std::string::npos) return -1;
    auto b = err.rfind(' ', at - 1);
    return std::stol(err.substr(b + 1, at - b - 1));
}

TEST(ErrorBounds, ABareValueBoundsEveryIntegrator) {
    auto loose = run_cli("run --stats --csv o.csv", bounded(""), {"o.csv"});
    auto bare =
        run_cli("run --stats --csv o.csv", bounded("RELERR 1.0E-9\nABSERR 1.0E-9\n"), {"o.csv"});
    auto named = run_cli("run --stats --csv o.csv",
                         bounded("RELERR X=1.0E-9, Y=1.0E-9, Z=1.0E-9\n"
                                 "ABSERR X=1.0E-9, Y=1.0E-9, Z=1.0E-9\n"),
                         {"o.csv"});
    ASSERT_EQ(bare.code, 0) << bare.err;
    ASSERT_EQ(named.code, 0) << named.err;
    EXPECT_GT(steps_of(bare.err), steps_of(loose.err)) << bare.err << loose.err;
    // The bare value is the same as naming every block: the same steps, the same numbers.
    EXPECT_EQ(steps_of(bare.err), steps_of(named.err));
    EXPECT_EQ(bare.files["o.csv"], named.files["o.csv"]);
    // X = exp(-t) at t = 2 within the tight bound (the table rounds to 5 digits; the CSV not).
    const auto csv = read_numeric_csv(bare.files["o.csv"]);
    EXPECT_NEAR(csv.rows.back()[2], std::exp(-2.0), 1e-8);
}

TEST(ErrorBounds, ANamedBoundWinsOverTheBareOne) {
    auto both = run_cli("run --stats", bounded("RELERR 1.0E-9, X=1.0E-3\n"));
    auto only = run_cli("run --stats", bounded("RELERR 1.0E-9\n"));
    ASSERT_EQ(both.code, 0) << both.err;
    EXPECT_LE(steps_of(both.err), steps_of(only.err));
}

TEST(ErrorBounds, NamingABlockWithInternalStatesBoundsThem) {
    // LEDLAG's output is not a state; its internal state is bounded through its name.
    auto loose = run_cli("run --stats", bounded("RELERR X=1.0E-2, Y=1.0E-2, Z=1.0E-2\n"));
    auto tight_z = run_cli("run --stats", bounded("RELERR X=1.0E-2, Y=1.0E-2, Z=1.0E-10\n"
                                                  "ABSERR Z=1.0E-10\n"));
    ASSERT_EQ(tight_z.code, 0) << tight_z.err;
    EXPECT_GT(steps_of(tight_z.err), steps_of(loose.err));
    const std::string cmpxpl = "X = CMPXPL(0.0, 0.0, 0.3, 2.0, 1.0)\nRELERR X=1.0E-8\n"
                               "TIMER FINTIM=1.0\nPRINT X\nEND\nSTOP\n";
    EXPECT_EQ(run_cli("check", cmpxpl).code, 0) << run_cli("check", cmpxpl).err;
}

TEST(ErrorBounds, NamingAVariableWithoutStatesIsAnError) {
    auto r = run_cli("check", "X = INTGRL(1.0, -X)\nH = ZHOLD(1.0, X)\nRELERR H=1.0E-6\n"
                              "TIMER FINTIM=1.0\nEND\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("H is not the output of an integrator or of a block with integrator "
                         "states"),
              std::string::npos)
        << r.err;
}

// ---- FINISH -------------------------------------------------------------------------------

// X = TIME exactly under every method; FINISH X=0.3141592 is crossed inside the step ending
// at 0.4 (DELT 0.1).
std::string ramp(const std::string& method) {
    return "X = INTGRL(0.0, 1.0)\nFINISH X=0.3141592\n"
           "TIMER FINTIM=1.0, DELT=0.1, PRDEL=0.1, DELMIN=1.0E-6\nMETHOD " +
           method + "\nPRINT X\nEND\nSTOP\n";
}

TEST(Finish, StopsAtTheEndOfTheStepAsCsmpDid) {
    for (const char* m : {"RKSFX", "RECT", "TRAPZ", "SIMP", "ADAMS", "MILNE", "RKS"}) {
        auto r = run_cli("run --csv o.csv", ramp(m), {"o.csv"});
        ASSERT_EQ(r.code, 0) << m << r.err;
        const auto csv = read_numeric_csv(r.files["o.csv"]);
        EXPECT_DOUBLE_EQ(csv.rows.back()[1], 0.4) << m; // the step's end, a print time
    }
}

TEST(Finish, LocateFinishFindsTheCrossingWithinDelminForEveryMethod) {
    for (const char* m : {"RKSFX", "RECT", "TRAPZ", "SIMP", "ADAMS", "MILNE", "RKS", "STIFF"}) {
        auto r = run_cli("run --locate-finish --csv o.csv", ramp(m), {"o.csv"});
        ASSERT_EQ(r.code, 0) << m << r.err;
        const auto csv = read_numeric_csv(r.files["o.csv"]);
        const double t = csv.rows.back()[1];
        // STIFF locates by CVODE's root finding (its own tolerance, far below DELMIN here).
        EXPECT_NEAR(t, 0.3141592, 1.0e-6) << m;
        EXPECT_GE(csv.rows.back()[2], 0.3141592 - 1e-9) << m; // the condition holds there
        if (std::string(m) != "STIFF") {
            EXPECT_NE(r.err.find("run 1: the FINISH crossing is at TIME=0.314159"),
                      std::string::npos)
                << m << r.err;
        }
    }
}

// ---- grid times ---------------------------------------------------------------------------

TEST(GridTimes, PrintTimesAreTheDecimalsTheDeckWrote) {
    for (const char* prdel : {"0.1", "0.05", "0.0125"}) {
        const std::string deck = std::string("X = INTGRL(0.0, 1.0)\nT = TIME\n"
                                             "TIMER FINTIM=0.3, DELT=0.0125, PRDEL=") +
                                 prdel + "\nMETHOD RKSFX\nPRINT T\nEND\nSTOP\n";
        auto r = run_cli("run --csv o.csv", deck, {"o.csv"});
        ASSERT_EQ(r.code, 0) << r.err;
        const auto rows = csmp::test::read_csv(r.files["o.csv"]);
        const double step = std::stod(prdel);
        const long n = std::lround(0.3 / step);
        ASSERT_EQ(rows.size(), static_cast<std::size_t>(n + 2)) << r.files["o.csv"];
        for (long k = 0; k <= n; ++k) {
            // The double nearest k*step: k*digits / 10^places, rounded once.
            const std::string p(prdel);
            const int places = static_cast<int>(p.size() - p.find('.') - 1);
            const double want = static_cast<double>(k * std::stol(p.substr(p.find('.') + 1))) /
                                std::pow(10.0, places);
            const auto& row = rows[static_cast<std::size_t>(k + 1)];
            EXPECT_EQ(std::stod(row[1]), want) << prdel << " row " << k;
            EXPECT_EQ(row[1], row[2]) << "the model's TIME at the row"; // T = TIME
            EXPECT_LE(row[1].size(), 6u) << row[1];                     // 0.15, not 0.1500..02
        }
    }
}

TEST(GridTimes, OutdelCutToAThirdOfPrdelGivesTheNearestThirds) {
    const std::string deck = "X = INTGRL(0.0, 1.0)\nT = TIME\nTIMER FINTIM=2.0, PRDEL=1.0, "
                             "OUTDEL=0.3\nMETHOD RKS\nPRINT T\nPREPAR T\nEND\nSTOP\n";
    auto r = run_cli("run", deck, {"d.prepar.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = csmp::test::read_csv(r.files["d.prepar.csv"]);
    ASSERT_EQ(rows.size(), 8u) << r.files["d.prepar.csv"]; // header, 0, 1/3, ..., 2
    for (long k = 0; k <= 6; ++k) {
        const auto& row = rows[static_cast<std::size_t>(k + 1)];
        EXPECT_EQ(std::stod(row[1]), static_cast<double>(k) / 3.0) << k;
        EXPECT_EQ(row[1], row[2]) << k; // the model saw the same TIME
    }
}

TEST(GridTimes, FintimIsTheLastTickAsWritten) {
    auto r = run_cli("run --csv o.csv",
                     "X = INTGRL(0.0, 1.0)\nTIMER FINTIM=0.15, PRDEL=0.05\nPRINT X\nEND\nSTOP\n",
                     {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = csmp::test::read_csv(r.files["o.csv"]);
    EXPECT_EQ(rows.back()[1], "0.15");
}

// ---- diagnostics users met ----------------------------------------------------------------

TEST(Diagnostics, FortranOutsideProceduralCodeSaysWhereItBelongs) {
    auto r = run_cli("check", "X = INTGRL(0.0, 1.0)\nIF (X .GT. 1.0) Y = 2.0\n      GO TO 10\n"
                              "CALL FOO(X)\nTIMER FINTIM=1.0\nEND\n");
    EXPECT_EQ(r.code, 65);
    for (const char* m : {"d.csmp:2:1: error: IF is a FORTRAN statement: it belongs in "
                          "procedural code, between NOSORT and SORT, in a PROCEDURE",
                          "d.csmp:3:7: error: GO TO is a FORTRAN statement",
                          "d.csmp:4:1: error: CALL is a FORTRAN statement"})
        EXPECT_NE(r.err.find(m), std::string::npos) << m << "\n" << r.err;
}

TEST(Diagnostics, AFinishConditionMetAtTimeZeroGetsANote) {
    auto r =
        run_cli("run --csv o.csv",
                "X = INTGRL(0.0, 1.0)\nFINISH X=0.0\nTIMER FINTIM=1.0\nPRINT X\nEND\n", {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("note: FINISH X=0 is met already at TIME 0 (X = 0): the run ends there\n"),
              std::string::npos)
        << r.err;
    // Once, not again after the run.
    EXPECT_EQ(r.err.find("FINISH X=0"), r.err.rfind("FINISH X=0"));
    EXPECT_EQ(r.files["o.csv"], "RUN,TIME,X\n1,0,0\n");
}

TEST(Diagnostics, ANonNumericDataValueNamesItsParameter) {
    auto r =
        run_cli("check", "X = INTGRL(0.0, -K*X)\nPARAMETER A=1.0, K=ABC\nTIMER FINTIM=1.0\nEND\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("d.csmp:2:20: error: PARAMETER: the value of K must be a number, not "
                         "'ABC'\nPARAMETER A=1.0, K=ABC\n                   ^"),
              std::string::npos)
        << r.err;
}

TEST(Diagnostics, AnAlgebraicLoopNamesTheRemedies) {
    auto r = run_cli("check", "A = B + 1.0\nB = A*2.0\nX = INTGRL(0.0, A)\nTIMER FINTIM=1.0\n"
                              "END\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("note: to break the loop: solve it with IMPL"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("a memory block (ZHOLD, DELAY)"), std::string::npos);
    EXPECT_NE(r.err.find("NOSORT ... SORT"), std::string::npos);
}

TEST(Diagnostics, TwoHoldsReadingEachOtherWarnThatTheOrderDecides) {
    const std::string both = "P = IMPULS(0.0, 0.1)\nA = ZHOLD(P, B + 1.0)\nC = 2.0*A\n"
                             "B = ZHOLD(P, C)\nTIMER FINTIM=1.0\nPRINT A, B\nEND\n";
    auto r = run_cli("check", both);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("d.csmp:4:1: warning: ZHOLD A and ZHOLD B read each other's output: A, "
                         "computed first, passes its new value to B within the same pass"),
              std::string::npos)
        << r.err;
    // One way only: no warning.
    auto one = run_cli("check", "P = IMPULS(0.0, 0.1)\nX = INTGRL(0.0, 1.0)\nA = ZHOLD(P, X)\n"
                                "B = ZHOLD(P, A)\nTIMER FINTIM=1.0\nPRINT A, B\nEND\n");
    EXPECT_EQ(one.err.find("read each other's output"), std::string::npos) << one.err;
}

TEST(OutputCards, AnArrayRangeInOutputPlotsEveryElement) {
    auto r = run_cli("run", "STORAGE C(3)\nC = INTGRL(IC, CD, 3)\nTABLE IC(1-3)=1.0\n"
                            "CD(1) = -C(1)\nCD(2) = -2.0*C(2)\nCD(3) = -3.0*C(3)\n"
                            "TIMER FINTIM=1.0, PRDEL=0.5, OUTDEL=0.1\nOUTPUT C(1-3)\nEND\n");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* n : {"C(1)", "C(2)", "C(3)"})
        EXPECT_NE(r.out.find(n), std::string::npos) << n;
}

} // namespace
