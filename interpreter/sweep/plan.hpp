// What a sweep runs: the cases, each a set of NAME=VALUE overrides of one deck. A grid axis
// lists its values ("K=0.1:1.0:10" is ten values from 0.1 to 1.0, "M=1,2,5" three); a random
// axis draws its value per case ("K~U(0.1,1)" uniform, "K~N(0.5,0.1)" normal). The grid's
// points are its axes' Cartesian product, the first axis varying slowest; with random axes
// each grid point is crossed with `samples` draws (a Monte Carlo sample around it).
//
// Draws are reproducible everywhere: case i's values come from a generator seeded with
// (seed, i) alone (SplitMix64), turned into numbers by formulas written here (not the
// standard library's distributions, whose output differs between implementations), so a
// shard, an MPI rank or a Dask worker gets exactly the values the whole sweep would.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace csmp::sweep {

struct Axis {
    enum class Kind { Grid, Uniform, Normal };
    std::string name; // upper case, as the deck's names
    Kind kind = Kind::Grid;
    std::vector<double> values; // Grid: its values
    double a = 0, b = 0;        // Uniform: [a, b); Normal: mean a, standard deviation b
};

struct Spec {
    std::vector<Axis> axes;  // in the order given (a name at most once)
    std::size_t samples = 0; // draws per grid point when there are random axes
    std::uint64_t seed = 1;
};

struct Plan {
    std::vector<std::string> names;         // every axis' name, in order
    std::vector<std::vector<double>> cases; // cases[i][j]: names[j]'s value in case i+1
};

// The most values one axis may list (its values are made before the plan's case limit is
// applied; a sweep is refused long before this by --max-cases).
constexpr std::size_t kMaxAxisValues = 10'000'000;

// The most cases a plan holds, whatever --max-cases says: the plan keeps every case's values
// in memory (100 million cases of one axis: about 3 GB).
constexpr std::size_t kMaxPlanCases = 100'000'000;

// Reads one axis: "K=0.1:1.0:10", "K=1,2,5", "K=3", "K~U(0.1,1)", "K~N(0.5,0.1)".
// "" or why not.
std::string parse_axis(const std::string& text, Axis& out);

// The plan of a spec; "" or why there is none (no axis, a name twice, random axes without
// samples or samples without random axes, more than `max_cases` or kMaxPlanCases: the real
// count, however large, is in the message).
std::string make_plan(const Spec& spec, Plan& plan, std::size_t max_cases);

// Cases [first, last) of shard k (1-based) of n: contiguous slices in case order, their sizes
// differing by at most one, so shards (and MPI ranks) concatenated are the whole sweep.
std::pair<std::size_t, std::size_t> shard_range(std::size_t cases, std::size_t k, std::size_t n);

// Reads "K/N" (1 <= K <= N); "" or why not.
std::string parse_shard(const std::string& text, std::size_t& k, std::size_t& n);

} // namespace csmp::sweep
