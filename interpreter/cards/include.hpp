// Deck preprocessing: csmp's two extensions that act on whole cards before the card reader.
//
//  - `INCLUDE path` (path relative to the including deck, quotes optional) splices in another
//    deck's *model*: its cards up to its first END card, and its FORTRAN subprograms (the cards
//    between its STOP and ENDJOB), which go after the including deck's STOP. The including deck
//    then gives its own data, control cards and END, which override the included ones (later
//    cards win). So one listing serves many cases (examples/fa18/) without copies.
//  - `*CSMP NATIVE name` (a comment card to CSMP, so the listing stays a valid original deck)
//    asks for the bundled native module `name`: its functions replace the deck's FORTRAN
//    FUNCTIONs of the same names unless the user runs with --fortran.
// Diagnostics keep pointing at the file and line each card came from (Sink::set_origins).
#pragma once

#include "diag/diagnostics.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace csmp::cards {

struct Directive {
    std::string word, argument; // NATIVE FA18
    diag::SourceLoc loc;        // in the expanded deck
};

struct Expanded {
    std::string text;                        // the deck with every INCLUDE spliced in
    std::vector<diag::Sink::Origin> origins; // per line of `text`
    std::vector<Directive> directives;
};

// Reads a file's text, or nothing when it cannot, with the reason in `why` ("No such file or
// directory", "it is a directory").
using FileReader =
    std::function<std::optional<std::string>(const std::string& path, std::string& why)>;

// Expands INCLUDE cards (at most 8 deep, at most `max_cards` cards in all) and collects `*CSMP`
// directives. Errors (a missing file, an INCLUDE cycle, the budget) are reported into `sink`
// at the INCLUDE card.
Expanded expand_includes(const std::string& source, const std::string& file, const FileReader& read,
                         diag::Sink& sink, std::size_t max_cards = 1'000'000);

} // namespace csmp::cards
