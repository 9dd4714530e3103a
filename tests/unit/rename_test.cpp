// RENAME (docs/language.md 3.9): `RENAME TIME=T, DELT=H, FINTIM=TEND` lets the deck use its own
// names for system variables, in statements and TIMER cards, and the listing and CSV head the
// columns with them. The renamed deck must run exactly as the same deck written with the system
// names (same rows, bit for bit), and both must match the closed form of Y' = -K*Y.
#include "test_support.hpp"

#include "api/csmp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using csmp::test::expect_error;
using csmp::test::run_cli;

// Y' = -K*Y, Y(0) = 1: Y = exp(-K*T). RKSFX (RK4, DELT = 0.01) has a global error of order
// DELT^4 * K^5 * T / 120 ~ 3e-11 here, so 1e-9 is a tolerance the method meets with margin and
// a wrong TIME, DELT or K (any other number) misses by far.
const std::string kRenamed = "RENAME TIME=T, DELT=H, FINTIM=TEND\n"
                             "PARAMETER K=2.0\n"
                             "      Y = INTGRL(1.0, -K*Y)\n"
                             "      Z = 2.0*T\n"
                             "TIMER H=0.01, TEND=1.0, PRDEL=0.25\n"
                             "METHOD RKSFX\n"
                             "PRINT Y, Z, H\n"
                             "END\n"
                             "STOP\n";
const std::string kSystemNames = "PARAMETER K=2.0\n"
                                 "      Y = INTGRL(1.0, -K*Y)\n"
                                 "      Z = 2.0*TIME\n"
                                 "TIMER DELT=0.01, FINTIM=1.0, PRDEL=0.25\n"
                                 "METHOD RKSFX\n"
                                 "PRINT Y, Z, DELT\n"
                                 "END\n"
                                 "STOP\n";

std::string rows_of(const std::string& csv) {
    return csv.substr(csv.find('\n') + 1);
}

TEST(Rename, CsvHeaderHasTheNewNamesAndTheRowsOfTheSystemNames) {
    const auto renamed = run_cli("run --csv o.csv", kRenamed, {"o.csv"});
    ASSERT_EQ(renamed.code, 0) << renamed.err;
    const auto plain = run_cli("run --csv o.csv", kSystemNames, {"o.csv"});
    ASSERT_EQ(plain.code, 0) << plain.err;
    const std::string& csv = renamed.files.at("o.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "RUN,T,Y,Z,H");
    EXPECT_EQ(rows_of(csv), rows_of(plain.files.at("o.csv")));

    const auto table = csmp::test::read_numeric_csv(csv);
    ASSERT_EQ(table.rows.size(), 5U); // T = 0, 0.25, ..., 1
    for (const auto& row : table.rows) {
        const double t = row[1];
        EXPECT_NEAR(row[2], std::exp(-2.0 * t), 1e-9) << "T=" << t;
        EXPECT_NEAR(row[3], 2.0 * t, 1e-15) << "T=" << t; // Z = 2T, exact but for rounding
        EXPECT_EQ(row[4], 0.01);                          // H is DELT
    }
    EXPECT_EQ(table.rows.back()[1], 1.0); // TEND is FINTIM
}

TEST(Rename, ListingHeadsTheColumnsAndTimerValuesWithTheNewNames) {
    const auto r = run_cli("run", kRenamed);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(
        r.out.find("\n    H            DELMIN     TEND        PRDEL      OUTDEL      DELMAX\n"),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\n  T                    Y             Z             H    \n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("FINISH CONDITION T  1.0000"), std::string::npos) << r.out;
    // Without RENAME the headings are CSMP's.
    const auto plain = run_cli("run", kSystemNames);
    EXPECT_NE(
        plain.out.find("\n    DELT         DELMIN     FINTIM      PRDEL      OUTDEL      DELMAX\n"),
        std::string::npos)
        << plain.out;
}

TEST(Rename, ApiColumnsCarryTheNewNames) {
    const auto model = csmp::Model::translate(kRenamed, "d.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    const auto r = model.run();
    ASSERT_EQ(r.runs.size(), 1U);
    EXPECT_EQ(r.runs[0].names, (std::vector<std::string>{"Y", "Z", "H"}));
    ASSERT_NE(r.runs[0].column("H"), nullptr);
    EXPECT_EQ(r.runs[0].column("H")->back(), 0.01);
}

TEST(Rename, TheSameInCompileMode) {
    const auto interpreted = run_cli("run --csv o.csv", kRenamed, {"o.csv"});
    const auto compiled = run_cli("run --compile --csv o.csv", kRenamed, {"o.csv"});
    ASSERT_EQ(compiled.code, 0) << compiled.err;
    EXPECT_EQ(compiled.files.at("o.csv"), interpreted.files.at("o.csv"));
}

// A renamed name in TERMINAL's FORTRAN and a FINISH condition is the system variable too.
TEST(Rename, FortranInTerminalAndFinishUseTheNewName) {
    const auto r = run_cli("run --csv o.csv",
                           "RENAME TIME=T\n"
                           "      Y = INTGRL(0.0, 1.0)\n"
                           "TIMER DELT=0.125, FINTIM=10.0, PRDEL=0.5\n"
                           "METHOD RKSFX\n"
                           "FINISH Y=0.8\n"
                           "PRINT Y\n"
                           "TERMINAL\n"
                           "      IF (T .LT. 1.0) WRITE (6, 10) T\n"
                           "   10 FORMAT (' ENDED AT T =', F6.3)\n"
                           "END\n"
                           "STOP\n",
                           {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    // Y = T crosses 0.8 inside the step 0.75 -> 0.875; the run ends at the end of that step
    // (docs/language.md 5.4), where TERMINAL reads T = 0.875.
    EXPECT_NE(r.out.find("ENDED AT T = 0.875"), std::string::npos) << r.out;
}

TEST(Rename, ARenameToANameInUseIsRefused) {
    const std::string body = "      Y = INTGRL(1.0, -Y)\nTIMER DELT=0.1, FINTIM=1.0\nPRINT Y\n"
                             "END\nSTOP\n";
    expect_error("RENAME TIME=DELT\n" + body,
                 "RENAME TIME=DELT: DELT is already a system variable");
    expect_error("RENAME TIME=KEEP\n" + body, "KEEP is already a system variable");
    expect_error("RENAME TIME=T, FINTIM=T\n" + body, "T is already the new name of TIME (line 1)");
    expect_error("RENAME TIME=INTGRL\n" + body,
                 "INTGRL is already the name of a csmp function block");
    expect_error("RENAME TIME=T\nRENAME TIME=S\n" + body, "TIME is already renamed T (line 1)");
    expect_error("RENAME KEEP=Q\n" + body,
                 "RENAME renames only TIME, DELT, DELMIN, FINTIM, PRDEL and OUTDEL, not 'KEEP'");
    // The new name defined by the deck: assigned, or given a value by a data card.
    expect_error("RENAME TIME=T\n      T = 3.0\n" + body,
                 "test.csmp:2:7: error: T is the deck's name for the system variable TIME "
                 "(RENAME, line 1): it cannot be assigned or given a value");
    expect_error("RENAME TIME=T\nPARAMETER T=3.0\n" + body,
                 "T is the deck's name for the system variable TIME");
}

TEST(Rename, TheOldNameAfterARenameIsAnErrorAtItsColumn) {
    expect_error("RENAME DELT=H\n      Y = INTGRL(1.0, -Y)\nTIMER FINTIM=1.0, DELT=0.1\nPRINT Y\n"
                 "END\nSTOP\n",
                 "test.csmp:3:19: error: DELT is renamed H by RENAME (line 1): write H");
}

// The rewrite keeps every character's column: an error after a renamed name (T, one letter,
// read as TIME, four) is reported at the column the deck has it.
TEST(Rename, ColumnsAfterARenamedNameStayTheDecks) {
    const auto r = csmp::test::run_deck("RENAME TIME=T\n      Y = INTGRL(1.0, -T*Y) + NOSUCH\n"
                                        "TIMER DELT=0.1, FINTIM=1.0\nPRINT Y\nEND\nSTOP\n");
    EXPECT_NE(r.diagnostics.find("test.csmp:2:31:"), std::string::npos) << r.diagnostics;
}

TEST(Rename, MalformedAndMisplacedCards) {
    const std::string body = "      Y = INTGRL(1.0, -Y)\nTIMER DELT=0.1, FINTIM=1.0\nPRINT Y\n";
    expect_error("RENAME TIME=T FINTIM=Q\n" + body + "END\nSTOP\n",
                 "RENAME: expected ',' between the SYSTEM=NEW pairs");
    expect_error("RENAME\n" + body + "END\nSTOP\n", "RENAME names no SYSTEM=NEW pair");
    expect_error("RENAME TIME=\n" + body + "END\nSTOP\n",
                 "RENAME TIME= needs a name that begins with a letter");
    expect_error(body + "END\nRENAME TIME=T\nEND\nSTOP\n",
                 "RENAME renames for the whole deck: it must come before the first END");
}

// A variable named RENAME is an assignment, not the card.
TEST(Rename, AnAssignmentToAVariableNamedRenameIsNotTheCard) {
    const auto r = csmp::test::run_ok("      RENAME = 2.0\n      Y = INTGRL(1.0, -RENAME*Y)\n"
                                      "TIMER DELT=0.1, FINTIM=1.0\nPRINT Y\nEND\nSTOP\n");
    EXPECT_TRUE(r.translated);
}

} // namespace
