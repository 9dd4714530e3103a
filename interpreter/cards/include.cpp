#include "cards/include.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

namespace csmp::cards {

namespace {

constexpr int kMaxIncludeDepth = 8;

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out;
    std::size_t p = 0;
    while (p <= s.size()) {
        const std::size_t q = s.find('\n', p);
        if (q == std::string::npos) {
            if (p < s.size()) out.push_back(s.substr(p));
            break;
        }
        out.push_back(s.substr(p, q - p));
        p = q + 1;
    }
    for (auto& l : out) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
    }
    return out;
}

// The first word of a card (columns 1-72), upper-cased, and where the rest starts.
std::string first_word(const std::string& line, std::size_t& rest) {
    const std::string t = line.substr(0, std::min<std::size_t>(line.size(), 72));
    std::size_t b = t.find_first_not_of(" \t");
    if (b == std::string::npos) {
        rest = t.size();
        return {};
    }
    std::size_t e = b;
    while (e < t.size() && std::isalnum(static_cast<unsigned char>(t[e])))
        ++e;
    std::string w = t.substr(b, e - b);
    for (auto& c : w)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    rest = e;
    return w;
}

bool alone(const std::string& line, std::size_t rest) {
    const std::string t = line.substr(0, std::min<std::size_t>(line.size(), 72));
    return t.find_first_not_of(" \t", rest) == std::string::npos;
}

std::string directory_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

struct Line {
    std::string text;
    diag::Sink::Origin origin;
};

class Expander {
  public:
    Expander(const FileReader& read, std::size_t max_cards) : read_(read), max_cards_(max_cards) {}

    // The lines of `file`: `whole` for the top deck; an included deck gives its model part
    // (up to its first END) into `out` and its subprograms into `tail_`.
    void expand(const std::string& source, const std::string& file, bool whole,
                std::vector<Line>& out, std::vector<std::string>& stack) {
        const auto lines = split_lines(source);
        bool in_model = true, in_fortran = false;
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const std::string& l = lines[i];
            const diag::Sink::Origin here{file, static_cast<int>(i) + 1};
            std::size_t rest = 0;
            const std::string w = in_fortran ? std::string() : first_word(l, rest);
            if (!whole) {
                if (in_fortran) {
                    std::size_t r2 = 0;
                    if (first_word(l, r2) == "ENDJOB" && alone(l, r2)) break;
                    tail_.push_back({l, here});
                    continue;
                }
                if (w == "STOP" && alone(l, rest)) {
                    in_fortran = true;
                    in_model = false;
                    continue;
                }
                if (!in_model) continue;
                if (w == "END" && alone(l, rest)) {
                    in_model = false; // its data ends here; its subprograms follow STOP
                    continue;
                }
            }
            if (l.rfind("*CSMP ", 0) == 0 || l.rfind("*csmp ", 0) == 0) directive(l, out.size());
            if (w == "INCLUDE" && !in_fortran && !alone(l, rest)) {
                out.push_back({"*" + l, here}); // the card stays, as a comment
                include(l, rest, file, out, stack, static_cast<int>(out.size()));
                continue;
            }
            out.push_back({l, here});
        }
    }

    std::vector<Line> tail_; // included subprograms, for after the deck's STOP
    std::vector<Directive> directives_;
    bool any_include_ = false; // an INCLUDE card was seen (the text then changes)
    struct Error {
        int line, col;
        std::string message, card;
    };
    std::vector<Error> errors_;

  private:
    void include(const std::string& l, std::size_t rest, const std::string& file,
                 std::vector<Line>& out, std::vector<std::string>& stack, int line_in_output) {
        any_include_ = true;
        std::string path = l.substr(rest, std::min<std::size_t>(l.size(), 72) - rest);
        path.erase(0, path.find_first_not_of(" \t'\""));
        path.erase(path.find_last_not_of(" \t'\"") + 1);
        const int col = static_cast<int>(l.find_first_not_of(" \t")) + 1;
        // A card of a file included many times fails the same way each time: reported once.
        auto fail = [&](const std::string& why) {
            if (reported_.insert(file + '\n' + why + '\n' + l).second)
                errors_.push_back({line_in_output, col, why, l.substr(0, 72)});
        };
        if (path.empty()) {
            fail("INCLUDE needs a file name");
            return;
        }
        // `lib/../lib/m.csmp` is `lib/m.csmp`: a cycle is found whatever the spelling.
        const std::string full =
            std::filesystem::path(path[0] == '/' ? path : directory_of(file) + path)
                .lexically_normal()
                .string();
        if (std::find(stack.begin(), stack.end(), full) != stack.end()) {
            fail("INCLUDE " + path + " includes itself");
            return;
        }
        if (static_cast<int>(stack.size()) >= kMaxIncludeDepth) {
            fail("INCLUDE nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
            return;
        }
        if (out.size() + tail_.size() > max_cards_) {
            if (!over_budget_)
                fail("INCLUDE: the deck with its included files passes " +
                     std::to_string(max_cards_) + " cards");
            over_budget_ = true;
            return;
        }
        std::string why = "no files can be read here";
        auto text = read_ ? read_(full, why) : std::nullopt;
        if (!text) {
            fail("cannot read INCLUDE file '" + full + "': " + why);
            return;
        }
        stack.push_back(full);
        expand(*text, full, false, out, stack);
        stack.pop_back();
    }

    void directive(const std::string& l, std::size_t line_index) {
        std::size_t rest = 0;
        const std::string body = l.substr(6);
        const std::string w = first_word(body, rest);
        std::string arg = body.substr(rest);
        arg.erase(0, arg.find_first_not_of(" \t"));
        arg.erase(arg.find_last_not_of(" \t") + 1);
        for (auto& c : arg)
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        directives_.push_back({w, arg, {static_cast<int>(line_index) + 1, 1}});
    }

    const FileReader& read_;
    std::size_t max_cards_;
    bool over_budget_ = false;
    std::set<std::string> reported_; // file, message and card of each error reported
};

} // namespace

Expanded expand_includes(const std::string& source, const std::string& file, const FileReader& read,
                         diag::Sink& sink, std::size_t max_cards) {
    Expander ex(read, max_cards);
    std::vector<Line> lines;
    std::vector<std::string> stack{std::filesystem::path(file).lexically_normal().string()};
    ex.expand(source, file, true, lines, stack);
    Expanded out;
    out.directives = ex.directives_;
    if (!ex.any_include_) {
        out.text = source; // nothing included: the deck as it is
        return out;
    }
    // The included subprograms go after the deck's STOP (a STOP is added if it has none).
    if (!ex.tail_.empty()) {
        std::optional<std::size_t> after_stop;
        for (std::size_t i = 0; i < lines.size() && !after_stop; ++i) {
            std::size_t rest = 0;
            if (first_word(lines[i].text, rest) == "STOP" && alone(lines[i].text, rest))
                after_stop = i + 1;
        }
        if (!after_stop) {
            lines.push_back(
                {"STOP", lines.empty() ? diag::Sink::Origin{file, 1} : lines.back().origin});
            after_stop = lines.size();
        }
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(*after_stop), ex.tail_.begin(),
                     ex.tail_.end());
    }
    for (const auto& l : lines) {
        out.text += l.text;
        out.text += '\n';
        out.origins.push_back(l.origin);
    }
    sink.set_origins(out.origins);
    for (const auto& e : ex.errors_) {
        // Lines before the tail insertion keep their index.
        sink.error({e.line, e.col}, e.message, e.card);
    }
    return out;
}

} // namespace csmp::cards
