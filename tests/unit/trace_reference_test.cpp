// Independent references for the RKS and F/A-18 trace goldens (tests/golden/trace): every pass
// csmp's trace records is recomputed here from the methods' definitions, not by csmp's code.
//
// RKS is Merson's Runge-Kutta (Merson 1957; docs/language.md "Variable-step methods"):
//   c = 0, 1/3, 1/3, 1/2, 1
//   k2 = f(y + h k1/3)            k3 = f(y + h (k1 + k2)/6)
//   k4 = f(y + h (k1 + 3 k3)/8)   k5 = f(y + h (k1 - 3 k3 + 4 k4)/2)
//   y1 = y + h (k1 + 4 k4 + k5)/6,  err = h (2 k1 - 9 k3 + 8 k4 - k5)/30
// and its step control (language.md): a step passes when |err| <= ABSERR + RELERR |y1|; a failed
// step is halved and repeated from the same point; a step whose |err| is under 1/32 of the
// bound lets the next one double, never beyond DELMAX; a step ends exactly on each print time
// and switching instant (D3). Around a switching instant the stages see the input of the open
// interval they integrate over: the step that ends on it evaluates its last stage a probe
// (1e-5 h) before it, the step after it starts with one extra pass a probe after it.
#include "golden.hpp"

#include "explain/trace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

namespace {

using csmp::explain::PassRecord;
using csmp::explain::Trace;
using csmp::explain::trace_run;
using csmp::explain::TraceOptions;
using csmp::run::PassKind;

constexpr double kProbe = 1e-5; // the limit probe, a fraction of the step (language.md D3)

// One evaluation as the method's definition says it happens.
struct Expected {
    PassKind kind;
    double time;
    double x; // the state in the pass (a stage's state, or the accepted value)
    double p; // the switched input the pass sees
    bool keep = false;
    bool rejected = false;
};

// The model X' = P - 0.5 X of both RKS decks, with P a pulse of height 1 on [on, off]
// (PULSE(0.2, IMPULS(0.5, 0.0)): triggered at 0.5, 1 through 0.7 inclusive, blocks.md).
struct PulseModel {
    double on = 0.5, off = 0.7;
    // The input on the open interval a step integrates over, from its start t0.
    [[nodiscard]] double piece(double t0) const { return t0 >= on && t0 < off ? 1.0 : 0.0; }
    // At an accepted point (the pulse's end is inclusive).
    [[nodiscard]] double at_point(double t) const { return t >= on && t <= off ? 1.0 : 0.0; }
    [[nodiscard]] static double f(double p, double x) { return p - 0.5 * x; }
};

struct RksSettings {
    double fintim = 1.0, prdel = 0.25;
    double delt = 0.25 / 16;             // no DELT card: PRDEL/16 (language.md 5.1, rule 4)
    double delmax = 0.25;                // no DELMAX card: PRDEL
    double abserr = 1e-3, relerr = 1e-4; // the defaults (language.md 5.3)
    // The longest step the model's blocks allow: DELAY(N, P, X) takes its N samples at
    // accepted points, so that they span P no step is longer than P/N (blocks.md, DELAY).
    double cap = HUGE_VAL;
};

// The whole run, pass by pass (INITIAL and TERMINAL left out), and the steps it took.
struct RksReference {
    std::vector<Expected> passes;
    long accepted = 0, rejected = 0;
};

RksReference merson_run(const PulseModel& m, const RksSettings& s) {
    RksReference out;
    out.passes.push_back({PassKind::First, 0.0, 0.0, m.at_point(0.0), false});
    out.passes.push_back({PassKind::Accepted, 0.0, 0.0, m.at_point(0.0), true});
    const double switches[] = {m.on, m.off};
    double h = std::min(s.delt, s.delmax);
    double t = 0.0, y = 0.0;
    long next_print = 1;
    bool after_switch = false, retry = false;
    while (t < s.fintim) {
        const double print_time = s.prdel * static_cast<double>(next_print);
        double sw = HUGE_VAL;
        for (double w : switches)
            if (w > t + 1e-9 * s.delmax) sw = std::min(sw, w);
        const double target = std::min(print_time, sw);
        double step = std::min(h, std::min(s.cap, s.delmax));
        bool lands = false;
        // A step that would end within a hair (1e-9 of it) of the target ends on it.
        if (t + step >= target - 1e-9 * step) {
            step = target - t;
            lands = true;
        }
        const bool at_switch = lands && sw <= target;
        const double p = m.piece(t);
        const std::size_t first = out.passes.size();
        if (after_switch && !retry)
            out.passes.push_back({PassKind::RightLimit, t + kProbe * step, y, p, false});
        const double k1 = PulseModel::f(p, y);
        const double y2 = y + step * (k1 / 3);
        const double k2 = PulseModel::f(p, y2);
        const double y3 = y + step * ((k1 + k2) / 6);
        const double k3 = PulseModel::f(p, y3);
        const double y4 = y + step * ((k1 + 3 * k3) / 8);
        const double k4 = PulseModel::f(p, y4);
        const double y5 = y + step * ((k1 - 3 * k3 + 4 * k4) / 2);
        const double k5 = PulseModel::f(p, y5);
        const double end_stage = at_switch ? t + step - kProbe * step : t + step;
        out.passes.push_back({PassKind::Stage, t + step / 3, y2, p});
        out.passes.push_back({PassKind::Stage, t + step / 3, y3, p});
        out.passes.push_back({PassKind::Stage, t + step / 2, y4, p});
        out.passes.push_back({PassKind::Stage, end_stage, y5, p});
        const double y1 = y + step * (k1 + 4 * k4 + k5) / 6;
        const double err = step * (2 * k1 - 9 * k3 + 8 * k4 - k5) / 30;
        const double ratio = std::fabs(err) / (s.abserr + s.relerr * std::fabs(y1));
        if (ratio > 1.0) {
            ++out.rejected;
            // The right-limit pass stays: the retry takes its stage 1 from it.
            for (std::size_t k = first; k < out.passes.size(); ++k)
                if (out.passes[k].kind == PassKind::Stage) out.passes[k].rejected = true;
            h = step / 2;
            retry = true;
            continue;
        }
        retry = false;
        ++out.accepted;
        t = lands ? target : t + step;
        y = y1;
        after_switch = at_switch;
        out.passes.push_back({PassKind::Accepted, t, y, m.at_point(t), true});
        if (lands && target == print_time) ++next_print;
        if (ratio < 1.0 / 32 && !lands)
            h = std::min(2 * step, s.delmax);
        else if (!lands)
            h = step;
    }
    return out;
}

// The trace of the whole first run, every pass.
Trace whole_trace(const std::string& deck) {
    auto t = csmp::test::translate_file(deck);
    EXPECT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    TraceOptions o;
    o.passes = 100000;
    o.variables = {"X", "P"};
    Trace tr = trace_run(*t, o);
    EXPECT_TRUE(tr.ok) << tr.error;
    EXPECT_FALSE(tr.cut);
    return tr;
}

// Both computations evaluate the same formulas in double, in an order that may differ: they
// agree to rounding, a few 1e-16 per step over at most a few dozen steps. 1e-12 leaves room for
// that; a wrong coefficient or a stage at the wrong state is off by 1e-6 or more here.
constexpr double kSameFormulas = 1e-12;

void expect_matches(const Trace& tr, const RksReference& ref) {
    // INITIAL first, TERMINAL last: the DYNAMIC passes lie between.
    ASSERT_EQ(tr.passes.size(), ref.passes.size() + 2);
    EXPECT_EQ(tr.passes.front().kind, PassKind::Initial);
    EXPECT_EQ(tr.passes.back().kind, PassKind::Terminal);
    for (std::size_t k = 0; k < ref.passes.size(); ++k) {
        const PassRecord& r = tr.passes[k + 1];
        const Expected& e = ref.passes[k];
        SCOPED_TRACE("pass " + std::to_string(k + 1) + " (" + r.what + " at TIME " +
                     std::to_string(r.time) + ")");
        EXPECT_EQ(r.pass, static_cast<long>(k + 1));
        EXPECT_EQ(r.kind, e.kind);
        EXPECT_NEAR(r.time, e.time, kSameFormulas);
        EXPECT_NEAR(r.values[0], e.x, kSameFormulas * std::max(1.0, std::fabs(e.x)));
        EXPECT_EQ(r.values[1], e.p);
        EXPECT_EQ(r.keep, e.keep);
        EXPECT_EQ(r.rejected, e.rejected);
    }
}

// The rows of a golden trace: pass number -> TIME and the printed values.
struct GoldenRow {
    double time;
    std::string what;
    std::vector<double> values;
};

std::map<long, GoldenRow> golden_rows(const std::string& relative, std::size_t columns) {
    const std::string text = csmp::test::read_file(csmp::test::repo_root() + "/" + relative);
    // "   34  0.566667    RKS stage 2          0  0.0666667     1             0"
    const std::regex row(R"(^\s*(\d+)\s+(\S+)\s+([A-Za-z][A-Za-z0-9 ]*?)\s+([01])\s+(.*)$)");
    std::map<long, GoldenRow> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        GoldenRow g{std::stod(m[2]), m[3], {}};
        std::istringstream values(m[5].str());
        double v = 0;
        while (g.values.size() < columns && values >> v)
            g.values.push_back(v);
        if (g.values.size() == columns) rows[std::stol(m[1])] = g;
    }
    return rows;
}

// A golden prints 6 significant digits ({:.6g}): within half a unit of the 6th digit.
void expect_printed(double printed, double exact) {
    EXPECT_NEAR(printed, exact, 5e-6 * std::fabs(exact) + 1e-300) << "printed " << printed;
}

// rks.csmp's D = DELAY(2, 0.2, X): steps of at most 0.1.
RksSettings rks_deck() {
    RksSettings s;
    s.cap = 0.2 / 2;
    return s;
}

// tests/golden/trace/rks.csmp with the default bounds: every step passes (the model is 0 until
// the pulse, then smooth on each piece), each at most 0.1 long.
TEST(TraceReference, RksDeckPassByPassAgainstMerson) {
    const RksReference ref = merson_run(PulseModel{}, rks_deck());
    EXPECT_EQ(ref.rejected, 0);
    expect_matches(whole_trace("tests/golden/trace/rks.csmp"), ref);
}

// The golden itself (TIME 0.4 on, as TraceGolden.RksLandsOnASwitchingInstant makes it) against
// the same reference, row by row.
TEST(TraceReference, RksGoldenRowsAgainstMerson) {
    const RksReference ref = merson_run(PulseModel{}, rks_deck());
    const auto rows = golden_rows("tests/golden/trace/rks.txt", 2);
    ASSERT_EQ(rows.size(), 30u); // 30 passes from TIME 0.4, all DYNAMIC
    for (const auto& [pass, g] : rows) {
        SCOPED_TRACE("golden pass " + std::to_string(pass));
        ASSERT_LE(static_cast<std::size_t>(pass), ref.passes.size());
        const Expected& e = ref.passes[static_cast<std::size_t>(pass - 1)];
        expect_printed(g.time, e.time);
        expect_printed(g.values[0], e.x);
        EXPECT_EQ(g.values[1], e.p);
    }
}

// tests/golden/trace/rks_rejected.csmp: the same model under bounds of 1e-10, so that steps
// fail their error test; the reference decides each step, and csmp must mark the same passes
// rejected.
TEST(TraceReference, RksRejectedStepsAgainstMerson) {
    RksSettings s;
    s.abserr = 1e-10;
    s.relerr = 1e-10;
    const RksReference ref = merson_run(PulseModel{}, s);
    EXPECT_GT(ref.rejected, 0);
    const Trace tr = whole_trace("tests/golden/trace/rks_rejected.csmp");
    expect_matches(tr, ref);
    long marked_ends = 0;
    for (const auto& r : tr.passes)
        marked_ends += r.last_of_rejected ? 1 : 0;
    EXPECT_EQ(marked_ends, ref.rejected);
}

// The F/A-18 golden around the stick reversal (figure 4.1, from TIME 1.975, RKSFX, DELT =
// RATE80 = 0.0125), through the listing's roll-stick path (models/fa18/fa18.csmp):
//   PR1 = 6*STEP(0) - 12*STEP(2)             (fig4_01.csmp's PARAMETER card)
//   PR2 = DEADSP(-PRBO, PRBO, PR1), PRBO = 2  (0 inside [-2, 2], X - 2 above, X + 2 below)
//   PR3 = CMPXPL(0, 0, 0.7, 27.3, 745.29*PR2): PR3'' + 2*0.7*27.3 PR3' + 27.3**2 PR3 = 745.29 PR2
//   PR4 = ZHOLD(IMP80, PR3)                   (samples PR3 in every KEEP=1 pass here)
//   PR5 = ZNOTCH(PR4, .75892, -1.24831, .70534, -1.24831, .46426, IMP80, ...): in a KEEP=1
//         pass at an 80 Hz sample, FOUT = KA FIN + KB FINZ1 + KC FINZ2 - KD FOUTZ1 - KE FOUTZ2,
//         then the delays shift; between samples it holds (fa18.csmp's MACRO ZNOTCH).
// By TIME 1.975 the lag and the filter have settled at PR2 = 4: CMPXPL's modes decay as
// exp(-0.7*27.3 t), 1e-16 after 1.975 s, and the filter's poles have radius sqrt(.46426) = .68,
// 1e-26 after 158 samples. From there the three RK4 steps (c = 0, 1/2, 1/2, 1; b = 1/6, 1/3,
// 1/3, 1/6; each stage sees PR1 at its own TIME, so stage 4 of the step ending at 2 sees the
// reversal) and the filter's difference equation are applied here by hand.
TEST(TraceReference, Fa18StickReversalThroughTheRollFilter) {
    auto t = csmp::test::translate_file("examples/fa18/fig4_01.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    TraceOptions o;
    o.from = 1.975;
    o.passes = 13;
    o.variables = {"PR1", "PR3", "PR4", "PR5"};
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    ASSERT_EQ(tr.passes.size(), 13u);

    const double h = 0.0125, zeta = 0.7, omega = 27.3;
    const auto pr1 = [](double time) { return time >= 2.0 ? -6.0 : 6.0; };
    const auto pr2 = [](double x) { return x > 2.0 ? x - 2.0 : (x < -2.0 ? x + 2.0 : 0.0); };
    // (PR3, PR3')' at TIME `time`
    const auto deriv = [&](double time, double y, double v, double& dy, double& dv) {
        dy = v;
        dv = 745.29 * pr2(pr1(time)) - 2 * zeta * omega * v - omega * omega * y;
    };
    const double ka = .75892, kb = -1.24831, kc = .70534, kd = -1.24831, ke = .46426;
    double y = 4.0, v = 0.0;                         // PR3 and PR3' at 1.975
    double fin1 = 4, fin2 = 4, fout1 = 4, fout2 = 4; // ZNOTCH's delays
    double held = 4.0, fout = 4.0;                   // PR4, PR5
    // Expected (PR1, PR3, PR4, PR5) pass by pass: the accepted point at 1.975, then per step
    // stages 2, 3, 4 and the accepted point.
    std::vector<std::array<double, 5>> expected = {{1.975, pr1(1.975), y, held, fout}};
    double t0 = 1.975;
    for (int step = 0; step < 3; ++step) {
        double k1y, k1v, k2y, k2v, k3y, k3v, k4y, k4v;
        deriv(t0, y, v, k1y, k1v);
        const double y2 = y + h / 2 * k1y, v2 = v + h / 2 * k1v;
        expected.push_back({t0 + h / 2, pr1(t0 + h / 2), y2, held, fout});
        deriv(t0 + h / 2, y2, v2, k2y, k2v);
        const double y3 = y + h / 2 * k2y, v3 = v + h / 2 * k2v;
        expected.push_back({t0 + h / 2, pr1(t0 + h / 2), y3, held, fout});
        deriv(t0 + h / 2, y3, v3, k3y, k3v);
        const double y4 = y + h * k3y, v4 = v + h * k3v;
        expected.push_back({t0 + h, pr1(t0 + h), y4, held, fout});
        deriv(t0 + h, y4, v4, k4y, k4v);
        y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        t0 = 1.975 + h * (step + 1);
        held = y; // the sample of this accepted pass
        fout = ka * held + kb * fin1 + kc * fin2 - kd * fout1 - ke * fout2;
        fout2 = fout1;
        fout1 = fout;
        fin2 = fin1;
        fin1 = held;
        expected.push_back({t0, pr1(t0), y, held, fout});
    }
    ASSERT_EQ(expected.size(), tr.passes.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const PassRecord& r = tr.passes[k];
        SCOPED_TRACE(r.what + " at TIME " + std::to_string(r.time));
        EXPECT_NEAR(r.time, expected[k][0], kSameFormulas);
        EXPECT_EQ(r.values[0], expected[k][1]); // PR1
        // The settled start agrees to 1e-15; the rest is rounding of the same formulas.
        for (std::size_t c = 1; c < 4; ++c)
            EXPECT_NEAR(r.values[c], expected[k][c + 1], kSameFormulas) << o.variables[c];
    }
    // The reversal reaches PR5 one sample after it: the step ending at 2 leaves PR3 at 4 (its
    // stages change only PR3'), so the first new sample is at 2.0125.
    EXPECT_NEAR(tr.passes[8].values[2], 4.0, kSameFormulas);
    EXPECT_LT(tr.passes[12].values[3], 3.7);

    // The golden's printed PR1 and PR5 (columns 1 and 2) against the same numbers.
    const auto rows = golden_rows("tests/golden/trace/fa18_fig4_01.txt", 2);
    ASSERT_EQ(rows.size(), expected.size());
    std::size_t k = 0;
    for (const auto& [pass, g] : rows) {
        SCOPED_TRACE("golden pass " + std::to_string(pass));
        expect_printed(g.time, expected[k][0]);
        EXPECT_EQ(g.values[0], expected[k][1]);
        expect_printed(g.values[1], expected[k][4]);
        ++k;
    }
}

} // namespace
