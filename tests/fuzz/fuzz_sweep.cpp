// libFuzzer target: any bytes through the sweep code that reads what a user or another
// process gives it. The first byte picks the part (its value modulo 3), the rest is its input:
//   0  the plan: each line an axis as --set takes it ("K=0.1:1:10", "K~N(0,1)"), a line
//      "#K/N" a shard as --shard takes it; the second byte the draws per grid point (0-7) and
//      the third the seed. Every case's values must be finite, the shards must tile the cases.
//   1  merge: files separated by lines "===", each a CSV text and, after a line "@@", its shard
//      record as written; without one, the record is made for exactly those bytes (shard i of
//      the files' count, of a plan of that count plus the second byte's cases), so the rows
//      themselves are what is fuzzed. A merged file must be the header and every body.
//   2  the MPI wire format: what read_all accepts, written again, must be the same bytes.
// A crash, a sanitizer report, a leak, a time-out or a broken property (abort) is a finding.
// Built by tools/fuzz with clang, ASan and UBSan; fuzz_sweep_replay replays its regressions.
#include "io/files.hpp"
#include "sweep/merge.hpp"
#include "sweep/plan.hpp"
#include "sweep/runner.hpp"
#include "sweep/shard_record.hpp"
#include "sweep/wire.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace sw = csmp::sweep;

// CSMP_FUZZ_VERBOSE=1: what each input came to, on stderr (to triage a finding, or to see that
// the regressions reach the paths they are kept for).
void note(const std::string& what) {
    static const bool verbose = std::getenv("CSMP_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "fuzz_sweep: %s\n", what.c_str());
}

// A broken property: stop with a message libFuzzer keeps with the input.
void require(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "fuzz_sweep: property broken: %s\n", what);
    std::abort();
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
    std::vector<std::string> out;
    std::size_t at = 0;
    for (auto k = s.find(sep); k != std::string::npos; k = s.find(sep, at)) {
        out.push_back(s.substr(at, k - at));
        at = k + sep.size();
    }
    out.push_back(s.substr(at));
    return out;
}

// The folder the merge part writes its files in: made once, removed at exit.
const std::string& scratch_dir() {
    static const std::string dir = [] {
        char t[] = "/tmp/csmp_fuzz_sweep_XXXXXX";
        const char* d = ::mkdtemp(t);
        if (!d) {
            std::perror("fuzz_sweep: mkdtemp");
            std::abort();
        }
        return std::string(d);
    }();
    return dir;
}

void plan_part(const std::string& in, std::uint8_t samples, std::uint8_t seed) {
    sw::Spec spec;
    spec.samples = samples % 8;
    spec.seed = seed;
    std::vector<std::pair<std::size_t, std::size_t>> shards;
    for (const auto& line : split(in, "\n")) {
        if (!line.empty() && line[0] == '#') {
            std::size_t k = 0, n = 0;
            if (sw::parse_shard(line.substr(1), k, n).empty()) {
                require(k >= 1 && k <= n, "parse_shard accepted K outside 1..N");
                shards.emplace_back(k, n);
            }
            continue;
        }
        sw::Axis a;
        if (!sw::parse_axis(line, a).empty()) continue;
        // (axes of a million values are legal but cost seconds each; keep inputs fast)
        if (a.values.size() > 10'000) continue;
        spec.axes.push_back(std::move(a));
    }
    sw::Plan plan;
    if (auto why = sw::make_plan(spec, plan, 10'000); !why.empty()) {
        note("plan refused: " + why);
        require(plan.cases.empty(), "a refused plan kept cases");
        return;
    }
    note("plan of " + std::to_string(plan.cases.size()) + " cases");
    require(!plan.cases.empty() && plan.cases.size() <= 10'000, "plan size out of its limit");
    for (const auto& c : plan.cases) {
        require(c.size() == plan.names.size(), "a case without a value per name");
        for (const double v : c)
            require(std::isfinite(v), "a case value is not finite");
    }
    (void)sw::plan_hash(plan);
    (void)sw::describe(plan, plan.cases.front());
    for (const auto& [k, n] : shards) {
        // Shard k's slice starts where shard k-1's ends; the last ends at the plan's end.
        const auto [first, last] = sw::shard_range(plan.cases.size(), k, n);
        require(first <= last && last <= plan.cases.size(), "a shard outside the plan");
        if (k > 1) require(sw::shard_range(plan.cases.size(), k - 1, n).second == first, "gap");
        if (k == n) require(last == plan.cases.size(), "the last shard ends early");
    }
}

void merge_part(const std::string& in, std::uint8_t extra) {
    const auto parts = split(in, "\n===\n");
    if (parts.size() > 16) return;
    std::vector<std::string> paths, bodies;
    std::string header;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        // (the lines "===" and "@@" follow the newline that ends what is before them)
        auto pieces = split(i + 1 < parts.size() ? parts[i] + '\n' : parts[i], "\n@@\n");
        if (pieces.size() > 1) pieces[0] += '\n';
        const std::string& text = pieces[0];
        const std::string path = scratch_dir() + "/s" + std::to_string(i) + ".csv";
        std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
        std::string record;
        if (pieces.size() > 1) {
            record = pieces[1];
        } else {
            sw::ShardRecord r;
            r.k = i + 1;
            r.n = parts.size();
            r.plan_cases = parts.size() + extra;
            r.plan_hash = 1;
            std::tie(r.first, r.last) = sw::shard_range(r.plan_cases, r.k, r.n);
            r.bytes = text.size();
            sw::Fnv1a h;
            h.add(text);
            r.hash = h.h;
            record = sw::format_record(r);
        }
        std::ofstream(sw::record_path(path), std::ios::binary | std::ios::trunc) << record;
        paths.push_back(path);
        const auto nl = text.find('\n');
        if (i == 0) header = text.substr(0, nl == std::string::npos ? 0 : nl + 1);
        bodies.push_back(nl == std::string::npos ? "" : text.substr(nl + 1));
    }
    const std::string out = scratch_dir() + "/merged.csv";
    std::remove(out.c_str());
    bool io_error = false;
    const auto why = sw::merge_files(paths, out, io_error);
    std::string why_read;
    const auto merged = csmp::io::read_text_file(out, why_read);
    if (!why.empty()) {
        note("merge refused: " + why);
        require(!merged, "a refused merge wrote its output");
        return;
    }
    note("merged " + std::to_string(parts.size()) + " files");
    require(merged.has_value(), "a merge that succeeded wrote nothing");
    // The same bytes in shard order: the body lengths add up (the order is merge's own).
    std::size_t size = header.size();
    for (const auto& b : bodies)
        size += b.size();
    require(merged->size() == size && merged->compare(0, header.size(), header) == 0,
            "the merged file is not the header and every body");
}

void wire_part(const std::string& in) {
    std::vector<sw::CaseOutcome> cases;
    if (!sw::read_all(in, cases)) {
        note("wire bytes refused");
        return;
    }
    note("wire: " + std::to_string(cases.size()) + " outcomes");
    std::string again;
    for (const auto& c : cases)
        sw::append(again, c);
    require(again == in, "read_all's outcomes written again are other bytes");
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    (void)scratch_dir();
    // Registered after the folder's name is made, so it runs before that string is destroyed.
    std::atexit([] {
        std::error_code ec;
        std::filesystem::remove_all(scratch_dir(), ec);
    });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
    switch (data[0] % 3) {
    case 0:
        plan_part(size > 3 ? rest.substr(2) : "", size > 1 ? data[1] : 0, size > 2 ? data[2] : 0);
        break;
    case 1: merge_part(size > 2 ? rest.substr(1) : "", size > 1 ? data[1] : 0); break;
    default: wire_part(rest);
    }
    return 0;
}
