// IMPL loops that plain substitution cannot solve (docs/language.md 3.6): the message when a
// loop diverges, and IMPLSC (the secant method) on the same loops. Plain substitution
// Y <- F(Y) converges near a root Y* only when |F'(Y*)| < 1; F(Y) = 2Y - 1 (root 1, F' = 2) and
// F(Y) = exp(Y) - 2 (root 1.1461932206205827 by Newton's method in double, F' = 3.146) do not
// contract. The secant method converges near a simple root of F(Y) - Y whatever F' is (not 1).
#include "test_support.hpp"

#include "explain/trace.hpp"
#include "pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using csmp::test::run_deck;

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string loop(const std::string& impl, const std::string& f, const std::string& ic = "0.0",
                 const std::string& errb = "1.0E-6") {
    return "      X = " + impl + "(" + ic + ", " + errb + ", FX)\n      FX = " + f +
           "\n      Y = INTGRL(0.0, X)\nTIMER FINTIM=1.0, DELT=0.25, PRDEL=0.5\n"
           "METHOD RKSFX\nPRINT X, FX\nEND\nSTOP\n";
}

TEST(ImplDivergence, TheMessageSaysTheLoopMustContractAndGivesTheLastIterates) {
    const auto r = run_deck(loop("IMPL", "2.0*X - 1.0"));
    ASSERT_TRUE(r.translated) << r.diagnostics;
    ASSERT_TRUE(r.failed);
    const std::string& d = r.diagnostics;
    EXPECT_TRUE(contains(d, "did not converge in 100 iterations")) << d;
    EXPECT_TRUE(contains(d, "|dFX/dX| < 1 at the solution")) << d;
    // From X = 0 the iterates are X_k = 1 - 2^k: the last four iterations are k = 96 ... 99,
    // and FX = 1 - 2^(k+1). In double 1 - 2^96 is -2^96 = -7.92282e+28 (6 digits printed).
    EXPECT_TRUE(contains(d, "The last iterates: X = -7.92282e+28, -1.58456e+29, -3.16913e+29, "
                            "-6.33825e+29; FX = -1.58456e+29"))
        << d;
    EXPECT_TRUE(contains(d, "dFX/dX is about 2)")) << d; // the divided difference, exact here
    EXPECT_TRUE(contains(d, "X = IMPLSC(...)")) << d;
}

TEST(ImplSecant, SolvesTheLinearLoopThatPlainSubstitutionCannot) {
    // On a linear residual the secant through two iterates is exact: X = 1 to rounding.
    const auto r = run_deck(loop("IMPLSC", "2.0*X - 1.0"));
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    for (const auto& row : r.rows)
        EXPECT_NEAR(row.values[0], 1.0, 1e-12) << "TIME " << row.time;
}

TEST(ImplSecant, SolvesANonlinearLoopThatPlainSubstitutionCannot) {
    const double root = 1.1461932206205827; // exp(x) - x - 2 = 0, Newton in double
    EXPECT_TRUE(run_deck(loop("IMPL", "EXP(X) - 2.0", "2.0", "1.0E-10")).failed);
    const auto r = run_deck(loop("IMPLSC", "EXP(X) - 2.0", "2.0", "1.0E-10"));
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    // Stopped at |FX - X| <= 1e-10 with X = FX; near the root the residual's slope is
    // F' - 1 = 2.146, so X is within 1e-10 * F'/(F' - 1) = 1.5e-10 of the root: 2e-10.
    for (const auto& row : r.rows)
        EXPECT_NEAR(row.values[0], root, 2e-10) << "TIME " << row.time;
}

TEST(ImplSecant, FollowsATimeVaryingRootUnderRks) {
    // FX = 2X - TIME - 1: the root X = 1 + TIME; the integral of X is TIME + TIME²/2.
    const std::string deck = "      X = IMPLSC(0.0, 1.0E-9, FX)\n      FX = 2.0*X - TIME - 1.0\n"
                             "      Y = INTGRL(0.0, X)\nTIMER FINTIM=2.0, PRDEL=0.5\n"
                             "PRINT X, Y\nEND\nSTOP\n";
    const auto r = run_deck(deck);
    ASSERT_TRUE(r.translated && !r.failed) << r.diagnostics;
    for (const auto& row : r.rows) {
        const double t = row.time;
        EXPECT_NEAR(row.values[0], 1.0 + t, 1e-12) << "TIME " << t;
        // RKS at the default bounds on a quadratic integral: Merson's RK4 is exact for it.
        EXPECT_NEAR(row.values[1], t + t * t / 2, 1e-9) << "TIME " << t;
    }
}

TEST(ImplSecant, ASecantThatCannotSettleSaysSo) {
    // FX - X = X*X + 1 has no real root.
    const auto r = run_deck(loop("IMPLSC", "X*X + X + 1.0"));
    ASSERT_TRUE(r.translated) << r.diagnostics;
    ASSERT_TRUE(r.failed);
    EXPECT_TRUE(contains(r.diagnostics, "IMPLSC's secant steps did not settle")) << r.diagnostics;
}

TEST(ImplSecant, ContractingLoopsGiveTheSameSolutionEitherWay) {
    // X = COS(X): both converge to the Dottie number 0.7390851332151607 (within 1e-9 at ERRB
    // 1e-10: |F'| = 0.67).
    for (const char* impl : {"IMPL", "IMPLSC"}) {
        const auto r = run_deck(loop(impl, "COS(X)", "1.0", "1.0E-10"));
        ASSERT_TRUE(r.translated && !r.failed) << impl << r.diagnostics;
        EXPECT_NEAR(r.last("X"), 0.7390851332151607, 1e-9) << impl;
    }
}

TEST(ImplIterations, TraceShowsTheIterationsOfEachPassAsYIter) {
    auto t = csmp::pipeline::translate(loop("IMPLSC", "EXP(X) - 2.0", "2.0", "1.0E-10"), "t.csmp");
    ASSERT_TRUE(t->ok) << csmp::diag::format_all(t->sink);
    csmp::explain::TraceOptions o;
    o.variables = {"X", "x#iter"};
    const auto tr = csmp::explain::trace_run(*t, o);
    ASSERT_TRUE(tr.ok) << tr.error;
    ASSERT_GE(tr.passes.size(), 3u);
    // The first pass starts from IC = 2.0: 11 iterations (the method followed by hand: a
    // substitution step to 5.39, then secant steps, as the algorithm of vm.cpp gives by hand).
    // Later passes start from the last accepted solution, within F' * ERRB = 3.1e-10 of the root:
    // at most a substitution step and a secant step more.
    const auto& first = tr.passes[1]; // passes[0] is INITIAL
    EXPECT_EQ(first.kind, csmp::run::PassKind::First);
    EXPECT_EQ(first.values[1], 11.0);
    EXPECT_EQ(tr.passes[2].values[1], 1.0); // the accepted pass at TIME 0 starts from X itself
    for (std::size_t k = 3; k < tr.passes.size(); ++k) {
        EXPECT_GE(tr.passes[k].values[1], 1.0) << "pass " << k;
        EXPECT_LE(tr.passes[k].values[1], 3.0) << "pass " << k;
    }
    EXPECT_TRUE(contains(csmp::explain::trace_text(tr), "X#ITER"));
}

} // namespace
