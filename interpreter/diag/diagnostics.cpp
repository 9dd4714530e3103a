#include "diag/diagnostics.hpp"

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
    out += printable(d.message);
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
