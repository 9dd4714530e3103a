#include "explain/statement_text.hpp"

#include <cctype>
#include <fmt/format.h>

namespace csmp::explain {

namespace {

// Precedence levels of an operator chain, loosest first (parse/grammar_def.hpp).
enum Level {
    kNone = -1,
    kOr,
    kAnd,
    kRelational,
    kAdditive,
    kMultiplicative,
    kPower,
    kSigned,
    kAtom
};

Level level_of_op(char op) {
    switch (op) {
    case '|': return kOr;
    case '&': return kAnd;
    case '+':
    case '-': return kAdditive;
    case '*':
    case '/': return kMultiplicative;
    case '^': return kPower;
    default: return kRelational; // < l = # > g
    }
}

const char* op_text(char op) {
    switch (op) {
    case '+': return " + ";
    case '-': return " - ";
    case '*': return "*";
    case '/': return "/";
    case '^': return "**";
    case '|': return " .OR. ";
    case '&': return " .AND. ";
    case '<': return ".LT.";
    case 'l': return ".LE.";
    case '=': return ".EQ.";
    case '#': return ".NE.";
    case '>': return ".GT.";
    case 'g': return ".GE.";
    default: return "?";
    }
}

// A REAL constant keeps a decimal point (0.0, 1.0E-06), an INTEGER one has none.
std::string number_text(const ast::Number& n) {
    if (n.is_integer) return fmt::format("{}", static_cast<long long>(n.value));
    std::string s = fmt::format("{}", n.value);
    const auto e = s.find('e');
    if (e != std::string::npos) {
        s[e] = 'E';
        if (s.find('.') == std::string::npos) s.insert(e, ".0");
    } else if (s.find('.') == std::string::npos && s.find_first_of("in") == std::string::npos) {
        s += ".0";
    }
    return s;
}

Level operand_level(const ast::Operand& op);

Level expr_level(const ast::Expr& e) {
    if (e.sign) return kAdditive;
    if (e.rest.empty()) return operand_level(e.first);
    return level_of_op(e.rest.front().op);
}

Level operand_level(const ast::Operand& op) {
    const auto& v = op.get();
    if (boost::get<ast::x3::forward_ast<ast::Signed>>(&v)) return kSigned;
    if (const auto* e = boost::get<ast::x3::forward_ast<ast::Expr>>(&v))
        return expr_level(e->get());
    return kAtom;
}

std::string operand_text(const ast::Operand& op, Level context);

// A chain of one level, in a context of level `context` (kNone at the top and in arguments).
// A chain at the same level as its context or looser was parenthesised in the deck (the
// grammar would have flattened it otherwise) or needs the parentheses; a lone operand is
// transparent.
std::string chain_text(const ast::Expr& e, int context) {
    if (!e.sign && e.rest.empty()) return operand_text(e.first, static_cast<Level>(context));
    const Level here = expr_level(e);
    std::string s = e.sign ? std::string(1, *e.sign) : std::string();
    s += operand_text(e.first, here);
    for (const auto& o : e.rest)
        s += op_text(o.op) + operand_text(o.operand, here);
    return here <= context ? "(" + s + ")" : s;
}

std::string operand_text(const ast::Operand& op, Level context) {
    const auto& v = op.get();
    if (const auto* n = boost::get<ast::Number>(&v)) return number_text(*n);
    if (const auto* n = boost::get<ast::Name>(&v)) return n->id;
    if (const auto* c = boost::get<ast::x3::forward_ast<ast::Call>>(&v)) return call_text(c->get());
    if (const auto* s = boost::get<ast::x3::forward_ast<ast::Signed>>(&v)) {
        const auto& sg = s->get();
        // `-X` takes a power (parse/grammar_def.hpp); as the base of a power it needs (-X).
        const std::string inner = operand_text(sg.operand, kMultiplicative);
        const std::string text = (sg.sign == '~' ? ".NOT. " : std::string(1, sg.sign)) + inner;
        return context >= kPower ? "(" + text + ")" : text;
    }
    return chain_text(boost::get<ast::x3::forward_ast<ast::Expr>>(v).get(), context);
}

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(' ');
    if (a == std::string::npos) return {};
    return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

// The card text without blanks, upper case: to see whether a card still says what runs.
std::string squeezed(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c != ' ') out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

std::string joined(const std::vector<std::string>& names, const char* sep) {
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "" : sep) + n;
    return s;
}

bool looks_generated(const std::string& name) {
    if (name.size() < 3 || name.compare(0, 2, "ZZ") != 0) return false;
    for (std::size_t i = 2; i < name.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
    }
    return true;
}

} // namespace

std::string expr_text(const ast::Expr& e) {
    return chain_text(e, kNone);
}

std::string call_text(const ast::Call& c) {
    std::string s = c.function.id + "(";
    for (std::size_t k = 0; k < c.args.size(); ++k)
        s += (k ? ", " : "") + expr_text(c.args[k]);
    return s + ")";
}

std::string card_text(const sema::Statement& st) {
    return trim(diag::printable(st.card));
}

std::string statement_text(const sema::Statement& st) {
    const std::string card = card_text(st);
    const std::string lhs = joined(st.outputs, ",");
    if (st.procedural) return card;
    // The deck's card, when it is this statement as written (not a copy a MACRO body or an
    // array integrator gave several statements, nor the card a call was hoisted out of).
    if (!st.generated && st.macros.empty() && squeezed(card).rfind(lhs + "=", 0) == 0) return card;
    if (st.generated && st.call) return lhs + " = " + call_text(*st.call);
    if (st.expr) return joined(st.outputs, ", ") + " = " + expr_text(*st.expr);
    return card;
}

std::string where(const pipeline::Translation& t, const diag::SourceLoc& loc) {
    if (loc.line <= 0) return "no card";
    const auto origin = t.sink.origin(loc.line);
    if (origin.file == t.sink.file()) return fmt::format("line {}", origin.line);
    const auto slash = origin.file.find_last_of('/');
    return fmt::format("{}:{}",
                       slash == std::string::npos ? origin.file : origin.file.substr(slash + 1),
                       origin.line);
}

std::string generated_reason(const pipeline::Translation& t, const sema::Statement& st,
                             const std::string& name) {
    if (auto it = t.model.macro_internals.find(name); it != t.model.macro_internals.end())
        return it->second.name + " of MACRO " + it->second.call.name;
    if (name != st.outputs.front()) return {};
    if (st.generated && st.call) return "the " + st.call->function.id + " call";
    if (st.procedural && st.procedural->name == "NOSORT") return "the NOSORT section";
    if (st.procedural && st.outputs.size() == 1 && looks_generated(name))
        return "the procedural block " + st.procedural->name;
    return {};
}

std::string macro_origin(const pipeline::Translation& t, const sema::Statement& st) {
    std::string s;
    for (auto it = st.macros.rbegin(); it != st.macros.rend(); ++it)
        s += (s.empty() ? "" : ", inside ") +
             fmt::format("MACRO {} called at {}", it->name, where(t, it->loc));
    return s;
}

std::string procedural_kind(const sema::Statement& st) {
    if (!st.procedural) return {};
    const std::string& block = st.procedural->name;
    if (block == "NOSORT") return block;
    std::string card = squeezed(card_text(st));
    for (char& c : card)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    // Not a PROCEDURE card: the call of a MACRO whose body is PROCEDURAL.
    if (card.rfind("PROCEDURE", 0) != 0) return "MACRO " + block;
    // A PROCEDURE card without a call on its right (procedure_header) is named "PROCEDURE".
    return block == "PROCEDURE" ? block : "PROCEDURE " + block;
}

std::string statement_name(const sema::Statement& st) {
    if (!st.procedural) return st.outputs.empty() ? std::string("?") : st.outputs.front();
    return procedural_kind(st) + " (" + joined(st.outputs, ", ") + ")";
}

std::vector<Expansion> expansion_chain(const pipeline::Translation& t, const sema::Statement& st) {
    std::vector<Expansion> chain;
    for (const auto& call : st.macros)
        chain.push_back({where(t, call.loc), trim(diag::printable(call.card)), call.name});
    return chain;
}

} // namespace csmp::explain
