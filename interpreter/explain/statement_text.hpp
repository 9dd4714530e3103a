// How `csmp explain` writes statements, places and generated names for a reader.
#pragma once

#include "pipeline/pipeline.hpp"

#include <string>
#include <vector>

namespace csmp::explain {

// An expression as a deck would write it: blanks around + and -, parentheses only where
// the precedence needs them or the deck wrote them around an operator of the same level.
std::string expr_text(const ast::Expr& e);
std::string call_text(const ast::Call& c);

// The statement as it runs: the deck's own card for its own statements; the expanded text
// (`ZZ1000 = INTGRL(0.0, X)`) for those hoisting, a MACRO or an array integrator made.
std::string statement_text(const sema::Statement& st);

// The statement's card as the deck wrote it, without the blanks around it.
std::string card_text(const sema::Statement& st);

// "line 12", or "fa18.csmp:12" for a card an INCLUDE brought in; "no card" for none.
std::string where(const pipeline::Translation& t, const diag::SourceLoc& loc);

// Why csmp made `name`, an output of `st`, or "" when the deck wrote the name itself:
// "XJDOT of MACRO CSTR", "the NOSORT section", "the INTGRL call".
std::string generated_reason(const pipeline::Translation& t, const sema::Statement& st,
                             const std::string& name);

// "MACRO CSTR called at line 9" (nested: "..., inside MACRO QUAD called at line 12"), or "".
std::string macro_origin(const pipeline::Translation& t, const sema::Statement& st);

// What a procedural block is: "PROCEDURE SPLIT" (the card `PROCEDURE P,Q=SPLIT(U,Z)`),
// "NOSORT", or "MACRO ZLAG" (a call of a MACRO whose body is PROCEDURAL); "" for others.
std::string procedural_kind(const sema::Statement& st);

// How a list ("needed by #6 ...") names a statement: by its first output, but a procedural
// block by what it is and every output it computes, since no one output stands for it:
// "PROCEDURE SPLIT (P, Q)", "NOSORT (ZZ1000, N)", "MACRO ZLAG (NZ5, NZ5Z1, NZ4Z1)".
std::string statement_name(const sema::Statement& st);

// One step of the chain of MACRO expansions that made a statement: the card of a call (the
// deck's, or a line of an enclosing MACRO's body) and the MACRO it calls.
struct Expansion {
    std::string where; // "line 22"
    std::string card;  // "A=AREA(S2)"
    std::string macro; // "AREA"
};

// The calls `st` was expanded through, outermost (the deck's card) first; empty for a
// statement no MACRO made.
std::vector<Expansion> expansion_chain(const pipeline::Translation& t, const sema::Statement& st);

} // namespace csmp::explain
