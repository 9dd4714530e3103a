// The tutorial's decks (examples/tutorial/*.csmp, taught in docs/tutorial.md) translate without
// a diagnostic, keep to 72 columns, sort as the tutorial shows, and give the numbers it states
// against their analytic answers, with the tolerances it states.
#include "test_support.hpp"

#include "pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using csmp::test::Row;
using csmp::test::run_ok;
using csmp::test::RunResult;

const std::string kRepo = std::string(CSMP_DECKS_DIR) + "/../..";
const std::string kDecks = kRepo + "/examples/tutorial/";

std::string deck(const std::string& name) {
    return csmp::test::read_file(kDecks + name);
}

// The value of column `name` in `row`.
double col(const RunResult& r, const Row& row, const std::string& name) {
    auto it = std::find(r.names.begin(), r.names.end(), name);
    if (it == r.names.end()) throw std::runtime_error("no column " + name);
    return row.values[static_cast<std::size_t>(it - r.names.begin())];
}

// The print rows of run `run` (1-based).
std::vector<Row> rows_of(const RunResult& r, int run) {
    std::vector<Row> out;
    for (const auto& row : r.rows)
        if (row.run == run) out.push_back(row);
    return out;
}

// The row of run `run` at TIME t (print times are k*PRDEL, so exact comparison is safe to 1e-9).
const Row& at(const RunResult& r, int run, double t) {
    for (const auto& row : r.rows)
        if (row.run == run && std::abs(row.time - t) < 1e-9) return row;
    throw std::runtime_error("no row at " + std::to_string(t));
}

std::vector<std::string> tutorial_decks() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(kDecks))
        if (e.path().extension() == ".csmp") names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// ---------------------------------------------------------------------------------------------
// Every deck

TEST(Tutorial, EveryDeckIsCleanAndWithinColumn72) {
    const auto names = tutorial_decks();
    ASSERT_EQ(names.size(), 6u);
    for (const auto& name : names) {
        const std::string text = deck(name);
        std::istringstream in(text);
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            EXPECT_LE(line.size(), 72u) << name << ":" << n << " passes column 72";
        }
        auto t = csmp::pipeline::translate(text, name);
        EXPECT_TRUE(t->ok) << name;
        EXPECT_EQ(csmp::diag::format_all(t->sink), "") << name << " has diagnostics";
        RunResult r; // deck 5 WRITEs a line per run: kept off the test's output
        csmp::test::captured_stdout([&] { r = run_ok(text); });
        EXPECT_EQ(r.diagnostics, "") << name;
    }
}

// docs/tutorial.md pastes each deck's `csmp sort` listing: it must be what csmp prints.
TEST(Tutorial, SortListingsInTheTutorialAreCurrent) {
    const std::string doc = csmp::test::read_file(kRepo + "/docs/tutorial.md");
    for (const auto& name : tutorial_decks()) {
        auto t = csmp::pipeline::translate(deck(name), name);
        ASSERT_TRUE(t->ok) << name;
        const std::string listing = csmp::pipeline::output_variable_sequence(*t);
        EXPECT_NE(doc.find(listing), std::string::npos)
            << "docs/tutorial.md does not show the sort of " << name << ":\n"
            << listing;
    }
}

// The tutorial's commands as a reader types them: `csmp check` is silent but for its summary.
TEST(Tutorial, CheckReportsEveryDeckOk) {
    for (const auto& name : tutorial_decks()) {
        auto r = csmp::test::run_cli("check", deck(name));
        EXPECT_EQ(r.code, 0) << name << "\n" << r.err;
        EXPECT_NE(r.out.find(": ok:"), std::string::npos) << name << "\n" << r.out;
    }
}

// ---------------------------------------------------------------------------------------------
// 1. Exponential decay, RKSFX, DELT = 0.01

TEST(Tutorial, DecayIsClassicalRk4AndWithin5e10OfTheExponential) {
    auto r = run_ok(deck("01_decay.csmp"));
    ASSERT_EQ(r.rows.size(), 11u); // TIME 0, 0.5, ..., 5
    const double h = 0.01;
    // One RK4 step multiplies y by the degree-4 Taylor polynomial of exp(-h).
    const double amp = 1 - h + h * h / 2 - h * h * h / 6 + h * h * h * h / 24;
    for (const auto& row : r.rows) {
        const double t = row.time;
        const double y = col(r, row, "Y");
        const double n = std::round(t / h);
        EXPECT_NEAR(y / std::pow(amp, n), 1.0, 1e-13) << "RK4 recursion at " << t;
        // Relative error t*8.4031e-11 (h**4/120 to leading order): 4.2015e-10 at TIME 5.
        const double rel = y / std::exp(-t) - 1;
        EXPECT_NEAR(rel, t * 8.40308e-11, 1e-14) << t;
        EXPECT_NEAR(col(r, row, "RELER"), rel, 1e-15) << t;
    }
    EXPECT_NEAR(r.last("RELER"), 4.2015e-10, 1e-14);
}

// ---------------------------------------------------------------------------------------------
// 2. Mass-spring-damper, PARAMETER C=(0.2,0.5,1.0)

double oscillator_exact(double c, double t) {
    const double zeta = c / 2.0, wd = std::sqrt(1 - zeta * zeta); // M = K = 1, WN = 1
    return std::exp(-zeta * t) * (std::cos(wd * t) + zeta / wd * std::sin(wd * t));
}

TEST(Tutorial, OscillatorFamilyMatchesTheDampedCosineWithin1e9) {
    auto r = run_ok(deck("02_oscillator.csmp"));
    const double cs[] = {0.2, 0.5, 1.0};
    for (int run = 1; run <= 3; ++run) {
        const auto rows = rows_of(r, run);
        ASSERT_EQ(rows.size(), 21u) << run; // TIME 0, 1, ..., 20
        double worst = 0;
        for (const auto& row : rows) {
            const double x = col(r, row, "X");
            EXPECT_NEAR(x, oscillator_exact(cs[run - 1], row.time), 1e-9) << run << " " << row.time;
            EXPECT_NEAR(col(r, row, "XEX"), oscillator_exact(cs[run - 1], row.time), 1e-14);
            worst = std::max(worst, std::abs(col(r, row, "ERR")));
        }
        // The tutorial quotes the largest |ERR| of each run: 2.9e-10, 1.3e-10, 6.5e-11.
        const double quoted[] = {2.9e-10, 1.3e-10, 6.5e-11};
        EXPECT_NEAR(worst / quoted[run - 1], 1.0, 0.05) << run << ": " << worst;
    }
    // Rows the tutorial shows (C = 0.2).
    EXPECT_NEAR(col(r, at(r, 1, 1.0), "X"), 0.56897, 5e-6);
    EXPECT_NEAR(col(r, at(r, 1, 1.0), "V"), -0.76276, 5e-6);
    EXPECT_NEAR(col(r, at(r, 1, 3.0), "X"), -0.72014, 5e-6);
}

// "The statements can be written in any order": the same deck with DYNAMIC reversed.
TEST(Tutorial, OscillatorStatementOrderDoesNotMatter) {
    const std::string text = deck("02_oscillator.csmp");
    const std::string a = "      X    = INTGRL(X0, V)\n      V    = INTGRL(0.0, A)\n";
    const std::string b = "      V    = INTGRL(0.0, A)\n      X    = INTGRL(X0, V)\n";
    std::string swapped = text;
    const auto pos = swapped.find(a);
    ASSERT_NE(pos, std::string::npos);
    swapped.replace(pos, a.size(), b);
    auto r1 = run_ok(text), r2 = run_ok(swapped);
    ASSERT_EQ(r1.rows.size(), r2.rows.size());
    for (std::size_t i = 0; i < r1.rows.size(); ++i)
        EXPECT_EQ(r1.rows[i].values, r2.rows[i].values) << i;
}

// What INTGRL breaks: without it, A and V form an algebraic loop.
TEST(Tutorial, OscillatorWithoutItsIntegratorIsAnAlgebraicLoop) {
    std::string text = deck("02_oscillator.csmp");
    const std::string v = "      V    = INTGRL(0.0, A)\n";
    const auto pos = text.find(v);
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, v.size(), "      V    = 0.5*A\n");
    csmp::test::expect_error(text, "algebraic loop in DYNAMIC: V, A");
}

// ---------------------------------------------------------------------------------------------
// 3. Tank: STEP, LIMIT, REALPL, PULSE, IMPULS, AFGEN under RKS

TEST(Tutorial, TankLagSteadyStateAndRecovery) {
    auto r = run_ok(deck("03_tank.csmp"));
    ASSERT_EQ(r.rows.size(), 21u); // TIME 0, 2, ..., 40
    // The pump lag: QIN = 2.5*(1 - EXP(-(TIME-1)/0.5)) after the step at TIME 1 (RKS: 6.8e-7).
    EXPECT_NEAR(col(r, at(r, 1, 2.0), "QIN"), 2.5 * (1 - std::exp(-2.0)), 1e-5);
    EXPECT_EQ(col(r, at(r, 1, 2.0), "QSAT"), 2.5); // the pump is saturated: LIMIT at QMAX
    EXPECT_EQ(col(r, at(r, 1, 16.0), "QDRAW"), 1.0);
    EXPECT_EQ(col(r, at(r, 1, 18.0), "QDRAW"), 0.0);
    // Between H = 4 and 9 the orifice table is Q = 2 + (H-4)/5, so after the draw-off
    // AREA*H' = 2.5 - Q gives H = 6.5 - (6.5 - H(18))*EXP(-(TIME-18)/2.5).
    const double h18 = col(r, at(r, 1, 18.0), "H");
    ASSERT_GT(h18, 4.0);
    for (double t = 20; t <= 40; t += 2) {
        const double exact = 6.5 - (6.5 - h18) * std::exp(-(t - 18) / 2.5);
        EXPECT_NEAR(col(r, at(r, 1, t), "H"), exact, 1e-8) << t;
    }
    // The steady state of the table is 6.5 (the true square-root law gives 6.25).
    EXPECT_NEAR(r.last("H"), 6.5, 3e-4);
    EXPECT_LT(r.last("H"), 6.5);
    EXPECT_NEAR(r.last("QOUT"), 2.5, 1e-4);
}

// ---------------------------------------------------------------------------------------------
// 4. Continuous and sampled PI, three runs: RKSFX, RKS, STIFF

struct Pi {
    double kp = 2, tau = 1, kc = 1, ti = 1, d0 = -0.5, ts = 0.25;
    // The continuous loop (TI = TAU cancels the plant pole).
    [[nodiscard]] double y(double t) const {
        const double s = t >= 3 ? t - 3 : 0;
        return 1 - std::exp(-2 * t) + 2 * d0 * (std::exp(-s) - std::exp(-2 * s));
    }
    [[nodiscard]] double u(double t) const {
        const double s = t >= 3 ? t - 3 : 0;
        return 0.5 * (1 + std::exp(-2 * t)) + (t >= 3 ? d0 * (std::exp(-2 * s) - 1) : 0.0);
    }
    // The sampled loop, exactly: the plant over one frame with U held (zero-order hold).
    // Y[k] and U[k] at TIME k*TS (U[k] computed from the sample Y[k]).
    void sampled(int frames, std::vector<double>& ys, std::vector<double>& us) const {
        const double a = std::exp(-ts / tau);
        double yk = 0, sum = 0;
        for (int k = 0; k <= frames; ++k) {
            const double t = k * ts, e = 1 - yk;
            sum += ts * e;
            const double uk = kc * (e + sum / ti);
            ys.push_back(yk);
            us.push_back(uk);
            const double d = t >= 3 - 1e-9 ? d0 : 0.0;
            yk = a * yk + (1 - a) * kp * (uk + d);
        }
    }
};

TEST(Tutorial, SampledPiAgainstTheExactLoopsUnderThreeMethods) {
    auto r = run_ok(deck("04_sampled_pi.csmp"));
    const Pi pi;
    std::vector<double> ys, us;
    pi.sampled(32, ys, us);
    auto sample = [&](double t) { return static_cast<std::size_t>(std::lround(t / pi.ts)); };
    for (int run = 1; run <= 3; ++run) {
        const auto rows = rows_of(r, run);
        ASSERT_EQ(rows.size(), 17u) << run; // TIME 0, 0.5, ..., 8
        double before = 0, after = 0, dbefore = 0, dafter = 0;
        for (const auto& row : rows) {
            const double t = row.time;
            const double ec = std::abs(col(r, row, "YC") - pi.y(t));
            const double ed = std::abs(col(r, row, "YD") - ys[sample(t)]);
            (t < 3 ? before : after) = std::max(t < 3 ? before : after, ec);
            (t < 3 ? dbefore : dafter) = std::max(t < 3 ? dbefore : dafter, ed);
            EXPECT_NEAR(col(r, row, "YEX"), pi.y(t), 1e-14);
            if (run == 2) { // measured 2.5e-8 and 3.8e-9
                EXPECT_NEAR(col(r, row, "UC"), pi.u(t), 1e-7) << t;
                EXPECT_NEAR(col(r, row, "UD"), us[sample(t)], 1e-8) << t;
            }
        }
        if (run == 1) { // RKSFX: RK4-exact until the load step at TIME 3 ...
            EXPECT_LT(before, 1e-9);
            EXPECT_LT(dbefore, 1e-9);
            // ... whose last stage sees the step: DELT/6*KP*|D0|/TAU = 1.6667e-3.
            EXPECT_NEAR(after, 0.01 / 6 * 2 * 0.5, 2e-5);
            EXPECT_NEAR(dafter, 0.01 / 6 * 2 * 0.5, 2e-5);
        } else if (run == 2) { // RKS lands on TIME 3 and steps up to it from below
            EXPECT_LT(std::max(before, after), 1e-7);
            EXPECT_LT(std::max(dbefore, dafter), 1e-8);
        } else { // STIFF with the default error bounds
            EXPECT_LT(std::max(before, after), 1e-3);
            EXPECT_LT(std::max(dbefore, dafter), 1e-3);
        }
    }
    // Integral action: Y -> 1 and U -> 1/KP - D0 = 1. At TIME 8, U = 1 - EXP(-10)/2 + ...
    const Row& end = at(r, 2, 8.0);
    EXPECT_NEAR(col(r, end, "UC"), 1 - 0.5 * std::exp(-10.0) + 0.5 * std::exp(-16.0), 1e-7);
    EXPECT_NEAR(col(r, end, "YC"), 1 - std::exp(-5.0) - std::exp(-16.0) + std::exp(-10.0), 1e-7);
    // The first sample: U(0) = KC*(1 + TS/TI) = 1.25 (the sum already holds the sample).
    EXPECT_DOUBLE_EQ(col(r, at(r, 1, 0.0), "UD"), 1.25);
}

// The tutorial's stability limit for the sampled loop: TS = 0.7593 (a pole at z = -1).
TEST(Tutorial, SampledPiGoesUnstablePastTheFrameLimit) {
    auto peak = [](const std::string& ts) {
        auto r = csmp::test::run_cli("run --set TS=" + ts + " --set FINTIM=20 --csv o.csv",
                                     deck("04_sampled_pi.csmp"), {"o.csv"});
        EXPECT_EQ(r.code, 0) << r.err;
        auto csv = csmp::test::read_numeric_csv(r.files["o.csv"]);
        const auto yd = static_cast<std::size_t>(
            std::find(csv.header.begin(), csv.header.end(), "YD") - csv.header.begin());
        double last = 0;
        for (const auto& row : csv.rows)
            if (row[0] == 2 && row[1] >= 16) last = std::max(last, std::abs(row[yd] - 1));
        return last; // the largest |YD - 1| over TIME 16-20 of the RKS run
    };
    EXPECT_LT(peak("0.5"), 1e-3);
    EXPECT_GT(peak("0.75"), 0.05); // a pole at -0.97: slowly decaying alternation
    EXPECT_GT(peak("0.8"), 1.0);   // unstable
}

// ---------------------------------------------------------------------------------------------
// 5. MACRO used twice: a fourth-order Butterworth filter, PARAMETER FR=(0.5,1.0,2.0), TERMINAL

TEST(Tutorial, ButterworthGainFromTwoMacroCalls) {
    RunResult r;
    csmp::test::captured_stdout([&] { r = run_ok(deck("05_macro_filter.csmp")); });
    const double frs[] = {0.5, 1.0, 2.0};
    for (int run = 1; run <= 3; ++run) {
        const auto rows = rows_of(r, run);
        ASSERT_EQ(rows.size(), 21u) << run;
        const double fr = frs[run - 1], gain = 1 / std::sqrt(1 + std::pow(fr, 8));
        EXPECT_NEAR(col(r, rows.back(), "GEX"), gain, 1e-15);
        // RK4 with DELT = 0.005: within 1.2e-8 (measured 1.6e-9, 1.2e-8, 7.2e-9).
        EXPECT_NEAR(col(r, rows.back(), "AMP"), gain, 2e-8) << fr;
        if (fr == 1.0) { // phase -180 degrees: Y2 = -X/SQRT(2) is 0 at every print time k/2
            for (const auto& row : rows) {
                if (row.time >= 8) {
                    EXPECT_NEAR(col(r, row, "Y2"), 0.0, 1e-7) << row.time;
                }
            }
        }
    }
}

TEST(Tutorial, ButterworthMacroNamesAndTerminalReport) {
    auto t = csmp::pipeline::translate(deck("05_macro_filter.csmp"), "t.csmp");
    ASSERT_TRUE(t->ok);
    EXPECT_EQ(csmp::pipeline::output_variable_sequence(*t),
              "OUTPUT VARIABLE SEQUENCE\nPI     Z1     Z2     WC     W      GEX    X      ZZ1000 "
              "YD1    Y1\nZZ1001 YD2    Y2     AMP\n");
    auto r = csmp::test::run_cli("run", deck("05_macro_filter.csmp"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("W/WC = 0.50  GAIN  0.998053  EXACT  0.998053"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("W/WC = 1.00  GAIN  0.707107  EXACT  0.707107"), std::string::npos);
    EXPECT_NE(r.out.find("W/WC = 2.00  GAIN  0.062378  EXACT  0.062378"), std::string::npos);
}

// The tutorial's answer to exercise 5.2: deck 4's sampled PI as a MACRO, called for two frames;
// its TS = 0.25 loop is deck 4's YD (run 2, RKS) within 1e-9 (today to the last bit).
TEST(Tutorial, SampledPiMacroEqualsDeck4) {
    const std::string text = "MACRO U = DPI(E, KC, TI, TS)\n"
                             "      TRIG = IMPULS(0.0, TS)\n"
                             "      SNEW = S + TS*E\n"
                             "      S    = ZHOLD(TRIG, SNEW)\n"
                             "      U    = ZHOLD(TRIG, KC*(E + SNEW/TI))\n"
                             "ENDMAC\n"
                             "PARAMETER KP=2.0, TAU=1.0, KC=1.0, TI=1.0, D0=-0.5\n"
                             "      R    = STEP(0.0)\n"
                             "      D    = D0*STEP(3.0)\n"
                             "      UA   = DPI(R - YA, KC, TI, 0.25)\n"
                             "      YA   = REALPL(0.0, TAU, KP*(UA + D))\n"
                             "      UB   = DPI(R - YB, KC, TI, 0.1)\n"
                             "      YB   = REALPL(0.0, TAU, KP*(UB + D))\n"
                             "TIMER FINTIM=8.0, DELT=0.01, PRDEL=0.5, OUTDEL=0.05\n"
                             "METHOD RKS\n"
                             "PRINT YA, YB, UA, UB\n"
                             "END\nSTOP\nENDJOB\n";
    auto m = run_ok(text);
    auto d = run_ok(deck("04_sampled_pi.csmp"));
    const auto rows = rows_of(d, 2);
    ASSERT_EQ(m.rows.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_NEAR(col(m, m.rows[i], "YA"), col(d, rows[i], "YD"), 1e-9) << rows[i].time;
        EXPECT_NEAR(col(m, m.rows[i], "UA"), col(d, rows[i], "UD"), 1e-9) << rows[i].time;
    }
    EXPECT_NEAR(m.last("YB"), 1.0, 1e-2);
}

} // namespace
