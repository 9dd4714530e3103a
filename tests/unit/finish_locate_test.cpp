// FINISH (docs/language.md 5.4): by default a run ends at the end of the step that meets the
// condition, past the crossing, and a note says by how much; `FINISH ..., LOCATE` (or
// --locate-finish) ends it at the crossing instead. The deck is a falling body, H = H0 - G t²/2,
// whose crossing of H = 0 is at sqrt(2 H0 / G). RKSFX (RK4) integrates a quadratic exactly, so
// the step values below are the closed form at the step times (to rounding, 1e-12).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using csmp::test::run_deck;

// H0 = 10, G = 9.81: the crossing at sqrt(20/9.81) = 1.42784..., inside the step 1.4 -> 1.5.
std::string falling(const std::string& finish, const std::string& more = "") {
    return "PARAMETER H0=10.0, G=9.81\n"
           "      H = INTGRL(H0, V)\n"
           "      V = INTGRL(0.0, -G)\n"
           "TIMER FINTIM=5.0, DELT=0.1, PRDEL=0.5, DELMIN=1.0E-9\n"
           "METHOD RKSFX\n"
           "PRINT H, V\n" +
           finish + "\nEND\n" + more + "STOP\n";
}

const double kCrossing = std::sqrt(2 * 10.0 / 9.81);

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// What `csmp run` writes on stderr for the deck (the notes of its runs).
std::string notes(const std::string& deck) {
    const auto r = csmp::test::run_cli("run", deck);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.err;
}

TEST(FinishNote, TheDefaultOvershootsAndTheNoteSaysByHowMuchAndHowToLocate) {
    const auto r = run_deck(falling("FINISH H=0.0"));
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    const std::string note = notes(falling("FINISH H=0.0"));
    // The old behaviour is kept: the last row is the end of the step, TIME 1.5.
    ASSERT_FALSE(r.rows.empty());
    EXPECT_DOUBLE_EQ(r.rows.back().time, 1.5);
    const double h_end = 10.0 - 0.5 * 9.81 * 1.5 * 1.5; // -1.03625
    EXPECT_NEAR(r.last("H"), h_end, 1e-12);
    // The note: the condition, the TIME, the overshot value, by how much, the remedy.
    EXPECT_TRUE(contains(note, "run 1: FINISH H=0 ended the run at TIME=1.5")) << note;
    EXPECT_TRUE(contains(note, "with H = -1.03625")) << note;
    EXPECT_TRUE(contains(note, "past its limit by 1.04")) << note;
    EXPECT_TRUE(contains(note, "FINISH H=0, LOCATE")) << note;
    EXPECT_TRUE(contains(note, "--locate-finish")) << note;
    // The straight line through H(1.4) and H(1.5): 1.4 + 0.1*H(1.4)/(H(1.4) - H(1.5)).
    const double h14 = 10.0 - 0.5 * 9.81 * 1.4 * 1.4;
    const double line = 1.4 + 0.1 * h14 / (h14 - h_end);
    char estimate[64];
    std::snprintf(estimate, sizeof estimate, "near TIME=%.6g", line);
    EXPECT_TRUE(contains(note, estimate)) << estimate << "\n" << note;
}

TEST(FinishNote, LocateOnTheCardEndsTheRunAtTheCrossingWithoutTheNote) {
    const auto r = run_deck(falling("FINISH H=0.0, LOCATE"));
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    // Bisection brackets the crossing within DELMIN = 1e-9 and ends at the bracket's end, where
    // H <= 0: at most DELMIN past the crossing (plus rounding of TIME, 1e-15).
    const double t = r.rows.back().time;
    EXPECT_GE(t, kCrossing - 1e-12);
    EXPECT_LE(t, kCrossing + 1e-9 + 1e-12);
    EXPECT_LE(r.last("H"), 0.0);
    EXPECT_GE(r.last("H"), -9.81 * kCrossing * 1.1e-9); // |dH/dt| * DELMIN, 10 % room
    const std::string note = notes(falling("FINISH H=0.0, LOCATE"));
    EXPECT_FALSE(contains(note, "ended the run at")) << note;
    EXPECT_TRUE(contains(note, "the FINISH crossing is at TIME=")) << note;
}

TEST(FinishNote, LocateBelongsToItsCardALaterFinishCardOvershootsAgain) {
    const auto r = run_deck(falling("FINISH H=0.0, LOCATE", "FINISH H=0.0\nEND\n"));
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    double end1 = -1, end2 = -1;
    for (const auto& row : r.rows)
        (row.run == 1 ? end1 : end2) = row.time;
    EXPECT_LE(std::fabs(end1 - kCrossing), 1e-9 + 1e-12);
    EXPECT_DOUBLE_EQ(end2, 1.5);
    const std::string note = notes(falling("FINISH H=0.0, LOCATE", "FINISH H=0.0\nEND\n"));
    EXPECT_TRUE(contains(note, "run 2: FINISH H=0 ended the run at TIME=1.5")) << note;
    EXPECT_FALSE(contains(note, "run 1: FINISH H=0 ended")) << note;
}

TEST(FinishNote, RESETFinishDropsLocateWithTheConditions) {
    // Run 2's condition V = -5: V = -G t crosses it at t = 0.5097 inside the step 0.5 -> 0.6,
    // and without LOCATE the run ends at 0.6 with the note.
    const std::string deck = falling("FINISH H=0.0, LOCATE", "RESET FINISH\nFINISH V=-5.0\nEND\n");
    const auto r = run_deck(deck);
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    EXPECT_NEAR(r.rows.back().time, 0.6, 1e-12);
    EXPECT_TRUE(contains(notes(deck), "run 2: FINISH V=-5 ended the run at TIME=0.6"));
}

TEST(FinishNote, AConditionMetExactlyAtAStepHasNoNote) {
    // X = TIME reaches 0.5 exactly at step 5 (TIME = 5*DELT is exact: D3).
    const std::string deck = "      X = TIME\n      Y = INTGRL(0.0, 1.0)\n"
                             "TIMER FINTIM=2.0, DELT=0.1, PRDEL=0.5\nMETHOD RKSFX\nPRINT X\n"
                             "FINISH X=0.5\nEND\nSTOP\n";
    const auto r = run_deck(deck);
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    EXPECT_DOUBLE_EQ(r.rows.back().time, 0.5);
    EXPECT_FALSE(contains(notes(deck), "ended the run at"));
}

TEST(FinishNote, StiffEndsAtCvodesRootWithoutTheNote) {
    std::string deck = falling("FINISH H=0.0");
    deck.replace(deck.find("METHOD RKSFX"), 12, "METHOD STIFF");
    const auto r = run_deck(deck);
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    EXPECT_NEAR(r.rows.back().time, kCrossing, 1e-3); // CVODE's root at the default bounds
    EXPECT_FALSE(contains(notes(deck), "ended the run at"));
}

TEST(FinishNote, TheNoteIsOnStderrFromTheCommandLine) {
    const auto r = csmp::test::run_cli("run", falling("FINISH H=0.0"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "FINISH H=0 ended the run at TIME=1.5")) << r.err;
    EXPECT_FALSE(contains(r.out, "ended the run at")) << r.out;
}

TEST(FinishCard, LocateAloneIsAnError) {
    csmp::test::expect_error(falling("FINISH LOCATE"), "FINISH LOCATE needs a condition");
}

TEST(FinishCard, ABareNameOtherThanLocateIsAnError) {
    csmp::test::expect_error(falling("FINISH H"),
                             "FINISH H needs a limit (H=value or H=VARIABLE); the only word "
                             "FINISH takes alone is LOCATE");
}

TEST(FinishCard, AVariableNamedLocateIsStillACondition) {
    const auto r = run_deck("      LOCATE = TIME\n      Y = INTGRL(0.0, 1.0)\n"
                            "TIMER FINTIM=2.0, DELT=0.1, PRDEL=0.5\nMETHOD RKSFX\nPRINT Y\n"
                            "FINISH LOCATE=0.5\nEND\nSTOP\n");
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    EXPECT_DOUBLE_EQ(r.rows.back().time, 0.5);
}

} // namespace
