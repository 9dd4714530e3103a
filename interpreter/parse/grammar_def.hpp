// Definitions of the CSMP statement grammar (see grammar.hpp).
//
//   expression := [+|-] term { (+|-) term }
//   term       := power { (*|/) power }
//   power      := primary { ** primary }            (right-associative, fixed in lowering)
//   primary    := number | call | name | ( expression ) | (+|-) power
//   call       := name ( expression {, expression} )
//
// Numbers are Fortran reals: `1.`, `.5`, `1.5E+06`, `8.7E5`, `1.0D0`; no NaN or infinity words.
#pragma once

#include "ast/ast.hpp"
#include "ast/ast_adapted.hpp"
#include "parse/annotation.hpp"
#include "parse/grammar.hpp"

namespace csmp::parse {

using x3::alnum;
using x3::alpha;
using x3::attr;
using x3::char_;
using x3::int_;
using x3::lexeme;
using x3::lit;

// Fortran real constants: a leading or trailing dot is fine, E or D starts the exponent.
template <typename Base> struct fortran_real_policies : Base {
    static bool const allow_leading_dot = true;
    static bool const allow_trailing_dot = true;
    static bool const expect_dot = false;

    template <typename It> static bool parse_exp(It& first, It const& last) {
        if (first == last) return false;
        char c = *first;
        if (c != 'e' && c != 'E' && c != 'd' && c != 'D') return false;
        ++first;
        return true;
    }
    // `1.EQ.2` is the integer 1 and the operator .EQ.: a dot that starts an operator word is
    // not part of the number.
    template <typename It> static bool parse_dot(It& first, It const& last) {
        if (first == last || *first != '.') return false;
        It word = first;
        ++word;
        std::string letters;
        while (word != last && std::isalpha(static_cast<unsigned char>(*word)) &&
               letters.size() < 6) {
            letters += static_cast<char>(std::toupper(static_cast<unsigned char>(*word)));
            ++word;
        }
        if (word != last && *word == '.' && is_dot_operator(letters)) return false;
        ++first;
        return true;
    }
    static bool is_dot_operator(const std::string& w) {
        return w == "EQ" || w == "NE" || w == "LT" || w == "LE" || w == "GT" || w == "GE" ||
               w == "AND" || w == "OR" || w == "NOT" || w == "TRUE" || w == "FALSE";
    }
    template <typename It, typename Attr> static bool parse_nan(It&, It const&, Attr&) {
        return false;
    }
    template <typename It, typename Attr> static bool parse_inf(It&, It const&, Attr&) {
        return false;
    }
};

x3::real_parser<double, fortran_real_policies<x3::ureal_policies<double>>> const unsigned_real;
x3::real_parser<double, fortran_real_policies<x3::real_policies<double>>> const signed_real;

// clang-format off
struct identifier_class;
struct number_class;
struct signed_number_class;
struct call_class;
struct term_class;
struct power_class;
struct primary_class;
struct signed_class;
struct data_item_class;
struct list_entry_class;
struct setting_class;
struct finish_item_class;
struct add_operation_class;
struct value_class;
struct and_level_class;
struct or_operation_class;
struct and_operation_class;
struct not_level_class;
struct negation_class;
struct relational_class;
struct rel_operation_class;
struct logical_constant_class;
struct arguments_class;
struct value_list_class;
struct data_value_class;
struct finish_limit_class;
struct table_values_class;
struct mul_operation_class;
struct pow_operation_class;
struct element_text_class;

x3::rule<identifier_class, std::string> const identifier = "name";
// `C`, `C(3)`, the range `C(1-5)`, or `A(2,3)`, `A(1-2,3)` as written (STORAGE arrays,
// csmp-language.md §2.5).
x3::rule<element_text_class, std::string> const element_text = "name";
x3::rule<number_class, ast::Number> const number = "number";
x3::rule<signed_number_class, ast::Number> const signed_number = "number";
x3::rule<call_class, ast::Call> const call = "function call";
x3::rule<term_class, ast::Expr> const term = "term";
x3::rule<power_class, ast::Expr> const power = "operand";
x3::rule<primary_class, ast::Operand> const primary = "operand";
x3::rule<signed_class, ast::Signed> const signed_operand = "operand";
x3::rule<data_item_class, ast::DataItem> const data_item = "NAME=value";
x3::rule<list_entry_class, ast::ListEntry> const list_entry = "value";
x3::rule<setting_class, ast::Setting> const setting = "NAME=value";
x3::rule<finish_item_class, ast::FinishItem> const finish_item = "NAME=value or LOCATE";
x3::rule<add_operation_class, ast::Operation> const add_operation = "term";
x3::rule<value_class, double> const value = "number";
// Named composites, so an expectation failure reads "expected expression", not a C++ type.
x3::rule<arguments_class, std::vector<ast::Expr>> const arguments = "expression";
x3::rule<value_list_class, std::vector<ast::ListEntry>> const value_list = "value";
x3::rule<data_value_class, x3::variant<double, std::vector<ast::ListEntry>>> const data_value =
    "number or (list of numbers)";
x3::rule<finish_limit_class, x3::variant<ast::Number, ast::Name>> const finish_limit =
    "number or name";
x3::rule<table_values_class, std::vector<double>> const table_values = "number";
x3::rule<mul_operation_class, ast::Operation> const mul_operation = "operand";
x3::rule<pow_operation_class, ast::Operation> const pow_operation = "operand";

expression_type const expression_rule = "expression";
assignment_type const assignment_rule = "assignment";
data_list_type const data_list_rule = "list of NAME=value";
setting_list_type const setting_list_rule = "list of NAME=value";
finish_list_type const finish_list_rule = "list of NAME=value (and LOCATE)";
name_list_type const name_list_rule = "list of names";
function_table_type const function_table_rule = "NAME=x1,y1,x2,y2,...";
lone_name_type const lone_name_rule = "name";
element_name_type const element_name_rule = "name";
logical_expression_type const logical_expression_rule = "expression";

// Fortran's logical level (procedural code only):
//   logical := and {.OR. and};  and := not {.AND. not};  not := .NOT. not | relational
//   relational := expression [relop expression]
x3::rule<and_level_class, ast::Expr> const and_level = "expression";
x3::rule<or_operation_class, ast::Operation> const or_operation = "expression";
x3::rule<and_operation_class, ast::Operation> const and_operation = "expression";
x3::rule<not_level_class, ast::Operand> const not_level = "expression";
x3::rule<negation_class, ast::Signed> const negation = "expression";
x3::rule<relational_class, ast::Expr> const relational = "expression";
x3::rule<rel_operation_class, ast::Operation> const rel_operation = "expression";
x3::rule<logical_constant_class, ast::Number> const logical_constant = ".TRUE. or .FALSE.";
// clang-format on

auto const identifier_def = lexeme[alpha >> *(alnum | char_('_') | char_('$'))];
auto const number_def = unsigned_real;
auto const signed_number_def = signed_real;

auto const add_op = char_('+') | char_('-');
auto const mul_op = (char_('*') >> !lit('*')) | char_('/');
auto const pow_op = lit("**") >> attr('^');

auto const value_def = signed_real;
auto const add_operation_def = add_op > term;
auto const mul_operation_def = mul_op > power;
auto const pow_operation_def = pow_op > primary;
auto const expression_rule_def = -add_op >> term >> *add_operation;
auto const term_def = attr(boost::optional<char>()) >> power >> *mul_operation;
auto const power_def = attr(boost::optional<char>()) >> primary >> *pow_operation;
auto const arguments_def = expression_rule % ',';
auto const call_def = lone_name_rule >> '(' > arguments > ')';
auto const signed_operand_def = add_op >> power;
auto const primary_def = logical_constant | number | call | lone_name_rule |
                         ('(' > logical_expression_rule > ')') | signed_operand;
using x3::no_case;
auto const logical_constant_def =
    (no_case[lit(".TRUE.")] >> attr(1.0)) | (no_case[lit(".FALSE.")] >> attr(0.0));
// Operator codes in ast::Operation: '|' .OR., '&' .AND., '<' .LT., 'l' .LE., '=' .EQ.,
// '#' .NE., '>' .GT., 'g' .GE.; .NOT. is a Signed with sign '~'.
auto const rel_op = (no_case[lit(".LT.")] >> attr('<')) | (no_case[lit(".LE.")] >> attr('l')) |
                    (no_case[lit(".EQ.")] >> attr('=')) | (no_case[lit(".NE.")] >> attr('#')) |
                    (no_case[lit(".GT.")] >> attr('>')) | (no_case[lit(".GE.")] >> attr('g'));
auto const logical_expression_rule_def =
    attr(boost::optional<char>()) >> and_level >> *or_operation;
auto const or_operation_def = (no_case[lit(".OR.")] >> attr('|')) > and_level;
auto const and_level_def = attr(boost::optional<char>()) >> not_level >> *and_operation;
auto const and_operation_def = (no_case[lit(".AND.")] >> attr('&')) > not_level;
auto const not_level_def = negation | relational;
auto const negation_def = (no_case[lit(".NOT.")] >> attr('~')) > not_level;
auto const relational_def = attr(boost::optional<char>()) >> expression_rule >>
                            x3::repeat(0, 1)[rel_operation];
auto const rel_operation_def = rel_op > expression_rule;
auto const lone_name_rule_def = identifier;
using x3::blank;
using x3::uint_;
// One subscript of an element name: `k` or the range `i-j`; two-dimensional arrays take two.
auto const subscript_text = *blank >> uint_ >> *blank >> -('-' >> *blank >> uint_ >> *blank);
auto const element_text_def =
    x3::raw[lexeme[identifier >> -('(' >> subscript_text >> -(',' >> subscript_text) >> ')')]];
auto const element_name_rule_def = element_text;

auto const assignment_rule_def = (element_name_rule % ',') >> '=' > expression_rule;

// The lookahead keeps a failed `n*` from leaving a count behind (X3 does not reset it).
auto const list_entry_def = -(&(int_ >> '*') >> int_ >> '*') >> value;
auto const value_list_def = list_entry % ',';
// `n*v` without parentheses (TABLE A(1-4)=4*2.0) is a one-entry list.
auto const data_value_def =
    ('(' > value_list > ')') | (&(int_ >> '*') >> x3::repeat(1)[list_entry]) | value;

auto const data_item_def = element_name_rule > '=' > data_value;
auto const data_list_rule_def = data_item % ',';

auto const setting_def = element_name_rule > '=' > value; // RELERR C(2)=1E-6
auto const setting_list_rule_def = setting % ',';

auto const finish_limit_def = signed_number | lone_name_rule;
// `VAR=limit`, or a bare word (LOCATE; sema refuses any other): no CSMP card has a bare word.
auto const finish_item_def = element_name_rule >> -(x3::lit('=') > finish_limit);
auto const finish_list_rule_def = finish_item % ',';

auto const name_list_rule_def = element_name_rule % ',';

auto const table_values_def = value % ',';
auto const function_table_rule_def = lone_name_rule > '=' > table_values;

BOOST_SPIRIT_DEFINE(arguments, value_list, data_value, finish_limit, table_values, element_text,
                    element_name_rule)
BOOST_SPIRIT_DEFINE(logical_expression_rule, and_level, or_operation, and_operation, not_level,
                    negation, relational, rel_operation, logical_constant)
BOOST_SPIRIT_DEFINE(value, add_operation, mul_operation, pow_operation, identifier, number,
                    signed_number, call, term, power, primary, signed_operand, data_item,
                    list_entry, setting, finish_item, expression_rule, assignment_rule,
                    data_list_rule, setting_list_rule, finish_list_rule, name_list_rule,
                    function_table_rule, lone_name_rule)

// Every rule ID records the offset of its node (annotate_offset ignores non-Tagged ones).
struct identifier_class : annotate_offset {};
struct number_class : annotate_offset {};
struct signed_number_class : annotate_offset {};
struct call_class : annotate_offset {};
struct term_class : annotate_offset {};
struct power_class : annotate_offset {};
struct primary_class : annotate_offset {};
struct signed_class : annotate_offset {};
struct data_item_class : annotate_offset {};
struct list_entry_class : annotate_offset {};
struct setting_class : annotate_offset {};
struct finish_item_class : annotate_offset {};
struct add_operation_class : annotate_offset {};
struct value_class : annotate_offset {};
struct arguments_class : annotate_offset {};
struct value_list_class : annotate_offset {};
struct data_value_class : annotate_offset {};
struct finish_limit_class : annotate_offset {};
struct table_values_class : annotate_offset {};

struct mul_operation_class : annotate_offset {};
struct pow_operation_class : annotate_offset {};

struct expression_class : annotate_offset {};
struct assignment_class : annotate_offset {};
struct data_list_class : annotate_offset {};
struct setting_list_class : annotate_offset {};
struct finish_list_class : annotate_offset {};
struct name_list_class : annotate_offset {};
struct function_table_class : annotate_offset {};
struct lone_name_class : annotate_offset {};
struct element_name_class : annotate_offset {};
struct element_text_class {};

struct logical_expression_class : annotate_offset {};
struct and_level_class : annotate_offset {};
struct or_operation_class : annotate_offset {};
struct and_operation_class : annotate_offset {};
struct not_level_class : annotate_offset {};
struct negation_class : annotate_offset {};
struct relational_class : annotate_offset {};
struct rel_operation_class : annotate_offset {};
struct logical_constant_class : annotate_offset {};

const expression_type& expression() {
    return expression_rule;
}
const assignment_type& assignment() {
    return assignment_rule;
}
const data_list_type& data_list() {
    return data_list_rule;
}
const setting_list_type& setting_list() {
    return setting_list_rule;
}
const finish_list_type& finish_list() {
    return finish_list_rule;
}
const name_list_type& name_list() {
    return name_list_rule;
}
const function_table_type& function_table() {
    return function_table_rule;
}
const logical_expression_type& logical_expression() {
    return logical_expression_rule;
}
const lone_name_type& lone_name() {
    return lone_name_rule;
}

} // namespace csmp::parse
