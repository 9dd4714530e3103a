// csmp margins (issue 26): the loop K/s around a CMPXPL, L(s) = K/(s^3 + 2 zeta wn s^2 + wn^2 s)
// with K = 2, zeta = 0.5, wn = 2 (tests/analysis/loop.csmp), against python-control's
// stability_margins definitions evaluated with numpy/scipy in tests/analysis/references.py
// (polynomial roots, not csmp's frequency grid). Tolerance 1e-4 relative (the
// specification's); csmp's bisection meets them to ~1e-9.
#include "api/analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

const std::string kDir = std::string(CSMP_DECKS_DIR) + "/../analysis/";

void expect_rel(const std::optional<double>& got, double want, const char* what) {
    ASSERT_TRUE(got.has_value()) << what;
    EXPECT_LE(std::fabs(*got - want), 1e-4 * std::fabs(want)) << what << ": " << *got;
}

TEST(AnalysisMargins, LoopAgainstPythonControlDefinitions) {
    const auto a = csmp::margins(csmp::Model::load(kDir + "loop.csmp"), "E", 0.0);
    ASSERT_EQ(a.error, "");
    const auto& m = a.margins;
    // Phase crossover where Im den(jw) = wn^2 w - w^3 = 0: w = wn = 2, L = -K/8, GM = 4.
    expect_rel(m.gain_margin, 4.000000000000002, "gain_margin");
    expect_rel(m.gain_margin_db, 12.041199826559252, "gain_margin_db");
    expect_rel(m.phase_crossover, 2.0000000000000004, "phase_crossover");
    expect_rel(m.phase_margin_deg, 74.5389939711304, "phase_margin_deg");
    expect_rel(m.gain_crossover, 0.51631627244626, "gain_crossover");
    expect_rel(m.delay_margin, 2.519678219236904, "delay_margin");
    expect_rel(m.stability_margin, 0.6907876869570406, "stability_margin");
}

// The sign convention: L = -(injection -> E's computed value) = +K/(s (s^2 + 2 s + 4)).
TEST(AnalysisMargins, LoopGainIsMinusTheOpenTransfer) {
    const auto a = csmp::margins(csmp::Model::load(kDir + "loop.csmp"), "E", 0.0);
    ASSERT_EQ(a.error, "");
    for (double w : {0.1, 1.0, 7.0}) {
        const std::complex<double> s(0, w);
        const auto want = 2.0 / (s * (s * s + 2.0 * s + 4.0));
        const auto got = csmp::analysis::loop_gain(a.lin, w);
        EXPECT_LE(std::abs(got - want), 1e-6 * std::abs(want)) << w;
    }
}

// L = 0.5/(s+1): the phase never reaches -180 deg and |L| <= 0.5 never crosses 1; |1+L| falls
// monotonically from 1.5 to 1, with no minimum at a finite w > 0.
TEST(AnalysisMargins, NoCrossoverGivesNone) {
    const auto a = csmp::margins(csmp::Model::load(kDir + "first_order.csmp"), "E", 0.0);
    ASSERT_EQ(a.error, "");
    EXPECT_FALSE(a.margins.gain_margin);
    EXPECT_FALSE(a.margins.phase_margin_deg);
    EXPECT_FALSE(a.margins.delay_margin);
    EXPECT_FALSE(a.margins.stability_margin);
    EXPECT_NE(csmp::margins_json(a).find("\"gain_margin\": null"), std::string::npos);
}

TEST(AnalysisMargins, OpeningMustBeComputedInDynamic) {
    const auto m = csmp::Model::load(kDir + "loop.csmp");
    EXPECT_NE(csmp::margins(m, "K", 0).error.find("no loop passes through it"), std::string::npos);
    EXPECT_EQ(csmp::margins(m, "NOPE", 0).error, "NOPE is not a variable of the deck");
}

std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(AnalysisMargins, CommandWritesJsonAndRefusesWithoutWriting) {
    const auto dir = std::filesystem::temp_directory_path() / "csmp_margins_test";
    std::filesystem::create_directories(dir);
    const std::string json = (dir / "m.json").string(), bad = (dir / "bad.json").string();
    std::filesystem::remove(bad);
    const std::string cmd = std::string(CSMP_BINARY) + " margins " + kDir +
                            "loop.csmp --open E --json " + json + " >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const auto text = slurp(json);
    for (const char* key :
         {"\"gain_margin\": 4", "\"gain_margin_db\": 12.04",
          "\"phase_crossover\": ", "\"phase_margin_deg\": 74.53", "\"gain_crossover\": 0.516",
          "\"delay_margin\": 2.51", "\"stability_margin\": 0.690"})
        EXPECT_NE(text.find(key), std::string::npos) << key << " in " << text;
    const std::string refused = std::string(CSMP_BINARY) + " margins " + kDir +
                                "loop.csmp --open NOPE --json " + bad + " 2>/dev/null";
    EXPECT_EQ(WEXITSTATUS(std::system(refused.c_str())), 64);
    EXPECT_FALSE(std::filesystem::exists(bad));
}

} // namespace
