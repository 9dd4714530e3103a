// `csmp trace` says what every pass is: rejected steps are marked (and agree with the
// simulator's own count), every kind of evaluation the table shows is explained once in its
// legend, and a PROCEDURE is named by its card and all its outputs.
#include "golden.hpp"

#include "explain/trace.hpp"
#include "run/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
        ++n;
    return n;
}

// The step from the pulse's start fails twice under bounds of 1e-10 (trace_reference_test
// checks every number of it against Merson's method).
TEST(TraceGolden, RksRejectedSteps) {
    auto t = csmp::test::translate_file("tests/golden/trace/rks_rejected.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    TraceOptions o;
    o.from = 0.5;
    o.passes = 40;
    csmp::test::expect_golden("trace/rks_rejected.txt", trace_text(trace_run(*t, o)));
}

// Each attempt the simulator rejects is one marked group of passes: as many as Stats::rejected
// counts, each group only KEEP=0 stage (or corrector) passes, the retry starting right after it
// from the same point.
void expect_marks_match_the_simulator(const std::string& deck) {
    auto t = translate(deck);
    csmp::run::Simulator plain(t->lowered);
    const auto outcome = plain.run(t->runs.front(), {});
    ASSERT_GT(outcome.stats.rejected, 0) << "the deck must reject steps";
    TraceOptions o;
    o.passes = 100000;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    ASSERT_FALSE(tr.cut);
    long groups = 0;
    for (std::size_t k = 0; k < tr.passes.size(); ++k) {
        const PassRecord& r = tr.passes[k];
        if (!r.rejected) {
            EXPECT_FALSE(r.last_of_rejected);
            continue;
        }
        SCOPED_TRACE(r.what + " at TIME " + std::to_string(r.time));
        EXPECT_FALSE(r.keep);
        EXPECT_TRUE(r.kind == PassKind::Stage || r.kind == PassKind::Corrector);
        if (!r.last_of_rejected) continue;
        ++groups;
        ASSERT_LT(k + 1, tr.passes.size());
        const PassRecord& retry = tr.passes[k + 1];
        EXPECT_EQ(retry.kind, PassKind::Stage); // its stage 1 is the saved one
        EXPECT_GT(retry.time, r.retried_from);
        EXPECT_LT(retry.time, r.time);
    }
    EXPECT_EQ(groups, outcome.stats.rejected);
    const std::string text = trace_text(tr);
    EXPECT_EQ(count(text, " was rejected: it is retried from there with half the length"),
              static_cast<std::size_t>(outcome.stats.rejected));
    EXPECT_EQ(count(text, "\n  rejected          the passes of a step whose error estimate"), 1u);
}

TEST(TraceRejected, RksMarksEveryRejectedAttempt) {
    expect_marks_match_the_simulator("      X = INTGRL(1.0, -5.0*X)\nTIMER FINTIM=1.0, PRDEL=0.5\n"
                                     "RELERR X=1.0E-9\nABSERR X=1.0E-9\nPRINT X\nEND\n");
}

// MILNE rejects a corrector step and restarts with Merson's steps (run/multistep.cpp).
TEST(TraceRejected, MilneMarksEveryRejectedAttempt) {
    expect_marks_match_the_simulator("      X = INTGRL(1.0, -5.0*X)\nTIMER FINTIM=1.0, PRDEL=0.5\n"
                                     "RELERR X=1.0E-9\nABSERR X=1.0E-9\nMETHOD MILNE\nPRINT X\n"
                                     "END\n");
}

// A run without rejections has no rejected pass and no "rejected" legend entry.
TEST(TraceRejected, NoneWhenNoStepFails) {
    auto t = csmp::test::translate_file("tests/golden/trace/rks.csmp");
    TraceOptions o;
    o.passes = 100000;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    for (const auto& r : tr.passes)
        EXPECT_FALSE(r.rejected) << r.what << " at TIME " << r.time;
    EXPECT_EQ(trace_text(tr).find("rejected"), std::string::npos);
}

// CVODE rejects steps inside its solver and does not say which evaluations were theirs: the
// trace marks none and says so.
TEST(TraceRejected, CvodesRejectionsAreNotMarkedAndTheHeaderSaysSo) {
    auto t = translate("      X = INTGRL(1.0, -50.0*X)\nTIMER FINTIM=0.1, PRDEL=0.05\n"
                       "METHOD STIFF\nPRINT X\nEND\n");
    TraceOptions o;
    o.passes = 100000;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    EXPECT_FALSE(tr.rejections_marked);
    for (const auto& r : tr.passes)
        EXPECT_FALSE(r.rejected);
    EXPECT_NE(trace_text(tr).find("CVODE rejects steps inside its solver: no pass is marked"),
              std::string::npos);
}

// The legend names each kind of evaluation the table shows exactly once, and no other: a row's
// evaluation "RKS stage 3" is explained by "RKS stage n".
TEST(TraceLegend, EachKindShownIsExplainedOnce) {
    for (const char* deck : {"tests/golden/trace/rks.csmp", "tests/golden/trace/rk4.csmp"}) {
        SCOPED_TRACE(deck);
        auto t = csmp::test::translate_file(deck);
        TraceOptions o;
        o.passes = 100000;
        const Trace tr = trace_run(*t, o);
        ASSERT_TRUE(tr.ok) << tr.error;
        const std::string text = trace_text(tr);
        const std::string header = text.substr(0, text.find("\n pass  TIME"));
        const std::string stage = tr.method + " stage n";
        for (const char* kind : {"INITIAL", "first pass", "accepted point", "right limit",
                                 "TERMINAL", stage.c_str()}) {
            const bool shown = std::any_of(tr.passes.begin(), tr.passes.end(), [&](const auto& r) {
                return r.what == kind || (r.kind == PassKind::Stage && kind == stage);
            });
            EXPECT_EQ(count(header, std::string("\n  ") + kind + " "), shown ? 1u : 0u) << kind;
        }
    }
}

// What a right-limit pass is, in the words of the legend: just after the instant, a probe of
// 1e-5 of the next step, so that stage 1 sees the inputs after the switch. Its TIME in the
// table agrees: t0 + 1e-5 h.
TEST(TraceLegend, ARightLimitPassIsExplainedAndIsAProbeAfterTheInstant) {
    auto t = csmp::test::translate_file("tests/golden/trace/rks.csmp");
    TraceOptions o;
    o.passes = 100000;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    const std::string text = trace_text(tr);
    EXPECT_NE(text.find("  right limit       KEEP=0: the pass just after a switching instant t0, "
                        "at TIME t0 + 1e-05 h"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("stage 1 of the step from t0 sees the inputs after the switch"),
              std::string::npos);
    int seen = 0;
    for (std::size_t k = 1; k + 1 < tr.passes.size(); ++k) {
        if (tr.passes[k].kind != PassKind::RightLimit) continue;
        ++seen;
        const double t0 = tr.passes[k - 1].time; // the accepted point at the instant
        EXPECT_EQ(tr.passes[k - 1].kind, PassKind::Accepted);
        // Stage 2 of Merson's step is at t0 + h/3: h from it.
        const double h = 3 * (tr.passes[k + 1].time - t0);
        EXPECT_NEAR(tr.passes[k].time - t0, csmp::run::kLimitProbe * h, 1e-15);
    }
    EXPECT_EQ(seen, 2); // the pulse's start (0.5) and end (0.7)
}

// A switching source inside a PROCEDURE is named by the PROCEDURE and all its outputs, not by
// the block's first output alone.
TEST(TraceNames, AProcedureIsNamedByItsCardAndAllItsOutputs) {
    auto t = translate("      X = INTGRL(1.0, -X + G)\nPROCEDURE H, G = SAMPLE(X)\n"
                       "      H = STEP(0.25)\n      G = 2.0*H\nENDPRO\n"
                       "TIMER FINTIM=1.0, PRDEL=0.1, DELT=0.1\nMETHOD RKSFX\nPRINT X, H, G\nEND\n");
    TraceOptions o;
    o.passes = 100;
    const Trace tr = trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    std::vector<std::string> fired;
    for (const auto& r : tr.passes)
        fired.insert(fired.end(), r.fired.begin(), r.fired.end());
    EXPECT_EQ(fired, (std::vector<std::string>{"STEP in PROCEDURE SAMPLE (H, G) on"}));
}

} // namespace
