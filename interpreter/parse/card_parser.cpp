#include "parse/card_parser.hpp"

#include "diag/suggest.hpp"
#include "parse/grammar.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace csmp::parse {

namespace {

using ast::CardKind;

// How the rest of a keyword card is read.
enum class Body { None, Data, Settings, Finish, Names, Table, Text, Word, Header, ProcedureHeader };

struct Keyword {
    const char* name;  // canonical spelling
    const char* alias; // a second accepted spelling (or nullptr)
    CardKind kind;
    Body body;
};

// The keyword table (decisions.md D10: full words and their 6-character forms).
// Cards not listed here and not of the form `NAME = ...` are errors.
constexpr std::array kKeywords = {
    Keyword{"INITIAL", "INITIA", CardKind::Initial, Body::None},
    Keyword{"DYNAMIC", "DYNAMI", CardKind::Dynamic, Body::None},
    Keyword{"TERMINAL", "TERMIN", CardKind::Terminal, Body::None},
    Keyword{"NOSORT", nullptr, CardKind::Nosort, Body::None},
    Keyword{"SORT", nullptr, CardKind::Sort, Body::None},
    Keyword{"END", nullptr, CardKind::End, Body::None},
    // CONTINUE in END's place (after the first END): the run goes on from the last one's final
    // state (sema/builder_data.cpp). Inside TERMINAL and procedural code it is FORTRAN's.
    Keyword{"CONTINUE", "CONTIN", CardKind::End, Body::None},
    Keyword{"STOP", nullptr, CardKind::Stop, Body::None},
    Keyword{"ENDJOB", nullptr, CardKind::Endjob, Body::None},
    Keyword{"PARAMETER", "PARAM", CardKind::Parameter, Body::Data},
    Keyword{"CONSTANT", "CONST", CardKind::Constant, Body::Data},
    Keyword{"INCON", nullptr, CardKind::Incon, Body::Data},
    Keyword{"FUNCTION", "FUNCTI", CardKind::Function, Body::Table},
    Keyword{"TIMER", nullptr, CardKind::Timer, Body::Settings},
    Keyword{"METHOD", nullptr, CardKind::Method, Body::Word},
    Keyword{"PRINT", nullptr, CardKind::Print, Body::Names},
    Keyword{"TITLE", nullptr, CardKind::Title, Body::Text},
    Keyword{"FINISH", nullptr, CardKind::Finish, Body::Finish},
    Keyword{"RELERR", nullptr, CardKind::Relerr, Body::Settings},
    Keyword{"MACRO", nullptr, CardKind::Macro, Body::Header},
    Keyword{"PROCEDURE", "PROCED", CardKind::Procedure, Body::ProcedureHeader},
    Keyword{"PROCEDURAL", nullptr, CardKind::Procedure, Body::ProcedureHeader},
    Keyword{"ENDPRO", "ENDPROCEDURE", CardKind::Endpro, Body::None},
    Keyword{"ENDMAC", nullptr, CardKind::Endmac, Body::None},
    Keyword{"ABSERR", nullptr, CardKind::Abserr, Body::Settings},
    Keyword{"STORAGE", "STORAG", CardKind::Storage, Body::Names},
    Keyword{"TABLE", nullptr, CardKind::Table, Body::Data},
    Keyword{"FIXED", nullptr, CardKind::Fixed, Body::Names},
    // Declarations read with STORAGE (sema/builder_arrays.cpp): FORTRAN subprograms that keep
    // storage per call, and COMMON in the model (refused there with what to do instead).
    Keyword{"MEMORY", nullptr, CardKind::Storage, Body::Names},
    Keyword{"HISTORY", "HISTOR", CardKind::Storage, Body::Names},
    Keyword{"COMMON", nullptr, CardKind::Storage, Body::Text},
    // Output requests (csmp-language.md §5.1), read in sema/output_cards.cpp.
    Keyword{"PRTPLT", "PRTPLOT", CardKind::OutputRequest, Body::Text},
    Keyword{"PREPAR", "PREPARE", CardKind::OutputRequest, Body::Text},
    Keyword{"OUTPUT", nullptr, CardKind::OutputRequest, Body::Text},
    Keyword{"PAGE", nullptr, CardKind::OutputRequest, Body::Text},
    Keyword{"LABEL", nullptr, CardKind::OutputRequest, Body::Text},
    Keyword{"RANGE", nullptr, CardKind::OutputRequest, Body::Text},
    Keyword{"RESET", nullptr, CardKind::OutputRequest, Body::Text},

};

// Translator controls of CSMP csmp has no use for, each with what to write instead, so the
// message says what is missing and what serves.
struct Unsupported {
    const char* word;
    const char* instead;
};
constexpr std::array kNotYetSupported = {
    Unsupported{"DECK", "csmp translates and runs the deck in one step: leave the card out"},
    Unsupported{"OVERLAY", "csmp has no overlay limits: leave the card out, or split a model "
                           "across files with INCLUDE"},
};

std::string upper(std::string_view s) {
    std::string out(s);
    for (auto& c : out)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

std::size_t skip_blanks(const std::string& t, std::size_t i) {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i])))
        ++i;
    return i;
}

// CALL, IF (...), GO TO, DO n, WRITE(...), FORMAT(...), CONTINUE, RETURN: not a CSMP card.
bool is_fortran_statement(const std::string& t) {
    const std::size_t b = skip_blanks(t, 0);
    std::size_t e = b;
    while (e < t.size() && std::isalpha(static_cast<unsigned char>(t[e])))
        ++e;
    const std::string w = upper(std::string_view(t).substr(b, e - b));
    const std::size_t after = skip_blanks(t, e);
    const char next = after < t.size() ? t[after] : '\0';
    if (next == '=') return false;
    if (w == "CALL" || w == "GO" || w == "GOTO") return true;
    if (w == "CONTINUE" || w == "RETURN") return next == '\0';
    if (w == "WRITE" || w == "FORMAT") return next == '(';
    if (w == "IF" && next == '(') { // IF (cond) ... but not an assignment IF(3) = ...
        int depth = 0;
        for (std::size_t i = after; i < t.size(); ++i) {
            if (t[i] == '(') ++depth;
            if (t[i] == ')' && --depth == 0) {
                const std::size_t k = skip_blanks(t, i + 1);
                return k < t.size() && t[k] != '=';
            }
        }
    }

    if (w.rfind("DO", 0) == 0 && w.size() == 2)
        return std::isdigit(static_cast<unsigned char>(next));
    return false;
}

// `NAME = ...` or `NAME(...) = ...`: an assignment, not a keyword card.
bool is_assignment(const std::string& t) {
    std::size_t i = skip_blanks(t, 0);
    while (i < t.size() && (std::isalnum(static_cast<unsigned char>(t[i])) || t[i] == '_'))
        ++i;
    i = skip_blanks(t, i);
    if (i < t.size() && t[i] == '(') {
        int depth = 0;
        for (; i < t.size(); ++i) {
            if (t[i] == '(') ++depth;
            if (t[i] == ')' && --depth == 0) break;
        }
        i = skip_blanks(t, i + 1);
    }
    return i < t.size() && t[i] == '=';
}

std::string first_word(const std::string& t) {

    std::size_t b = skip_blanks(t, 0), e = b;
    while (e < t.size() && std::isalnum(static_cast<unsigned char>(t[e])))
        ++e;
    return upper(std::string_view(t).substr(b, e - b));
}

const Keyword* find_keyword(const std::string& word) {
    for (const auto& k : kKeywords) {
        if (word == k.name || (k.alias && word == k.alias)) return &k;
    }
    return nullptr;
}

std::optional<std::string> closest_keyword(const std::string& word) {
    std::vector<std::string_view> names;
    for (const auto& k : kKeywords)
        names.emplace_back(k.name);
    return diag::closest(word, names);
}

class CardParser {
  public:
    CardParser(const cards::Deck& deck, diag::Sink& sink) : deck_(deck), sink_(sink) {}

    std::optional<ast::Card> parse(std::size_t index) {
        const auto& st = deck_.statements[index];
        const std::string& t = st.text;
        if (auto deep = too_deep(t)) {
            report(st, *deep,
                   "parentheses or signs nested more than " + std::to_string(kMaxNesting) +
                       " deep");
            return std::nullopt;
        }
        std::size_t w0 = skip_blanks(t, 0);
        std::size_t w1 = w0;
        auto name_char = [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$';
        };
        while (w1 < t.size() && name_char(t[w1]))
            ++w1;
        std::string word = upper(std::string_view(t).substr(w0, w1 - w0));
        std::size_t after = skip_blanks(t, w1);
        bool assignment_like =
            after < t.size() && (t[after] == '=' || t[after] == ',' || t[after] == '(');

        ast::Card card;
        card.statement = index;
        // IF, GO TO, DO, CALL, WRITE, FORMAT among the sorted statements.
        if (is_fortran_statement(t) && word != "CONTINUE" &&
            std::none_of(kNotYetSupported.begin(), kNotYetSupported.end(),
                         [&](const Unsupported& u) { return word == u.word; })) {
            const std::string what = word == "GO"
                                         ? std::string("GO TO")
                                         : word.substr(0, word.find_first_of("0123456789"));
            report(st, w0,
                   what + " is a FORTRAN statement: it belongs in procedural code, between NOSORT "
                          "and SORT, in a PROCEDURE ... ENDPRO block, in TERMINAL, or in a "
                          "FUNCTION or SUBROUTINE after STOP");
            return std::nullopt;
        }
        if (!assignment_like) {
            if (const Keyword* k = find_keyword(word)) {
                card.kind = k->kind;
                card.keyword = k->name;
                if (!parse_body(*k, st, after, card)) return std::nullopt;
                return card;
            }
            report(st, w0, unknown_statement_message(word));
            return std::nullopt;
        }
        ast::Assignment a;
        if (!run(assignment(), st, w0, a, "assignment")) return std::nullopt;
        card.kind = CardKind::Assignment;
        card.body = std::move(a);
        return card;
    }

  private:
    // The grammar is recursive; bounding the nesting keeps the parser's stack small.
    static constexpr int kMaxNesting = 100;
    // Parentheses and runs of unary signs (`--1.0`) are what the grammar recurses on.
    static std::optional<std::size_t> too_deep(const std::string& t) {
        int depth = 0, signs = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (t[i] == '(' && ++depth > kMaxNesting) return i;
            if (t[i] == ')') --depth;
            if (t[i] == '+' || t[i] == '-') {
                if (++signs > kMaxNesting) return i;
            } else if (t[i] != ' ') {
                signs = 0;
            }
        }
        return std::nullopt;
    }

    std::string unknown_statement_message(const std::string& word) const {

        if (word.empty()) return "this card is not a CSMP statement";
        for (const auto& k : kNotYetSupported) {
            if (word == k.word)
                return "'" + word + "' statements are not supported by this version of csmp; " +
                       k.instead;
        }
        std::string m = "'" + word + "' is not a CSMP statement (LABEL INCORRECTLY WRITTEN)";
        if (auto hint = closest_keyword(word)) m += "; did you mean " + *hint + "?";
        return m;
    }

    bool parse_body(const Keyword& k, const cards::Statement& st, std::size_t after,
                    ast::Card& card) {
        const std::string& t = st.text;
        const bool empty = after >= t.size();
        switch (k.body) {
        case Body::None:
            if (!empty) return report(st, after, std::string("nothing may follow ") + k.name);
            return true;
        case Body::Text: card.body = t.substr(std::min(after, t.size())); return true;
        case Body::ProcedureHeader: // PROCEDURE outputs = NAME(inputs), or a bare PROCEDURAL
            if (empty) {
                card.kind = CardKind::Procedural;
                return true;
            }
            [[fallthrough]];
        case Body::Header: { // MACRO outputs = NAME(inputs)
            if (empty)
                return report(st, after,
                              std::string("expected OUTPUTS=NAME(INPUTS) after ") + k.name);
            ast::Assignment a;
            if (!run(assignment(), st, after, a, "macro header")) return false;
            card.body = std::move(a);
            return true;
        }
        case Body::Word: {
            if (empty) return report(st, after, std::string("expected a name after ") + k.name);
            ast::Name n;
            if (!run(lone_name(), st, after, n, "name")) return false;
            card.body = n;
            return true;
        }
        case Body::Data:
            if (!numeric_values(st, after, k)) return false;
            return body_of(data_list(), st, after, card, k);
        case Body::Settings:
            if (auto bound = bare_bound(k, t, after)) { // RELERR 1.0E-6[, X=...]
                std::vector<ast::Setting> list{bound->first};
                if (bound->second < t.size()) {
                    std::vector<ast::Setting> named;
                    if (!run(setting_list(), st, bound->second, named, setting_list().name))
                        return false;
                    list.insert(list.end(), named.begin(), named.end());
                }
                card.body = std::move(list);
                return true;
            }
            return body_of(setting_list(), st, after, card, k);
        case Body::Finish: return body_of(finish_list(), st, after, card, k);
        case Body::Names: return body_of(name_list(), st, after, card, k);
        case Body::Table: {
            // Parentheses around x,y pairs are optional in CSMP; blank them (keeping columns).
            cards::Statement plain = st;
            for (std::size_t i = after; i < plain.text.size(); ++i) {
                if (plain.text[i] == '(' || plain.text[i] == ')') plain.text[i] = ' ';
            }
            if (empty)
                return report(st, after, std::string("expected NAME=x1,y1,... after ") + k.name);
            ast::FunctionTable tab;
            if (!run(function_table(), plain, after, tab, "function table")) return false;
            card.body = std::move(tab);
            return true;
        }
        }
        return false;
    }

    // A data card's values are numbers: `PARAMETER K=ABC` names K in its message. False
    // (reported) at the first item whose value starts with a letter.
    bool numeric_values(const cards::Statement& st, std::size_t after, const Keyword& k) {
        const std::string& t = st.text;
        int depth = 0;
        std::size_t item = after;
        for (std::size_t i = after; i <= t.size(); ++i) {
            const char c = i < t.size() ? t[i] : ',';
            if (c == '(') ++depth;
            if (c == ')') --depth;
            if (c != ',' || depth != 0) continue;
            const std::string piece = t.substr(item, i - item);
            const auto eq = piece.find('=');
            if (eq != std::string::npos) {
                const std::size_t v = skip_blanks(piece, eq + 1);
                if (v < piece.size() && std::isalpha(static_cast<unsigned char>(piece[v]))) {
                    std::string name = piece.substr(0, eq);
                    name.erase(0, name.find_first_not_of(" \t"));
                    name.erase(name.find_last_not_of(" \t") + 1);
                    std::string value = piece.substr(v);
                    value.erase(value.find_last_not_of(" \t") + 1);
                    return report(st, item + v,
                                  std::string(k.name) + ": the value of " + upper(name) +
                                      " must be a number, not '" + value + "'");
                }
            }
            item = i + 1;
        }
        return true;
    }

    // `RELERR value` / `ABSERR value` with no name (csmp's extension, docs/language.md §5.3),
    // alone or before named bounds: a setting with an empty name, the bound of every integrator
    // state no name bounds; with the offset where the named ones start (or the card's end).
    static std::optional<std::pair<ast::Setting, std::size_t>>
    bare_bound(const Keyword& k, const std::string& t, std::size_t after) {
        if (k.kind != CardKind::Relerr && k.kind != CardKind::Abserr) return std::nullopt;
        const std::size_t b = skip_blanks(t, after);
        std::size_t comma = t.find(',', b);
        std::size_t e = comma == std::string::npos ? t.size() : comma;
        while (e > b && std::isspace(static_cast<unsigned char>(t[e - 1])))
            --e;
        if (b >= e) return std::nullopt;
        std::string u = upper(std::string_view(t).substr(b, e - b));
        const char c0 = u[0];
        if (!std::isdigit(static_cast<unsigned char>(c0)) && c0 != '.' && c0 != '+' && c0 != '-')
            return std::nullopt;
        for (auto& c : u)
            if (c == 'D') c = 'E';
        char* end = nullptr;
        const double v = std::strtod(u.c_str(), &end);
        if (end != u.c_str() + u.size() || !std::isfinite(v)) return std::nullopt;
        ast::Setting s;
        s.offset = b;
        s.name.offset = b;
        s.value = v;
        return std::make_pair(s, comma == std::string::npos ? t.size() : comma + 1);
    }

    template <typename Rule>
    bool body_of(const Rule& rule, const cards::Statement& st, std::size_t after, ast::Card& card,
                 const Keyword& k) {
        if (after >= st.text.size()) {
            return report(st, after, std::string("expected ") + rule.name + " after " + k.name);
        }
        typename Rule::attribute_type attr;
        if (!run(rule, st, after, attr, rule.name)) return false;
        card.body = std::move(attr);
        return true;
    }

    bool report(const cards::Statement& st, std::size_t offset, std::string message) {
        deck_.report(sink_, diag::Severity::Error, st, offset, std::move(message));
        return false;
    }

  public:
    // Runs an X3 rule over st.text[from..]; true when it consumed the whole statement.
    template <typename Rule, typename Attr>
    bool run(const Rule& rule, const cards::Statement& st, std::size_t from, Attr& attr,
             const std::string& what) {
        SourceBegin src{st.text.cbegin()};
        iterator_type first = st.text.cbegin() + static_cast<std::ptrdiff_t>(from);
        iterator_type last = st.text.cend();
        try {
            bool ok = x3::phrase_parse(first, last, x3::with<source_begin_tag>(std::ref(src))[rule],
                                       x3::ascii::space, attr);
            first = st.text.cbegin() +
                    static_cast<std::ptrdiff_t>(
                        skip_blanks(st.text, static_cast<std::size_t>(first - st.text.cbegin())));
            if (ok && first == last) return true;
            auto at = static_cast<std::size_t>(first - st.text.cbegin());
            if (auto range = out_of_range(st.text, at)) return report(st, at, *range);
            if (!ok) return report(st, from, "could not read this card as " + article(what));
            // A number that stops short ("1.0E", "1.2.3") leaves its tail behind.
            const auto digitish = [](char c) {
                return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
            };
            if (at > 0 && digitish(st.text[at - 1]) &&
                (std::isalpha(static_cast<unsigned char>(*first)) || *first == '.')) {
                std::size_t start = at;
                while (start > 0 && digitish(st.text[start - 1]))
                    --start;
                return report(st, start, "malformed number (NUMBER INCORRECTLY WRITTEN)");
            }
            return report(st, at, "unexpected '" + std::string(1, *first) + "' in " + what);

        } catch (const x3::expectation_failure<iterator_type>& e) {
            auto at = skip_blanks(st.text, static_cast<std::size_t>(e.where() - st.text.cbegin()));
            if (auto range = out_of_range(st.text, at)) return report(st, at, *range);
            std::string found =
                at < st.text.size() ? "'" + std::string(1, st.text[at]) + "'" : "end of card";
            return report(st, at, "expected " + e.which() + ", found " + found);
        }
    }

  private:
    // The grammar's number parser refuses a number too large for a double (1.0E400): when one
    // starts at `at`, the message that says so.
    static std::optional<std::string> out_of_range(const std::string& text, std::size_t at) {
        std::size_t e = at;
        const auto digits = [&] {
            while (e < text.size() && std::isdigit(static_cast<unsigned char>(text[e])))
                ++e;
        };
        digits();
        if (e < text.size() && text[e] == '.') ++e, digits();
        if (e == at || e >= text.size() || std::string("EeDd").find(text[e]) == std::string::npos)
            return std::nullopt;
        ++e;
        if (e < text.size() && (text[e] == '+' || text[e] == '-')) ++e;
        const std::size_t exponent = e;
        digits();
        if (e == exponent) return std::nullopt;
        std::string literal = text.substr(at, e - at);
        std::string c_form = literal;
        for (auto& ch : c_form)
            if (ch == 'D' || ch == 'd') ch = 'E';
        errno = 0;
        const double v = std::strtod(c_form.c_str(), nullptr);
        if (!std::isinf(v) && errno != ERANGE) return std::nullopt;
        if (v != 0 && !std::isinf(v)) return std::nullopt; // denormal: representable, accepted
        return "number out of range: " + literal +
               (v == 0 ? " is below the smallest REAL (about 4.9E-324)"
                       : " is beyond the largest REAL (about 1.8E308)");
    }

    static std::string article(const std::string& what) {
        if (what.empty()) return what;
        return (std::string("aeiou").find(what[0]) != std::string::npos ? "an " : "a ") + what;
    }

    const cards::Deck& deck_;
    diag::Sink& sink_;
};

// A control or data card (TIMER, METHOD, PRINT, PARAMETER, a segment card, ...) among the
// statements of a PROCEDURE: its keyword, or nullptr for a FORTRAN statement. Not an
// assignment to a name spelled as a keyword (`PRINT = 1.0`, `TITLE(2) = X`), and not END,
// STOP or COMMON, which are FORTRAN statements too (the FORTRAN reader says what they do).
const Keyword* control_card_in_procedure(const std::string& t) {
    const std::string word = first_word(t);
    const std::size_t next = skip_blanks(t, skip_blanks(t, 0) + word.size());
    if (next < t.size() && (t[next] == '=' || t[next] == ',' || t[next] == '(')) return nullptr;
    // (CONTINUE there is FORTRAN's statement, not the control card.)
    if (word == "END" || word == "STOP" || word == "COMMON" || word == "CONTINUE") return nullptr;
    const Keyword* k = find_keyword(word);
    if (!k || k->kind == CardKind::Endpro || k->kind == CardKind::Endmac) return nullptr;
    return k;
}

// "line 12", or "plant.csmp line 12" when the card is in another file than `from`.
std::string line_text(const diag::Sink& sink, const cards::Statement& st,
                      const diag::Sink::Origin& from) {
    const int line = st.pieces.empty() ? 0 : st.pieces.front().line;
    const auto o = sink.origin(line);
    return (o.file == from.file ? "" : o.file + " ") + "line " + std::to_string(o.line);
}

// The error for control card `k` at statement `at`, inside the procedural block opened by
// statement `open`: where the block begins and where it ends (its ENDPRO, or the ENDMAC of
// a MACRO's bare PROCEDURAL card; the first of them after `at`, as parse_cards ends the
// block), or that nothing ends it.
void report_control_card_in_procedure(const cards::Deck& deck, diag::Sink& sink, std::size_t at,
                                      std::size_t open, bool bare, const Keyword& k) {
    const auto& st = deck.statements[at];
    const auto here = sink.origin(st.pieces.empty() ? 0 : st.pieces.front().line);
    const std::string block =
        first_word(deck.statements[open].text) == "PROCEDURAL" ? "PROCEDURAL block" : "PROCEDURE";
    // Outside the block; a MACRO's bare PROCEDURAL block ends the MACRO too, so outside that.
    const std::string outside =
        bare ? "outside the MACRO" : "before the " + block + " or after its end";
    std::string m = std::string(k.name) + " cannot stand inside a " + block +
                    ": a control or data card belongs " + outside + "; this " + block +
                    " begins at " + line_text(sink, deck.statements[open], here);
    std::size_t end = at + 1;
    for (; end < deck.statements.size(); ++end) {
        const std::string w = first_word(deck.statements[end].text);
        if (w == "ENDPRO" || w == "ENDPROCEDURE" || w == "ENDMAC") break;
    }
    if (end < deck.statements.size()) {
        m += " and ends at " + first_word(deck.statements[end].text) + " on " +
             line_text(sink, deck.statements[end], here);
    } else {
        m += bare ? " and has no ENDMAC" : " and has no ENDPRO";
    }
    deck.report(sink, diag::Severity::Error, st, skip_blanks(st.text, 0), std::move(m));
}

} // namespace

std::vector<ast::Card> parse_cards(const cards::Deck& deck, diag::Sink& sink) {
    std::vector<ast::Card> out;
    CardParser parser(deck, sink);
    // Between PROCEDURE and ENDPRO, and after a bare PROCEDURAL card up to ENDMAC, cards are
    // procedural FORTRAN: the model builder reads them with the FORTRAN reader.
    // A NOSORT section is procedural up to SORT, a segment card or END.
    bool procedural = false, nosort = false, terminal = false, terminal_procedural = false;
    std::size_t procedure_at = 0; // the PROCEDURE (or PROCEDURAL) card of the open block
    bool bare_procedural = false; // it is a MACRO's bare PROCEDURAL card (ends at ENDMAC)
    for (std::size_t i = 0; i < deck.statements.size(); ++i) {
        if (nosort) {
            const std::string word = first_word(deck.statements[i].text);
            const std::string& t = deck.statements[i].text;
            const std::size_t b = skip_blanks(t, 0);
            const bool alone = skip_blanks(t, b + word.size()) >= t.size(); // the word alone
            const std::size_t next = skip_blanks(t, b + word.size());
            const bool assignment_like =
                next < t.size() && (t[next] == '=' || t[next] == ',' || t[next] == '(');
            const Keyword* k = find_keyword(word);
            if (alone && (word == "SORT" || word == "END" || word == "STOP" || word == "INITIAL" ||
                          word == "DYNAMIC" || word == "TERMINAL" || word == "NOSORT")) {
                nosort = false; // parsed below as the card it is
            } else if (k && k->body != Body::None && !assignment_like && !alone) {
                // A data or control card (TIMER, PRINT, PARAMETER, ...) among the NOSORT
                // statements is that card; the NOSORT section goes on after it.
                if (auto card = parser.parse(i)) out.push_back(std::move(*card));
                continue;
            } else {

                ast::Card card;
                card.statement = i;
                card.kind = CardKind::Fortran;
                out.push_back(std::move(card));
                continue;
            }
        }
        if (procedural) {
            std::string word = first_word(deck.statements[i].text);
            ast::Card card;
            card.statement = i;
            if (word == "ENDPRO" || word == "ENDPROCEDURE") {
                card.kind = CardKind::Endpro;
                procedural = false;
            } else if (word == "ENDMAC") {
                card.kind = CardKind::Endmac;
                procedural = false;
            } else if (const Keyword* k = control_card_in_procedure(deck.statements[i].text)) {
                // Reported here, where the deck says where the block ends; the card is left
                // out (the FORTRAN reader would call it an unknown statement).
                report_control_card_in_procedure(deck, sink, i, procedure_at, bare_procedural, *k);
                continue;
            } else {
                card.kind = CardKind::Fortran;
            }
            out.push_back(std::move(card));
            continue;
        }
        // In TERMINAL (written order), FORTRAN statements may stand among the structure
        // statements: each run of them becomes procedural code.
        if (terminal && (is_fortran_statement(deck.statements[i].text) ||
                         (terminal_procedural && is_assignment(deck.statements[i].text)))) {

            ast::Card card;
            card.statement = i;
            card.kind = CardKind::Fortran;
            out.push_back(std::move(card));
            continue;
        }
        if (auto card = parser.parse(i)) {
            procedural = card->kind == CardKind::Procedure || card->kind == CardKind::Procedural;
            if (procedural) procedure_at = i;
            bare_procedural = card->kind == CardKind::Procedural;
            nosort = card->kind == CardKind::Nosort;
            if (card->kind == CardKind::Terminal) {
                terminal = true;
                // A TERMINAL with FORTRAN statements is read as one run of FORTRAN, so its
                // labels and GO TOs may span its assignments.
                terminal_procedural = false;
                for (std::size_t j = i + 1; j < deck.statements.size(); ++j) {
                    const std::string w = first_word(deck.statements[j].text);
                    if (w == "END" || w == "STOP" || w == "INITIAL" || w == "DYNAMIC") break;
                    if (is_fortran_statement(deck.statements[j].text)) terminal_procedural = true;
                }
            }
            if (card->kind == CardKind::Initial || card->kind == CardKind::Dynamic ||
                card->kind == CardKind::End || card->kind == CardKind::Stop)
                terminal = false;
            out.push_back(std::move(*card));
        }
    }
    return out;
}

bool parse_logical_expression(const cards::Deck& deck, const cards::Statement& st, std::size_t from,
                              std::size_t to, ast::Expr& out, diag::Sink& sink) {
    cards::Statement part = st;
    part.text.resize(std::min(to, st.text.size()));
    CardParser parser(deck, sink);
    return parser.run(logical_expression(), part, from, out, "expression");
}

bool parse_expression(const cards::Deck& deck, const cards::Statement& st, ast::Expr& out,
                      diag::Sink& sink) {
    CardParser parser(deck, sink);
    return parser.run(expression(), st, 0, out, "expression");
}

} // namespace csmp::parse
