// Every card of every deck the repository ships fits the 72-column statement field of a punched
// card. Columns 73-80 are the card's sequence field: the card reader drops them, silently in a
// comment card (interpreter/cards/card_reader.cpp), so a longer card reads differently from how
// it looks, and a comment cut at column 72 loses words. models/fa18/README.md says "All cards fit
// in 72 columns"; this test keeps that true for every shipped deck.
//
// Shipped decks: the *.csmp files under models/, examples/ and stdlib/ (the only deck extension
// the repository ships; INCLUDE and macro files are *.csmp too), and every file one of them
// INCLUDEs, wherever it is. The decks under tests/ are left out: they are test inputs, not shipped,
// and some have long cards on purpose (tests/decks/diagnostics/past_column_72.csmp checks that text
// past column 72 is ignored with a warning).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kStatementColumns = 72; // columns 73-80: the card's sequence field

// CSMP_DECKS_DIR is <source>/tests/decks (tests/CMakeLists.txt).
fs::path source_root() {
    return fs::weakly_canonical(fs::path(CSMP_DECKS_DIR) / ".." / "..");
}

// The columns a card occupies as the card reader counts them: a tab advances to the next
// multiple of 8 (a tab in column c, 1-based, moves to column 8*ceil(c/8)+1), a carriage return
// (a CRLF file) occupies none, every other byte one column.
std::size_t card_width(std::string_view card) {
    std::size_t width = 0;
    for (char c : card) {
        if (c == '\t') {
            width = (width / 8 + 1) * 8;
        } else if (c != '\r') {
            ++width;
        }
    }
    return width;
}

std::vector<std::string> read_cards(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::vector<std::string> cards;
    for (std::string line; std::getline(in, line);)
        cards.push_back(line);
    return cards;
}

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
}

// The file an `INCLUDE name` card names, relative to the including deck, or empty.
fs::path included_file(const fs::path& deck, const std::string& card) {
    if (card.empty() || card[0] == '*') return {};
    std::istringstream words(card.substr(0, std::min(card.size(), kStatementColumns)));
    std::string keyword, name;
    words >> keyword >> name;
    if (upper(keyword) != "INCLUDE" || name.empty()) return {};
    if (name.size() >= 2 && (name.front() == '\'' || name.front() == '"'))
        name = name.substr(1, name.size() - 2);
    return fs::weakly_canonical(deck.parent_path() / name);
}

// The shipped decks, sorted, with every file they INCLUDE (transitively).
std::vector<fs::path> shipped_decks() {
    const fs::path root = source_root();
    std::set<fs::path> decks;
    for (const char* tree : {"models", "examples", "stdlib"}) {
        if (!fs::is_directory(root / tree)) continue;
        for (const auto& e : fs::recursive_directory_iterator(root / tree))
            if (e.is_regular_file() && e.path().extension() == ".csmp")
                decks.insert(fs::weakly_canonical(e.path()));
    }
    std::vector<fs::path> todo(decks.begin(), decks.end());
    while (!todo.empty()) {
        const fs::path deck = todo.back();
        todo.pop_back();
        for (const auto& card : read_cards(deck)) {
            const fs::path inc = included_file(deck, card);
            if (!inc.empty() && fs::is_regular_file(inc) && decks.insert(inc).second)
                todo.push_back(inc);
        }
    }
    return {decks.begin(), decks.end()};
}

std::string source_relative(const fs::path& p) {
    return fs::relative(p, source_root()).generic_string();
}

TEST(CardWidth, CountsColumnsAsTheCardReaderDoes) {
    EXPECT_EQ(card_width(""), 0u);
    EXPECT_EQ(card_width(std::string(72, 'X')), 72u);
    EXPECT_EQ(card_width(std::string(73, 'X')), 73u);
    EXPECT_EQ(card_width("X\r"), 1u);        // CRLF: the CR is no column
    EXPECT_EQ(card_width("\tX"), 9u);        // tab from column 1 to column 9
    EXPECT_EQ(card_width("1234567\tX"), 9u); // tab in column 8 to column 9
    EXPECT_EQ(card_width("12345678\tX"), 17u);
}

TEST(CardWidth, FindsTheShippedDecksAndWhatTheyInclude) {
    const auto decks = shipped_decks();
    std::set<std::string> names;
    for (const auto& d : decks)
        names.insert(source_relative(d));
    // One deck of each tree that has decks, and the listing the F/A-18 figure decks INCLUDE:
    // if the search broke, the width test below would pass on nothing.
    EXPECT_TRUE(names.count("models/fa18/fa18.csmp"));
    EXPECT_TRUE(names.count("examples/fa18/fig4_01.csmp"));
    EXPECT_TRUE(names.count("examples/tutorial/05_macro_filter.csmp"));
    EXPECT_GE(decks.size(), 20u) << "models/ and examples/ shipped 22 decks when this was written";
    const fs::path fig = source_root() / "examples" / "fa18" / "fig4_01.csmp";
    bool includes_listing = false;
    for (const auto& card : read_cards(fig))
        includes_listing =
            includes_listing || included_file(fig, card) == source_root() / "models/fa18/fa18.csmp";
    EXPECT_TRUE(includes_listing) << "fig4_01.csmp's INCLUDE card was not recognised";
}

TEST(CardWidth, EveryCardOfEveryShippedDeckFitsTheStatementField) {
    int cards = 0;
    for (const auto& deck : shipped_decks()) {
        const auto lines = read_cards(deck);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            ++cards;
            const std::size_t w = card_width(lines[i]);
            EXPECT_LE(w, kStatementColumns)
                << source_relative(deck) << ":" << i + 1 << ": " << w
                << " columns; columns 73-80 are the sequence field and are dropped: " << lines[i];
        }
    }
    EXPECT_GT(cards, 1000) << "models/fa18/fa18.csmp alone has 1118 cards";
}

} // namespace
