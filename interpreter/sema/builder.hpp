// Builds the semantic model from parsed cards: segment order, hoisting of nested dynamic
// blocks, built-in lookup and argument counts, and the data/control cards of every run.
#pragma once

#include "ast/card.hpp"
#include "cards/card_reader.hpp"
#include "diag/limits.hpp"
#include "sema/model.hpp"

#include <map>

namespace csmp::sema {

// The deck's FORTRAN subprograms as the model sees them: FUNCTIONs by argument count, and
// SUBROUTINEs with which of their arguments they assign (those are outputs of a CALL, D6).
struct DeckSubprograms {
    std::map<std::string, int> functions;
    std::map<std::string, std::vector<bool>> subroutines;
};

// The cards' assignment expressions are moved into the model: `cards` keeps its cards, without
// them.
Model build_model(const cards::Deck& deck, std::vector<ast::Card>& cards,
                  const diag::Limits& limits, const DeckSubprograms& subprograms, diag::Sink& sink);

} // namespace csmp::sema
