// CSV output (decisions.md D11): RUN,TIME,<PRINT variables in PRINT order>, one row per print
// time of every run, numbers written exactly (shortest round-trip form).
//
// The same writer makes PREPAR's data set: RUN,TIME,<PREPAR variables>, one row per output
// time (k*OUTDEL), the S/360 data set for an external plotting program.
//
// A deck may change its PRINT list between runs; the file still has one header: the PRINT
// variables of every run in order of first appearance, and a run leaves the cells of the
// variables it does not print empty.
#pragma once

#include "io/files.hpp"
#include "output/writer.hpp"

#include <memory>
#include <string>
#include <vector>

namespace csmp::output {

class CsvWriter final : public Writer {
  public:
    enum class Source { Print, Prepar };
    // Writes into `file` (an AtomicFile opened, renamed onto its target by close(); or a
    // StringOutput). `sep` is ',' (CSV) or
    // '\t' (TSV).
    // `time_name` heads the TIME column (RENAME TIME=T: "T").
    CsvWriter(std::unique_ptr<io::Output> file, std::vector<std::string> columns, char sep = ',',
              Source source = Source::Print, const std::string& time_name = "TIME");

    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override;
    void end_run(const RunEnd& e) override;
    [[nodiscard]] bool failed() const override { return file_->failed(); }
    [[nodiscard]] std::string error() const override { return file_->error(); }
    bool close() override { return file_->commit(); }

    // The columns for a list of runs' PRINT lists: every name once, in order of first use.
    static std::vector<std::string> union_of(const std::vector<std::vector<std::string>>& lists);

  private:
    std::unique_ptr<io::Output> file_;
    std::vector<std::string> columns_;
    char sep_;
    Source source_;
    bool skip_run_ = false;

    std::vector<int> where_; // per column: index into the run's values, or -1
    int run_ = 1;
    std::string line_;
};

} // namespace csmp::output
