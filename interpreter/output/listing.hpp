// The listing of a run (stdout, or the text a host receives): the print table and the
// printer plots written to one stream, in the order CSMP III printed them:
//
//   the TIMER header and heading, every print row (in a transposed table, every block of 9
//   print times, the last partial block too), then the printer plots and the RANGE table,
//   then "$$$ SIMULATION HALTED FOR FINISH CONDITION ...".
//
// The two writers share the stream, so the order is this one writer's to keep: as two
// writers ended one after the other, the plots came before the table's closing line, but
// also before the table's last partial block, which the table prints at its end.
#pragma once

#include "output/print_table.hpp"
#include "output/printer_plot.hpp"

namespace csmp::output {

class Listing final : public Writer {
  public:
    explicit Listing(const ListingStream& out) : table_(out), plots_(out.same_target()) {}

    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override;
    void end_run(const RunEnd& e) override;
    [[nodiscard]] bool failed() const override;
    [[nodiscard]] std::string error() const override;
    bool close() override;

    // A deck of several runs: each table's heading names its run (PrintTable::label_runs).
    void label_runs(bool on) { table_.label_runs(on); }

  private:
    PrintTable table_;
    PrinterPlots plots_;
};

} // namespace csmp::output
