#include "sweep/shard_record.hpp"

#include <charconv>
#include <cstring>
#include <fmt/format.h>
#include <map>

namespace csmp::sweep {

namespace {

bool integer(const std::string& t, std::uint64_t& v, int base = 10) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v, base);
    return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

bool hex(const std::string& t, std::uint64_t& v) {
    return t.size() > 2 && t.compare(0, 2, "0x") == 0 && integer(t.substr(2), v, 16);
}

} // namespace

std::uint64_t plan_hash(const Plan& plan) {
    Fnv1a f;
    auto number = [&](std::uint64_t bits) {
        char b[8];
        for (int k = 0; k < 8; ++k)
            b[k] = static_cast<char>((bits >> (8 * k)) & 0xff);
        f.add(b, 8);
    };
    number(plan.names.size());
    for (const auto& n : plan.names) {
        f.add(n);
        f.add("", 1); // (a NUL between names: "AB","C" is not "A","BC")
    }
    number(plan.cases.size());
    for (const auto& c : plan.cases) {
        for (const double v : c) {
            std::uint64_t bits = 0;
            std::memcpy(&bits, &v, sizeof bits);
            number(bits);
        }
    }
    return f.h;
}

std::string format_record(const ShardRecord& r) {
    return fmt::format("csmp-shard 1\nshard {}/{}\nplan-cases {}\nplan-hash {:#018x}\n"
                       "cases {} {}\nbytes {}\nfnv1a64 {:#018x}\n",
                       r.k, r.n, r.plan_cases, r.plan_hash, r.first, r.last, r.bytes, r.hash);
}

std::string parse_record(const std::string& text, ShardRecord& out) {
    out = ShardRecord{};
    std::map<std::string, std::string> lines;
    std::size_t at = 0;
    while (at < text.size()) {
        const auto nl = text.find('\n', at);
        if (nl == std::string::npos) return "it ends in the middle of a line";
        const std::string line = text.substr(at, nl - at);
        at = nl + 1;
        const auto sp = line.find(' ');
        if (sp == std::string::npos) return "'" + line + "' is not KEY VALUE";
        if (!lines.emplace(line.substr(0, sp), line.substr(sp + 1)).second)
            return "'" + line.substr(0, sp) + "' is there twice";
    }
    if (lines["csmp-shard"] != "1")
        return lines.count("csmp-shard") && !lines["csmp-shard"].empty()
                   ? "version '" + lines["csmp-shard"] + "' of the format, this csmp reads 1"
                   : "no 'csmp-shard 1' line";
    std::uint64_t k = 0, n = 0, cases = 0, first = 0, last = 0;
    const std::string& shard = lines["shard"];
    const auto slash = shard.find('/');
    if (slash == std::string::npos || !integer(shard.substr(0, slash), k) ||
        !integer(shard.substr(slash + 1), n) || k < 1 || k > n)
        return "no 'shard K/N' line with 1 <= K <= N";
    if (!integer(lines["plan-cases"], cases)) return "no 'plan-cases COUNT' line";
    if (!hex(lines["plan-hash"], out.plan_hash)) return "no 'plan-hash 0xHEX' line";
    const std::string& range = lines["cases"];
    const auto sp = range.find(' ');
    if (sp == std::string::npos || !integer(range.substr(0, sp), first) ||
        !integer(range.substr(sp + 1), last))
        return "no 'cases FIRST LAST' line";
    if (!integer(lines["bytes"], out.bytes)) return "no 'bytes COUNT' line";
    if (!hex(lines["fnv1a64"], out.hash)) return "no 'fnv1a64 0xHEX' line";
    out.k = k;
    out.n = n;
    out.plan_cases = cases;
    out.first = first;
    out.last = last;
    // The slice must be the one shard_range gives: the record is self-consistent.
    if (std::make_pair(out.first, out.last) != shard_range(out.plan_cases, out.k, out.n))
        return fmt::format("'cases {} {}' is not shard {} of {} of {} cases", first, last, k, n,
                           cases);
    return "";
}

} // namespace csmp::sweep
