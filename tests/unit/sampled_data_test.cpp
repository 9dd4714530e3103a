// Sampled-data timing (docs/semantics.md, "Sampled data"): what a fixed step cannot represent is
// warned before the run and can be landed on exactly; a sample fires once per instant, TIME 0
// included; a switching instant a few ulps from a print time is that print time; DELAY's N sets
// its resolution under variable steps; a negative zero is written as 0.
//
// Every expected number here is computed by hand from the block's definition (blocks.md), not
// by csmp.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using csmp::test::run_cli;
using csmp::test::run_deck;
using csmp::test::run_ok;

namespace {

// N counts the samples: each firing of TRIG adds one (ZHOLD holds N between samples and breaks
// the loop N -> N+1, decisions.md D6).
std::string counter_deck(const std::string& head, const std::string& timer) {
    return head +
           "      TRIG = IMPULS(0.0, 0.03)\n"
           "      N = ZHOLD(TRIG, N + 1.0)\n" +
           timer + "PRINT N\nEND\n";
}
const char* kRksfx = "TIMER FINTIM=0.6, PRDEL=0.06, DELT=0.004\nMETHOD RKSFX\n";

TEST(SampledData, ImpulsBetweenStepsIsWarnedWithWhatTheRunDoes) {
    // 0.03 / 0.004 = 15/2: only every second instant (0, 0.06, ..., 0.6) is a step time, so the
    // train fires 11 times in [0, 0.6] instead of 21.
    auto r = run_deck(counter_deck("", kRksfx));
    ASSERT_TRUE(r.translated) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("warning: IMPULS period 0.03 is not a multiple of DELT 0.004: it "
                                 "fires every 0.06 (first at 0), 11 of its 21 instants up to "
                                 "FINTIM=0.6"),
              std::string::npos)
        << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("*CSMP SAMPLES EXACT"), std::string::npos) << r.diagnostics;
    EXPECT_EQ(r.last("N"), 11.0);
}

TEST(SampledData, ExactSamplesLandAStepOnEveryInstant) {
    // The card (and --exact-samples) land a step on 0.03, 0.09, ...: all 21 instants fire, the
    // print rows stay on k*PRDEL, and no warning is left to give.
    auto r = run_ok(counter_deck("*CSMP SAMPLES EXACT\n", kRksfx));
    EXPECT_EQ(r.diagnostics.find("IMPULS period"), std::string::npos) << r.diagnostics;
    EXPECT_EQ(r.last("N"), 21.0);
    ASSERT_EQ(r.rows.size(), 11u);
    for (std::size_t k = 0; k < r.rows.size(); ++k)
        EXPECT_NEAR(r.rows[k].time, 0.06 * static_cast<double>(k), 1e-12);
    // 150 grid steps plus one landing step for each of the 10 instants between steps.
    EXPECT_EQ(r.steps, 160);
}

TEST(SampledData, ExactSamplesChangeNothingWhenTheTimingFits) {
    // DELT 0.005 divides 0.03: every instant is a step time, with or without the card.
    const char* timer = "TIMER FINTIM=0.6, PRDEL=0.06, DELT=0.005\nMETHOD RKSFX\n";
    auto plain = run_ok(counter_deck("", timer));
    auto exact = run_ok(counter_deck("*CSMP SAMPLES EXACT\n", timer));
    EXPECT_EQ(plain.diagnostics, "");
    EXPECT_EQ(plain.last("N"), 21.0);
    EXPECT_EQ(exact.last("N"), 21.0);
    EXPECT_EQ(plain.steps, exact.steps);
}

TEST(SampledData, ASamplesCardWithAnotherWordIsAnError) {
    csmp::test::expect_error(counter_deck("*CSMP SAMPLES SOMETIMES\n", kRksfx),
                             "*CSMP SAMPLES takes EXACT");
}

TEST(SampledData, CheckPrintsTheWarningToo) {
    auto r = run_cli("check", counter_deck("", kRksfx));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("d.csmp:1:"), std::string::npos) << r.err; // the IMPULS card
    EXPECT_NE(r.err.find("it fires every 0.06"), std::string::npos) << r.err;
    auto exact = run_cli("check --exact-samples", counter_deck("", kRksfx));
    EXPECT_EQ(exact.err.find("IMPULS period"), std::string::npos) << exact.err;
}

TEST(SampledData, APulseWidthBetweenStepsIsWarned) {
    // PULSE(0.05, ...) at DELT 0.02: on at T, T+0.02, T+0.04, off from T+0.06.
    auto r = run_deck("      P = PULSE(0.05, IMPULS(0.0, 0.2))\n"
                      "TIMER FINTIM=0.4, PRDEL=0.02, DELT=0.02\nMETHOD RECT\nPRINT P\nEND\n");
    EXPECT_NE(r.diagnostics.find("PULSE width 0.05 is not a multiple of DELT 0.02: each pulse is "
                                 "on at its trigger and 2 steps after it, and off 0.06 after the "
                                 "trigger"),
              std::string::npos)
        << r.diagnostics;
    ASSERT_GE(r.rows.size(), 4u);
    EXPECT_EQ(r.rows[2].values[0], 1.0); // T + 0.04
    EXPECT_EQ(r.rows[3].values[0], 0.0); // T + 0.06
}

TEST(SampledData, ADelayWithTooFewSamplesPerStepIsWarnedUnderAFixedStep) {
    auto r = run_deck("      X = TIME\n      Y = DELAY(100, 1.0, X)\n"
                      "TIMER FINTIM=2.0, PRDEL=0.5, DELT=0.05\nMETHOD RKSFX\nPRINT Y\nEND\n");
    EXPECT_NE(r.diagnostics.find("DELAY(100, 1, ...) needs steps of at most P/N = 0.01"),
              std::string::npos)
        << r.diagnostics;
}

TEST(SampledData, APidSampledByImpulsRunsOnceAtTimeZero) {
    // The natural sampled PID (no KEEP gate): IMPULS is 1 in the KEEP=1 pass at TIME 0 only, not
    // in the initialisation pass too, so the first sample integrates once and keeps its
    // derivative kick: with E = 1 from TIME 0, TS = 0.05, KP = 2, KI = 5, KD = 0.5,
    //   SUM = E*TS = 0.05,  U = KP*E + KI*SUM + KD*(E - 0)/TS = 2 + 0.25 + 10 = 12.25.
    // (Twice, it was SUM = 0.1 and U = 2 + 0.5 + 0 = 2.5: the doubled integral, no kick.)
    auto r = run_ok("PARAMETER KP=2.0, KI=5.0, KD=0.5, TS=0.05\n"
                    "      E = STEP(0.0)\n"
                    "      TRIG = IMPULS(0.0, TS)\n"
                    "PROCEDURE U = PID(E, TRIG)\n"
                    "      IF (TRIG .LE. 0.0) GO TO 20\n"
                    "      SUM = SUM + E*TS\n"
                    "      U = KP*E + KI*SUM + KD*(E - EPREV)/TS\n"
                    "      EPREV = E\n"
                    "   20 CONTINUE\n"
                    "ENDPRO\n"
                    "TIMER FINTIM=0.1, PRDEL=0.05, DELT=0.05\nMETHOD RECT\n"
                    "PRINT U, SUM\nEND\n");
    ASSERT_FALSE(r.rows.empty());
    EXPECT_DOUBLE_EQ(r.rows[0].values[0], 12.25);
    EXPECT_DOUBLE_EQ(r.rows[0].values[1], 0.05);
    // Then one sample a step: SUM = 0.10 at 0.05, 0.15 at 0.1; E stays 1 so the kick is gone.
    EXPECT_DOUBLE_EQ(r.last("SUM"), 0.15);
    EXPECT_DOUBLE_EQ(r.last("U"), 2.0 + 5.0 * 0.15);
}

TEST(SampledData, ASwitchAFewUlpsFromAPrintTimeIsThatPrintTime) {
    // The pulses end at 0.2 + 0.1 = 0.30000000000000004 and 0.7 + 0.1, one ulp from the print
    // times 0.3 and 0.8. Landing there as switches (their right limits probed), RKS integrates
    // the two unit pulses of width 0.1 to Y(1) = 0.2 as closely as when the times are
    // binary-exact; stepping across a jump one ulp away gave an error of 2.4e-3 and 25
    // rejected steps. Both inclusive ends print P = 1.
    auto r = run_ok("      P = PULSE(0.1, IMPULS(0.2, 0.5))\n"
                    "      Y = INTGRL(0.0, P)\n"
                    "TIMER FINTIM=1.0, PRDEL=0.1\nPRINT P, Y\nEND\n");
    EXPECT_NEAR(r.last("Y"), 0.2, 1e-5); // RKS at its default bounds: ABSERR 1e-3, RELERR 1e-4
    EXPECT_LE(r.rejected, 2);
    for (const auto& row : r.rows) {
        if (std::fabs(row.time - 0.3) < 1e-9 || std::fabs(row.time - 0.8) < 1e-9) {
            EXPECT_EQ(row.values[0], 1.0) << "P at " << row.time;
        }
        if (std::fabs(row.time - 0.4) < 1e-9 || std::fabs(row.time - 0.9) < 1e-9) {
            EXPECT_EQ(row.values[0], 0.0) << "P at " << row.time;
        }
    }
}

TEST(SampledData, DelayPointsSetItsResolutionUnderVariableSteps) {
    // DELAY(100, 1, SIN(TIME)) = SIN(TIME - 1) for TIME >= 1. With samples P/N = 0.01 apart the
    // linear interpolation errs by at most h^2/8 * max|x''| = 1.25e-5; with one sample per
    // DELMAX = 0.25 step it erred by 1.3 %.
    auto r = run_ok("      X = SIN(TIME)\n      Y = DELAY(100, 1.0, X)\n"
                    "TIMER FINTIM=3.0, PRDEL=0.25, DELMAX=0.25\nPRINT Y\nEND\n");
    for (const auto& row : r.rows) {
        if (row.time >= 1.0) {
            EXPECT_NEAR(row.values[0], std::sin(row.time - 1.0), 2e-5) << row.time;
        }
    }
}

TEST(SampledData, ANegativeZeroIsWrittenAsZero) {
    auto r = run_cli("run --csv out.csv",
                     "      X = 0.0*TIME\n      Y = -X\n      Q = QNTZR(0.01, Y)\n"
                     "TIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y, Q\nEND\n",
                     {"out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.files["out.csv"].find("-0"), std::string::npos) << r.files["out.csv"];
    EXPECT_NE(r.files["out.csv"].find("1,0,0,0"), std::string::npos) << r.files["out.csv"];
}

} // namespace
