// A sweep's result files, fed case by case in case order (whole under their names after
// close(), as every csmp result file: io::AtomicFile):
//   --csv FILE      the long table (tables.hpp) as CSV
//   --summary FILE  the summary as CSV
//   --mat FILE      MAT v5, two structs of column vectors: `sweep`, the long table (fields
//                   TIME, CASE, the swept names, RUN, the PRINT variables; NaN where a run does
//                   not print one), and `summary` (CASE, the swept names, RUN, STATUS: 0 ok,
//                   1 failed, 2 cancelled; TIME: when the run ended; the final values;
//                   NAME_MIN/NAME_MAX).
// With FileNames::shard (csmp sweep --shard K/N), each CSV file gets its record FILE.shard
// (shard_record.hpp) once it is whole, for csmp merge.
#pragma once

#include "io/files.hpp"
#include "output/mat_writer.hpp"
#include "sweep/shard_record.hpp"
#include "sweep/tables.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace csmp::sweep {

struct FileNames {
    std::string csv, summary, mat;
    // A shard's record but its `bytes` and `hash` (Files counts them as it writes).
    std::optional<ShardRecord> shard;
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
    // A CSV file and the bytes written to it (their count and hash: its shard record).
    struct Csv {
        std::unique_ptr<io::AtomicFile> file;
        std::uint64_t bytes = 0;
        Fnv1a hash;
        void write(const std::string& text);
        explicit operator bool() const { return file != nullptr; }
    };
    Csv csv_, summary_;
    std::unique_ptr<output::MatWriter> mat_;
    std::vector<std::vector<double>> mat_summary_; // the summary's rows, written at close
    std::vector<double> scratch_;
};

} // namespace csmp::sweep
