// Deck tests: every tests/decks/**/NAME.csmp is run through the csmp binary, and its results
// are compared with the expectations it carries:
//   * EXPECT-EXIT: n            exit code (default 0)
//   * EXPECT-RTOL: r / ATOL: a  tolerance for NAME.expected.csv (|got-exp| <= a + r*|exp|)
//   NAME.expected.csv           the --csv output (an empty cell means "not known": skipped)
//   * EXPECT-ROWS: SUBSET       the expected rows are some of the printed ones, matched by
//                               RUN and TIME (published listings print only some times)
//   * PENDING: reason           the deck needs a feature not built yet: reported as skipped
//   NAME.expected.err           stderr, exactly (the deck is run as `csmp run NAME.csmp`
//                               from its own folder, so diagnostics name it NAME.csmp)
//   NAME.expected.out           stdout, exactly
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> all_decks() {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(CSMP_DECKS_DIR)) {
        if (e.is_regular_file() && e.path().extension() == ".csmp")
            out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string expectation(const std::string& deck, const std::string& key, const std::string& dflt) {
    std::istringstream in(csmp::test::read_file(deck));
    std::string line, tag = key == "PENDING" ? "* PENDING:" : "* EXPECT-" + key + ":";
    while (std::getline(in, line)) {
        if (line.rfind(tag, 0) == 0) {
            auto v = line.substr(tag.size());
            v.erase(0, v.find_first_not_of(' '));
            return v.substr(0, v.find_last_not_of(" \r") + 1);
        }
    }
    return dflt;
}

class Deck : public ::testing::TestWithParam<std::string> {};

TEST_P(Deck, MatchesItsExpectations) {
    const fs::path deck = GetParam();
    if (auto pending = expectation(deck, "PENDING", ""); !pending.empty())
        GTEST_SKIP() << "pending: " << pending;
    const fs::path dir = deck.parent_path();
    const std::string stem = (dir / deck.stem()).string();
    const fs::path tmp = fs::temp_directory_path() /
                         ("csmp_deck_" + deck.stem().string() + "_" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    const std::string csv = (tmp / "out.csv").string();
    const std::string cmd = "cd '" + dir.string() + "' && '" CSMP_BINARY "' run '" +
                            deck.filename().string() + "' --csv '" + csv + "' > '" +
                            (tmp / "stdout").string() + "' 2> '" + (tmp / "stderr").string() + "'";
    int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    const int code = WEXITSTATUS(status);
    const std::string err = csmp::test::read_file((tmp / "stderr").string());
    EXPECT_EQ(code, std::stoi(expectation(deck, "EXIT", "0"))) << err;

    if (fs::exists(stem + ".expected.err")) {
        EXPECT_EQ(err, csmp::test::read_file(stem + ".expected.err"));
    }
    if (fs::exists(stem + ".expected.out")) {
        EXPECT_EQ(csmp::test::read_file((tmp / "stdout").string()),
                  csmp::test::read_file(stem + ".expected.out"));
    }
    if (fs::exists(stem + ".expected.csv")) {
        const double rtol = std::stod(expectation(deck, "RTOL", "1e-9"));
        const double atol = std::stod(expectation(deck, "ATOL", "1e-12"));
        ASSERT_TRUE(fs::exists(csv)) << "no CSV written; stderr:\n" << err;
        auto got = csmp::test::read_csv(csmp::test::read_file(csv));
        auto want = csmp::test::read_csv(csmp::test::read_file(stem + ".expected.csv"));
        ASSERT_FALSE(want.empty());
        ASSERT_FALSE(got.empty());
        EXPECT_EQ(got[0], want[0]) << "CSV header differs";
        const bool subset = expectation(deck, "ROWS", "ALL") == "SUBSET";
        if (!subset) {
            ASSERT_EQ(got.size(), want.size()) << "row count differs; stderr:\n" << err;
        }
        std::size_t g_row = 1;
        for (std::size_t r = 1; r < want.size(); ++r) {
            if (subset) {
                // Find the printed row with the same RUN and TIME.
                while (g_row < got.size() &&
                       !(got[g_row][0] == want[r][0] &&
                         std::fabs(std::stod(got[g_row][1]) - std::stod(want[r][1])) <=
                             1e-9 * (1 + std::fabs(std::stod(want[r][1])))))
                    ++g_row;
                ASSERT_LT(g_row, got.size())
                    << "no printed row for RUN " << want[r][0] << " TIME " << want[r][1];
            } else {
                g_row = r;
            }
            const auto& have = got[g_row];
            ASSERT_EQ(have.size(), want[r].size()) << "row " << r;
            for (std::size_t c = 0; c < want[r].size(); ++c) {
                if (want[r][c].empty()) continue;
                const double g = std::stod(have[c]), w = std::stod(want[r][c]);
                EXPECT_LE(std::fabs(g - w), atol + rtol * std::fabs(w))
                    << want[0][c] << " at RUN " << want[r][0] << " TIME " << want[r][1] << ": got "
                    << have[c] << ", expected " << want[r][c];
            }
        }
    }
    fs::remove_all(tmp);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
    return csmp::test::deck_test_name(info.param);
}

INSTANTIATE_TEST_SUITE_P(Decks, Deck, ::testing::ValuesIn(all_decks()), test_name);

} // namespace
