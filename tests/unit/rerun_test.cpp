// CALL RERUN (docs/language.md 5.7): TERMINAL asks for another run, which starts again at TIME 0
// with the PARAMETER, CONSTANT and INCON values TERMINAL left. The test is a shooting problem
// with a closed-form answer: Y' = -K*Y, Y(0) = 1, and K found by the secant method in TERMINAL
// so that Y(1) = 0.5, that is K = ln 2.
#include "test_support.hpp"

#include "api/csmp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {

using csmp::test::run_cli;

// Run 1 tries K = 0.5, run 2 K = 1; every later run the secant step through the two before.
const std::string kShooting = "TITLE SHOOTING\n"
                              "PARAMETER K=0.5, KOLD=0.0, FOLD=0.0, ITER=0.0\n"
                              "      Y = INTGRL(1.0, -K*Y)\n"
                              "TIMER DELT=0.01, FINTIM=1.0, PRDEL=0.5\n"
                              "METHOD RKSFX\n"
                              "PRINT Y, K\n"
                              "TERMINAL\n"
                              "      F = Y - 0.5\n"
                              "      IF (ITER .GT. 0.5) GO TO 10\n"
                              "      KOLD = K\n"
                              "      FOLD = F\n"
                              "      K = 1.0\n"
                              "      ITER = 1.0\n"
                              "      CALL RERUN\n"
                              "      GO TO 20\n"
                              "   10 IF (ABS(F) .LT. 1.0E-12) GO TO 20\n"
                              "      KNEW = K - F*(K - KOLD)/(F - FOLD)\n"
                              "      KOLD = K\n"
                              "      FOLD = F\n"
                              "      K = KNEW\n"
                              "      ITER = ITER + 1.0\n"
                              "      CALL RERUN\n"
                              "   20 CONTINUE\n"
                              "END\n"
                              "STOP\n";

// Each run's K and Y(1) (its last row), from the CSV RUN,TIME,Y,K.
struct Trial {
    double k = 0, y1 = 0;
};
std::vector<Trial> trials(const std::string& csv) {
    std::map<int, Trial> by_run;
    for (const auto& row : csmp::test::read_numeric_csv(csv).rows)
        by_run[static_cast<int>(row[0])] = {row[3], row[2]};
    std::vector<Trial> out;
    for (const auto& [run, t] : by_run)
        out.push_back(t);
    return out;
}

TEST(Rerun, SecantShootingInTerminalFindsLn2) {
    const auto r = run_cli("run --csv o.csv", kShooting, {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto t = trials(r.files.at("o.csv"));
    ASSERT_GE(t.size(), 4U);
    ASSERT_LE(t.size(), 12U); // the secant method converges superlinearly from 0.5 and 1
    EXPECT_EQ(t[0].k, 0.5);
    EXPECT_EQ(t[1].k, 1.0);
    // Each rerun's K is the secant step through the two runs before it, computed here
    // independently from the CSV (same formula; 1e-12 relative allows for the last bits).
    for (std::size_t n = 2; n < t.size(); ++n) {
        const double f1 = t[n - 1].y1 - 0.5, f0 = t[n - 2].y1 - 0.5;
        const double expect = t[n - 1].k - f1 * (t[n - 1].k - t[n - 2].k) / (f1 - f0);
        EXPECT_NEAR(t[n].k, expect, 1e-12 * expect) << "run " << n + 1;
    }
    // The last run meets TERMINAL's test; its K is ln 2 to the error of RK4 at DELT = 0.01:
    // Y(1) is off by about DELT^4 K^5 exp(-K) / 120 ~ 6e-12, so K by that / Y(1), ~1e-11.
    EXPECT_LT(std::abs(t.back().y1 - 0.5), 1e-12);
    EXPECT_NEAR(t.back().k, std::log(2.0), 1e-9);
    // Y(0.5) of the last run is exp(-K/2) = 1/sqrt(2): INITIAL and the integrator restart.
    const auto csv = csmp::test::read_numeric_csv(r.files.at("o.csv"));
    EXPECT_NEAR(csv.rows[csv.rows.size() - 2][2], std::sqrt(0.5), 1e-9);
    EXPECT_EQ(csv.rows[csv.rows.size() - 3][2], 1.0); // TIME 0 of the last run: Y = 1 again
}

TEST(Rerun, EachRerunIsARunOfTheListingLabelledByWhatChanged) {
    const auto r = run_cli("run", kShooting);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("  RUN 1\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  RUN 2   RERUN of run 1, FOLD = .10653, ITER = 1.0000, K = 1.0000, "
                         "KOLD = .50000\n"),
              std::string::npos)
        << r.out;
}

TEST(Rerun, ApiResultHoldsEveryRunAndCompileModeIsTheSame) {
    const auto model = csmp::Model::translate(kShooting, "d.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    const auto result = model.run();
    ASSERT_EQ(result.status, csmp::RunStatus::Ok);
    const auto cli = run_cli("run --csv o.csv", kShooting, {"o.csv"});
    EXPECT_EQ(result.runs.size(), trials(cli.files.at("o.csv")).size());
    EXPECT_EQ(result.runs[1].family.rfind("RERUN of run 1", 0), 0U) << result.runs[1].family;
    const auto compiled = run_cli("run --compile --csv o.csv", kShooting, {"o.csv"});
    ASSERT_EQ(compiled.code, 0) << compiled.err;
    EXPECT_EQ(compiled.files.at("o.csv"), cli.files.at("o.csv"));
}

// A rerun comes right after the run that asked for it; the runs of later END cards follow,
// numbered after it, with the data of their own cards.
TEST(Rerun, ARerunComesBeforeTheNextEndsRun) {
    const auto r = run_cli("run --csv o.csv",
                           "PARAMETER N=0.0\n"
                           "      Y = INTGRL(0.0, N)\n"
                           "TIMER DELT=0.5, FINTIM=1.0, PRDEL=1.0\n"
                           "METHOD RKSFX\n"
                           "PRINT Y, N\n"
                           "TERMINAL\n"
                           "      N = N + 1.0\n"
                           "      IF (N .LT. 1.5) CALL RERUN\n"
                           "END\n"
                           "PARAMETER N=5.0\n"
                           "END\n"
                           "STOP\n",
                           {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    // Run 1: N = 0 (Y(1) = 0), asks again; run 2: N = 1 (Y(1) = 1) does not; run 3: N = 5.
    // Y(1) = N: RK4 (its 1/6 weights) rounds it, to 1e-15.
    const auto csv = csmp::test::read_numeric_csv(r.files.at("o.csv"));
    ASSERT_EQ(csv.rows.size(), 6U);
    const double n_of_run[] = {0.0, 1.0, 5.0};
    for (std::size_t i = 0; i < 6; ++i) {
        const double n = n_of_run[i / 2];
        EXPECT_EQ(csv.rows[i][0], static_cast<double>(i / 2 + 1)); // RUN
        EXPECT_EQ(csv.rows[i][3], n);                              // N
        EXPECT_NEAR(csv.rows[i][2], i % 2 ? n : 0.0, 1e-15 * n);   // Y at TIME 0, then 1
    }
}

TEST(Rerun, ALoopThatNeverEndsStopsAtTheBudgetNamingTheCard) {
    const std::string deck = "      Y = INTGRL(0.0, 1.0)\n"
                             "TIMER DELT=0.5, FINTIM=1.0, PRDEL=1.0\n"
                             "PRINT Y\n"
                             "TERMINAL\n"
                             "      CALL RERUN\n"
                             "END\n"
                             "STOP\n";
    const auto r = run_cli("run --max-reruns 3 --csv o.csv", deck, {"o.csv"});
    EXPECT_EQ(r.code, 70);
    EXPECT_NE(r.err.find("d.csmp:5:7: error: run 4: CALL RERUN asked for rerun 4, past the budget "
                         "of 3 reruns (--max-reruns N)"),
              std::string::npos)
        << r.err;
    // The four runs made are kept.
    EXPECT_EQ(trials(r.files.at("o.csv")).size(), 4U);
}

TEST(Rerun, OutsideTerminalKeepsCsmpsError) {
    const auto r = run_cli("check", "NOSORT\n      CALL RERUN\nSORT\n      X = INTGRL(0.0, 1.0)\n"
                                    "TIMER FINTIM=1.0, DELT=0.1\nEND\nSTOP\n");
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("d.csmp:2:12: error: \"CALL RERUN\" CAN ONLY BE USED IN A TERMIN SEGMENT"),
              std::string::npos)
        << r.err;
    const auto args = run_cli("check", "      X = INTGRL(0.0, 1.0)\nTERMINAL\n      CALL RERUN(X)\n"
                                       "TIMER FINTIM=1.0, DELT=0.1\nEND\nSTOP\n");
    EXPECT_EQ(args.code, 65);
    EXPECT_NE(args.err.find("CALL RERUN takes no arguments"), std::string::npos) << args.err;
}

} // namespace
