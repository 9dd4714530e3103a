// python-control's step_info on recorded runs (issue 26; `csmp run --stepinfo`).
// Hand-made series with answers worked by hand, and second_order.csmp (a unit step into
// wn^2/(s^2 + 2 zeta wn s + wn^2), zeta = 0.3, wn = 2) against scipy.signal.step on the same
// print grid with python-control's definitions (tests/analysis/references.py). Times have the
// print grid's resolution, PRDEL = 0.05: each must be within PRDEL/2 of the reference (it is the
// same grid point unless the integration error moved a threshold crossing across one).
// Overshoot and Peak: within 1e-4 (percent, value): RKS's error at its default bounds is ~1e-5.
#include "api/analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using csmp::analysis::step_info;

TEST(AnalysisStepInfo, HandWorkedSeries) {
    // y = 0, 0.5, 1.2, 0.99, 1.0 at t = 0..4: 10% first reached at t=1, 90% at t=2; last
    // sample with |y/1 - 1| >= 2% is t=2 (0.2), so settled at t=3; peak 1.2 at t=2.
    const auto s = step_info({0, 1, 2, 3, 4}, {0, 0.5, 1.2, 0.99, 1.0});
    EXPECT_DOUBLE_EQ(s.rise_time, 1.0);
    EXPECT_DOUBLE_EQ(s.settling_time, 3.0);
    EXPECT_NEAR(s.overshoot, 20.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.undershoot, 0.0);
    EXPECT_DOUBLE_EQ(s.peak, 1.2);
    EXPECT_DOUBLE_EQ(s.peak_time, 2.0);
    EXPECT_DOUBLE_EQ(s.settling_min, 0.99);
    EXPECT_DOUBLE_EQ(s.settling_max, 1.2);
}

TEST(AnalysisStepInfo, UndershootNegativeFinalAndTimesFromTheFirstSample) {
    // A non-minimum-phase start: -0.1 against a final 1 is 10% undershoot.
    const auto u = step_info({10, 11, 12, 13}, {0, -0.1, 0.5, 1.0});
    EXPECT_NEAR(u.undershoot, 10.0, 1e-12);
    EXPECT_DOUBLE_EQ(u.settling_time, 3.0); // t = 13, from the first sample at 10
    // A falling step to -2: the definitions work in the sign of the final value.
    const auto n = step_info({0, 1, 2, 3}, {0, -1.0, -2.5, -2.0});
    EXPECT_DOUBLE_EQ(n.rise_time, 1.0); // -0.2 first reached at t=1, -1.8 at t=2
    EXPECT_NEAR(n.overshoot, 25.0, 1e-12);
    EXPECT_DOUBLE_EQ(n.peak, 2.5);
    // A final value of 0 leaves the metrics undefined (NaN), as python-control.
    EXPECT_TRUE(std::isnan(step_info({0, 1}, {1.0, 0.0}).rise_time));
}

TEST(AnalysisStepInfo, SecondOrderDeckAgainstScipy) {
    const auto m =
        csmp::Model::load(std::string(CSMP_DECKS_DIR) + "/../analysis/second_order.csmp");
    ASSERT_TRUE(m.ok()) << m.messages_text();
    csmp::RunOptions o;
    o.listing_text = false;
    const auto r = m.run(o);
    ASSERT_EQ(r.status, csmp::RunStatus::Ok);
    const auto rows = csmp::step_info(r, 0.0);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].variable, "Y");
    const auto& s = rows[0].info;
    const double half = 0.05 / 2;
    EXPECT_NEAR(s.rise_time, 0.65, half);
    EXPECT_NEAR(s.settling_time, 5.65, half);
    EXPECT_NEAR(s.peak_time, 1.65, half);
    EXPECT_NEAR(s.overshoot, 37.232645397083715, 1e-4);
    EXPECT_NEAR(s.peak, 1.3723177192599614, 1e-4);
    EXPECT_NEAR(s.steady_state_value, 0.9999936351071201, 1e-4);
    EXPECT_DOUBLE_EQ(s.undershoot, 0.0);
    // --from 1: the rows from TIME 1 on, times measured from there (the peak at 1.65 is 0.65).
    const auto later = csmp::step_info(r, 1.0);
    EXPECT_NEAR(later[0].info.peak_time, 0.65, half);
}

// The CLI prints the table on stdout after the listing.
TEST(AnalysisStepInfo, RunPrintsTheTableAfterTheListing) {
    const auto out = (std::filesystem::temp_directory_path() / "csmp_stepinfo_test.txt").string();
    const std::string cmd = std::string(CSMP_BINARY) + " run " + CSMP_DECKS_DIR +
                            "/../analysis/second_order.csmp --stepinfo >" + out;
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream f(out);
    std::stringstream text;
    text << f.rdbuf();
    const auto s = text.str();
    const auto table = s.find("RiseTime SettlingTime");
    ASSERT_NE(table, std::string::npos) << s;
    EXPECT_GT(table, s.find("SIMULATION HALTED")); // after the listing
    EXPECT_NE(s.find("   1 Y                0.65         5.65      37.2327"), std::string::npos)
        << s.substr(table);
}

} // namespace
