// RENAME's names in the output: a writer wrapped in RenamedWriter sees each run's heading with
// the deck's names for the renamed system variables (RENAME TIME=T, DELT=H: the TIME column
// headed T, a printed DELT headed H). The rows are unchanged: only the names differ.
#pragma once

#include "output/writer.hpp"

#include <map>
#include <string>
#include <vector>

namespace csmp::output {

// `names`: system name -> the deck's ("TIME" -> "T"), as cards::Renames.
using NameMap = std::map<std::string, std::string>;

// The deck's name for `name` (itself when it is not renamed).
std::string renamed(const NameMap& names, const std::string& name);
std::vector<std::string> renamed(const NameMap& names, std::vector<std::string> list);

class RenamedWriter final : public Writer {
  public:
    RenamedWriter(Writer* inner, NameMap names);

    // PRINT, recorded, PREPAR and plotted names renamed, the TIME heading set; TIME in a plot
    // request stays TIME (the plot writers' name for the time axis).
    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override {
        inner_->row(time, values, kind);
    }
    void step(double time, const std::vector<double>& values) override {
        inner_->step(time, values);
    }
    void end_run(const RunEnd& e) override;
    [[nodiscard]] bool failed() const override { return inner_->failed(); }
    [[nodiscard]] std::string error() const override { return inner_->error(); }
    bool close() override { return inner_->close(); }

  private:
    Writer* inner_;
    NameMap names_;
};

} // namespace csmp::output
