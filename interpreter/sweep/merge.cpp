#include "sweep/merge.hpp"

#include "io/files.hpp"
#include "sweep/shard_record.hpp"

#include <algorithm>
#include <charconv>
#include <fmt/format.h>

namespace csmp::sweep {

namespace {

struct Shard {
    std::string path, text;
    ShardRecord record;
    std::size_t body = 0; // where the rows start
};

// The fields of the CSV row starting at `at` (RFC 4180: a quoted field may hold commas,
// doubled quotes and newlines), its first field and where the next row starts; false when a
// quoted field is not closed before the end.
bool row(const std::string& text, std::size_t at, std::size_t& fields, std::string& first,
         std::size_t& next) {
    fields = 1;
    first.clear();
    bool quoted = false;
    for (std::size_t k = at; k < text.size(); ++k) {
        const char c = text[k];
        if (quoted) {
            if (c == '"') quoted = k + 1 < text.size() && text[k + 1] == '"' ? (++k, true) : false;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            ++fields;
        } else if (c == '\n') {
            next = k + 1;
            return true;
        } else if (fields == 1) {
            first += c;
        }
    }
    return false; // (read_shard checked that the file ends in a newline: an open quote)
}

std::string cases_text(std::size_t first, std::size_t last) { // [first, last), 0-based
    if (first == last) return "no cases";
    if (last - first == 1) return fmt::format("case {}", first + 1);
    return fmt::format("cases {}-{}", first + 1, last);
}

// Reads one shard: its text, its record, and checks the two agree and every row is whole.
// "" or why not; `io_error` when a file cannot be read.
std::string read_shard(const std::string& path, Shard& s, bool& io_error) {
    s.path = path;
    std::string why;
    auto text = io::read_text_file(path, why);
    if (!text) {
        io_error = true;
        return "cannot read '" + path + "': " + why;
    }
    s.text = std::move(*text);
    const std::string rpath = record_path(path);
    auto record = io::read_text_file(rpath, why);
    if (!record) {
        io_error = true;
        return "'" + path + "' has no shard record: cannot read '" + rpath + "': " + why +
               " (csmp sweep --shard K/N writes it beside each --csv and --summary file once "
               "the file is whole)";
    }
    if (auto bad = parse_record(*record, s.record); !bad.empty())
        return "'" + rpath + "' is not a csmp shard record: " + bad;
    Fnv1a h;
    h.add(s.text);
    if (s.text.size() != s.record.bytes)
        return fmt::format("'{}' has {} bytes, its shard record says {}: it was cut short (or "
                           "changed) after the shard wrote it",
                           path, s.text.size(), s.record.bytes);
    if (h.h != s.record.hash)
        return "'" + path +
               "' differs from what its shard wrote (its FNV-1a hash is not the "
               "one in '" +
               rpath + "')";
    if (!s.text.empty() && s.text.back() != '\n')
        return "'" + path + "' ends in the middle of a row (is the shard finished?)";
    s.body = s.text.find('\n');
    if (s.body == std::string::npos || s.text.compare(0, 5, "CASE,") != 0)
        return "'" + path + "' is not a csmp sweep table (no CASE header)";
    ++s.body;
    return "";
}

// Checks the rows of a shard: as many fields as the header, CASE in the shard's slice and
// nondecreasing, and (`summary`: a row per case always) every case of the slice there.
std::string check_rows(const Shard& s, std::size_t width, bool summary) {
    std::size_t previous = s.record.first, line = 2, expected = s.record.first + 1;
    std::string first;
    for (std::size_t at = s.body, next = 0; at < s.text.size(); at = next, ++line) {
        std::size_t fields = 0, c = 0;
        if (!row(s.text, at, fields, first, next))
            return fmt::format("'{}' line {}: a quoted field is not closed", s.path, line);
        if (fields != width)
            return fmt::format("'{}' line {}: {} field{}, the header has {}", s.path, line, fields,
                               fields == 1 ? "" : "s", width);
        const auto [p, ec] = std::from_chars(first.data(), first.data() + first.size(), c);
        if (ec != std::errc() || p != first.data() + first.size() || c == 0)
            return fmt::format("'{}' line {}: no CASE number", s.path, line);
        if (c <= s.record.first || c > s.record.last)
            return fmt::format("'{}' line {}: CASE {} is not in shard {}/{} ({})", s.path, line, c,
                               s.record.k, s.record.n, cases_text(s.record.first, s.record.last));
        if (c < previous)
            return fmt::format("'{}' line {}: CASE {} after CASE {}", s.path, line, c, previous);
        if (summary && c > expected)
            return fmt::format("'{}' has no row of {} (line {} is CASE {})", s.path,
                               cases_text(expected - 1, c - 1), line, c);
        previous = c;
        expected = std::max(expected, c + 1);
    }
    if (summary && expected <= s.record.last)
        return fmt::format("'{}' has no row of {} (its last rows are missing)", s.path,
                           cases_text(expected - 1, s.record.last));
    return "";
}

std::size_t header_fields(const std::string& header) {
    std::size_t fields = 0, next = 0;
    std::string first;
    return row(header, 0, fields, first, next) ? fields : 0;
}

} // namespace

std::string merge_files(const std::vector<std::string>& inputs, const std::string& output,
                        bool& io_error) {
    io_error = false;
    if (inputs.empty()) return "no files to merge";
    std::vector<Shard> shards(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (auto why = read_shard(inputs[i], shards[i], io_error); !why.empty()) return why;
    }
    // One sweep: the same plan, the same shard count, the same columns.
    const Shard& one = shards.front();
    const std::string header = one.text.substr(0, one.body);
    for (const auto& s : shards) {
        if (s.record.plan_cases != one.record.plan_cases ||
            s.record.plan_hash != one.record.plan_hash || s.record.n != one.record.n)
            return fmt::format("'{}' (shard {}/{} of a sweep of {} cases, plan {:#x}) and '{}' "
                               "(shard {}/{} of {} cases, plan {:#x}) are shards of different "
                               "sweeps",
                               s.path, s.record.k, s.record.n, s.record.plan_cases,
                               s.record.plan_hash, one.path, one.record.k, one.record.n,
                               one.record.plan_cases, one.record.plan_hash);
        if (s.text.compare(0, s.body, header) != 0)
            return "'" + s.path + "' has other columns than '" + one.path +
                   "' (a --summary file with a --csv file?)";
    }
    const bool summary = header.find(",STATUS,") != std::string::npos && header.size() >= 9 &&
                         header.compare(header.size() - 9, 9, ",MESSAGE\n") == 0;
    const std::size_t width = header_fields(header);
    for (const auto& s : shards) {
        if (auto why = check_rows(s, width, summary); !why.empty()) return why;
    }
    // Every shard once.
    std::stable_sort(shards.begin(), shards.end(),
                     [](const Shard& a, const Shard& b) { return a.record.k < b.record.k; });
    std::size_t want = 1;
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const auto& r = shards[i].record;
        if (r.k < want)
            return fmt::format("'{}' and '{}' are both shard {}/{}", shards[i - 1].path,
                               shards[i].path, r.k, r.n);
        if (r.k > want) break;
        ++want;
    }
    if (want <= one.record.n) {
        const auto [first, last] = shard_range(one.record.plan_cases, want, one.record.n);
        return fmt::format("shard {}/{} ({}) is in none of the files{}", want, one.record.n,
                           cases_text(first, last),
                           shards.size() < one.record.n ? fmt::format(" ({} of {} shards given)",
                                                                      shards.size(), one.record.n)
                                                        : "");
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
