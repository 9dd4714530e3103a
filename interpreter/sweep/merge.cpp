#include "sweep/merge.hpp"

#include "io/files.hpp"

#include <algorithm>
#include <charconv>

namespace csmp::sweep {

namespace {

struct Shard {
    std::string path, text;
    std::size_t body = 0;            // where the rows start
    std::size_t first = 0, last = 0; // CASE of the first and last row (0: no rows)
};

// The CASE of the line starting at `at` (its first field); false when it is not a number.
bool case_of(const std::string& text, std::size_t at, std::size_t& c) {
    const auto end = text.find_first_of(",\n", at);
    const char* b = text.data() + at;
    const char* e = text.data() + (end == std::string::npos ? text.size() : end);
    const auto [p, ec] = std::from_chars(b, e, c);
    return ec == std::errc() && p == e;
}

} // namespace

std::string merge_files(const std::vector<std::string>& inputs, const std::string& output,
                        bool& io_error) {
    io_error = false;
    if (inputs.empty()) return "no files to merge";
    std::vector<Shard> shards;
    std::string header;
    bool summary = false;
    for (const auto& path : inputs) {
        Shard s;
        s.path = path;
        std::string why;
        auto text = io::read_text_file(path, why);
        if (!text) {
            io_error = true;
            return "cannot read '" + path + "': " + why;
        }
        s.text = std::move(*text);
        if (!s.text.empty() && s.text.back() != '\n')
            return "'" + path + "' ends in the middle of a row (is the shard finished?)";
        s.body = s.text.find('\n');
        if (s.body == std::string::npos || s.text.compare(0, 5, "CASE,") != 0)
            return "'" + path + "' is not a csmp sweep table (no CASE header)";
        ++s.body;
        const std::string h = s.text.substr(0, s.body);
        if (header.empty()) {
            header = h;
            summary = h.find(",STATUS,") != std::string::npos && h.size() >= 9 &&
                      h.compare(h.size() - 9, 9, ",MESSAGE\n") == 0;
        } else if (h != header) {
            return "'" + path + "' has other columns than '" + inputs.front() +
                   "' (shards of another sweep?)";
        }
        // Rows in nondecreasing CASE order; the first and the last.
        std::size_t previous = 0, line = 2;
        for (std::size_t at = s.body; at < s.text.size(); ++line) {
            std::size_t c = 0;
            if (!case_of(s.text, at, c))
                return "'" + path + "' line " + std::to_string(line) + ": no CASE number";
            if (c < previous)
                return "'" + path + "' line " + std::to_string(line) + ": CASE " +
                       std::to_string(c) + " after CASE " + std::to_string(previous);
            if (!s.first) s.first = c;
            s.last = previous = c;
            // (a quoted MESSAGE may hold no newline: csmp writes failures on one line)
            at = s.text.find('\n', at) + 1;
        }
        shards.push_back(std::move(s));
    }
    std::stable_sort(shards.begin(), shards.end(),
                     [](const Shard& a, const Shard& b) { return a.first < b.first; });
    std::size_t last = 0;
    for (const auto& s : shards) {
        if (!s.first) continue; // a shard without rows (every case of it failed before output)
        if (s.first <= last)
            return "'" + s.path + "' repeats CASE " + std::to_string(s.first) +
                   " (the same shard twice?)";
        if (summary && s.first != last + 1)
            return (s.first - 1 == last + 1 ? "case " + std::to_string(last + 1) + " is"
                                            : "cases " + std::to_string(last + 1) + "-" +
                                                  std::to_string(s.first - 1) + " are") +
                   " in none of the files (a shard missing?)";
        last = s.last;
    }
    io::AtomicFile out(output);
    if (out.open()) {
        out.write(header);
        for (const auto& s : shards)
            out.write(s.text.data() + s.body, s.text.size() - s.body);
        if (out.commit()) return "";
    }
    io_error = true;
    return out.error();
}

} // namespace csmp::sweep
