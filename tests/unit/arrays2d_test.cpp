// Two-dimensional arrays (docs/semantics.md "Arrays"): STORAGE A(n1,n2), TABLE with ranges in
// either subscript, PRINT of elements and whole arrays in storage order (column-major), constant
// subscripts as element variables of the sort, the array integrator over a 2-D array, computed
// subscripts in procedural code and subprograms checked in each dimension at run time, model
// arrays passed to DIMENSION A(n1,n2) dummies element for element, and the translation errors.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using csmp::test::expect_error;
using csmp::test::run_deck;
using csmp::test::run_ok;

namespace {

const char* kTimer = "TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.125\nMETHOD RECT\n";

std::string deck(const std::string& model, const std::string& print,
                 const std::string& fortran = "") {
    return model + kTimer + "PRINT " + print + "\nEND\nSTOP\n" + fortran +
           (fortran.empty() ? "" : "ENDJOB\n");
}

// ---- STORAGE, TABLE, PRINT ------------------------------------------------------------------

// A whole array is listed (and filled from a list) in storage order: the first subscript
// varies fastest, as Fortran stores it.
TEST(Arrays2D, WholeArrayInStorageOrder) {
    auto r = run_ok(deck("STORAGE A(2,3)\nTABLE A=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)\n"
                         "      Y = A(1,1)\n",
                         "A"));
    EXPECT_EQ(r.names, (std::vector<std::string>{"A(1,1)", "A(2,1)", "A(1,2)", "A(2,2)", "A(1,3)",
                                                 "A(2,3)"}));
    ASSERT_FALSE(r.rows.empty());
    EXPECT_EQ(r.rows.back().values, (std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}));
}

TEST(Arrays2D, TableRangesInEitherSubscript) {
    auto r =
        run_ok(deck("STORAGE A(3,4)\nTABLE A(1-3,1-4)=0.5, A(1-2,3)=7.0, A(3,2-4)=(1.0, 2*2.0)\n"
                    "TABLE A(2,1)=9.0\nPARAM A(1,4)=-1.0\n      Y = A(3,4) + A(2,1)\n",
                    "A(1,3), A(2,3), A(3,3), A(3,2), A(3,4), A(2,1), A(1,4), A(1,1), Y"));
    EXPECT_EQ(r.rows.back().values,
              (std::vector<double>{7.0, 7.0, 2.0, 1.0, 2.0, 9.0, -1.0, 0.5, 11.0}));
}

TEST(Arrays2D, PrintRangesOfElements) {
    auto r =
        run_ok(deck("STORAGE A(3,2)\nTABLE A=(6*1.0)\n      Y = A(1,1)\n", "A(2-3,1-2), A(1,2-2)"));
    EXPECT_EQ(r.names,
              (std::vector<std::string>{"A(2,1)", "A(3,1)", "A(2,2)", "A(3,2)", "A(1,2)"}));
}

// Constant subscripts name elements, which the sort orders like any variable (written here in
// the wrong order). Blanks inside the subscripts do not matter.
TEST(Arrays2D, ConstantSubscriptsAreSortedAsVariables) {
    auto r = run_ok(deck("STORAGE A(2,2)\n      Y = A(1,2) + A(2, 2)\n      A(2,2) = 2.0*A(1,2)\n"
                         "      A( 1 , 2 ) = 1.0 + TIME\n",
                         "Y, A(1,2), A(2,2)"));
    EXPECT_EQ(r.diagnostics, "");
    // By hand: A(1,2) = 1 + t, A(2,2) = 2 A(1,2) = 2 (1 + t), Y = A(1,2) + A(2,2) = 3 (1 + t).
    // Each is one or two roundings from the printed value, so DOUBLE_EQ (4 ulps) is the check.
    EXPECT_EQ(r.names, (std::vector<std::string>{"Y", "A(1,2)", "A(2,2)"}));
    ASSERT_EQ(r.rows.size(), 5u); // FINTIM 1, PRDEL 0.25: TIME 0, 0.25, ..., 1
    for (const auto& row : r.rows) {
        ASSERT_EQ(row.values.size(), 3u);
        EXPECT_DOUBLE_EQ(row.values[0], 3.0 * (1.0 + row.time)) << row.time;
        EXPECT_DOUBLE_EQ(row.values[1], 1.0 + row.time) << row.time;
        EXPECT_DOUBLE_EQ(row.values[2], 2.0 * (1.0 + row.time)) << row.time;
    }
}

// ---- the array integrator over a two-dimensional array ------------------------------------

// Six decoupled decays Y(i,j)' = -K(i,j) Y(i,j) in a 2x3 array, derivatives written by a NOSORT
// double DO loop with computed subscripts. RECT: Y = Y0 (1 - K h)**n exactly; RKSFX: within
// RK4's error of EXP(-K t).
TEST(Arrays2D, ArrayIntegratorOfDecoupledDecays) {
    const std::string model =
        "STORAGE Y(2,3), Y0(2,3), YD(2,3), K(2,3)\n"
        "TABLE Y0(1-2,1-3)=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)\n"
        "TABLE K(1-2,1-3)=(0.5, 1.0, 1.5, 2.0, 2.5, 3.0)\n"
        "      Y = INTGRL(Y0, YD, 6)\nNOSORT\n      DO 10 J = 1, 3\n      DO 10 I = 1, 2\n"
        "      YD(I,J) = -K(I,J)*Y(I,J)\n10    CONTINUE\nSORT\n";
    const double y0[] = {1, 2, 3, 4, 5, 6}, k[] = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, h = 0.125;
    auto rect = run_ok(deck(model, "Y"));
    EXPECT_EQ(rect.names.front(), "Y(1,1)");
    EXPECT_EQ(rect.names.back(), "Y(2,3)");
    ASSERT_EQ(rect.rows.size(), 5u);
    for (const auto& row : rect.rows) {
        const double n = std::round(row.time / h);
        for (int e = 0; e < 6; ++e)
            EXPECT_NEAR(row.values[e], y0[e] * std::pow(1.0 - k[e] * h, n), 1e-13)
                << rect.names[e] << " at " << row.time;
    }
    std::string rk = model + "TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.0625\nMETHOD RKSFX\n"
                             "PRINT Y\nEND\nSTOP\n";
    auto r4 = run_ok(rk);
    for (const auto& row : r4.rows)
        for (int e = 0; e < 6; ++e)
            EXPECT_NEAR(row.values[e], y0[e] * std::exp(-k[e] * row.time), 2e-5 * y0[e])
                << r4.names[e] << " at " << row.time;
}

// Y, IC and X of the array integrator may have different shapes of N elements: element k of
// each in storage order.
TEST(Arrays2D, ArrayIntegratorPairsElementsInStorageOrder) {
    auto r = run_ok(deck("STORAGE Y(2,2), YD(4)\nTABLE ICY(1-4)=(1.0, 2.0, 3.0, 4.0)\n"
                         "TABLE YD(1-4)=(1.0, 2.0, 3.0, 4.0)\n      Y = INTGRL(ICY, YD, 4)\n",
                         "Y"));
    // Y(i,j) = ICY(k) + YD(k)*t, k = i + 2(j-1).
    for (const auto& row : r.rows)
        for (int e = 0; e < 4; ++e)
            EXPECT_NEAR(row.values[e], (e + 1) * (1.0 + row.time), 1e-13) << e;
}

// ---- computed subscripts ----------------------------------------------------------------------

// A PROCEDURE filling a 3x4 matrix and summing it with computed subscripts.
TEST(Arrays2D, ComputedSubscriptsInProceduralCode) {
    auto r =
        run_ok(deck("STORAGE M(3,4)\n      Z = S\nPROCEDURE S = SUMM(TIME)\n"
                    "      DO 10 J = 1, 4\n      DO 10 I = 1, 3\n      M(I,J) = 10.0*I + J\n"
                    "10    CONTINUE\n      S = 0.0\n      DO 20 I = 1, 3\n      DO 20 J = 1, 4\n"
                    "20    S = S + M(I,J)\nENDPRO\n",
                    "Z, M(2,3), M(3,1)"));
    EXPECT_EQ(r.diagnostics, "");
    // sum of 10i + j over i = 1..3, j = 1..4 = 10*6*4 + 10*3 = 270.
    EXPECT_EQ(r.rows.back().values, (std::vector<double>{270.0, 23.0, 31.0}));
}

// Each subscript is checked against its own dimension: A(3,1) of a 2x3 array has storage
// position 3 (inside the array) but is outside it; the run ends naming the dimension.
TEST(Arrays2D, EachSubscriptIsCheckedAtRunTime) {
    auto r = run_deck("STORAGE A(2,3)\nNOSORT\n      I = 1.0 + TIME*4.0\n      Y = A(I,1)\nSORT\n"
                      "TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.25\nMETHOD RECT\nPRINT Y\nEND\nSTOP\n");
    ASSERT_TRUE(r.translated) << r.diagnostics;
    EXPECT_TRUE(r.failed);
    EXPECT_NE(r.diagnostics.find("at TIME=0.5, subscript 3 is outside dimension 1 of A(1-2)"),
              std::string::npos)
        << r.diagnostics;
    auto second = run_deck("STORAGE A(2,3)\nNOSORT\n      J = 4.0\n      A(1,J) = 1.0\nSORT\n"
                           "      Y = A(1,1)\n" +
                           std::string(kTimer) + "PRINT Y\nEND\nSTOP\n");
    EXPECT_TRUE(second.failed);
    EXPECT_NE(second.diagnostics.find("subscript 4 is outside dimension 2 of A(1-3)"),
              std::string::npos)
        << second.diagnostics;
}

// ---- FORTRAN subprograms ----------------------------------------------------------------------

// A model array passed to a DIMENSION A(3,4) dummy lines up element for element: the
// subroutine's A(I,J) is the model's B(I,J).
TEST(Arrays2D, ModelArrayToTwoDimensionalDummy) {
    auto r = run_ok(deck("STORAGE B(3,4)\nNOSORT\n      CALL FILL(B)\n      T = TRACE(B)\nSORT\n",
                         "B(2,3), B(3,1), B(1,4), T",
                         "      SUBROUTINE FILL(A)\n      DIMENSION A(3,4)\n      DO 10 J = 1, 4\n"
                         "      DO 10 I = 1, 3\n   10 A(I,J) = 10.0*I + J\n      END\n"
                         "      FUNCTION TRACE(A)\n      DIMENSION A(3,4)\n      TRACE = 0.0\n"
                         "      DO 10 I = 1, 3\n   10 TRACE = TRACE + A(I,I)\n      END\n"));
    EXPECT_EQ(r.rows.back().values, (std::vector<double>{23.0, 31.0, 14.0, 11.0 + 22.0 + 33.0}));
}

// Local two-dimensional arrays (DIMENSION, typed declarations), an INTEGER one truncating.
TEST(Arrays2D, LocalArraysInSubprograms) {
    auto r = run_ok(deck("NOSORT\n      Y = DET(2.0)\n", "Y",
                         "      FUNCTION DET(X)\n      REAL W(2,2)\n      INTEGER N(2,2)\n"
                         "      W(1,1) = X\n      W(2,1) = 1.0\n      W(1,2) = 3.0\n"
                         "      W(2,2) = X*X\n      N(2,2) = 2.7\n"
                         "      DET = W(1,1)*W(2,2) - W(1,2)*W(2,1) + N(2,2)\n      END\n"));
    EXPECT_DOUBLE_EQ(r.rows.back().values[0], 8.0 - 3.0 + 2.0);
}

// An element with computed subscripts passed to a SUBROUTINE that assigns it comes back.
TEST(Arrays2D, ComputedElementArgumentIsCopiedBack) {
    auto r = run_ok(deck("STORAGE A(2,2)\nNOSORT\n      I = 2.0\n      J = 1.0\n"
                         "      CALL SETV(A(I,J))\n      CALL SETV(A(1,2))\n",
                         "A", "      SUBROUTINE SETV(V)\n      V = 5.0\n      END\n"));
    EXPECT_EQ(r.rows.back().values, (std::vector<double>{0.0, 5.0, 5.0, 0.0}));
}

// ---- translation errors -----------------------------------------------------------------------

TEST(Arrays2DErrors, WrongNumberOfSubscripts) {
    const std::string s = "STORAGE A(2,3), B(4)\nTABLE A=(6*1.0), B=(4*1.0)\n";
    expect_error(deck(s + "      Y = A(1)\n", "Y"),
                 "A is a two-dimensional array A(1-2,1-3): two subscripts, e.g. A(1,1)");
    expect_error(deck(s + "NOSORT\n      I = 1.0\n      Y = A(I)\nSORT\n", "Y"),
                 "A is a two-dimensional array A(1-2,1-3): two subscripts");
    expect_error(deck(s + "      Y = B(1,1)\n", "Y"),
                 "B is a one-dimensional array: one subscript");
    expect_error(deck(s + "NOSORT\n      A(1) = 2.0\nSORT\n      Y = 1.0\n", "Y"),
                 "A is a two-dimensional array");
    expect_error(deck(s + "      Y = 1.0\n", "A(1)"), "A is a two-dimensional array");
    expect_error(deck(s + "TABLE A(1-2)=3.0\n      Y = 1.0\n", "Y"),
                 "A is a two-dimensional array");
    expect_error(deck(s + "NOSORT\n      Y = F(1.0)\nSORT\n", "Y",
                      "      FUNCTION F(X)\n      DIMENSION W(2,2)\n      F = W(1) + X\n"
                      "      END\n"),
                 "W is a two-dimensional array W(1-2,1-2): two subscripts");
    expect_error(deck(s + "NOSORT\n      Y = F(1.0)\nSORT\n", "Y",
                      "      FUNCTION F(X)\n      DIMENSION W(2)\n      W(1,1) = X\n"
                      "      F = W(1)\n      END\n"),
                 "W is a one-dimensional array: one subscript");
}

TEST(Arrays2DErrors, ConstantSubscriptsOutsideTheirDimension) {
    const std::string s = "STORAGE A(2,3)\nTABLE A=(6*1.0)\n";
    expect_error(deck(s + "      Y = A(3,1)\n", "Y"), "first subscript outside A(1-2,1-3)");
    expect_error(deck(s + "      Y = A(1,4)\n", "Y"), "second subscript outside A(1-2,1-3)");
    expect_error(deck(s + "      A(0,1) = 1.0\n      Y = 1.0\n", "Y"),
                 "first subscript outside A(1-2,1-3)");
    expect_error(deck(s + "NOSORT\n      A(2,4) = 1.0\nSORT\n      Y = 1.0\n", "Y"),
                 "second subscript outside A(1-2,1-3)");
    expect_error(deck(s + "      Y = 1.0\n", "A(3,1)"), "first subscript outside A(1-2,1-3)");
    expect_error(deck(s + "TABLE A(1,2-4)=0.0\n      Y = 1.0\n", "Y"),
                 "second subscript outside A(1-2,1-3)");
    expect_error(deck("NOSORT\n      Y = F(1.0)\nSORT\n", "Y",
                      "      FUNCTION F(X)\n      DIMENSION W(2,2)\n      W(3,1) = X\n"
                      "      F = W(1,2)\n      END\n"),
                 "first subscript 3 outside W(1-2,1-2)");
}

TEST(Arrays2DErrors, DeclarationsMustAgree) {
    expect_error(deck("STORAGE A(2,3), A(3,2)\n      Y = 1.0\n", "Y"),
                 "array A is A(1-2,1-3) elsewhere; here A(1-3,1-2)");
    expect_error(deck("STORAGE A(0,2)\n      Y = 1.0\n", "Y"),
                 "STORAGE declares arrays as NAME(size) or NAME(n1,n2)");
    expect_error(deck("STORAGE A(2-3,2)\n      Y = 1.0\n", "Y"),
                 "STORAGE declares arrays as NAME(size) or NAME(n1,n2)");
    expect_error(deck("STORAGE A(100000,100000)\n      Y = 1.0\n", "Y"),
                 "array A has 10000000000 elements");
    expect_error(deck("NOSORT\n      Y = F(1.0)\nSORT\n", "Y",
                      "      FUNCTION F(X)\n      DIMENSION W(2,0)\n      F = X\n      END\n"),
                 "an array is dimensioned NAME(n) or NAME(n1,n2)");
    expect_error(deck("NOSORT\n      Y = F(1.0)\nSORT\n", "Y",
                      "      FUNCTION F(X)\n      DIMENSION W(2,2)\n      REAL W(4)\n"
                      "      F = X\n      END\n"),
                 "W is dimensioned twice");
    expect_error(deck("NOSORT\n      Y = F(1.0)\nSORT\n", "Y",
                      "      FUNCTION F(X)\n      DIMENSION W(2,2)\n      W(1,1,1) = X\n"
                      "      F = X\n      END\n"),
                 "an array element has one or two subscripts");
}

// Diagnostics read file:line:col: error: with the card and a caret at the subscript.
TEST(Arrays2DErrors, DiagnosticsPointAtTheCard) {
    auto r = run_deck(deck("STORAGE A(2,3)\nTABLE A=(6*1.0)\n      Y = A(1,7)\n", "Y"));
    EXPECT_FALSE(r.translated);
    EXPECT_NE(r.diagnostics.find("test.csmp:3:15: error: second subscript outside A(1-2,1-3)\n"
                                 "      Y = A(1,7)\n              ^"),
              std::string::npos)
        << r.diagnostics;
}

} // namespace
