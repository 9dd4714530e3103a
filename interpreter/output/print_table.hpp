// The CSMP III print table on stdout (csmp-language.md §5.2):
//
//   TIMER VARIABLES header of the run, the TITLE (or the standard heading), in a deck of several
//   runs "RUN n" and what differs in the run, then
//   up to 9 variables:  one line per print time, TIME then the variables in 14-column fields;
//   10 or more:         transposed, blocks of 9 print times: a TIME line, then one line per
//                       variable with its 9 values.
//   $$$ SIMULATION HALTED FOR FINISH CONDITION <name> <value>  at the end of the run.
#pragma once

#include "output/listing_stream.hpp"
#include "output/writer.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace csmp::output {

class PrintTable final : public Writer {
  public:
    explicit PrintTable(std::FILE* out) : out_(out) {}
    explicit PrintTable(const ListingStream& out) : out_(out) {}

    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override;
    void end_run(const RunEnd& e) override;
    [[nodiscard]] bool failed() const override { return out_.failed(); }
    [[nodiscard]] std::string error() const override { return out_.error(); }
    bool close() override { return out_.flush(); }

    // A deck of several runs: each table's heading names its run, then what differs in it
    // (RunHeader::family), "RUN 2   K = .50000".
    void label_runs(bool on) { label_runs_ = on; }

    // Just the table (no TIMER header, no end line): OUTPUT lists of 6 or more variables.
    void begin_rows(const RunHeader& h);
    void end_rows() { flush_transposed(); }

  private:
    void flush_transposed();
    void put(const std::string& s) { out_.put(s); }

    ListingStream out_;
    std::vector<std::string> names_;
    std::string time_name_ = "TIME"; // RunHeader::time_name
    bool transposed_ = false;
    bool label_runs_ = false;
    std::vector<double> times_;
    std::vector<std::vector<double>> rows_;
};

} // namespace csmp::output
