// The record `csmp sweep --shard K/N` writes beside each of its CSV files (FILE.shard), once
// the file is whole, so `csmp merge` can tell a finished shard from a cut one, a missing shard
// and shards of different sweeps, while the CSV itself stays plain CSV. A few lines of text:
//
//   csmp-shard 1                  the format's version
//   shard 3/8                     which shard of how many
//   plan-cases 10000              the whole sweep's cases
//   plan-hash 0x5c3e...           FNV-1a 64 of the plan (its names and every case's values)
//   cases 2500 3750               the shard's cases [first, last), counted from 0
//   bytes 123456                  the CSV file's size
//   fnv1a64 0x9a1f...             FNV-1a 64 of the CSV file's bytes
#pragma once

#include "sweep/plan.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace csmp::sweep {

// FNV-1a, 64 bits (Fowler, Noll, Vo): h = (h XOR byte) * 1099511628211 from 14695981039346656037.
// Not cryptographic: it tells a cut or changed file, not a forged one.
struct Fnv1a {
    std::uint64_t h = 14695981039346656037ULL;
    void add(const char* data, std::size_t n) {
        for (std::size_t k = 0; k < n; ++k)
            h = (h ^ static_cast<unsigned char>(data[k])) * 1099511628211ULL;
    }
    void add(const std::string& s) { add(s.data(), s.size()); }
};

struct ShardRecord {
    std::size_t k = 0, n = 0;        // shard k of n (1-based)
    std::size_t plan_cases = 0;      // the whole sweep's
    std::uint64_t plan_hash = 0;     // plan_hash()
    std::size_t first = 0, last = 0; // shard_range(plan_cases, k, n)
    std::uint64_t bytes = 0;         // the CSV file's
    std::uint64_t hash = 0;          // Fnv1a of the CSV file's bytes
};

// FILE.shard.
inline std::string record_path(const std::string& file) {
    return file + ".shard";
}

// Of the names and the cases' values (each value's IEEE bits, least significant byte first,
// so every machine computes the same number).
std::uint64_t plan_hash(const Plan& plan);

std::string format_record(const ShardRecord& r);
// "" or what is wrong with the text (a missing or malformed line, an inconsistent range).
std::string parse_record(const std::string& text, ShardRecord& out);

} // namespace csmp::sweep
