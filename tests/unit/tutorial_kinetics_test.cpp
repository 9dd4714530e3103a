// Tutorial section 6 (docs/tutorial.md): examples/tutorial/kinetics.csmp, Robertson's stiff
// kinetics under METHOD STIFF at the default error bounds, against an independent reference:
// tests/decks/stiff/radau_reference.py (Radau IIA, rtol 1e-11; within 4.2e-11 of scipy's Radau at
// rtol 1e-12), as written by gen_expected_robertson_default.py for the same print times.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace {

const std::string kDeck = std::string(CSMP_DECKS_DIR) + "/../../examples/tutorial/kinetics.csmp";

struct Point {
    double time, a, b, c;
};
// A = Y1, B = Y2, C = Y3 of ROBER at TIME 4, 8, ..., 40.
constexpr std::array<Point, 10> kReference{{
    {4.0, 0.9055186785842182, 2.2404756875634416e-05, 0.09445891665890635},
    {8.0, 0.8585488445670644, 1.7663779545829354e-05, 0.14143349165339014},
    {12.0, 0.8266583571126987, 1.5120541110018481e-05, 0.17332652234619159},
    {16.0, 0.8022756295901747, 1.347591727264706e-05, 0.19771089449255302},
    {20.0, 0.7824221993683157, 1.2299274165257127e-05, 0.21756550135751954},
    {24.0, 0.765614304480626, 1.1402411367846966e-05, 0.2343742931080067},
    {28.0, 0.7510028034517575, 1.0688509273518676e-05, 0.24898650803896946},
    {32.0, 0.7380548732662718, 1.010204355013043e-05, 0.26193502469017865},
    {36.0, 0.7264134373726465, 9.608594042382176e-06, 0.2735769540333116},
    {40.0, 0.7158270687191868, 9.185534764578822e-06, 0.28416374574604913},
}};

double column(const csmp::test::RunResult& r, const csmp::test::Row& row, const std::string& n) {
    const auto it = std::find(r.names.begin(), r.names.end(), n);
    if (it == r.names.end()) throw std::runtime_error("no column " + n);
    return row.values[static_cast<std::size_t>(it - r.names.begin())];
}

// The tutorial states: every concentration within 3e-4 relative (measured: 6.3e-5, in B), the
// rate K2*B*B within 6e-4 (twice B's relative error; measured 1.3e-4), B positive throughout,
// and A + B + C = 1 to rounding: BDF's step is a linear combination of derivatives whose sum
// is 0, so the total moves only by rounding (measured 5e-14 over 131 steps; 1e-12 is 20 times
// that).
TEST(TutorialKinetics, StiffAtTheDefaultBoundsIsWithinThreeTenThousandthsOfTheReference) {
    const auto r = csmp::test::run_ok(csmp::test::read_file(kDeck));
    ASSERT_EQ(r.rows.size(), 11u); // TIME 0, 4, ..., 40
    for (const auto& row : r.rows) {
        EXPECT_NEAR(column(r, row, "TOTAL"), 1.0, 1e-12) << "TIME " << row.time;
        if (row.time == 0) continue;
        EXPECT_GT(column(r, row, "B"), 0.0) << "TIME " << row.time;
        const auto ref = std::find_if(kReference.begin(), kReference.end(),
                                      [&](const Point& p) { return p.time == row.time; });
        ASSERT_NE(ref, kReference.end()) << "a row at TIME " << row.time;
        EXPECT_NEAR(column(r, row, "A"), ref->a, 3e-4 * ref->a) << "TIME " << row.time;
        EXPECT_NEAR(column(r, row, "B"), ref->b, 3e-4 * ref->b) << "TIME " << row.time;
        EXPECT_NEAR(column(r, row, "C"), ref->c, 3e-4 * ref->c) << "TIME " << row.time;
        const double rate = 3.0e7 * ref->b * ref->b;
        EXPECT_NEAR(column(r, row, "RATE"), rate, 6e-4 * rate) << "TIME " << row.time;
    }
}

// The tutorial's other claim: RKS cannot run it at these bounds (its step falls below DELMIN).
TEST(TutorialKinetics, RksStopsWithItsStepBelowDelmin) {
    std::string deck = csmp::test::read_file(kDeck);
    deck.replace(deck.find("\nMETHOD STIFF"), 13, "\nMETHOD RKS");
    const auto r = csmp::test::run_deck(deck);
    ASSERT_TRUE(r.translated) << r.diagnostics;
    EXPECT_TRUE(r.failed);
    EXPECT_NE(r.diagnostics.find("the step fell below DELMIN"), std::string::npos) << r.diagnostics;
}

} // namespace
