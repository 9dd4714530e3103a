// csmp.load's reading of a deck: the deck's text and the text of every file its INCLUDE cards
// read, so that a model pickles as the texts it was translated from, not as a path that may
// since have been deleted or edited (python/csmp/__init__.py, docs/python.md "Pickling").
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace csmp::python {

struct DeckFiles {
    std::string text;                         // the deck itself
    std::map<std::string, std::string> files; // INCLUDEd path (as INCLUDE resolves it) -> text
};

// Reads `path` and expands its INCLUDE cards (at most `max_cards` cards, as the translation
// does) to learn which files they read; each file is read once. Nothing when `path` itself
// cannot be read (Model::load then says why). A missing INCLUDE file is simply not in
// `files`: the translation reports it.
std::optional<DeckFiles> read_deck_files(const std::string& path, std::size_t max_cards);

} // namespace csmp::python
