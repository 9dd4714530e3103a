// CONTINUE (docs/language.md 5.8): a CONTINUE card in END's place makes a run that goes on from
// the final state of the run before it (TIME, integrators, memory blocks) with the data cards
// before it, without INITIAL; FINTIM is its absolute end time. The closed form across the
// boundary: X' = -K X, X(0) = 1, K = 1 to TIME 1, then K = 2 to TIME 2, so
//   X(t) = exp(-t) for t <= 1,  X(t) = exp(-1) exp(-2 (t - 1)) after,  X(2) = exp(-3).
#include "test_support.hpp"

#include "api/csmp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using csmp::test::read_numeric_csv;
using csmp::test::run_cli;

std::string decay(const std::string& method, const std::string& bounds = "") {
    return "PARAMETER K=1.0\n"
           "      X = INTGRL(1.0, -K*X)\n"
           "TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.01\n"
           "METHOD " +
           method + "\n" + bounds +
           "PRINT X\n"
           "END\n"
           "PARAMETER K=2.0\n"
           "TIMER FINTIM=2.0\n"
           "CONTINUE\n"
           "STOP\n";
}

// X at every row of the CSV RUN,TIME,X against the closed form, within `tol` relative.
void expect_closed_form(const std::string& csv, double tol) {
    const auto rows = read_numeric_csv(csv).rows;
    ASSERT_EQ(rows.size(), 10U); // 5 rows a run: TIME 0..1 and 1..2 by 0.25
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double run = rows[i][0], t = rows[i][1], x = rows[i][2];
        EXPECT_EQ(run, i < 5 ? 1.0 : 2.0);
        // Run 2's rows start where run 1 ended: TIME 1, 1.25, ..., 2.
        EXPECT_NEAR(t, i < 5 ? 0.25 * i : 1.0 + 0.25 * (i - 5), 1e-15);
        const double expect = t <= 1.0 ? std::exp(-t) : std::exp(-1.0) * std::exp(-2.0 * (t - 1));
        EXPECT_NEAR(x, expect, tol * expect) << "TIME " << t;
    }
    EXPECT_EQ(rows[5][2], rows[4][2]); // the same state, not restarted from INCON
}

TEST(Continue, DecayUnderRksfxMeetsTheClosedFormToRk4Error) {
    const auto r = run_cli("run --csv o.csv", decay("RKSFX"), {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    // RK4's local error on X' = -K X is (K h)^5/120 X a step: 100 steps of h = 0.01 at K = 1
    // and at K = 2 give 100 (0.01^5 + 0.02^5)/120 = 2.8e-9 relative at TIME 2; 1e-8 allows
    // for that bound being an estimate (met: 2.8e-9).
    expect_closed_form(r.files.at("o.csv"), 1e-8);
}

TEST(Continue, DecayUnderRksAndStiffMeetsTheClosedForm) {
    // Bounds of 1e-8 relative, 1e-10 absolute per step; over a few hundred steps the global
    // error stays below 1e-6 relative (met: RKS 1.6e-7, STIFF 1e-9).
    for (const char* m : {"RKS", "STIFF"}) {
        const auto r =
            run_cli("run --csv o.csv", decay(m, "RELERR X=1.0E-8\nABSERR X=1.0E-10\n"), {"o.csv"});
        ASSERT_EQ(r.code, 0) << m << ": " << r.err;
        SCOPED_TRACE(m);
        expect_closed_form(r.files.at("o.csv"), 1e-6);
    }
}

TEST(Continue, TheListingShowsTheContinuedRunFromItsStartTime) {
    const auto r = run_cli("run", decay("RKSFX"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("START TIME = 1.0000\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  RUN 2   CONTINUE, K = 2.0000, FINTIM = 2.0000"), std::string::npos)
        << r.out;
}

// INITIAL is not run again: A = K from INITIAL keeps run 1's K = 1, so X(2) = exp(-2).
TEST(Continue, InitialIsNotRunAgain) {
    const auto r = run_cli("run --csv o.csv",
                           "INITIAL\n"
                           "      A = K\n"
                           "DYNAMIC\n"
                           "PARAMETER K=1.0\n"
                           "      X = INTGRL(1.0, -A*X)\n"
                           "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.01\n"
                           "METHOD RKSFX\n"
                           "PRINT X, A, K\n"
                           "END\n"
                           "PARAMETER K=2.0\n"
                           "TIMER FINTIM=2.0\n"
                           "CONTINUE\n"
                           "STOP\n",
                           {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = read_numeric_csv(r.files.at("o.csv")).rows;
    ASSERT_EQ(rows.size(), 6U);
    EXPECT_EQ(rows.back()[3], 1.0); // A
    EXPECT_EQ(rows.back()[4], 2.0); // K
    // RK4 at h = 0.01, K = 1 over TIME 2: 200 * 0.01^5/120 = 1.7e-10 relative; 1e-9.
    EXPECT_NEAR(rows.back()[2], std::exp(-2.0), 1e-9 * std::exp(-2.0));
}

// A sampled signal keeps its phase: IMPULS(0, 0.5) fires at 0, 0.5, 1, 1.5, 2, each instant
// once (TIME 1 is the last point of run 1 and the first of run 2: counted once); ZHOLD holds
// the TIME of the last impulse; the integrator of 1 goes on (X = TIME).
const std::string kSampled = "      P = IMPULS(0.0, 0.5)\n"
                             "      H = ZHOLD(P, TIME)\n"
                             "      X = INTGRL(0.0, 1.0)\n"
                             "NOSORT\n"
                             "      IF (P .GT. 0.5) N = N + 1.0\n"
                             "SORT\n"
                             "TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.01\n"
                             "METHOD RKSFX\n"
                             "PRINT H, N, X\n"
                             "END\n"
                             "TIMER FINTIM=2.0\n"
                             "CONTINUE\n"
                             "STOP\n";

TEST(Continue, ZholdAndImpulsKeepTheirPhaseAcrossTheBoundary) {
    const auto r = run_cli("run --csv o.csv", kSampled, {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = read_numeric_csv(r.files.at("o.csv")).rows;
    ASSERT_EQ(rows.size(), 10U);
    for (const auto& row : rows) {
        const double t = row[1];
        const double last_impulse = std::floor(t / 0.5 + 1e-9) * 0.5;
        EXPECT_NEAR(row[2], last_impulse, 1e-12) << "H at TIME " << t;
        EXPECT_EQ(row[3], last_impulse / 0.5 + 1.0) << "N at TIME " << t;
        EXPECT_NEAR(row[4], t, 1e-13) << "X at TIME " << t; // sums of 0.01: a few ulps
    }
}

TEST(Continue, CompileModeIsTheSame) {
    for (const std::string& deck : {decay("RKSFX"), kSampled}) {
        const auto a = run_cli("run --csv o.csv", deck, {"o.csv"});
        const auto b = run_cli("run --compile --csv o.csv", deck, {"o.csv"});
        ASSERT_EQ(a.code, 0) << a.err;
        ASSERT_EQ(b.code, 0) << b.err;
        EXPECT_EQ(a.files.at("o.csv"), b.files.at("o.csv"));
    }
}

TEST(Continue, ApiResultHoldsTheContinuedRun) {
    const auto model = csmp::Model::translate(decay("RKSFX"), "d.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    const auto result = model.run();
    ASSERT_EQ(result.status, csmp::RunStatus::Ok);
    ASSERT_EQ(result.runs.size(), 2U);
    EXPECT_EQ(result.runs[1].family.rfind("CONTINUE", 0), 0U) << result.runs[1].family;
}

TEST(Continue, AMultiValuedParameterUsesItsLastValueAndSaysSo) {
    const auto r = run_cli("run --csv o.csv",
                           "PARAMETER K=1.0\n"
                           "      X = INTGRL(1.0, -K*X)\n"
                           "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.01\n"
                           "METHOD RKSFX\n"
                           "PRINT X, K\n"
                           "END\n"
                           "PARAMETER K=(3.0, 2.0)\n"
                           "TIMER FINTIM=2.0\n"
                           "CONTINUE\n"
                           "STOP\n",
                           {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("d.csmp:7:11: warning: CONTINUE makes one run: K takes the last of its 2 "
                         "values (ONLY LAST VALUE OF FAMILY USED FOR CONTIN RUN)"),
              std::string::npos)
        << r.err;
    const auto rows = read_numeric_csv(r.files.at("o.csv")).rows;
    ASSERT_EQ(rows.size(), 6U); // one continued run, not two
    EXPECT_EQ(rows.back()[3], 2.0);
    EXPECT_NEAR(rows.back()[2], std::exp(-3.0), 1e-8 * std::exp(-3.0)); // as in the RKSFX test
}

TEST(Continue, CallRerunInAContinuedRunIsIgnoredWithCsmpsMessage) {
    const auto r = run_cli("run --csv o.csv",
                           "      X = INTGRL(1.0, -X)\n"
                           "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.01\n"
                           "METHOD RKSFX\n"
                           "PRINT X\n"
                           "TERMINAL\n"
                           "      IF (TIME .GT. 1.5) CALL RERUN\n"
                           "END\n"
                           "TIMER FINTIM=2.0\n"
                           "CONTINUE\n"
                           "STOP\n",
                           {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("run 2: CALL RERUN is ignored in a run that CONTINUE started (RERUN FROM "
                         "TERMIN CANCELED FOR CONTIN RUN)"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(read_numeric_csv(r.files.at("o.csv")).rows.size(), 6U); // no third run
}

TEST(Continue, RefusesWhatItCannotContinue) {
    const std::string model = "      X = INTGRL(1.0, -X)\nPRINT X\n";
    // No run before it.
    auto r = run_cli("check", model + "TIMER FINTIM=1.0\nCONTINUE\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("d.csmp:4:1: error: CONTINUE takes the place of an END card after the "
                         "first run"),
              std::string::npos)
        << r.err;
    // FINTIM not after the end of the run before.
    r = run_cli("check", model + "TIMER FINTIM=1.0\nEND\nTIMER FINTIM=1.0\nCONTINUE\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("d.csmp:6:1: error: CONTINUE: FINTIM=1 is not after the end of the run "
                         "it continues (FINTIM=1)"),
              std::string::npos)
        << r.err;
    // A fixed step that does not land on the start TIME 0.9.
    r = run_cli("check", model + "METHOD RKSFX\nTIMER FINTIM=0.9, PRDEL=0.3, DELT=0.1\nEND\n"
                                 "TIMER FINTIM=2.0, PRDEL=0.25, DELT=0.25\nCONTINUE\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("d.csmp:7:1: error: CONTINUE: the run before ends at TIME=0.9, which is "
                         "not a step of DELT=0.25"),
              std::string::npos)
        << r.err;
}

} // namespace
