#include "cards/rename.hpp"

#include "stdlib/registry.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <string_view>

namespace csmp::cards {

namespace {

// The system variables RENAME may rename (csmp-language.md §3, the RENAME row).
constexpr std::array<std::string_view, 6> kRenamable = {"TIME",   "DELT",  "DELMIN",
                                                        "FINTIM", "PRDEL", "OUTDEL"};
// Names a new name may not take: every system variable (DELMAX and KEEP too).
constexpr std::array<std::string_view, 8> kSystem = {"TIME",  "DELT",   "DELMIN", "FINTIM",
                                                     "PRDEL", "OUTDEL", "DELMAX", "KEEP"};

bool is_letter(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0;
}
bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

std::string upper(std::string_view s) {
    std::string out(s);
    for (auto& c : out)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

// The statement's first word, upper case; "" for an assignment (RENAME = 2 is a variable).
std::string first_word(const std::string& text) {
    std::size_t b = 0;
    while (b < text.size() && std::isspace(static_cast<unsigned char>(text[b])))
        ++b;
    std::size_t e = b;
    while (e < text.size() && is_name_char(text[e]))
        ++e;
    std::size_t k = e;
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k])))
        ++k;
    if (k < text.size() && (text[k] == '=' || text[k] == '(')) return "";
    return upper(std::string_view(text).substr(b, e - b));
}

// Where the names a statement defines end: an assignment's left side (`T = ...`, `A(2) = ...`,
// `X, Y = ...`) ends at its first '=' outside parentheses; a data card (PARAMETER, INCON, ...)
// defines every name it holds; any other statement defines none (0).
std::size_t defined_until(const std::string& text) {
    static const std::array<std::string_view, 14> kData = {
        "PARAMETER", "PARAM",  "CONSTANT", "CONST",  "INCON",    "TABLE",  "FIXED",
        "STORAGE",   "MEMORY", "HISTORY",  "HISTOR", "FUNCTION", "FUNCTN", "AFGEN"};
    std::size_t b = text.find_first_not_of(" \t");
    if (b == std::string::npos) return 0;
    std::size_t e = b;
    while (e < text.size() && is_name_char(text[e]))
        ++e;
    const std::string w = upper(std::string_view(text).substr(b, e - b));
    if (std::find(kData.begin(), kData.end(), w) != kData.end()) return text.size();
    std::size_t k = text.find_first_not_of(" \t", e);
    if (k == std::string::npos || (text[k] != '=' && text[k] != '(' && text[k] != ',')) return 0;
    int depth = 0;
    for (std::size_t i = b; i < text.size(); ++i) {
        if (text[i] == '(') ++depth;
        if (text[i] == ')') --depth;
        if (text[i] == '=' && depth == 0) return i;
    }
    return 0;
}

template <std::size_t N>
bool among(const std::array<std::string_view, N>& a, const std::string& s) {
    return std::find(a.begin(), a.end(), s) != a.end();
}

struct Reader {
    Deck& deck;
    diag::Sink& sink;
    Renames renames;                  // system -> new
    std::map<std::string, int> lines; // system -> the RENAME card's line

    void error(const Statement& st, std::size_t at, const std::string& message) {
        deck.report(sink, diag::Severity::Error, st, at, message);
    }

    // `RENAME old=new, old=new ...`: each pair checked and recorded.
    void read(const Statement& st) {
        const std::string& t = st.text;
        std::size_t i = t.find_first_not_of(" \t");
        i += 6; // the keyword
        bool any = false;
        while (true) {
            i = t.find_first_not_of(" \t", i);
            if (i == std::string::npos) break;
            const std::size_t old_at = i;
            while (i < t.size() && is_name_char(t[i]))
                ++i;
            const std::string old_name = upper(std::string_view(t).substr(old_at, i - old_at));
            i = t.find_first_not_of(" \t", i);
            if (old_name.empty() || i == std::string::npos || t[i] != '=') {
                error(st, old_at,
                      "RENAME takes SYSTEM=NEW pairs separated by commas "
                      "(RENAME TIME=T, DELT=H)");
                return;
            }
            i = t.find_first_not_of(" \t", i + 1);
            const std::size_t new_at = i == std::string::npos ? t.size() : i;
            while (i < t.size() && is_name_char(t[i]))
                ++i;
            const std::string new_name =
                upper(std::string_view(t).substr(new_at, std::min(i, t.size()) - new_at));
            if (new_name.empty() || !is_letter(new_name[0])) {
                error(st, new_at,
                      "RENAME " + old_name +
                          "= needs a name that begins with a "
                          "letter");
                return;
            }
            pair(st, old_at, old_name, new_at, new_name);
            any = true;
            i = i == std::string::npos ? t.size() : t.find_first_not_of(" \t", i);
            if (i == std::string::npos || i >= t.size()) break;
            if (t[i] != ',') {
                error(st, i, "RENAME: expected ',' between the SYSTEM=NEW pairs");
                return;
            }
            ++i;
        }
        if (!any) error(st, t.size(), "RENAME names no SYSTEM=NEW pair (RENAME TIME=T, DELT=H)");
    }

    void pair(const Statement& st, std::size_t old_at, const std::string& old_name,
              std::size_t new_at, const std::string& new_name) {
        if (!among(kRenamable, old_name)) {
            error(st, old_at,
                  "RENAME renames only TIME, DELT, DELMIN, FINTIM, PRDEL and OUTDEL, not '" +
                      old_name + "'");
            return;
        }
        if (renames.count(old_name)) {
            error(st, old_at,
                  old_name + " is already renamed " + renames[old_name] + " (line " +
                      std::to_string(lines[old_name]) + ")");
            return;
        }
        if (new_name == old_name) return; // RENAME TIME=TIME changes nothing
        if (among(kSystem, new_name)) {
            error(st, new_at,
                  "RENAME " + old_name + "=" + new_name + ": " + new_name +
                      " is already a system variable; choose a name the model does not use");
            return;
        }
        for (const auto& [system, taken] : renames) {
            if (taken == new_name) {
                error(st, new_at,
                      "RENAME " + old_name + "=" + new_name + ": " + new_name +
                          " is already the new name of " + system + " (line " +
                          std::to_string(lines[system]) + ")");
                return;
            }
        }
        if (stdlib::find(new_name)) {
            error(st, new_at,
                  "RENAME " + old_name + "=" + new_name + ": " + new_name +
                      " is already the name of a csmp function block");
            return;
        }
        renames[old_name] = new_name;
        lines[old_name] = st.loc(old_at).line;
    }

    // Rewrites the new names of `st` to the system names; a renamed system name is an error.
    // Every piece of the result still maps to the card and column its characters came from.
    void rewrite(Statement& st) {
        std::map<std::string, std::string> back; // new -> system
        for (const auto& [system, name] : renames)
            back[name] = system;
        const std::string& t = st.text;
        std::string out;
        std::vector<Piece> pieces;
        auto mark = [&](std::size_t old_offset) {
            const auto loc = st.loc(old_offset);
            if (!pieces.empty() && pieces.back().offset == out.size()) pieces.pop_back();
            pieces.push_back({out.size(), loc.line, loc.col});
        };
        std::size_t next_piece = 0;
        const std::size_t defines_until = defined_until(t);
        char quote = 0;
        for (std::size_t i = 0; i < t.size();) {
            while (next_piece < st.pieces.size() && st.pieces[next_piece].offset <= i) {
                mark(i);
                ++next_piece;
            }
            const char c = t[i];
            if (quote) {
                if (c == quote) quote = 0;
                out += c;
                ++i;
                continue;
            }
            if (c == '\'' || c == '"') {
                quote = c;
                out += c;
                ++i;
                continue;
            }
            if (std::isdigit(static_cast<unsigned char>(c))) {
                // A number: 1.5E-3 is not the name E: digits, a point, an exponent.
                std::size_t j = i;
                while (j < t.size() &&
                       (std::isdigit(static_cast<unsigned char>(t[j])) || t[j] == '.'))
                    ++j;
                if (j < t.size() && std::strchr("EeDd", t[j]) && t[j] != '\0') {
                    std::size_t k = j + 1;
                    if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
                    if (k < t.size() && std::isdigit(static_cast<unsigned char>(t[k]))) {
                        j = k;
                        while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j])))
                            ++j;
                    }
                }
                out.append(t, i, j - i);
                i = j;
                continue;
            }
            if (!is_letter(c)) {
                out += c;
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j < t.size() && is_name_char(t[j]))
                ++j;
            const std::string word = upper(std::string_view(t).substr(i, j - i));
            auto b = back.find(word);
            if (b != back.end() && i < defines_until) {
                // Left as the deck wrote it, so the sort does not report TIME again.
                error(st, i,
                      word + " is the deck's name for the system variable " + b->second +
                          " (RENAME, line " + std::to_string(lines[b->second]) +
                          "): it cannot be assigned or given a value; RENAME " + b->second +
                          " to a name the deck does not use");
                out.append(t, i, j - i);
            } else if (b != back.end()) {
                mark(i);
                out += b->second;
                if (j < t.size()) mark(j);
            } else {
                if (auto r = renames.find(word); r != renames.end())
                    error(st, i,
                          word + " is renamed " + r->second + " by RENAME (line " +
                              std::to_string(lines[word]) + "): write " + r->second);
                out.append(t, i, j - i);
            }
            // Skip the piece starts inside the word: the word maps from its first column.
            while (next_piece < st.pieces.size() && st.pieces[next_piece].offset < j)
                ++next_piece;
            i = j;
        }
        st.text = std::move(out);
        st.pieces = std::move(pieces);
    }
};

} // namespace

Renames apply_renames(Deck& deck, diag::Sink& sink) {
    Reader r{deck, sink, {}, {}};
    bool after_end = false;
    bool any = false;
    for (const auto& st : deck.statements) {
        const std::string w = first_word(st.text);
        if (w == "END") after_end = true;
        if (w != "RENAME") continue;
        any = true;
        if (after_end) {
            r.error(st, 0, "RENAME renames for the whole deck: it must come before the first END");
            continue;
        }
        r.read(st);
    }
    if (!any) return {};
    std::erase_if(deck.statements,
                  [](const Statement& st) { return first_word(st.text) == "RENAME"; });
    if (r.renames.empty()) return {};
    for (auto& st : deck.statements) {
        const std::string w = first_word(st.text);
        if (w == "TITLE" || w == "LABEL" || w == "FORMAT") continue;
        r.rewrite(st);
    }
    return r.renames;
}

} // namespace csmp::cards
