#include "cards/card_reader.hpp"

#include <algorithm>
#include <cctype>

namespace csmp::cards {

namespace {

std::string expand_tabs(std::string_view line) {
    std::string out;
    for (char c : line) {
        if (c == '\t') {
            do
                out += ' ';
            while (out.size() % 8 != 0);
        } else if (c != '\r') {
            out += c;
        }
    }
    return out;
}

bool is_blank(std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c); });
}

std::string upper_trimmed(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
        ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
        --e;
    std::string out(s.substr(b, e - b));
    for (auto& c : out)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

// Position of the `...` continuation mark at the end of the card text, or npos.
std::size_t continuation_mark(const std::string& text) {
    std::size_t e = text.size();
    while (e > 0 && std::isspace(static_cast<unsigned char>(text[e - 1])))
        --e;
    if (e >= 3 && text.compare(e - 3, 3, "...") == 0) return e - 3;
    return std::string::npos;
}

// A sequence field normally holds an identifier or digits; operators there suggest a
// statement that ran past column 72 and would be silently cut.
bool looks_like_statement_text(std::string_view field) {
    return field.find_first_of("=+*/(),") != std::string_view::npos;
}

// Strips a leading numeric label ("10 CONTINUE"); returns the label or -1.
int take_label(std::string& text, int& col) {
    std::size_t i = 0;
    while (i < text.size() && text[i] == ' ')
        ++i;
    std::size_t d = i;
    while (d < text.size() && std::isdigit(static_cast<unsigned char>(text[d])))
        ++d;
    if (d == i || d - i > 5 || d >= text.size() || text[d] != ' ') return -1;
    std::size_t rest = d;
    while (rest < text.size() && text[rest] == ' ')
        ++rest;
    if (rest >= text.size()) return -1;
    int label = std::stoi(text.substr(i, d - i));
    col += static_cast<int>(rest);
    text.erase(0, rest);
    return label;
}

// The first byte of a card that a card punch could not make: a control character or a byte
// outside ASCII (half of a UTF-8 sequence). Its 0-based column, or npos.
std::size_t first_foreign_byte(std::string_view card) {
    for (std::size_t i = 0; i < card.size(); ++i) {
        const auto c = static_cast<unsigned char>(card[i]);
        if (c < 0x20 || c >= 0x7F) return i;
    }
    return std::string_view::npos;
}

// "byte \xC3": how a diagnostic names a foreign byte.
std::string byte_name(unsigned char c) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    return std::string("byte \\x") + kHex[c >> 4] + kHex[c & 15];
}

} // namespace

diag::SourceLoc Statement::loc(std::size_t offset) const {
    if (pieces.empty()) return {};
    auto it = std::upper_bound(pieces.begin(), pieces.end(), offset,
                               [](std::size_t off, const Piece& p) { return off < p.offset; });
    const Piece& p = *(it == pieces.begin() ? it : it - 1);
    return {p.line, p.col + static_cast<int>(offset - p.offset)};
}

const std::string& Deck::card(int line) const {
    static const std::string none;
    if (line < 1 || static_cast<std::size_t>(line) > lines.size()) return none;
    return lines[static_cast<std::size_t>(line) - 1];
}

void Deck::report(diag::Sink& sink, diag::Severity sev, const Statement& s, std::size_t offset,
                  std::string message) const {
    auto loc = s.loc(offset);
    sink.report(sev, loc, std::move(message), card(loc.line));
}

Deck read_cards(std::string_view source, std::string file, diag::Sink& sink) {
    Deck deck;
    deck.file = std::move(file);

    // Split into physical cards.
    std::vector<std::string> raw;
    std::size_t start = 0;
    while (start <= source.size()) {
        auto nl = source.find('\n', start);
        if (nl == std::string_view::npos) {
            if (start < source.size()) raw.push_back(expand_tabs(source.substr(start)));
            break;
        }
        raw.push_back(expand_tabs(source.substr(start, nl - start)));
        start = nl + 1;
    }

    bool in_fortran = false;
    Statement* open = nullptr; // statement awaiting a continuation card
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const int line = static_cast<int>(i) + 1;
        std::string text =
            raw[i].substr(0, std::min<std::size_t>(raw[i].size(), kStatementColumns));
        deck.lines.push_back(text);
        const bool comment = !text.empty() && text[0] == '*';
        // Input is bytes: a foreign byte in a comment or the sequence field is harmless (a
        // warning); in a statement it is an error and the card is left out, so no later stage
        // sees it.
        if (auto at = first_foreign_byte(raw[i]); at != std::string_view::npos) {
            const bool ignored =
                comment || at >= kStatementColumns || (!in_fortran && !open && is_blank(text));
            const std::string what =
                byte_name(static_cast<unsigned char>(raw[i][at])) +
                " is not a character of a CSMP card (cards are ASCII: letters, digits, blanks "
                "and + - * / ( ) = , . ' $)";
            const diag::SourceLoc where{line, static_cast<int>(at) + 1};
            if (ignored) {
                sink.warning(where, what + "; it stands in a comment or past column 72", text);
            } else {
                sink.error(where, what, text);
                continue;
            }
        }
        if (raw[i].size() > kStatementColumns && !comment) {

            std::string_view field(raw[i]);
            field.remove_prefix(kStatementColumns);
            if (looks_like_statement_text(field) || raw[i].size() > kCardColumns) {
                sink.warning({line, kStatementColumns + 1},
                             "text after column 72 is ignored (columns 73-80 are the card "
                             "sequence field)",
                             text);
            }
        }

        if (in_fortran) {
            if (upper_trimmed(text) == "ENDJOB") {
                in_fortran = false;
                Statement s;
                s.text = text;
                s.pieces.push_back({0, line, 1});
                deck.statements.push_back(std::move(s));
            } else {
                deck.fortran.push_back({line, text});
            }
            continue;
        }
        if (!open && (text.empty() || text[0] == '*' || is_blank(text))) continue;
        if (open && (is_blank(text) || text[0] == '*')) continue; // between continuations

        int col = 1;
        int label = -1;
        if (!open) label = take_label(text, col);
        auto mark = continuation_mark(text);
        std::string body = mark == std::string::npos ? text : text.substr(0, mark);

        if (open) {
            open->pieces.push_back({open->text.size(), line, col});
            open->text += body;
        } else {
            Statement s;
            s.label = label;
            s.pieces.push_back({0, line, col});
            s.text = body;
            deck.statements.push_back(std::move(s));
            open = &deck.statements.back();
        }
        if (mark == std::string::npos) {
            if (upper_trimmed(open->text) == "STOP") in_fortran = true;
            open = nullptr;
        }
    }
    if (open) {
        sink.error(open->loc(open->text.size()),
                   "the last card ends with '...' but no card follows",
                   deck.card(open->pieces.back().line));
    }
    return deck;
}

} // namespace csmp::cards
