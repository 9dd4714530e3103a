// `csmp trace` (interpreter/explain/trace.hpp): the evaluation cycle of decisions.md D2, pass by
// pass. Golden tables for tests/golden/trace/*.csmp and the F/A-18 listing; facts about the
// cycle (RK4's stages, KEEP, memory commits, sources) checked on the data form.
#include "golden.hpp"

#include "explain/trace.hpp"
#include "run/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using csmp::explain::PassRecord;
using csmp::explain::Trace;
using csmp::explain::trace_run;
using csmp::explain::trace_text;
using csmp::explain::TraceOptions;
using csmp::run::PassKind;

std::unique_ptr<csmp::pipeline::Translation> translate(const std::string& text) {
    auto t = csmp::pipeline::translate(text, "t.csmp");
    EXPECT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    return t;
}

bool has(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

TEST(TraceGolden, Rk4) {
    auto t = csmp::test::translate_file("tests/golden/trace/rk4.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    csmp::test::expect_golden("trace/rk4.txt", trace_text(trace_run(*t)));
}

TEST(TraceGolden, RksLandsOnASwitchingInstant) {
    auto t = csmp::test::translate_file("tests/golden/trace/rks.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    TraceOptions o;
    o.from = 0.4;
    o.passes = 30;
    csmp::test::expect_golden("trace/rks.txt", trace_text(trace_run(*t, o)));
}

// The stick reversal of figure 4.1 at TIME 2 (PR1=6*STEP(0)-12*STEP(2)), in the listing's 80 Hz
// frame: IMPULS(0,RATE80) fires every accepted pass, the 40 Hz and 20 Hz ones every 2nd, 4th.
TEST(TraceGolden, TheFa18ListingAroundTheReversal) {
    auto t = csmp::test::translate_file("examples/fa18/fig4_01.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    TraceOptions o;
    o.from = 1.975;
    o.passes = 13;
    o.variables = {"pr1", "PR5", "RSTDEF"};
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    EXPECT_TRUE(tr.cut); // 4 s of the run, stopped right after these passes
    csmp::test::expect_golden("trace/fa18_fig4_01.txt", trace_text(tr));
}

// RKSFX: INITIAL, the TIME-0 first pass and accepted pass, then per step three stage passes
// (stage 1 is the accepted pass before) and one accepted pass with KEEP=1.
TEST(Trace, Rk4HasThreeStagePassesThenOneAcceptedPassPerStep) {
    auto t = csmp::test::translate_file("tests/golden/trace/rk4.csmp");
    TraceOptions o;
    o.passes = 3 + 4 * 10 + 1; // the whole run: 10 steps, and TERMINAL
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    ASSERT_EQ(tr.passes.size(), o.passes);
    EXPECT_FALSE(tr.cut);
    EXPECT_EQ(tr.passes[0].kind, PassKind::Initial);
    EXPECT_EQ(tr.passes[1].kind, PassKind::First);
    EXPECT_FALSE(tr.passes[1].keep);
    EXPECT_EQ(tr.passes[2].kind, PassKind::Accepted);
    EXPECT_TRUE(tr.passes[2].keep);
    for (int step = 0; step < 10; ++step) {
        const double t0 = 0.1 * step;
        for (int s = 0; s < 4; ++s) {
            const PassRecord& r = tr.passes[3 + 4 * step + s];
            SCOPED_TRACE("step " + std::to_string(step + 1) + ", pass " + std::to_string(s));
            EXPECT_EQ(r.step, step);
            EXPECT_EQ(r.pass, 3 + 4 * step + s); // INITIAL is no DYNAMIC pass
            if (s < 3) {
                EXPECT_EQ(r.kind, PassKind::Stage);
                EXPECT_EQ(r.stage, s + 2);
                EXPECT_EQ(r.what, "RKSFX stage " + std::to_string(s + 2));
                EXPECT_FALSE(r.keep);
                EXPECT_NEAR(r.time, t0 + (s < 2 ? 0.05 : 0.1), 1e-12);
            } else {
                EXPECT_EQ(r.kind, PassKind::Accepted);
                EXPECT_TRUE(r.keep);
                EXPECT_NEAR(r.time, t0 + 0.1, 1e-12);
            }
        }
    }
    EXPECT_EQ(tr.passes.back().kind, PassKind::Terminal);
    EXPECT_EQ(tr.passes.back().time, 1.0);
}

// The hold samples only in KEEP=1 passes at its IMPULS's instants, never in a stage pass.
TEST(Trace, AZholdCommitsOnlyInKeepPassesAtSampleTimes) {
    auto t = csmp::test::translate_file("tests/golden/trace/rk4.csmp");
    TraceOptions o;
    o.passes = 1000;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    std::vector<double> commits, impulses;
    for (const auto& r : tr.passes) {
        if (has(r.committed, "ZHOLD H")) {
            EXPECT_TRUE(r.keep) << r.what << " at TIME " << r.time;
            commits.push_back(r.time);
        }
        if (has(r.fired, "IMPULS H fired")) {
            EXPECT_TRUE(r.keep) << r.what << " at TIME " << r.time;
            impulses.push_back(r.time);
        }
    }
    // TIME 0 (X is 1: the hold changes from 0), 0.2, 0.4, ... 1.0.
    ASSERT_EQ(commits.size(), 6u);
    for (std::size_t k = 0; k < commits.size(); ++k)
        EXPECT_NEAR(commits[k], 0.2 * static_cast<double>(k), 1e-12);
    // IMPULS is 1 once per instant: in the KEEP=1 pass at TIME 0 (not the initialisation
    // pass before it; docs/semantics.md, "Sampled data"), then at every sample time.
    ASSERT_EQ(impulses.size(), 6u);
    for (std::size_t k = 0; k < impulses.size(); ++k)
        EXPECT_NEAR(impulses[k], 0.2 * static_cast<double>(k), 1e-12);
}

// STEP(0.25) switches in the first pass whose TIME reaches 0.25: stage 2 of the step from 0.2.
TEST(Trace, AStepSwitchesOnInTheFirstPassPastItsTime) {
    auto t = csmp::test::translate_file("tests/golden/trace/rk4.csmp");
    TraceOptions o;
    o.passes = 1000;
    const Trace tr = trace_run(*t, o);
    std::vector<const PassRecord*> on;
    for (const auto& r : tr.passes)
        if (has(r.fired, "STEP U on")) on.push_back(&r);
    ASSERT_EQ(on.size(), 1u);
    EXPECT_NEAR(on[0]->time, 0.25, 1e-12);
    EXPECT_EQ(on[0]->what, "RKSFX stage 2");
}

TEST(Trace, VariablesDefaultToThePrintListAndFromSkipsEarlierPasses) {
    auto t = csmp::test::translate_file("tests/golden/trace/rk4.csmp");
    TraceOptions o;
    o.from = 0.5;
    o.passes = 5;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    EXPECT_EQ(tr.variables, (std::vector<std::string>{"X", "U", "H"}));
    ASSERT_EQ(tr.passes.size(), 5u);
    EXPECT_NEAR(tr.passes[0].time, 0.5, 1e-12);
    EXPECT_EQ(tr.passes[0].kind, PassKind::Accepted);
    for (const auto& r : tr.passes) {
        EXPECT_GE(r.time, 0.5 - 1e-12);
        EXPECT_EQ(r.values.size(), 3u);
    }
    EXPECT_TRUE(tr.cut);
}

TEST(Trace, AnUnknownVariableOrAFailedTranslationIsAnError) {
    auto t = csmp::test::translate_file("tests/golden/trace/rk4.csmp");
    TraceOptions o;
    o.variables = {"X", "NOSUCH"};
    const Trace tr = trace_run(*t, o);
    EXPECT_FALSE(tr.ok);
    EXPECT_EQ(tr.error, "NOSUCH is not a variable of this model");
    EXPECT_EQ(trace_text(tr), "no trace: NOSUCH is not a variable of this model\n");

    auto bad = csmp::test::translate_file("tests/golden/explain/loop.csmp");
    EXPECT_FALSE(trace_run(*bad).ok);
}

// A trace of a few passes of a very long run stops the run at once.
TEST(Trace, StopsALongRunAsSoonAsItIsFull) {
    auto t = translate("      X = INTGRL(0.0, 1.0)\nTIMER FINTIM=1.0E6, DELT=0.001, PRDEL=1.0E5\n"
                       "METHOD RKSFX\nPRINT X\nEND\n");
    // The whole run would be 4e9 passes (1e9 steps of four RK4 passes): that this returns at all,
    // with the 20 passes asked for and the cut flag, is the proof that it stopped early.
    const Trace tr = trace_run(*t);
    ASSERT_TRUE(tr.ok) << tr.error;
    EXPECT_EQ(tr.passes.size(), 20u);
    EXPECT_TRUE(tr.cut);
}

// RKS is Merson's five-stage rule: stages 2 to 5, then the accepted pass.
TEST(Trace, RksHasFourStagePassesPerStep) {
    auto t = translate("      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT X\nEND\n");
    const Trace tr = trace_run(*t);
    ASSERT_TRUE(tr.ok) << tr.error;
    ASSERT_GE(tr.passes.size(), 8u);
    for (int s = 0; s < 4; ++s)
        EXPECT_EQ(tr.passes[3 + s].what, "RKS stage " + std::to_string(s + 2));
    EXPECT_EQ(tr.passes[7].kind, PassKind::Accepted);
}

// Under STIFF every evaluation CVODE asks for is KEEP=0; each step it accepts gets one KEEP=1
// pass, and only those commit memory.
TEST(Trace, StiffEvaluationsAndAcceptedPasses) {
    auto t = translate("      X = INTGRL(1.0, -50.0*X)\n      H = ZHOLD(1.0, X)\n"
                       "TIMER FINTIM=0.1, PRDEL=0.05\nMETHOD STIFF\nPRINT X, H\nEND\n");
    TraceOptions o;
    o.passes = 100;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    int evaluations = 0, accepted = 0;
    for (const auto& r : tr.passes) {
        if (r.kind == PassKind::Solver) {
            ++evaluations;
            EXPECT_EQ(r.what, "STIFF evaluation");
            EXPECT_FALSE(r.keep);
            EXPECT_TRUE(r.committed.empty()) << r.time;
        }
        if (r.kind == PassKind::Accepted) ++accepted;
    }
    EXPECT_GT(evaluations, accepted);
    EXPECT_GT(accepted, 2);
}

// The observer only watches: a run with one gives exactly the run without.
TEST(Trace, TheObserverChangesNothing) {
    auto t = csmp::test::translate_file("tests/golden/trace/rks.csmp");
    csmp::run::Simulator plain(t->lowered), watched(t->lowered);
    long calls = 0;
    watched.set_pass_observer([&](const csmp::run::PassInfo&, const double*) {
        ++calls;
        return true;
    });
    const auto a = plain.run(t->runs.front(), {});
    const auto b = watched.run(t->runs.front(), {});
    EXPECT_EQ(a.stats.passes, b.stats.passes);
    EXPECT_EQ(calls, b.stats.passes + 2); // and INITIAL and TERMINAL
    for (const char* v : {"X", "P", "D"})
        EXPECT_EQ(plain.value(v), watched.value(v)) << v;
}

} // namespace
