// How `csmp explain` writes statements, places and generated names for a reader.
#pragma once

#include "pipeline/pipeline.hpp"

#include <string>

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

} // namespace csmp::explain
