// The writers the API adds to a run: one keeping every output row as columns of numbers
// (RunData), one calling the host's progress function about ten times a second.
#pragma once

#include "api/csmp.hpp"
#include "output/writer.hpp"

#include <chrono>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace csmp::api {

class Recorder final : public output::Writer {
  public:
    // `stairs`: the model's names whose values are held between samples.
    // `keep_values`: false keeps only each run's header (names, title), not its rows.
    Recorder(std::vector<RunData>& runs, const std::set<std::string>& stairs, bool keep_values)
        : runs_(runs), stairs_(stairs), keep_(keep_values) {}
    void begin_run(const output::RunHeader& h) override;
    void row(double time, const std::vector<double>& values, output::RowKind kind) override;
    void end_run(const output::RunEnd& e) override;

  private:
    std::vector<RunData>& runs_;
    const std::set<std::string>& stairs_;
    bool keep_;
};

class ProgressCallback final : public output::Writer {
  public:
    explicit ProgressCallback(std::function<void(int, double, double)> f) : f_(std::move(f)) {}
    void begin_run(const output::RunHeader& h) override;
    void row(double time, const std::vector<double>& values, output::RowKind kind) override;
    void end_run(const output::RunEnd& e) override;

  private:
    using Clock = std::chrono::steady_clock;
    std::function<void(int, double, double)> f_;
    int run_ = 1;
    double fintim_ = 0;
    Clock::time_point last_;
};

} // namespace csmp::api
