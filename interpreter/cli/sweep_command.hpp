// `csmp sweep` (a grid or a Monte Carlo sample of one deck, on threads, MPI ranks or batch
// shards) and `csmp merge` (shard files joined).
#pragma once

#include "cli/common.hpp"
#include "cli/output_checks.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace csmp::cli {

struct SweepArgs {
    std::string deck;
    std::vector<std::string> axes; // --set NAME=VALUES | NAME~DIST
    std::size_t samples = 0;       // --sample N
    std::uint64_t seed = 1;        // --seed S
    unsigned jobs = 0;             // --jobs J (0: a thread per core; 1 per rank under MPI)
    bool jobs_given = false;
    std::string csv, summary, mat; // result files
    std::string shard;             // --shard K/N
    std::vector<std::string> show; // --show A,B: finals printed in the table
    bool quiet = false;            // --quiet: no table on stdout
    bool locate_finish = false;
    std::size_t max_cases = 1000000;
};

// `paths`: the deck, modules and result files (checked again once the deck's INCLUDEs are
// known).
int sweep_command(const SweepArgs& args, Loading how, ResultPaths paths);
// The output may not be one of the inputs (exit 64, nothing written).
int merge_command(const std::string& output, const std::vector<std::string>& inputs);

} // namespace csmp::cli
