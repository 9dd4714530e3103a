// Diagnostics: one format for every stage (decisions.md D11).
//
//   FILE:LINE:COL: error: message
//   <the card as written>
//   <spaces>^
//
// Stages never print: they report into a Sink, and the CLI (or a test, or a future
// Python host) decides what to do with the list. Reporting continues after an error so one
// run lists every bad card of a deck.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace csmp::diag {

enum class Severity { Note, Warning, Error };

// A place in the deck: LINE is the physical line (card) number in the file, COL the 1-based
// column on that card. line == 0 means "no particular card" (e.g. a missing FINTIM).
struct SourceLoc {
    int line = 0;
    int col = 0;
};

struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLoc loc;
    std::string message;
    std::string card; // the physical card text (columns 1-72), echoed under the message
};

// A sink keeps the first `keep` diagnostics of each severity (diag::Limits::diagnostics) and
// only counts the rest, so a deck with ten thousand bad cards costs neither memory nor a
// screenful per card; error_count() counts them all.
class Sink {
  public:
    static constexpr std::size_t kKeep = 200;
    explicit Sink(std::string file = "", std::size_t keep = kKeep)
        : file_(std::move(file)), keep_(keep) {}

    void report(Severity s, SourceLoc loc, std::string message, std::string card = {});
    void error(SourceLoc loc, std::string message, std::string card = {}) {
        report(Severity::Error, loc, std::move(message), std::move(card));
    }
    void warning(SourceLoc loc, std::string message, std::string card = {}) {
        report(Severity::Warning, loc, std::move(message), std::move(card));
    }
    void note(SourceLoc loc, std::string message, std::string card = {}) {
        report(Severity::Note, loc, std::move(message), std::move(card));
    }

    [[nodiscard]] bool has_errors() const { return errors_ > 0; }
    [[nodiscard]] std::size_t error_count() const { return errors_; }
    [[nodiscard]] const std::vector<Diagnostic>& all() const { return list_; }
    [[nodiscard]] const std::string& file() const { return file_; }
    // Diagnostics counted but not kept (past `keep` of their severity).
    [[nodiscard]] std::size_t dropped() const { return dropped_; }

    // Where each line of the deck came from, when INCLUDE cards spliced other files in
    // (cards/include.hpp): entry i is (file, line) of the deck's line i+1.
    struct Origin {
        std::string file;
        int line = 0;
    };
    void set_origins(std::vector<Origin> o) { origins_ = std::move(o); }
    // The file and line to print for a deck line.
    [[nodiscard]] Origin origin(int line) const {
        if (line > 0 && static_cast<std::size_t>(line) <= origins_.size())
            return origins_[static_cast<std::size_t>(line) - 1];
        return {file_, line};
    }

  private:
    std::string file_;
    std::vector<Origin> origins_;

    std::vector<Diagnostic> list_;
    std::size_t keep_;
    std::size_t kept_[3] = {0, 0, 0}; // by Severity
    std::size_t errors_ = 0;
    std::size_t dropped_ = 0;
};

// Renders one diagnostic in the D11 format (with a trailing newline).
std::string format(const Diagnostic& d, const std::string& file);
std::string format(const Diagnostic& d, const Sink::Origin& where);

// Renders all diagnostics of a sink, in the order reported, then the count of those not kept
// (dropped_line).
std::string format_all(const Sink& sink);
// "... and 9,970 more diagnostics not shown\n", or "" when none was dropped.
std::string dropped_line(const Sink& sink);

// Text safe to print: a byte that is not printable ASCII (a control character, half of a
// UTF-8 sequence) is written as \xHH. `col` (1-based, optional) is moved to the same
// character in the result.
std::string printable(const std::string& text, int* col = nullptr);
// A message's text safe to print: as printable(), but a well-formed UTF-8 character is kept
// (messages are UTF-8: "docs/language.md §12"); a malformed sequence, a control character
// (C0, DEL, C1) or a bidirectional control is written as \xHH per byte. A card keeps
// printable()'s escapes, whose caret column counts bytes.
std::string printable_message(const std::string& text);

} // namespace csmp::diag
