// docs/tutorial.md, "Choosing a METHOD": the table of nine methods (steps, passes, and the
// errors max |YC - YEX| before TIME 3 and over the run) is read from the document itself and
// every number in it is measured again on examples/tutorial/04_sampled_pi.csmp with its first
// METHOD card changed, over the first run only, as the table says. YEX is the deck's closed
// form of the continuous loop (tutorial section 4, "Checks against exact answers"), so the
// errors are against an independent answer, not against another method.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kRepo = std::string(CSMP_DECKS_DIR) + "/../..";

struct TableRow {
    std::string method;
    long steps = 0, passes = 0;
    std::string before3, overall; // as printed, e.g. "4.2e-8"
};

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(' ');
    const auto b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line.substr(1)); // past the leading '|'
    while (std::getline(in, cell, '|'))
        out.push_back(trim(cell));
    return out;
}

// The rows of the table under "| METHOD | what it is | steps | passes | ...".
std::vector<TableRow> method_table() {
    std::istringstream in(csmp::test::read_file(kRepo + "/docs/tutorial.md"));
    std::string line;
    while (std::getline(in, line) &&
           line.rfind("| METHOD | what it is | steps | passes |", 0) != 0) {
    }
    std::getline(in, line); // |---|---|...
    std::vector<TableRow> rows;
    while (std::getline(in, line) && line.rfind('|', 0) == 0) {
        const auto c = cells(line);
        if (c.size() < 6) throw std::runtime_error("short row in the METHOD table: " + line);
        TableRow r;
        r.method = c[0].substr(0, c[0].find(' ')); // "RKS (default)" -> "RKS"
        r.steps = std::stol(c[2]);
        r.passes = std::stol(c[3]);
        r.before3 = c[4];
        r.overall = c[5];
        rows.push_back(r);
    }
    return rows;
}

// The tutorial deck up to its first END (run 1), with its first METHOD card replaced.
std::string first_run_under(const std::string& method) {
    std::istringstream in(csmp::test::read_file(kRepo + "/examples/tutorial/04_sampled_pi.csmp"));
    std::string line, out;
    bool replaced = false;
    while (std::getline(in, line)) {
        if (!replaced && line.rfind("METHOD ", 0) == 0) {
            line = "METHOD " + method;
            replaced = true;
        }
        out += line + '\n';
        if (line == "END") break;
    }
    EXPECT_TRUE(replaced) << "no METHOD card in the tutorial deck";
    return out + "STOP\n";
}

// True when `printed` (two significant digits, "4.2e-8") is `value` correctly rounded: the
// table's own precision, half a unit of its last digit.
::testing::AssertionResult rounds_to(double value, const std::string& printed) {
    const double p = std::stod(printed);
    const auto e = printed.find_first_of("eE");
    const std::string mantissa = printed.substr(0, e);
    const auto dot = mantissa.find('.');
    const int decimals = dot == std::string::npos ? 0 : int(mantissa.size() - dot - 1);
    const int exponent = e == std::string::npos ? 0 : std::stoi(printed.substr(e + 1));
    const double half_unit = 0.5 * std::pow(10.0, exponent - decimals);
    if (std::fabs(value - p) <= half_unit * (1 + 1e-9)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "measured " << value << ", printed " << printed << " (allowed +-" << half_unit << ")";
}

TEST(TutorialMethods, TheTableOfNineMethodsIsWhatTheyMeasure) {
    const auto table = method_table();
    ASSERT_EQ(table.size(), 9u) << "the tutorial's METHOD table has nine methods";
    for (const auto& row : table) {
        SCOPED_TRACE("METHOD " + row.method);
        const auto r = csmp::test::run_ok(first_run_under(row.method));
        const auto yc = std::find(r.names.begin(), r.names.end(), "YC") - r.names.begin();
        const auto yex = std::find(r.names.begin(), r.names.end(), "YEX") - r.names.begin();
        ASSERT_LT(std::size_t(yc), r.names.size());
        ASSERT_LT(std::size_t(yex), r.names.size());
        ASSERT_EQ(r.rows.size(), 17u); // FINTIM 8, PRDEL 0.5
        double before3 = 0, overall = 0;
        for (const auto& p : r.rows) {
            const double err = std::fabs(p.values[yc] - p.values[yex]);
            overall = std::max(overall, err);
            if (p.time < 3.0 - 1e-9) before3 = std::max(before3, err);
        }
        EXPECT_EQ(r.steps, row.steps);
        EXPECT_EQ(r.passes, row.passes);
        EXPECT_TRUE(rounds_to(before3, row.before3)) << "error before TIME 3";
        EXPECT_TRUE(rounds_to(overall, row.overall)) << "error over the run";
    }
}

} // namespace
