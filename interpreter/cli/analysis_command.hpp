// `csmp linearize` and `csmp margins` (control-law analysis, docs/analysis.md), and the step
// metrics table of `csmp run --stepinfo`.
#pragma once

#include "api/csmp.hpp"
#include "cli/common.hpp"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace csmp::cli {

class AnalysisCommands {
  public:
    // Adds the subcommands to `app`.
    explicit AnalysisCommands(CLI::App& app);
    // Whether the command line chose one of them (after parsing).
    [[nodiscard]] bool chosen() const;
    // Runs the chosen one: 0, 64 (a bad request), 65 (the deck), 74 (the --json file).
    int run(const Loading& how) const;

  private:
    CLI::App* linearize_ = nullptr;
    CLI::App* margins_ = nullptr;
    std::string deck_, json_;
    std::vector<std::string> inputs_, outputs_;
    std::string open_;
    double at_ = 0;
};

// `csmp run --stepinfo [--from T0]`: the metrics of every PRINT variable, after the listing.
void print_step_info(const Result& result, double from, std::FILE* to);

} // namespace csmp::cli
