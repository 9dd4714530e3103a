// Graves (NPS 1984), Chapter IV, Figures 4.1-4.13: what the thesis says of each figure, checked on
// the example decks examples/fa18/fig4_NN.csmp (each INCLUDEs models/fa18/fa18.csmp and sets the
// figure's flight condition with data cards). Every deck is run by the csmp binary with --csv and
// the print table (every DELT = 0.0125 s, 0..4 s) is checked here. "seed line N" is the line of
// the thesis OCR (models/fa18/thesis-ocr.txt) a quoted sentence is on.
//
// Two outcomes besides a pass:
//  * "LISTING CANNOT EXPRESS: ..." (skip): kept for decks whose printed input is exactly a
//    hard-coded one of an older listing. Since the listing's input cards read PARAMETERs, the
//    shipped decks carry every figure's inputs and this skip does not fire; anything else fails.
//    FA18_FIGURE_DECKS=DIR runs the tests on other decks.
//  * A failure: the model or a deck broke something the thesis states.
// Where the model, given a figure's inputs, contradicts the thesis (two sentences of Fig. 4.1),
// the test asserts what csmp gives and the reason for the difference, with the numbers
// (examples/fa18/README.md, "The two disagreements"): it fails if either changes.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

constexpr double kDelt = 0.0125;    // the listing's DELT, the decks' PRDEL (80 Hz frame)
constexpr double kOvershoot = 0.05; // zeta=0.7 actuators overshoot a step by 4.6 %
constexpr double kTiny = 1e-9;

std::string decks_dir() {
    if (const char* d = std::getenv("FA18_FIGURE_DECKS"); d && *d) return d;
    return FA18_EXAMPLES_DIR;
}

struct DeckRun {
    int code = -1;
    std::string err;
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows; // RUN, TIME, PRINT variables

    [[nodiscard]] std::size_t index(const std::string& name) const {
        auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) throw std::runtime_error("no column " + name);
        return static_cast<std::size_t>(it - names.begin());
    }
    [[nodiscard]] std::vector<double> col(const std::string& name) const {
        const auto i = index(name);
        std::vector<double> v;
        for (const auto& r : rows)
            v.push_back(r[i]);
        return v;
    }
    [[nodiscard]] std::vector<double> time() const { return col("TIME"); }
    // Value at time t (a print time: a multiple of DELT).
    [[nodiscard]] double at(const std::string& name, double t) const {
        const auto i = index(name);
        for (const auto& r : rows)
            if (std::fabs(r[1] - t) < 1e-7) return r[i];
        throw std::runtime_error("no row at t=" + std::to_string(t));
    }
    [[nodiscard]] bool has(const std::string& name) const {
        return std::find(names.begin(), names.end(), name) != names.end();
    }
    [[nodiscard]] bool not_a_parameter() const {
        return code != 0 && err.find("not a PARAMETER") != std::string::npos;
    }
};

// Runs examples/fa18/fig4_NN.csmp (or FA18_FIGURE_DECKS/...) once per (figure, --set list).
const DeckRun& run(int fig, const std::vector<std::string>& sets = {}) {
    static std::map<std::string, DeckRun> cache;
    char deck[32];
    std::snprintf(deck, sizeof deck, "fig4_%02d.csmp", fig);
    std::string key = deck;
    std::string flags;
    for (const auto& s : sets) {
        key += " " + s;
        flags += " --set " + s;
    }
    if (auto it = cache.find(key); it != cache.end()) return it->second;

    static int serial = 0;
    const auto tmp = std::filesystem::temp_directory_path();
    const std::string stem =
        "fa18_fig_" + std::to_string(::getpid()) + "_" + std::to_string(++serial);
    const std::string csv = (tmp / (stem + ".csv")).string();
    const std::string err = (tmp / (stem + ".err")).string();
    const std::string cmd = "'" CSMP_BINARY "' run '" + decks_dir() + "/" + deck + "'" + flags +
                            " --csv '" + csv + "' > /dev/null 2> '" + err + "'";
    const int status = std::system(cmd.c_str());
    DeckRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = csmp::test::read_file(err);
    auto parsed = csmp::test::read_numeric_csv(csmp::test::read_file(csv));
    std::filesystem::remove(csv);
    std::filesystem::remove(err);
    r.names = std::move(parsed.header);
    r.rows = std::move(parsed.rows);
    return cache.emplace(key, std::move(r)).first->second;
}

double step(double t, double t0) {
    return t >= t0 ? 1.0 : 0.0;
}
double ramp(double t, double t0) {
    return t > t0 ? t - t0 : 0.0;
}

enum class Source { Thesis, Listing, Other };
using Signal = std::function<double(double)>;
// Whether the printed input `name` is the thesis' signal, the listing's hard-coded one, or neither.
Source input_source(const DeckRun& r, const std::string& name, const Signal& thesis,
                    const Signal& listing) {
    bool is_thesis = true, is_listing = true;
    const auto t = r.time();
    const auto v = r.col(name);
    for (std::size_t i = 0; i < t.size(); ++i) {
        is_thesis = is_thesis && std::fabs(v[i] - thesis(t[i])) < 1e-9;
        is_listing = is_listing && std::fabs(v[i] - listing(t[i])) < 1e-9;
    }
    return is_thesis ? Source::Thesis : is_listing ? Source::Listing : Source::Other;
}

// The listing's input cards (models/fa18/fa18.csmp, DYNAMIC).
const Signal kListingPR1 = [](double) { return 0.0; }; // PR1=0.0*STEP(0.0)-00.0*STEP(2.0)
const Signal kListingRG1 = [](double) { return 0.0; }; // RG1=00.0*RAMP(0.0)-00.0*RAMP(2.0)
const Signal kListingNY1 = [](double) { return 0.0; }; // NY1=0.0*RAMP(0.0)-0.0*RAMP(2.0)
const Signal kListingAA1 = [](double) { return 7.0; }; // AA1=7.0*STEP(0.0)+0.0*RAMP(0.0)
// The thesis' inputs (examples/fa18/README.md gives the sources and the assumed values).
const Signal kStick6 = [](double t) { return 6.0 * step(t, 0) - 12.0 * step(t, 2); };
const Signal kStick10 = [](double t) { return 10.0 * step(t, 0) - 20.0 * step(t, 2); };
const Signal kPedal20 = [](double t) { return 20.0 * step(t, 0) - 40.0 * step(t, 2); };
const Signal kRollRamp = [](double t) { return 10.0 * ramp(t, 0) - 30.0 * ramp(t, 2); };
const Signal kAlphaRamp = [](double t) { return 7.0 * step(t, 0) + 8.0 * ramp(t, 0); };
const Signal kYawRamp = [](double t) { return 0.5 * ramp(t, 0) - 1.5 * ramp(t, 2); };
const Signal kNyRamp = [](double t) { return 0.05 * ramp(t, 0) - 0.15 * ramp(t, 2); };
const Signal kRollRampFig12 = [](double t) { return 1.0 * ramp(t, 0) - 3.0 * ramp(t, 2); };

// Skips the test when the deck runs the listing's hard-coded input instead of the thesis' one.
#define REQUIRE_INPUT(r, name, thesis, listing, what)                                              \
    do {                                                                                           \
        ASSERT_EQ((r).code, 0) << (r).err;                                                         \
        switch (input_source((r), (name), (thesis), (listing))) {                                  \
        case Source::Thesis: break;                                                                \
        case Source::Listing:                                                                      \
            GTEST_SKIP() << "LISTING CANNOT EXPRESS: " << what << ": models/fa18/fa18.csmp "       \
                         << "computes " << (name) << " from literal coefficients and a data card " \
                         << "cannot replace a computed variable (examples/fa18/README.md)";        \
        case Source::Other: FAIL() << (name) << " is neither the thesis' input nor the listing's"; \
        }                                                                                          \
    } while (0)

// A --set variant that needs the parametric input cards.
#define REQUIRE_RUN(r, what)                                                                       \
    do {                                                                                           \
        if ((r).not_a_parameter())                                                                 \
            GTEST_SKIP() << "LISTING CANNOT EXPRESS: " << what << " (" << (r).err.substr(0, 120)   \
                         << ")";                                                                   \
        ASSERT_EQ((r).code, 0) << (r).err;                                                         \
    } while (0)

// A pair's differential deflection: half the difference of its two sides, signed so that it is
// positive when the surfaces roll the aircraft right (for the leading-edge flaps, whose rolling
// sense the thesis does not state, positive is the listing's right-stick sign).
using Measure = std::function<double(const DeckRun&, std::size_t row)>;
Measure diff(const std::string& plus, const std::string& minus) {
    return [plus, minus](const DeckRun& r, std::size_t i) {
        return 0.5 * (r.rows[i][r.index(plus)] - r.rows[i][r.index(minus)]);
    };
}
const Measure kDiffStab = diff("LSTDEF", "RSTDEF");    // right stabilator TEU, left TED
const Measure kDiffAileron = diff("LALDEF", "RALDEF"); // right aileron TEU, left TED
const Measure kDiffLef = diff("RLEDEF", "LLEDEF");     // RLE1=LE5+DLE3, LLE1=LE5-DLE3
const Measure kDiffTef = diff("LTEDEF", "RTEDEF");     // right TEF up: RTE1=TE4-DTE1
const Measure kRudder = [](const DeckRun& r, std::size_t i) {
    return r.rows[i][r.index("RRDDEF")];
};

std::vector<double> series(const DeckRun& r, const Measure& m) {
    std::vector<double> v;
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        v.push_back(m(r, i));
    return v;
}
double value_at(const DeckRun& r, const Measure& m, double t) {
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        if (std::fabs(r.rows[i][1] - t) < 1e-7) return m(r, i);
    throw std::runtime_error("no row at t=" + std::to_string(t));
}
double peak(const DeckRun& r, const Measure& m, double t0, double t1) {
    double p = 0;
    for (std::size_t i = 0; i < r.rows.size(); ++i)
        if (r.rows[i][1] > t0 && r.rows[i][1] <= t1) p = std::max(p, std::fabs(m(r, i)));
    return p;
}

// "The shift from right to left stick takes place at the 2.0 second mark" (seed line 316): the
// measure has sign `first` from 0.25 s to 2.0 s, the opposite sign from 2.25 s to 4.0 s (the
// thesis' print interval is 0.25 s), and it crosses zero once, between 2.0 s and 2.25 s.
void expect_sign_and_reversal(const DeckRun& r, const Measure& m, double first, const char* what) {
    const auto t = r.time();
    const auto v = series(r, m);
    int crossings = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] >= 0.25 - 1e-9 && t[i] <= 2.0 + 1e-9) {
            EXPECT_GT(first * v[i], 0.0) << what << " at t=" << t[i] << ": " << v[i];
        }
        if (t[i] >= 2.25 - 1e-9) {
            EXPECT_LT(first * v[i], 0.0) << what << " at t=" << t[i] << ": " << v[i];
        }
        if (i > 0 && t[i] > 0.25 && v[i - 1] * v[i] < 0) {
            ++crossings;
            EXPECT_GT(t[i], 2.0) << what << " reverses before the input does";
            EXPECT_LE(t[i], 2.25 + 1e-9) << what << " reverses late";
        }
    }
    EXPECT_EQ(crossings, 1) << what;
}

// Fractional reduction of |measure| at 2.0 s (the end of the right-stick half) by the feedback.
double damping(const DeckRun& without, const DeckRun& with, const Measure& m) {
    return 1.0 - std::fabs(value_at(with, m, 2.0)) / std::fabs(value_at(without, m, 2.0));
}

// "This causes the damping effect" (seed line 323), "a damping effect is present, as it should be"
// (line 334): with the rate feedback the response is never larger during the first half (the
// feedback builds up with the ramp), ends the half smaller, and peaks lower.
void expect_damped(const DeckRun& without, const DeckRun& with, const Measure& m,
                   const char* what) {
    ASSERT_EQ(without.rows.size(), with.rows.size());
    for (std::size_t i = 0; i < with.rows.size(); ++i) {
        const double t = with.rows[i][1];
        if (t > 0 && t <= 2.0 + 1e-9) {
            EXPECT_LE(std::fabs(m(with, i)), std::fabs(m(without, i)) + 1e-9) << what << " t=" << t;
        }
    }
    EXPECT_LT(std::fabs(value_at(with, m, 2.0)), std::fabs(value_at(without, m, 2.0))) << what;
    EXPECT_LT(peak(with, m, 0, 2.0), peak(without, m, 0, 2.0)) << what;
    EXPECT_GT(damping(without, with, m), 0.01) << what;
}

// Flight conditions (1976 standard day, QC = impact pressure, examples/fa18/README.md).
const std::vector<std::string> k10kM06 = {"PS=1455.3", "QC=400.9"};
const std::vector<std::string> kSLM06 = {"PS=2116.2", "QC=583.0"};
const std::vector<std::string> k20kM09 = {"PS=972.5", "QC=672.3"};
const std::vector<std::string> kSLM09 = {"PS=2116.2", "QC=1462.9"};

// ---------------------------------------------------------------------------------------------
// Every figure.

const char* const kPair[13][2] = {{"RSTDEF", "LSTDEF"}, {"RSTDEF", "LSTDEF"}, {"RSTDEF", "LSTDEF"},
                                  {"RALDEF", "LALDEF"}, {"RALDEF", "LALDEF"}, {"RALDEF", "LALDEF"},
                                  {"RLEDEF", "LLEDEF"}, {"RLEDEF", "LLEDEF"}, {"RTEDEF", "LTEDEF"},
                                  {"RTEDEF", "LTEDEF"}, {"RRDDEF", "LRDDEF"}, {"RRDDEF", "LRDDEF"},
                                  {"RRDDEF", "LRDDEF"}};

// "Figures presented in this chapter are based on a time scale of four seconds per maneuver.
// Control surface deflections are in degrees." (seed line 312)
TEST(Fa18Figures, EveryDeckRunsFourSecondsAndPrintsItsFigureFirst) {
    for (int fig = 1; fig <= 13; ++fig) {
        const DeckRun& r = run(fig);
        ASSERT_EQ(r.code, 0) << "fig " << fig << ": " << r.err;
        ASSERT_EQ(r.rows.size(), 321u) << "fig " << fig; // 0 .. 4 s every 0.0125 s
        EXPECT_NEAR(r.rows.back()[1], 4.0, 1e-9);
        ASSERT_GE(r.names.size(), 4u);
        EXPECT_EQ(r.names[2], kPair[fig - 1][0]) << "fig " << fig;
        EXPECT_EQ(r.names[3], kPair[fig - 1][1]) << "fig " << fig;
        for (const auto& row : r.rows)
            for (double v : row)
                ASSERT_TRUE(std::isfinite(v)) << "fig " << fig;
    }
}

struct Limit {
    const char* name;
    double lo, hi;
    bool actuator; // an actuator output (CMPXPL, zeta 0.7): allow its overshoot
};
// The listing's position limits (LIMIT cards of each surface path).
const Limit kPositionLimits[] = {
    {"RST2", -24.0, 10.5, false},  {"LST2", -24.0, 10.5, false},  {"RAL1", -40.0, 40.0, false},
    {"LAL1", -25.0, 40.0, false},  {"AL5", -40.0, 40.0, false},   {"RLE2", -3.0, 33.0, false},
    {"LLE2", -3.0, 33.0, false},   {"RTE2", -8.0, 45.0, false},   {"LTE2", -8.0, 45.0, false},
    {"RD3", -30.0, 30.0, false},   {"RSTDEF", -24.0, 10.5, true}, {"LSTDEF", -24.0, 10.5, true},
    {"RALDEF", -40.0, 40.0, true}, {"LALDEF", -25.0, 40.0, true}, {"RLEDEF", -3.0, 33.0, true},
    {"LLEDEF", -3.0, 33.0, true},  {"RTEDEF", -8.0, 45.0, true},  {"LTEDEF", -8.0, 45.0, true},
    {"RRDDEF", -30.0, 30.0, true}, {"LRDDEF", -30.0, 30.0, true}};

// Thesis: the model generates "output control surface deflections which correspond to those
// expected for the F/A-18 aircraft" (abstract); limit functions are part of every path (Ch. III,
// "Descriptions of the algorithms used to implement ... limit functions"). The limits are the
// listing's; the test checks every figure's run keeps them.
TEST(Fa18Figures, EveryPositionLimitHolds) {
    for (int fig = 1; fig <= 13; ++fig) {
        const DeckRun& r = run(fig);
        ASSERT_EQ(r.code, 0) << r.err;
        for (const auto& l : kPositionLimits) {
            const double m = l.actuator ? kOvershoot * (l.hi - l.lo) : kTiny;
            for (double v : r.col(l.name)) {
                EXPECT_GE(v, l.lo - m) << "fig " << fig << " " << l.name;
                EXPECT_LE(v, l.hi + m) << "fig " << fig << " " << l.name;
            }
        }
        // Differential stabilator authority: DS4=LIMIT(-ST2R,ST2R,DS3).
        const auto ds4 = r.col("DS4"), st2r = r.col("ST2R");
        for (std::size_t i = 0; i < ds4.size(); ++i)
            EXPECT_LE(std::fabs(ds4[i]), st2r[i] + kTiny) << "fig " << fig;
    }
}

// The listing's rate limiters (RATLM cards): per 80 Hz frame, a command moves at most rate*DELT.
// The actuator outputs may exceed the command rate by the zeta=0.7 overshoot of a ramp (4.6 %).
TEST(Fa18Figures, EveryRateLimitHolds) {
    struct Rate {
        const char* name;
        double limit; // deg/s
    };
    const Rate commands[] = {{"DS5", 35.0},  {"RAL2", 100.0}, {"LAL2", 100.0},
                             {"RLE3", 18.0}, {"LLE3", 18.0},  {"DTE1", 18.0}};
    const std::pair<Measure, double> surfaces[] = {
        {kDiffStab, 35.0},
        {kDiffTef, 18.0},
        {[](const DeckRun& r, std::size_t i) { return r.rows[i][r.index("RALDEF")]; }, 100.0},
        {[](const DeckRun& r, std::size_t i) { return r.rows[i][r.index("LALDEF")]; }, 100.0},
        {[](const DeckRun& r, std::size_t i) { return r.rows[i][r.index("RLEDEF")]; }, 18.0},
        {[](const DeckRun& r, std::size_t i) { return r.rows[i][r.index("LLEDEF")]; }, 18.0}};
    for (int fig = 1; fig <= 13; ++fig) {
        const DeckRun& r = run(fig);
        ASSERT_EQ(r.code, 0) << r.err;
        const auto t = r.time();
        for (std::size_t k = 1; k < t.size(); ++k)
            ASSERT_NEAR(t[k] - t[k - 1], kDelt, 1e-9);
        for (const auto& c : commands) {
            const auto v = r.col(c.name);
            for (std::size_t k = 1; k < v.size(); ++k)
                EXPECT_LE(std::fabs(v[k] - v[k - 1]) / kDelt, c.limit + 1e-6)
                    << "fig " << fig << " " << c.name << " t=" << t[k];
        }
        int s = 0;
        for (const auto& [m, limit] : surfaces) {
            const auto v = series(r, m);
            for (std::size_t k = 1; k < v.size(); ++k)
                EXPECT_LE(std::fabs(v[k] - v[k - 1]) / kDelt, limit * (1.0 + kOvershoot))
                    << "fig " << fig << " surface #" << s << " t=" << t[k];
            ++s;
        }
    }
}

// "Directional control system responses are made by the twin rudders, which do not act
// differentially in the Auto Flap Up mode." (seed line 387). "The stabilators, leading-edge and
// trailing-edge flaps are capable of differential movement." (line 164): the law adds the
// differential command to one side and subtracts it from the other (RST1=ST16-DS5,
// LST1=ST16+DS5; RLE1=LE5+DLE3, LLE1=LE5-DLE3; RTE1=TE4-DTE1, LTE1=TE4+DTE1; RAL1 and LAL1 from
// AL5, the right aileron actuator inverted), so each pair is antisymmetric about its symmetric
// part wherever no limit cuts one side; the deflections are exact mirror images as long as the
// symmetric stabilator ST16 has stayed 0 (no pitch input, ALPHAT <= 22 deg, no roll x yaw rate)
// and |AL5| has stayed below 25 deg (LAL1's -25 deg limit).
TEST(Fa18Figures, LeftRightPairsAreAntisymmetricWhereTheLawMakesThemSo) {
    for (int fig = 1; fig <= 13; ++fig) {
        const DeckRun& r = run(fig);
        ASSERT_EQ(r.code, 0) << r.err;
        const auto rr = r.col("RRDDEF"), lr = r.col("LRDDEF");
        const auto rs = r.col("RSTDEF"), ls = r.col("LSTDEF"), st16 = r.col("ST16");
        const auto rs2 = r.col("RST2"), ls2 = r.col("LST2");
        const auto ra = r.col("RALDEF"), la = r.col("LALDEF"), al5 = r.col("AL5");
        const auto rle = r.col("RLE2"), lle = r.col("LLE2"), le5 = r.col("LE5");
        const auto rte = r.col("RTE2"), lte = r.col("LTE2"), te4 = r.col("TE4");
        bool symmetric_stab_moved = false, aileron_limited = false;
        for (std::size_t i = 0; i < rr.size(); ++i) {
            EXPECT_EQ(rr[i], lr[i]) << "fig " << fig << " rudders differ, row " << i;
            // commands: each side is the symmetric part -/+ the differential one
            if (rs2[i] > -24.0 && rs2[i] < 10.5 && ls2[i] > -24.0 && ls2[i] < 10.5) {
                EXPECT_NEAR(rs2[i] + ls2[i], 2.0 * st16[i], 1e-9) << "fig " << fig << " row " << i;
            }
            if (rle[i] > -3.0 && rle[i] < 33.0 && lle[i] > -3.0 && lle[i] < 33.0) {
                EXPECT_NEAR(rle[i] + lle[i], 2.0 * le5[i], 1e-9)
                    << "fig " << fig << " LEF row " << i;
            }
            if (rte[i] > -8.0 && rte[i] < 45.0 && lte[i] > -8.0 && lte[i] < 45.0) {
                EXPECT_NEAR(rte[i] + lte[i], 2.0 * te4[i], 1e-9)
                    << "fig " << fig << " TEF row " << i;
            }
            // deflections, while nothing has made the two sides' histories differ
            symmetric_stab_moved = symmetric_stab_moved || st16[i] != 0.0;
            aileron_limited = aileron_limited || std::fabs(al5[i]) >= 25.0;
            if (!symmetric_stab_moved) {
                EXPECT_EQ(rs[i], -ls[i]) << "fig " << fig << " row " << i;
            }
            if (!aileron_limited) {
                EXPECT_EQ(ra[i], -la[i]) << "fig " << fig << " row " << i;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Figure 4.1. Differential Stabilator Response to Roll (20,000 ft, M 0.6; +/-6 lb stick).

// "Figure 4.1. depicts differential stabilator response to a +/- 6.0lb lateral stick input. The
// shift from right to left stick takes place at the 2.0 second mark." (seed line 316); "Pilot roll
// input (PR1) in lb, + = right stick" (line 292). Right stick rolls right: right stabilator
// trailing edge up, left down.
TEST(Fig4_01, RightStickMovesRightStabilatorUpLeftDownAndReversesAt2s) {
    const DeckRun& r = run(1);
    REQUIRE_INPUT(r, "PR1", kStick6, kListingPR1, "Fig. 4.1's +/-6 lb stick");
    expect_sign_and_reversal(
        r, [](const DeckRun& x, std::size_t i) { return x.rows[i][x.index("RSTDEF")]; }, -1.0,
        "RSTDEF");
    expect_sign_and_reversal(
        r, [](const DeckRun& x, std::size_t i) { return x.rows[i][x.index("LSTDEF")]; }, +1.0,
        "LSTDEF");
}

// Fig. 4.1's flight condition (20,000 ft, M 0.6: PS 972.5, QC 267.9 lb/ft2, RI = QC/PS) and the
// stick gain the listing's roll path applies there, evaluated by hand from the FUNCTIONs of
// models/fa18/fa18.csmp (independently of csmp's native schedules):
//   F4  = LIMIT(F4T5, 0.3, 0.36 - 0.0012*QC)            = 0.03852 (PS > 500: F4T5 = 0.00275)
//   F7  = 0.05*LIMIT(25, 125, QC) + 3.75                = 10      (QC <= 325)
//   F13 = C + D*(B + D*A), D = RI, PS > 800:             = 0.15332
//         A = 0.00122*PS - 0.637, B = 0.192 - 5.42E-4*PS, C = 0.152 + 5.34E-5*PS
//         (inside its LIMIT(0.13, (445+828)*2.39E-4))
// RV2A = PR9*((F4+F13)*F7) - RG7, PR9 = the stick past the 2 lb breakout (PRBO) once the
// unity-gain pre-filter and notches have settled: 4 lb for the 6 lb stick.
struct StickGain {
    double f4, f7, f13;
    [[nodiscard]] double k() const { return (f4 + f13) * f7; }
};
StickGain stick_gain(double ps, double qc) {
    const auto limit = [](double lo, double hi, double x) { return std::min(std::max(x, lo), hi); };
    const double ri = qc / ps;
    const double p = limit(200.0, 2116.0, ps);
    const double a = p <= 800.0 ? 0.0004 + p * 3.59e-4 : 0.00122 * p - 0.637;
    const double b = p <= 800.0 ? -0.1745 - p * 8.4e-5 : 0.192 - p * 5.42e-4;
    const double c = 0.152 + p * 5.34e-5;
    const double d = limit(0.0, 2.8, ri);
    const double f13 = limit(0.13, (445.0 + limit(242.0, 828.0, p)) * 2.39e-4, c + d * (b + d * a));
    const double f4t2 = limit(200.0, 1000.0, ps);
    const double f4t5 = f4t2 <= 500.0 ? 0.2 - 0.0003 * f4t2 : 0.1 - 0.0001 * f4t2;
    const double f4 = limit(f4t5, 0.3, 0.36 - 0.0012 * qc);
    const double f7 =
        qc <= 325.0
            ? 0.05 * limit(25.0, 125.0, qc) + 3.75
            : limit(-325.0, 325.0, qc - 325.0) * limit(-386.0, 0.0, ps - 628.0) * 2.71e-5 + 10.0;
    return {f4, f7, f13};
}
constexpr double kStickPastBreakout = 6.0 - 2.0; // lb: Fig. 4.1's stick less PRBO
// The surface path quantises the command in steps of RATE80 = 0.0125 deg (RST3=QNTZR(RATE80,..)).
constexpr double kQuantum = 0.0125;
// Pins of csmp's own numbers: the fixed-step RKSFX run is deterministic, so 0.002 deg (about
// 0.1 % of the values) is far above rounding differences between builds, and below what a
// change of a gain, a limit or the breakout by one percent does to them.
constexpr double kPinTol = 0.002;

// "For the given flight conditions and pilot input, the stabilator response is very close to
// maximum." (seed line 316). Read literally (the differential stabilator near its authority
// ST2R = 10 deg, DS4=LIMIT(-ST2R,ST2R,DS3)) csmp DISAGREES: the peak is 1.684 deg, 17 % of it.
// Why: the +/-6 lb stick reaches RV2 = 4 lb * (F4+F13)*F7 = 4 * 1.918 = 7.67 through the
// reconstructed stick path (2 lb breakout), and RV7 = 0.20 (F6's ceiling) makes DS3 = RV2*RV7 =
// 1.535 deg, 1.5375 after the quantiser; the peak is that level plus the zeta = 0.7 actuator's
// overshoot of the 3.075 deg swing at the reversal (2.26 s). The reconstructed breakout does not
// explain it: without it, 6 lb * 1.918 * 0.2 = 2.3 deg, still under a quarter of the authority.
// Read as the gain (RV7 at its maximum), the sentence holds: the next test.
TEST(Fig4_01, StabilatorResponseIsFarBelowMaximumInThisModel) {
    const DeckRun& r = run(1);
    REQUIRE_INPUT(r, "PR1", kStick6, kListingPR1, "Fig. 4.1's +/-6 lb stick");
    const StickGain g = stick_gain(972.5, 267.9);
    EXPECT_NEAR(g.f4, 0.03852, 1e-9);
    EXPECT_NEAR(g.f7, 10.0, 1e-12);
    EXPECT_NEAR(g.f13, 0.15332, 1e-5);
    // The gain chain, csmp against the hand evaluation (1e-6: the same formulas in double
    // precision, and the CSV carries 16 digits; what is left is the stick filters' transient,
    // below 1e-7 by 2 s).
    const double rv2 = r.at("RV2", 2.0), rv7 = r.at("RV7", 2.0);
    EXPECT_NEAR(rv2, kStickPastBreakout * g.k(), 1e-6);
    EXPECT_NEAR(rv7, 0.2, 1e-9);
    // The settled deflection at 2 s is RV2*RV7 to within half a quantum.
    const double settled = value_at(r, kDiffStab, 2.0);
    EXPECT_NEAR(settled, rv2 * rv7, 0.5 * kQuantum + 1e-9);
    // The peak: the settled level plus at most the actuator's overshoot of the whole swing.
    const double p = peak(r, kDiffStab, 0, 4.0);
    EXPECT_GT(p, settled);
    EXPECT_LE(p, settled + kOvershoot * 2.0 * settled);
    EXPECT_NEAR(p, 1.684, kPinTol);
    // The disagreement itself: nowhere near the 10 deg authority.
    const double authority = r.at("ST2R", 1.0);
    EXPECT_EQ(authority, 10.0);
    EXPECT_LT(p, 0.2 * authority) << "the thesis' 'very close to maximum' would now hold: update "
                                     "examples/fa18/README.md";
}

// The same sentence read as the gain: "The pertinent gain schedule functions are Functions 6 and
// 101. For the given flight conditions ... the stabilator response is very close to maximum. The
// response is decreased at higher dynamic pressures." RV7 = min(F6*F35, F6-F101) is at F6's
// ceiling 0.2 here (F35 = 1, F101 = 0 with NZ = 0) and lower at sea level M 0.9.
TEST(Fig4_01, DifferentialStabilatorGainIsAtItsMaximumHereAndLowerAtHighQ) {
    const DeckRun& r = run(1);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NEAR(r.at("RV7", 2.0), 0.2, 1e-6);
    const DeckRun& hq = run(1, kSLM09);
    ASSERT_EQ(hq.code, 0) << hq.err;
    EXPECT_LT(hq.at("RV7", 2.0), 0.2 - 0.01);
}

// "The response is decreased at higher dynamic pressures." (seed line 316) At constant Mach
// (RI = qc/ps fixed) q rises as the altitude falls: 20,000 ft, 10,000 ft, sea level at M 0.6.
TEST(Fig4_01, ResponseDecreasesAtHigherDynamicPressureAtConstantMach) {
    const DeckRun& a = run(1);
    const DeckRun& b = run(1, k10kM06);
    const DeckRun& c = run(1, kSLM06);
    REQUIRE_INPUT(a, "PR1", kStick6, kListingPR1, "Fig. 4.1's +/-6 lb stick");
    ASSERT_EQ(b.code, 0) << b.err;
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_LT(peak(b, kDiffStab, 0, 2.0), peak(a, kDiffStab, 0, 2.0));
    EXPECT_LT(peak(c, kDiffStab, 0, 2.0), peak(b, kDiffStab, 0, 2.0));
}

// The same sentence at constant altitude: q rises with Mach (20,000 ft, M 0.6 -> M 0.9, qc 267.9
// -> 672.3 lb/ft2). csmp DISAGREES: the first-half peak differential stabilator grows, 1.611 ->
// 1.993 deg. Why: RV7 stays at F6's ceiling 0.2 at both Mach numbers, and the stick gain
// (F4+F13)*F7 rises from 1.918 to 2.376 (+24 %): F13 reads RI = qc/ps, which grows with Mach
// (0.275 -> 0.691), and rises 0.153 -> 0.235, more than F4 (which reads qc) falls, 0.0385 ->
// its floor 0.00275; F7 is 10 at both. The thesis' sentence holds at constant Mach (the test
// above), where RI is fixed and only the qc-scheduled gains move.
TEST(Fig4_01, ResponseGrowsWithMachAtConstantAltitudeInThisModel) {
    const DeckRun& a = run(1);
    const DeckRun& b = run(1, k20kM09);
    REQUIRE_INPUT(a, "PR1", kStick6, kListingPR1, "Fig. 4.1's +/-6 lb stick");
    ASSERT_EQ(b.code, 0) << b.err;
    const StickGain low = stick_gain(972.5, 267.9), high = stick_gain(972.5, 672.3);
    EXPECT_GT(high.f13 - low.f13, low.f4 - high.f4); // F13's rise outweighs F4's fall
    EXPECT_NEAR(high.f4, 0.00275, 1e-9);             // F4 at its floor F4T5
    EXPECT_NEAR(high.f7, 10.0, 1e-12);
    EXPECT_NEAR(high.k() / low.k(), 2.376 / 1.918, 1e-3);
    // csmp's chain at both Mach numbers (1e-6 as above).
    EXPECT_NEAR(a.at("RV7", 2.0), 0.2, 1e-9);
    EXPECT_NEAR(b.at("RV7", 2.0), 0.2, 1e-9);
    EXPECT_NEAR(a.at("RV2", 2.0), kStickPastBreakout * low.k(), 1e-6);
    EXPECT_NEAR(b.at("RV2", 2.0), kStickPastBreakout * high.k(), 1e-6);
    // The response follows the gain: the settled levels are RV2*RV7 to half a quantum, and the
    // first-half peaks are csmp's pinned numbers.
    EXPECT_NEAR(value_at(b, kDiffStab, 2.0), kStickPastBreakout * high.k() * 0.2,
                0.5 * kQuantum + 1e-9);
    const double low_q = peak(a, kDiffStab, 0, 2.0), high_q = peak(b, kDiffStab, 0, 2.0);
    EXPECT_NEAR(low_q, 1.611, kPinTol);
    EXPECT_NEAR(high_q, 1.993, kPinTol);
    EXPECT_GT(high_q, low_q) << "the thesis' 'decreased at higher dynamic pressures' would now "
                                "hold at constant altitude: update examples/fa18/README.md";
}

// ---------------------------------------------------------------------------------------------
// Figure 4.2. Differential Stabilizer Response with Roll Rate Feedback.

// "Figure 4.2. shows differential stabilator response to the same input as for Figure 4.1., but
// with roll rate gyro feedback added as a ramp type input. This causes the damping effect on the
// stabilator motion." (seed line 323)
TEST(Fig4_02, RollRateFeedbackDampsTheDifferentialStabilator) {
    const DeckRun& with = run(2);
    const DeckRun& without = run(1);
    REQUIRE_INPUT(with, "PR1", kStick6, kListingPR1, "Fig. 4.2's +/-6 lb stick");
    REQUIRE_INPUT(with, "RG1", kRollRamp, kListingRG1, "Fig. 4.2's roll rate ramp");
    REQUIRE_INPUT(without, "PR1", kStick6, kListingPR1, "Fig. 4.1's +/-6 lb stick");
    expect_damped(without, with, kDiffStab, "differential stabilator");
    expect_sign_and_reversal(with, kDiffStab, +1.0, "differential stabilator with feedback");
}

// "The overshoot caused when the input signals are reversed in sign is to some extent believed to
// be an artifact of the programming of the roll rate feedback input" (seed line 323): after the
// reversal the response overshoots its final value, and beyond the unfed response's.
TEST(Fig4_02, OvershootWhenTheInputsReverse) {
    const DeckRun& with = run(2);
    const DeckRun& without = run(1);
    REQUIRE_INPUT(with, "PR1", kStick6, kListingPR1, "Fig. 4.2's +/-6 lb stick");
    REQUIRE_INPUT(with, "RG1", kRollRamp, kListingRG1, "Fig. 4.2's roll rate ramp");
    const double after = peak(with, kDiffStab, 2.0, 4.0);
    EXPECT_GT(after, 1.2 * std::fabs(value_at(with, kDiffStab, 4.0)));
    EXPECT_GT(after, peak(without, kDiffStab, 2.0, 4.0));
}

// ---------------------------------------------------------------------------------------------
// Figure 4.3. Differential Stabilator Response to Yaw (pedal, angle-of-attack ramp).

// "Figure 4.3. shows differential stabilator motion due to a rudder input. This demonstrates the
// rudder-to-roll surface CAS interconnect, which is gain-scheduled by Function 39 using
// angle-of-attack. A ramp input was used to simulate the angle-of-attack signal." (seed line 325)
// F39 is 0 up to ALPHAT = 13 deg and 1 at 25 deg: no differential stabilator while ALPHAT < 13,
// then one that grows with ALPHAT, rolling the way the pedal yaws (right pedal, right roll).
void expect_interconnect_grows_with_alpha(const DeckRun& r, const Measure& m, const char* what) {
    const auto t = r.time(), alpha = r.col("ALPHAT");
    const auto v = series(r, m);
    double onset = -1;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (alpha[i] < 13.0 && onset < 0) {
            EXPECT_NEAR(v[i], 0.0, 1e-9)
                << what << " moves at ALPHAT " << alpha[i] << ", t=" << t[i];
        } else if (onset < 0) {
            onset = t[i];
        }
    }
    ASSERT_GT(onset, 0.0) << "ALPHAT never reaches 13 deg";
    ASSERT_LT(onset, 1.75) << "the interconnect should act in the right-pedal half";
    // Right pedal (t < 2): roll right, growing as ALPHAT rises.
    EXPECT_GT(value_at(r, m, 1.875), 0.0) << what;
    EXPECT_GT(value_at(r, m, 2.0), value_at(r, m, 1.875)) << what;
    // Left pedal (t > 2.25): roll left, growing with ALPHAT up to 22 deg (3.38 s).
    EXPECT_LT(value_at(r, m, 2.5), 0.0) << what;
    EXPECT_LT(value_at(r, m, 3.25), value_at(r, m, 2.5)) << what;
    EXPECT_LT(value_at(r, m, 3.25), value_at(r, m, 2.75)) << what;
}

TEST(Fig4_03, PedalMovesTheDifferentialStabilatorAsAlphaRisesThroughF39) {
    const DeckRun& r = run(3);
    REQUIRE_INPUT(r, "PY1", kPedal20, kPedal20, "Fig. 4.3's pedal");
    REQUIRE_INPUT(r, "AA1", kAlphaRamp, kListingAA1, "Fig. 4.3's angle-of-attack ramp");
    expect_interconnect_grows_with_alpha(r, kDiffStab, "differential stabilator");
}

// ---------------------------------------------------------------------------------------------
// Figure 4.4. Aileron Response to Roll.

// "Aileron motion due to a +/- 6.0lb roll input is depicted in Figure 4.4." (seed line 327);
// + = right stick: right aileron trailing edge up (RALDEF < 0), left down.
TEST(Fig4_04, RightStickMovesRightAileronUpLeftDownAndReversesAt2s) {
    const DeckRun& r = run(4);
    REQUIRE_INPUT(r, "PR1", kStick6, kListingPR1, "Fig. 4.4's +/-6 lb stick");
    expect_sign_and_reversal(
        r, [](const DeckRun& x, std::size_t i) { return x.rows[i][x.index("RALDEF")]; }, -1.0,
        "RALDEF");
    expect_sign_and_reversal(
        r, [](const DeckRun& x, std::size_t i) { return x.rows[i][x.index("LALDEF")]; }, +1.0,
        "LALDEF");
}

// "the air data gain schedule lessens aileron response at high dynamic pressures where aeroelastic
// effects would otherwise cause aileron reversal." (seed line 327): smaller at 10,000 ft than at
// 20,000 ft (M 0.6), nil at sea level M 0.9 (F36 = 0; "At the indicated Mach number, aileron
// response is nil", line 358).
TEST(Fig4_04, AileronResponseLessensAtHighDynamicPressure) {
    const DeckRun& a = run(4);
    const DeckRun& b = run(4, k10kM06);
    const DeckRun& c = run(4, kSLM09);
    REQUIRE_INPUT(a, "PR1", kStick6, kListingPR1, "Fig. 4.4's +/-6 lb stick");
    ASSERT_EQ(b.code, 0) << b.err;
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_LT(peak(b, kDiffAileron, 0, 2.0), peak(a, kDiffAileron, 0, 2.0));
    EXPECT_LT(peak(c, kDiffAileron, 0, 4.0), 1e-9);
    EXPECT_GT(peak(c, kDiffStab, 0, 2.0), 0.5) << "the stick still acts at sea level M 0.9";
}

// "Both functions decrease gain as their input values increase: in the case of increasing
// angle-of-attack, this is to reduce sideslip" (seed line 327). F35 is 1 up to ALPHAT 14 deg and
// falls above; AA1 = 25 (ALPHAT 16.65 deg, below F39's and the pitch AOA feedback's effect on the
// ailerons) against the figure's AA1 = 7 (6.03 deg).
TEST(Fig4_04, AileronGainDecreasesWithAngleOfAttack) {
    const DeckRun& a = run(4);
    REQUIRE_INPUT(a, "PR1", kStick6, kListingPR1, "Fig. 4.4's +/-6 lb stick");
    const DeckRun& b = run(4, {"AA1A=25.0"});
    REQUIRE_RUN(b, "a higher constant angle of attack needs AA1 to read a parameter");
    EXPECT_LT(peak(b, kDiffAileron, 0.5, 2.0), 0.95 * peak(a, kDiffAileron, 0.5, 2.0));
}

// ---------------------------------------------------------------------------------------------
// Figure 4.5. Aileron Response with Roll Rate Feedback.

// "When roll rate feedback is added to the aileron roll motion, it is seen that a damping effect
// is present, as it should be. This is shown in Figure 4.5." (seed line 334)
TEST(Fig4_05, RollRateFeedbackDampsTheAilerons) {
    const DeckRun& with = run(5);
    const DeckRun& without = run(4);
    REQUIRE_INPUT(with, "PR1", kStick6, kListingPR1, "Fig. 4.5's +/-6 lb stick");
    REQUIRE_INPUT(with, "RG1", kRollRamp, kListingRG1, "Fig. 4.5's roll rate ramp");
    REQUIRE_INPUT(without, "PR1", kStick6, kListingPR1, "Fig. 4.4's +/-6 lb stick");
    expect_damped(without, with, kDiffAileron, "aileron");
    expect_sign_and_reversal(with, kDiffAileron, +1.0, "aileron with feedback");
}

// "Roll rate feedback is gain-scheduled by Function 4, which acts to decrease feedback gain as
// dynamic pressure increases." (seed line 334): the fed-back signal RG7 (F4*p plus the listing's
// small-rate term (0.12-F4)*LIMIT(-10,10,p)) for the same roll-rate ramp falls as q rises.
TEST(Fig4_05, RollRateFeedbackGainDecreasesAsDynamicPressureIncreases) {
    const DeckRun& a = run(5);
    const DeckRun& b = run(5, k10kM06);
    const DeckRun& c = run(5, kSLM09);
    REQUIRE_INPUT(a, "RG1", kRollRamp, kListingRG1, "Fig. 4.5's roll rate ramp");
    ASSERT_EQ(b.code, 0) << b.err;
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_GT(a.at("RG7", 2.0), b.at("RG7", 2.0));
    EXPECT_GE(b.at("RG7", 2.0), c.at("RG7", 2.0) - 1e-9);
    EXPECT_GT(c.at("RG7", 2.0), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Figure 4.6. Aileron Response to Yaw.

// "The rudder-to-roll surface CAS interconnect signal causes an aileron deflection as
// angle-of-attack is increased. This effect is shown in Figure 4.6., and is analogous to that
// noted in Figure 4.3." (seed line 356)
TEST(Fig4_06, PedalMovesTheAileronsAsAlphaRisesThroughF39) {
    const DeckRun& r = run(6);
    REQUIRE_INPUT(r, "PY1", kPedal20, kPedal20, "Fig. 4.6's pedal");
    REQUIRE_INPUT(r, "AA1", kAlphaRamp, kListingAA1, "Fig. 4.6's angle-of-attack ramp");
    expect_interconnect_grows_with_alpha(r, kDiffAileron, "aileron");
}

// ---------------------------------------------------------------------------------------------
// Figure 4.7. Differential Leading-Edge Flap Response to Roll (sea level, M 0.9; +/-10 lb).

// "Differential leading-edge flap motion in response to a +/- 10.0 lb roll input is displayed in
// Figure 4.7. At the indicated Mach number, aileron response is nil." (seed line 358)
TEST(Fig4_07, AileronIsNilWhileTheDifferentialLeadingEdgeFlapsAct) {
    const DeckRun& r = run(7);
    REQUIRE_INPUT(r, "PR1", kStick10, kListingPR1, "Fig. 4.7's +/-10 lb stick");
    for (double v : r.col("RALDEF"))
        EXPECT_NEAR(v, 0.0, 1e-9);
    for (double v : r.col("LALDEF"))
        EXPECT_NEAR(v, 0.0, 1e-9);
    EXPECT_GT(peak(r, kDiffLef, 0, 2.0), 0.5);
    // the listing's sign (seed line 1057, RI1=LE5+LE3): right LEF down for right stick
    expect_sign_and_reversal(r, kDiffLef, +1.0, "differential LEF");
}

// "At higher dynamic pressures, as noted earlier, aileron gain is decreased to reduce aeroelastic
// effects. Differential leading-edge and trailing-edge flaps are incorporated to maintain an
// acceptable roll response under these circumstances." (seed line 358): at the low-q condition of
// Fig. 4.1 (20,000 ft M 0.6, F93 = 0) the same stick moves the leading-edge flaps together only.
TEST(Fig4_07, NoDifferentialLeadingEdgeFlapAtLowDynamicPressure) {
    const DeckRun& r = run(1);
    REQUIRE_INPUT(r, "PR1", kStick6, kListingPR1, "Fig. 4.1's +/-6 lb stick");
    EXPECT_LT(peak(r, kDiffLef, 0, 4.0), 1e-9);
    EXPECT_GT(peak(r, kDiffAileron, 0, 2.0), 1.0);
}

// ---------------------------------------------------------------------------------------------
// Figure 4.8. Differential Leading-Edge Flap Response to Roll with Roll Rate Feedback.

// "The expected effect of roll rate feedback on differential leading-edge flap motion is shown in
// Figure 4.8. The damping is noticeably less than for the differential stabilator and aileron
// damping observed previously" (seed line 370). "Noticeably less": at most half the fractional
// reduction at 2 s that the same roll-rate ramp gives the differential stabilator (4.2 vs 4.1)
// and the ailerons (4.5 vs 4.4).
TEST(Fig4_08, RollRateFeedbackDampsTheLeadingEdgeFlapsNoticeablyLess) {
    const DeckRun& with = run(8);
    const DeckRun& without = run(7);
    REQUIRE_INPUT(with, "PR1", kStick10, kListingPR1, "Fig. 4.8's +/-10 lb stick");
    REQUIRE_INPUT(with, "RG1", kRollRamp, kListingRG1, "Fig. 4.8's roll rate ramp");
    REQUIRE_INPUT(run(2), "RG1", kRollRamp, kListingRG1, "Fig. 4.2's roll rate ramp");
    REQUIRE_INPUT(run(5), "RG1", kRollRamp, kListingRG1, "Fig. 4.5's roll rate ramp");
    expect_damped(without, with, kDiffLef, "differential LEF");
    const double lef = damping(without, with, kDiffLef);
    const double stab = damping(run(1), run(2), kDiffStab);
    const double ail = damping(run(4), run(5), kDiffAileron);
    EXPECT_LT(lef, 0.5 * stab) << "LEF " << lef << ", stabilator " << stab;
    EXPECT_LT(lef, 0.5 * ail) << "LEF " << lef << ", aileron " << ail;
}

// ---------------------------------------------------------------------------------------------
// Figures 4.9 and 4.10. Differential Trailing-Edge Flap Response to Roll, without and with roll
// rate feedback.

// "Figures 4.9. and 4.10. depict similar responses for differential trailing-edge flaps, without
// and with roll rate feedback, respectively." (seed line 370); the differential flaps are there
// "to maintain an acceptable roll response" (line 358): right stick, right TEF up, left down.
TEST(Fig4_09, DifferentialTrailingEdgeFlapsRollWithTheStickAndReverseAt2s) {
    const DeckRun& r = run(9);
    REQUIRE_INPUT(r, "PR1", kStick10, kListingPR1, "Fig. 4.9's +/-10 lb stick");
    EXPECT_GT(peak(r, kDiffTef, 0, 2.0), 0.5);
    expect_sign_and_reversal(r, kDiffTef, +1.0, "differential TEF");
}

// "similar responses ... with roll rate feedback" (seed line 370), as Fig. 4.8: damped, and
// noticeably less than the differential stabilator and the ailerons.
TEST(Fig4_10, RollRateFeedbackDampsTheTrailingEdgeFlapsNoticeablyLess) {
    const DeckRun& with = run(10);
    const DeckRun& without = run(9);
    REQUIRE_INPUT(with, "PR1", kStick10, kListingPR1, "Fig. 4.10's +/-10 lb stick");
    REQUIRE_INPUT(with, "RG1", kRollRamp, kListingRG1, "Fig. 4.10's roll rate ramp");
    REQUIRE_INPUT(run(2), "RG1", kRollRamp, kListingRG1, "Fig. 4.2's roll rate ramp");
    REQUIRE_INPUT(run(5), "RG1", kRollRamp, kListingRG1, "Fig. 4.5's roll rate ramp");
    expect_damped(without, with, kDiffTef, "differential TEF");
    const double tef = damping(without, with, kDiffTef);
    EXPECT_LT(tef, 0.5 * damping(run(1), run(2), kDiffStab));
    EXPECT_LT(tef, 0.5 * damping(run(4), run(5), kDiffAileron));
}

// ---------------------------------------------------------------------------------------------
// Figure 4.11. Rudder Response to Yaw (20,000 ft, M 0.6; +/-20 lb pedal, no feedback).

// "Rudder response to a +/- 20.0lb rudder pedal input is shown in Figure 4.11." (seed line 387);
// "Pilot yaw input (PY1) in lb, + = right rudder" (line 293). Right pedal: both rudders trailing
// edge right (negative: the listing's rudder is + trailing edge left), reversing at 2 s.
TEST(Fig4_11, RightPedalMovesBothRuddersTrailingEdgeRightAndReversesAt2s) {
    const DeckRun& r = run(11);
    REQUIRE_INPUT(r, "PY1", kPedal20, kPedal20, "Fig. 4.11's pedal");
    for (double v : r.col("YG8"))
        ASSERT_EQ(v, 0.0) << "Fig. 4.11 has no yaw-rate feedback";
    expect_sign_and_reversal(r, kRudder, -1.0, "rudder");
    EXPECT_GT(peak(r, kRudder, 0, 2.0), 1.0);
}

// ---------------------------------------------------------------------------------------------
// Figure 4.12. Rudder Response to Yaw with Feedback.

// "Figure 4.12. shows rudder motion when feedback signals are added to the simulation. The damping
// effect is the sum of stability axis yaw rate ... and lateral acceleration feedbacks." (seed line
// 387). The listing's yaw-rate ramp alone already damps the pedal response.
TEST(Fig4_12, FeedbackDampsTheRudder) {
    const DeckRun& with = run(12);
    const DeckRun& without = run(11);
    REQUIRE_INPUT(with, "PY1", kPedal20, kPedal20, "Fig. 4.12's pedal");
    REQUIRE_INPUT(with, "YG1", kYawRamp, kYawRamp, "Fig. 4.12's yaw rate ramp");
    expect_damped(without, with, kRudder, "rudder");
    expect_sign_and_reversal(with, kRudder, -1.0, "rudder with feedback");
}

// "The damping effect is the sum of stability axis yaw rate (this feedback signal is a blend of
// yaw and roll rates, and angle-of-attack data), and lateral acceleration feedbacks." (seed line
// 387): with the lateral acceleration (and roll rate) ramps of the LABEL card "WITH YG,NY, RG
// FEEDBACK" the rudder is damped more than by the yaw rate alone.
TEST(Fig4_12, LateralAccelerationFeedbackAddsToTheDamping) {
    const DeckRun& all = run(12);
    REQUIRE_INPUT(all, "NY1", kNyRamp, kListingNY1, "Fig. 4.12's lateral acceleration ramp");
    REQUIRE_INPUT(all, "RG1", kRollRampFig12, kListingRG1, "Fig. 4.12's roll rate ramp");
    const DeckRun& yaw_only = run(12, {"NY1A=0.0", "NY1B=0.0", "RG1A=0.0", "RG1B=0.0"});
    REQUIRE_RUN(yaw_only, "the yaw-rate-only variant needs NY1 and RG1 to read parameters");
    const DeckRun& none = run(11);
    EXPECT_GT(damping(none, all, kRudder), damping(none, yaw_only, kRudder) + 0.05);
}

// ---------------------------------------------------------------------------------------------
// Figure 4.13. Rudder Response to Roll.

// "Rolling surface-to-rudder interconnect signal operation can be seen in Figure 4.13. Functions
// 30 (air data), and 38 (angle-of-attack and air data) shape this response." (seed line 401), for
// "sideslip reduction" (line 397): with no pedal the stick moves both rudders, trailing edge right
// for right stick (into the turn, as right pedal does), reversing with the stick.
TEST(Fig4_13, RollingSurfaceInterconnectMovesTheRuddersWithTheStick) {
    const DeckRun& r = run(13);
    REQUIRE_INPUT(r, "PR1", kStick6, kListingPR1, "Fig. 4.13's +/-6 lb stick");
    for (double v : r.col("PY1"))
        ASSERT_EQ(v, 0.0) << "Fig. 4.13 has no pedal input";
    EXPECT_GT(peak(r, kRudder, 0, 2.0), 0.5);
    expect_sign_and_reversal(r, kRudder, -1.0, "rudder");
}

} // namespace
