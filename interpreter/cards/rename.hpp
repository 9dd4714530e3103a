// RENAME (S/360 CSMP, csmp-language.md §3): `RENAME TIME=T, DELT=H` gives system variables the
// model's own names. It is a translator card: csmp applies it to the statement text before
// anything is parsed, so every later stage (the sort, the TIMER card, TERMINAL's FORTRAN, the
// run) sees the system names, and the writers show the new ones (output::RenamedWriter).
#pragma once

#include "cards/card_reader.hpp"
#include "diag/diagnostics.hpp"

#include <map>
#include <string>

namespace csmp::cards {

// System name -> the deck's name ("TIME" -> "T"); empty when the deck has no RENAME card.
using Renames = std::map<std::string, std::string>;

// Reads every RENAME card of `deck` (and removes it from deck.statements), checks it, and
// rewrites each statement's names from the new names to the system ones, keeping every
// character's card and column. Reported errors: a name RENAME cannot rename, a new name that
// is already a system variable, a name of csmp's library, or another rename's; a system name
// used after it was renamed; a RENAME after the first END. Statements not rewritten: TITLE
// and LABEL (text), FORMAT (Hollerith), and text inside quotes.
Renames apply_renames(Deck& deck, diag::Sink& sink);

} // namespace csmp::cards
