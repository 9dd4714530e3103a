// csmp.load's reading of a deck and its INCLUDEd files (deck_files.hpp).
#include "deck_files.hpp"

#include "cards/include.hpp"
#include "diag/diagnostics.hpp"
#include "io/files.hpp"

namespace csmp::python {

std::optional<DeckFiles> read_deck_files(const std::string& path, std::size_t max_cards) {
    std::string why;
    auto text = io::read_text_file(path, why);
    if (!text) return std::nullopt;
    DeckFiles d;
    d.text = std::move(*text);
    // The expansion's own diagnostics are dropped: the translation that follows, from these
    // very texts, reports them again at the right cards.
    diag::Sink scratch(path);
    const cards::FileReader record = [&d](const std::string& file,
                                          std::string& reason) -> std::optional<std::string> {
        // A file INCLUDEd twice is read once: both copies are the text that was pickled.
        if (auto it = d.files.find(file); it != d.files.end()) return it->second;
        auto t = io::read_text_file(file, reason);
        if (t) d.files.emplace(file, *t);
        return t;
    };
    cards::expand_includes(d.text, path, record, scratch, max_cards);
    return d;
}

} // namespace csmp::python
