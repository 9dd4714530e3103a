// csmp linearize (issue 26): the frame seam and A, B, C, D by central differences, against
// matrices written by hand from the decks' equations and eigenvalues from scipy
// (tests/analysis/references.py). Tolerance 1e-6 relative (the specification's): the 4-point
// difference of these polynomial models is exact but for rounding, ~1e-10.
#include "api/analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace {

const std::string kDir = std::string(CSMP_DECKS_DIR) + "/../analysis/";

csmp::Model load(const std::string& name) {
    auto m = csmp::Model::load(kDir + name);
    EXPECT_TRUE(m.ok()) << m.messages_text();
    return m;
}

void expect_near_rel(double got, double want, const std::string& what) {
    EXPECT_LE(std::fabs(got - want), 1e-6 * std::fmax(1.0, std::fabs(want)))
        << what << ": " << got << " vs " << want;
}

void expect_matrix(const csmp::analysis::Matrix& got, const csmp::analysis::Matrix& want,
                   const char* name) {
    ASSERT_EQ(got.size(), want.size()) << name;
    for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(got[i].size(), want[i].size()) << name;
        for (std::size_t j = 0; j < want[i].size(); ++j)
            expect_near_rel(got[i][j], want[i][j],
                            std::string(name) + "[" + std::to_string(i) + "][" + std::to_string(j) +
                                "]");
    }
}

// loop.csmp: U' = K (R - Y), Y'' + 2 zeta wn Y' + wn^2 Y = U with K = 2, zeta = 0.5, wn = 2;
// states U, Y, Y#1 (= Y').
TEST(AnalysisLinearize, LoopMatricesAreTheDecksEquations) {
    const auto m = load("loop.csmp");
    const auto a = csmp::linearize(m, {{"R"}, {"Y", "e"}, {}, 0.0});
    ASSERT_EQ(a.error, "");
    const auto& l = a.lin;
    EXPECT_EQ(l.states, (std::vector<std::string>{"U", "Y", "Y#1"}));
    EXPECT_EQ(l.outputs, (std::vector<std::string>{"Y", "E"}));
    expect_matrix(l.A, {{0, -2, 0}, {0, 0, 1}, {1, -4, -2}}, "A");
    expect_matrix(l.B, {{2}, {0}, {0}}, "B");
    expect_matrix(l.C, {{0, 1, 0}, {0, -1, 0}}, "C");
    expect_matrix(l.D, {{0}, {1}}, "D");
    // scipy.linalg.eigvals of that A, sorted by (re, im).
    ASSERT_EQ(l.eigenvalues.size(), 3u);
    const double want[3][2] = {{-0.6805515402643234, -1.633170240915238},
                               {-0.6805515402643234, 1.633170240915238},
                               {-0.6388969194713531, 0}};
    for (int k = 0; k < 3; ++k) {
        expect_near_rel(l.eigenvalues[k].re, want[k][0], "re");
        expect_near_rel(l.eigenvalues[k].im, want[k][1], "im");
    }
    // wn = |s|, zeta = -re/|s|, tau = -1/re of the real pole.
    expect_near_rel(l.eigenvalues[2].zeta, 1.0, "zeta of the real pole");
    expect_near_rel(l.eigenvalues[2].tau, 1 / 0.6388969194713531, "tau");
    expect_near_rel(l.eigenvalues[0].wn, std::hypot(want[0][0], want[0][1]), "wn");
    // TIME 0: R = 1, Y = 0, so U' = K (R - Y) = 2 is the residual.
    expect_near_rel(l.residual[0], 2.0, "residual");
}

// A PARAMETER as the input: dU'/dK = R - Y = 1 at TIME 0; nothing else depends on K.
TEST(AnalysisLinearize, ParameterInputIsHeldAtItsValuePlusDu) {
    const auto a = csmp::linearize(load("loop.csmp"), {{"K"}, {"Y"}, {}, 0.0});
    ASSERT_EQ(a.error, "");
    expect_matrix(a.lin.B, {{1}, {0}, {0}}, "B");
    expect_matrix(a.lin.D, {{0}}, "D");
}

// --at T runs the deck there: X = 1/(1+T), so A = -2/(1+T) and C (of Y = 3X) = 3. RKSFX at
// DELT = 0.001 is 4th order: X(T) to ~1e-13, far inside the 1e-6 tolerance.
TEST(AnalysisLinearize, NonlinearJacobianAtTime) {
    const auto m = load("nonlinear.csmp");
    for (double t : {0.0, 1.0, 1.5}) {
        // Perturbing Y (read by nothing) would reach only Y itself: D = 1.
        const auto a = csmp::linearize(m, {{"Y"}, {"Y"}, {}, t});
        ASSERT_EQ(a.error, "") << t;
        EXPECT_DOUBLE_EQ(a.lin.time, t);
        expect_matrix(a.lin.A, {{-2 / (1 + t)}}, "A");
        expect_matrix(a.lin.C, {{3}}, "C");
        // Nothing reads Y: exactly 0, not a few ulps (the "reaches nothing" refusal relies on it).
        EXPECT_EQ(a.lin.B[0][0], 0.0) << t;
        expect_matrix(a.lin.D, {{1}}, "D");
        expect_near_rel(a.lin.residual[0], -1 / ((1 + t) * (1 + t)), "x' = -x^2");
    }
}

// procedure.csmp: E = 1 - X, V = G*E limited to 10 by IF/GO TO in a PROCEDURE, W = 2V, X' = W.
// The overrides inserted after E's statement and after the PROCEDURE (whose GO TO 20 lands on
// its last statement) must keep every jump on its instruction (without that this test fails).
// At TIME 0, X = 0: E = 1, V = G.
TEST(AnalysisLinearize, ProcedureWithJumpsOnThePath) {
    const auto a = csmp::linearize(load("procedure.csmp"), {{"E", "V"}, {"W", "V"}, {}, 0.0});
    ASSERT_EQ(a.error, "");
    const auto& l = a.lin;
    expect_matrix(l.A, {{-6}}, "A"); // dX'/dX = 2 G (-1)
    expect_matrix(l.B, {{6, 2}}, "B");
    expect_matrix(l.C, {{-6}, {-3}}, "C");
    expect_matrix(l.D, {{6, 2}, {3, 1}}, "D");
    // G = 30 saturates V at 10: E reaches nothing there, V still does.
    csmp::TranslateOptions o;
    o.read_disk = true;
    o.set["G"] = 30;
    const auto text = [] {
        std::ifstream f(kDir + "procedure.csmp");
        std::stringstream s;
        s << f.rdbuf();
        return s.str();
    }();
    const auto saturated = csmp::Model::translate(text, kDir + "procedure.csmp", o);
    ASSERT_TRUE(saturated.ok()) << saturated.messages_text();
    EXPECT_NE(csmp::linearize(saturated, {{"E"}, {"W"}, {}, 0.0}).error.find("reaches no state"),
              std::string::npos);
    const auto v = csmp::linearize(saturated, {{"V"}, {"W"}, {}, 0.0});
    ASSERT_EQ(v.error, "");
    expect_matrix(v.lin.A, {{0}}, "A saturated");
    expect_matrix(v.lin.B, {{2}}, "B saturated");
}

TEST(AnalysisLinearize, BadRequestsAreRefusedByName) {
    const auto m = load("loop.csmp");
    EXPECT_EQ(csmp::linearize(m, {{"NOPE"}, {"Y"}, {}, 0}).error,
              "NOPE is not a variable of the deck");
    EXPECT_NE(csmp::linearize(m, {{"R"}, {"NOPE"}, {}, 0}).error.find("--output NOPE"),
              std::string::npos);
    EXPECT_NE(csmp::linearize(m, {{"U"}, {"Y"}, {}, 0}).error.find("U is an integrator's state"),
              std::string::npos);
    EXPECT_NE(csmp::linearize(m, {{"R"}, {"Y"}, {}, -1}).error.find("must be >= 0"),
              std::string::npos);
    // SPARE is read only by Z, which reaches neither a state nor Y.
    for (const char* in : {"SPARE", "Z"}) {
        const auto nothing = csmp::linearize(m, {{in}, {"Y"}, {}, 0});
        EXPECT_NE(
            nothing.error.find(std::string("--input ") + in + " reaches no state and no output"),
            std::string::npos)
            << nothing.error;
    }
    // A system variable is no analysis point.
    EXPECT_NE(csmp::linearize(m, {{"FINTIM"}, {"Y"}, {}, 0}).error.find("FINTIM is not data"),
              std::string::npos);
}

TEST(AnalysisLinearize, SampledDeckIsRefusedNamingTheCard) {
    const auto a = csmp::linearize(load("sampled.csmp"), {{"Y"}, {"Y"}, {}, 0});
    EXPECT_NE(a.error.find("the discrete frame map is not implemented yet"), std::string::npos)
        << a.error;
    EXPECT_NE(a.error.find("IMPULS(0.0, 0.1)"), std::string::npos) << a.error;
}

} // namespace
