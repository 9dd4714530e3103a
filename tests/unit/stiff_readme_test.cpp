// tests/decks/stiff/README.md, table "Decks": its "measured" and "steps" columns are read from
// the document and measured again. Each deck is run as the deck test runs it (`csmp run
// NAME.csmp --stats --csv`, from its folder):
//   measured = max over the compared cells of |got - exp| / (ATOL + RTOL |exp|), the share of
//              the deck's own tolerance used (the deck test fails above 1), with the cell
//              "VAR at TIME" where it is largest; printed to two significant digits, checked to
//              half a unit of the last digit printed;
//   steps    = the accepted steps of each run from --stats, exactly, and "(N restarts)" the
//              CVODE restarts at switching instants summed over the runs, exactly.
// The expected values are the decks' own independent references (published solutions, closed
// forms), so this checks the document against the same answers the deck test uses.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kStiff = std::string(CSMP_DECKS_DIR) + "/stiff";

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(' ');
    const auto b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

struct Claim {
    std::string deck, measured, steps;
};

// The rows of the "| deck | method | ... | measured | steps |" table.
std::vector<Claim> claims() {
    std::istringstream in(csmp::test::read_file(kStiff + "/README.md"));
    std::string line;
    while (std::getline(in, line) && line.rfind("| deck | method |", 0) != 0) {
    }
    std::vector<std::string> head;
    {
        std::istringstream h(line.substr(1));
        for (std::string c; std::getline(h, c, '|');)
            head.push_back(trim(c));
    }
    if (head.size() < 2 || head[head.size() - 2] != "measured" || head.back() != "steps")
        throw std::runtime_error("README.md: no table ending in measured | steps: " + line);
    std::getline(in, line); // |---|...
    std::vector<Claim> out;
    while (std::getline(in, line) && line.rfind('|', 0) == 0) {
        std::vector<std::string> c;
        std::istringstream row(line.substr(1));
        for (std::string cell; std::getline(row, cell, '|');)
            c.push_back(trim(cell));
        if (c.size() != head.size()) throw std::runtime_error("README.md: bad row " + line);
        out.push_back({c.front().substr(1, c.front().size() - 2), c[c.size() - 2], c.back()});
    }
    return out;
}

std::string expectation(const std::string& text, const std::string& key, const std::string& dflt) {
    std::istringstream in(text);
    std::string line, tag = "* EXPECT-" + key + ":";
    while (std::getline(in, line))
        if (line.rfind(tag, 0) == 0) return trim(line.substr(tag.size()));
    return dflt;
}

struct Worst {
    double share = -1;
    std::string where;
};

// The deck test's comparison (tests/unit/deck_test.cpp), keeping the largest share of the
// tolerance instead of failing.
Worst worst_share(const std::string& deck_text, const std::string& got_csv,
                  const std::string& want_csv) {
    const double rtol = std::stod(expectation(deck_text, "RTOL", "1e-9"));
    const double atol = std::stod(expectation(deck_text, "ATOL", "1e-12"));
    const bool subset = expectation(deck_text, "ROWS", "ALL") == "SUBSET";
    const auto got = csmp::test::read_csv(got_csv), want = csmp::test::read_csv(want_csv);
    Worst w;
    std::size_t g = 1;
    for (std::size_t r = 1; r < want.size(); ++r) {
        if (subset) {
            while (g < got.size() && !(got[g][0] == want[r][0] &&
                                       std::fabs(std::stod(got[g][1]) - std::stod(want[r][1])) <=
                                           1e-9 * (1 + std::fabs(std::stod(want[r][1])))))
                ++g;
        } else {
            g = r;
        }
        if (g >= got.size()) throw std::runtime_error("no printed row for " + want[r][1]);
        for (std::size_t c = 1; c < want[r].size(); ++c) { // TIME too (FINISH decks check it)
            if (want[r][c].empty()) continue;
            const double e = std::stod(want[r][c]);
            const double share = std::fabs(std::stod(got[g][c]) - e) / (atol + rtol * std::fabs(e));
            if (share > w.share) w = {share, want[0][c] + " at " + want[r][1]};
        }
    }
    return w;
}

// "0.11 (Y1 at 1e+11)" -> 0.11 and "Y1 at 1e+11".
void parse_measured(const std::string& cell, double& value, int& digits_after, int& exponent,
                    std::string& where) {
    const auto space = cell.find(' ');
    const std::string number = cell.substr(0, space);
    value = std::stod(number);
    const auto e = number.find_first_of("eE");
    const std::string mantissa = number.substr(0, e);
    const auto dot = mantissa.find('.');
    digits_after = dot == std::string::npos ? 0 : int(mantissa.size() - dot - 1);
    exponent = e == std::string::npos ? 0 : std::stoi(number.substr(e + 1));
    const auto open = cell.find('('), close = cell.rfind(')'); // "(C(4) at 2.0)"
    where = open == std::string::npos ? "" : cell.substr(open + 1, close - open - 1);
}

TEST(StiffReadme, MeasuredAndStepsColumnsAreWhatTheDecksGive) {
    const auto rows = claims();
    ASSERT_GE(rows.size(), 16u);
    const std::regex stats(R"(^csmp: run (\d+): METHOD \w+, (\d+) steps)");
    const std::regex restarts(R"((\d+) restarts at switching instants)");
    for (const auto& claim : rows) {
        SCOPED_TRACE(claim.deck);
        const std::string text = csmp::test::read_file(kStiff + "/" + claim.deck + ".csmp");
        auto r = csmp::test::run_shell("cd '" + kStiff + "' && \"$CSMP\" run " + claim.deck +
                                           ".csmp --stats --csv \"$OLDPWD/o.csv\" > /dev/null",
                                       "", {"o.csv"});
        ASSERT_EQ(r.code, 0) << r.err;

        // steps: one count per run, then the restarts.
        std::vector<long> steps;
        long restart_sum = 0;
        std::istringstream err(r.err);
        for (std::string line; std::getline(err, line);) {
            std::smatch m;
            if (!std::regex_search(line, m, stats)) continue;
            steps.push_back(std::stol(m[2]));
            if (std::regex_search(line, m, restarts)) restart_sum += std::stol(m[1]);
        }
        std::string printed;
        for (std::size_t k = 0; k < steps.size(); ++k)
            printed += (k ? ", " : "") + std::to_string(steps[k]);
        if (restart_sum > 0) printed += " (" + std::to_string(restart_sum) + " restarts)";
        EXPECT_EQ(claim.steps, printed) << "the steps column, as --stats gives it";

        // measured: the largest share of the tolerance, and where.
        const Worst w =
            worst_share(text, r.files["o.csv"],
                        csmp::test::read_file(kStiff + "/" + claim.deck + ".expected.csv"));
        double value = 0;
        int after = 0, exponent = 0;
        std::string where;
        parse_measured(claim.measured, value, after, exponent, where);
        const double half_unit = 0.5 * std::pow(10.0, exponent - after);
        EXPECT_NEAR(w.share, value, half_unit * (1 + 1e-9))
            << "measured " << w.share << " (" << w.where << "), printed " << claim.measured;
        EXPECT_EQ(where, w.where) << "the cell where the share is largest";
    }
}

} // namespace
