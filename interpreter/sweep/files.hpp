// A sweep's result files, fed case by case in case order (whole under their names after
// close(), as every csmp result file: io::AtomicFile):
//   --csv FILE      the long table (tables.hpp) as CSV
//   --summary FILE  the summary as CSV
//   --mat FILE      MAT v5, two structs of column vectors: `sweep`, the long table (fields
//                   TIME, CASE, the swept names, RUN, the PRINT variables; NaN where a run does
//                   not print one), and `summary` (CASE, the swept names, RUN, STATUS: 0 ok,
//                   1 failed, 2 cancelled; TIME: when the run ended; the final values;
//                   NAME_MIN/NAME_MAX).
#pragma once

#include "io/files.hpp"
#include "output/mat_writer.hpp"
#include "sweep/tables.hpp"

#include <memory>
#include <string>
#include <vector>

namespace csmp::sweep {

struct FileNames {
    std::string csv, summary, mat;
};

class Files {
  public:
    Files(Layout layout, FileNames names) : layout_(std::move(layout)), names_(std::move(names)) {}
    // Makes the files (their temporaries) and writes the headers; false with `why`.
    bool open(std::string& why);
    // The case's rows as text for the files asked for (its CSV rows need RunnerOptions::csv),
    // from its summary rows; safe on any thread (RunnerOptions::prepare).
    [[nodiscard]] CaseOutcome::Rendered render(const CaseOutcome& c,
                                               const std::vector<SummaryRow>& rows) const;
    // Writes the case: its rendered rows, else renders them now.
    void take(const CaseOutcome& c);
    // Completes every file; false with `why` (the first failure) when one cannot be written.
    bool close(std::string& why);

  private:
    Layout layout_;
    FileNames names_;
    std::unique_ptr<io::AtomicFile> csv_, summary_;
    std::unique_ptr<output::MatWriter> mat_;
    std::vector<std::vector<double>> mat_summary_; // the summary's rows, written at close
    std::vector<double> scratch_;
};

} // namespace csmp::sweep
