// The abstract syntax of CSMP statements, as produced by the X3 grammar (parse/).
//
// Every node that a later stage may point at derives from Tagged: `offset` is the position of
// the node's first character in its logical statement text, which cards::Statement::loc maps
// back to the card and column.
//
// Expressions keep the shape of the grammar's precedence levels (a chain of operands joined by
// operators of one level); lowering evaluates `**` chains right to left, as Fortran does.
#pragma once

#include <boost/optional.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>

#include <string>
#include <vector>

namespace csmp::ast {

namespace x3 = boost::spirit::x3;

struct Tagged {
    std::size_t offset = 0;
};

struct Number : Tagged {
    Number() = default;
    Number(double v) : value(v) {} // NOLINT(google-explicit-constructor): built by X3
    double value = 0.0;
    bool is_integer = false; // written without '.', E or D: a Fortran INTEGER constant (D8)
};

// A symbolic name, upper-cased (CSMP names are case-insensitive; D10 allows more than 6 chars).
struct Name : Tagged {
    Name() = default;
    Name(std::string s); // NOLINT(google-explicit-constructor): X3 builds it from the parsed text
    std::string id;
};

struct Expr;
struct Call;
struct Signed;

struct Operand : x3::variant<Number, Name, x3::forward_ast<Call>, x3::forward_ast<Signed>,
                             x3::forward_ast<Expr>> {
    using base_type::base_type;
    using base_type::operator=;
};

// One operator and its right operand: '+', '-', '*', '/', or '^' for `**`.
struct Operation {
    char op = '+';
    Operand operand;
};

// A chain `[sign] first op operand op operand ...` of one precedence level.
struct Expr : Tagged {
    boost::optional<char> sign; // leading unary sign (only at the additive level)
    Operand first;
    std::vector<Operation> rest;
};

// A unary sign inside a term (`A*-B`, accepted as most Fortran compilers did).
struct Signed : Tagged {
    char sign = '-';
    Operand operand;
};

struct Call : Tagged {
    Name function;
    std::vector<Expr> args;
};

// ---------------------------------------------------------------------------------------------
// Statements

// `A = expr` or `A,B = F(...)`.
struct Assignment : Tagged {
    std::vector<Name> targets;
    Expr value;
};

// One entry of a multi-valued PARAMETER list: `v` or `n*d` (n further values, each d more than
// the last: decisions.md D9).
struct ListEntry : Tagged {
    boost::optional<int> count;
    double value = 0.0;
};

// `NAME=value` or `NAME=(v1, v2, n*d, ...)` on a PARAMETER/CONSTANT/INCON card.
struct DataItem : Tagged {
    Name name;
    x3::variant<double, std::vector<ListEntry>> value;
};

// `NAME=value` on TIMER, RELERR, ABSERR cards.
struct Setting : Tagged {
    Name name;
    double value = 0.0;
};

// `VAR=limit` on a FINISH card; the limit is a number or another variable. Without a limit, a
// bare word (only LOCATE is one: sema says so).
struct FinishItem : Tagged {
    Name variable;
    boost::optional<x3::variant<Number, Name>> limit;
};

// `FUNCTION NAME = x1,y1, x2,y2, ...` (pairs may be parenthesised).
struct FunctionTable : Tagged {
    Name name;
    std::vector<double> values;
};

} // namespace csmp::ast
