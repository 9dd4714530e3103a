// The order of a run's listing (output/listing.hpp): a transposed print table's blocks, the
// last partial one too, come before the printer plots, and the closing $$$ line after them.
// Issue 23: the last partial block of examples/fa18/fig4_12.csmp came after the plots.
#include "api/csmp.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

// 10 PRINT variables: the table is transposed, in blocks of 9 print times. FINTIM 1.0 at
// PRDEL 0.1 is 11 print times (0, .1, ..., 1.0): a block of 9, then a partial block of 2.
const char* kDeck = R"(TITLE TEN PRINTED, ONE PLOTTED
      Y = INTGRL(0.0, 1.0)
      A = Y + 1.0
      B = Y + 2.0
      C = Y + 3.0
      D = Y + 4.0
      E = Y + 5.0
      F = Y + 6.0
      G = Y + 7.0
      H = Y + 8.0
      P = Y + 9.0
TIMER FINTIM=1.0, PRDEL=0.1, OUTDEL=0.1, DELT=0.01
PRINT Y,A,B,C,D,E,F,G,H,P
OUTPUT Y
END
STOP
ENDJOB
)";

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

// The index of the first line for which `is` holds, or the line count.
template <class F> std::size_t first_line(const std::vector<std::string>& lines, F is) {
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (is(lines[i])) return i;
    return lines.size();
}

TEST(ListingOrder, LastPartialBlockOfATransposedTableComesBeforeThePlots) {
    const auto model = csmp::Model::translate(kDeck, "d.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    const auto r = model.run();
    ASSERT_EQ(r.status, csmp::RunStatus::Ok);
    const auto lines = lines_of(r.listing);

    // A block of the table starts with "  TIME" (indented); a plot's heading with "TIME" in
    // column 1, under its scale line "... '+'=Y ...".
    std::vector<std::size_t> blocks;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].rfind("  TIME ", 0) == 0) blocks.push_back(i);
    const std::size_t plot = first_line(
        lines, [](const std::string& l) { return l.find("'+'=Y") != std::string::npos; });
    const std::size_t halted = first_line(
        lines, [](const std::string& l) { return l.rfind("$$$ SIMULATION HALTED", 0) == 0; });
    ASSERT_EQ(blocks.size(), 2U) << r.listing;
    ASSERT_LT(plot, lines.size()) << r.listing;
    ASSERT_LT(halted, lines.size()) << r.listing;
    EXPECT_LT(blocks[1], plot) << r.listing;
    EXPECT_LT(plot, halted) << r.listing;

    // The partial block holds the last two print times, .9 and 1.0, and is followed by the
    // rows of its 10 variables: all of it before the plot.
    std::istringstream times(lines[blocks[1]].substr(6));
    std::vector<double> t;
    for (double x; times >> x;)
        t.push_back(x);
    ASSERT_EQ(t.size(), 2U) << lines[blocks[1]];
    EXPECT_DOUBLE_EQ(t[0], 0.9);
    EXPECT_DOUBLE_EQ(t[1], 1.0);
    EXPECT_LT(blocks[1] + 10, plot);
    EXPECT_EQ(lines[blocks[1] + 10].rfind("  P ", 0), 0U) << lines[blocks[1] + 10];
}

} // namespace
