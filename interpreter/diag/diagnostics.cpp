#include "diag/diagnostics.hpp"

#include <cstdint>

namespace csmp::diag {

void Sink::report(Severity s, SourceLoc loc, std::string message, std::string card) {
    if (s == Severity::Error) ++errors_;
    auto& kept = kept_[static_cast<int>(s)];
    if (kept >= keep_) {
        ++dropped_;
        return;
    }
    ++kept;
    list_.push_back({s, loc, std::move(message), std::move(card)});
}

std::string printable(const std::string& text, int* col) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(text.size());
    int moved = col ? *col : 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
            continue;
        }
        out += "\\x";
        out += kHex[c >> 4];
        out += kHex[c & 15];
        if (col && static_cast<int>(i) + 1 < *col) moved += 3; // the escape is 4 characters
    }
    if (col) *col = moved;
    return out;
}

namespace {
// The length of the UTF-8 sequence at text[i] when it is well formed (the shortest form of
// a code point, not a surrogate, at most U+10FFFF) and a character a message may show, else 0.
// Lead bytes C2-DF take 1 continuation byte (80-BF), E0-EF 2, F0-F4 3; E0 needs A0-BF next
// (no overlong form), ED 80-9F (no surrogate D800-DFFF), F0 90-BF, F4 80-8F (<= U+10FFFF).
// Not shown: the C1 controls U+0080-U+009F and the bidirectional controls U+202A-U+202E,
// U+2066-U+2069 (they reorder what a terminal shows after them).
std::size_t utf8_character(const std::string& text, std::size_t i) {
    const auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = at(i);
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF; // the range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;
    } else {
        return 0;
    }
    if (i + n > text.size()) return 0;
    if (at(i + 1) < lo || at(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (at(i + k) < 0x80 || at(i + k) > 0xBF) return 0;
    std::uint32_t cp = c & (0xFFu >> (n + 1));
    for (std::size_t k = 1; k < n; ++k)
        cp = (cp << 6) | (at(i + k) & 0x3Fu);
    if (cp <= 0x9F) return 0;
    if ((cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069)) return 0;
    return n;
}
} // namespace

std::string printable_message(const std::string& text) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
            ++i;
        } else if (const std::size_t n = utf8_character(text, i); n > 0) {
            out.append(text, i, n);
            i += n;
        } else {
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
            ++i;
        }
    }
    return out;
}

namespace {
const char* severity_word(Severity s) {
    switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
    }
    return "error";
}
} // namespace

std::string format(const Diagnostic& d, const std::string& file) {
    return format(d, Sink::Origin{file, d.loc.line});
}

std::string format(const Diagnostic& d, const Sink::Origin& where) {
    std::string out = where.file;
    if (d.loc.line > 0) {
        out +=
            ':' + std::to_string(where.line) + ':' + std::to_string(d.loc.col > 0 ? d.loc.col : 1);
    }
    out += ": ";
    out += severity_word(d.severity);
    out += ": ";
    out += printable_message(d.message);
    out += '\n';
    if (d.loc.line > 0 && !d.card.empty()) {
        int col = d.loc.col;
        out += printable(d.card, &col);
        out += '\n';
        out.append(static_cast<std::size_t>(col > 1 ? col - 1 : 0), ' ');
        out += "^\n";
    }
    return out;
}

std::string dropped_line(const Sink& sink) {
    if (sink.dropped() == 0) return "";
    std::string n = std::to_string(sink.dropped());
    for (int i = static_cast<int>(n.size()) - 3; i > 0; i -= 3)
        n.insert(static_cast<std::size_t>(i), ",");
    return "... and " + n + " more diagnostic" + (sink.dropped() == 1 ? "" : "s") + " not shown\n";
}

std::string format_all(const Sink& sink) {
    std::string out;
    for (const auto& d : sink.all())
        out += format(d, sink.origin(d.loc.line));
    return out + dropped_line(sink);
}

} // namespace csmp::diag
