// Output volume is bounded (issue 24 part I): Limits::output_rows refuses, at translation and
// at the TIMER card, a deck whose runs together would write more rows than the limit (10
// million by default, --max-rows N); `csmp check` notes the rows and a bound of the CSV bytes.
// The numbers are checked against the CSV a run actually writes.
#include "api/csmp.hpp"
#include "api/output_volume.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using csmp::test::run_cli;

// TIME 0 to 10 every 0.1: 101 rows. K a family of two values: two runs.
const char* kFamily = "PARAMETER K=(1.0, 2.0)\nY = INTGRL(0.0, K)\nZ = Y*Y\n"
                      "TIMER FINTIM=10, PRDEL=0.1\nPRINT Y, Z\nEND\n";

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(OutputVolume, CountsTheRowsTheCsvHas) {
    const auto m = csmp::Model::translate(kFamily, "d.csmp");
    ASSERT_TRUE(m.ok()) << m.messages_text();
    const auto v = csmp::output_volume(m);
    EXPECT_EQ(v.runs, 2u);
    EXPECT_EQ(v.max_rows_per_run, 101.0);
    EXPECT_EQ(v.min_rows_per_run, 101.0);
    EXPECT_EQ(v.rows, 202.0);
    EXPECT_EQ(v.csv_columns, 2u);
    // Independently: the CSV a run writes has a header line and one line per row, and its
    // size is within the bound (a bound, not an estimate: each number at most 24 bytes).
    csmp::RunOptions o;
    o.csv_text = true;
    const auto r = m.run(o);
    ASSERT_EQ(r.exit_code, 0);
    EXPECT_EQ(static_cast<double>(lines(r.csv) - 1), v.csv_rows);
    EXPECT_LE(static_cast<double>(r.csv.size()), v.csv_bytes);
    // And not a vacuous bound: these numbers (TIME and Y near 5 digits, Z up to 17) keep the
    // real file above a fifth of it.
    EXPECT_GT(static_cast<double>(r.csv.size()), v.csv_bytes / 5);
}

TEST(OutputVolume, CsvRowsFollowPrdelRowsTheFinerInterval) {
    // OUTDEL=0.05 makes 201 output rows a run; the CSV is printed every PRDEL=0.1: 101.
    const auto m = csmp::Model::translate("Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=10, PRDEL=0.1, "
                                          "OUTDEL=0.05\nPRINT Y\nOUTPUT Y\nEND\n",
                                          "d.csmp");
    ASSERT_TRUE(m.ok()) << m.messages_text();
    const auto v = csmp::output_volume(m);
    EXPECT_EQ(v.rows, 201.0);
    csmp::RunOptions o;
    o.csv_text = true;
    const auto r = m.run(o);
    ASSERT_EQ(r.exit_code, 0);
    EXPECT_EQ(v.csv_rows, 101.0);
    EXPECT_EQ(static_cast<double>(lines(r.csv) - 1), v.csv_rows);
}

// Past the limit: refused at the TIMER card with the numbers; the limit counts every run.
TEST(OutputVolume, RefusedAtTheTimerCardPastTheLimit) {
    csmp::TranslateOptions o;
    o.limits.output_rows = 201; // two runs of 101 rows are 202
    const auto m = csmp::Model::translate(kFamily, "d.csmp", o);
    EXPECT_FALSE(m.ok());
    bool found = false;
    for (const auto& msg : m.messages()) {
        if (msg.message.find("output rows") == std::string::npos) continue;
        found = true;
        EXPECT_EQ(msg.line, 4) << msg.formatted; // TIMER FINTIM=10, PRDEL=0.1
        EXPECT_NE(msg.message.find("202 output rows in all"), std::string::npos) << msg.message;
        EXPECT_NE(msg.message.find("2 runs of the family"), std::string::npos) << msg.message;
        EXPECT_NE(msg.message.find("at most 201"), std::string::npos) << msg.message;
        EXPECT_NE(msg.message.find("--max-rows"), std::string::npos) << msg.message;
    }
    EXPECT_TRUE(found) << m.messages_text();
    o.limits.output_rows = 202; // exactly at the limit: allowed
    EXPECT_TRUE(csmp::Model::translate(kFamily, "d.csmp", o).ok());
}

TEST(OutputVolume, TheDefaultRefusesAHundredMillionRows) {
    // FINTIM/PRDEL = 1e8 rows, within the 1e9 steps budget: the rows limit refuses it.
    const auto m = csmp::Model::translate(
        "Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=1e4, PRDEL=1e-4\nPRINT Y\nEND\n");
    EXPECT_FALSE(m.ok());
    EXPECT_NE(m.messages_text().find("100000001 output rows"), std::string::npos)
        << m.messages_text();
    EXPECT_EQ(csmp::Limits{}.output_rows, 1.0e7);
}

TEST(OutputVolume, RunOverridesAreCheckedToo) {
    // A run's --set FINTIM replans the runs: the limit applies there as well (exit 65).
    const auto m = csmp::Model::translate(kFamily, "d.csmp");
    ASSERT_TRUE(m.ok());
    csmp::RunOptions o;
    o.set = {{"FINTIM", 1.0e7}};
    const auto r = m.run(o);
    EXPECT_EQ(r.exit_code, 65);
    EXPECT_TRUE(r.runs.empty());
}

TEST(OutputVolume, CliChecksNotesAndRunRefusesBeforeWriting) {
    const auto check = run_cli("check", kFamily);
    EXPECT_EQ(check.code, 0) << check.err;
    EXPECT_NE(check.err.find("csmp: note: the output: 2 runs of 101 rows each, 202 rows in all"),
              std::string::npos)
        << check.err;
    const auto refused = run_cli("run --max-rows 201 --csv o.csv", kFamily, {"o.csv"});
    EXPECT_EQ(refused.code, 65) << refused.err;
    EXPECT_NE(refused.err.find("d.csmp:4:"), std::string::npos) << refused.err;
    EXPECT_EQ(refused.files.at("o.csv"), ""); // not made
    EXPECT_EQ(refused.out, "");
    const auto allowed = run_cli("run --max-rows 202 --csv o.csv", kFamily, {"o.csv"});
    EXPECT_EQ(allowed.code, 0) << allowed.err;
    EXPECT_EQ(lines(allowed.files.at("o.csv")), 203u); // the header and 202 rows
    const auto bad = run_cli("check --max-rows -5", kFamily);
    EXPECT_EQ(bad.code, 64) << bad.err;
}

} // namespace
