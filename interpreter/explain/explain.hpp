// `csmp explain`: why each statement of the OUTPUT VARIABLE SEQUENCE stands where it does
// (csmp-language.md §7, decisions.md D6), for a student reading a deck.
//
// explain_text: one block per statement in sorted order (INITIAL, then DYNAMIC): each name it
// reads and where the value comes from (the statement computing it, an integrator state or
// memory output known at the start of the pass, data, a system variable); what waits for it;
// the MACRO call it came from. Then every algebraic loop, card by card, with the remedies
// CSMP offers, and every generated ZZnnnn name with its card.
//
// dependency_dot: the same as a Graphviz digraph: one node per statement, an edge from the
// statement computing a name to each reader; edges from states and memory outputs dashed,
// the links of an algebraic loop red.
//
// Both work on a translation that failed on an algebraic loop (the sort still ran); the
// format is stable (tests/golden/explain).
#pragma once

#include "pipeline/pipeline.hpp"

#include <string>

namespace csmp::explain {

std::string explain_text(const pipeline::Translation& t);
std::string dependency_dot(const pipeline::Translation& t);

} // namespace csmp::explain
