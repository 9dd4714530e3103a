// `--mat FILE`: every run's output in one MAT v5 file, for MATLAB, Octave or SciPy: a struct per
// run, `run1`, `run2`, ..., with a column vector TIME and one per PRINT and OUTPUT/PRTPLT
// variable (the values at every output row; names not valid as MATLAB identifiers have other
// characters replaced: C(1) is C_1), and `title`, the run's TITLE as a char row.
//
// Written directly (MAT-File Format, level 5: 128-byte header, then one miMATRIX element per
// run), so csmp does not load libmatio and HDF5 at start-up; the tests read the file back with
// libmatio. Memory does not grow with a run's length: rows go to an unlinked scratch file beside
// the target as they come, and at the end of each run one pass over it writes each column into
// its place in the struct. The file itself is an io::AtomicFile: whole under its name after
// close(), with every run that ended (an interrupted run ends with its rows so far).
#pragma once

#include "io/files.hpp"
#include "output/writer.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace csmp::output {

class MatWriter final : public Writer {
  public:
    explicit MatWriter(std::string path);
    ~MatWriter() override;
    MatWriter(const MatWriter&) = delete;
    MatWriter& operator=(const MatWriter&) = delete;

    // Makes the temporary file and writes the header; false (error() set) when it cannot.
    bool open();
    void begin_run(const RunHeader& h) override;
    void row(double time, const std::vector<double>& values, RowKind kind) override;
    void end_run(const RunEnd& e) override;
    [[nodiscard]] bool failed() const override { return !error_.empty(); }
    [[nodiscard]] std::string error() const override { return error_; }
    // Renames the finished file onto its path.
    bool close() override;

    // The struct the next run is written as, instead of `runN` (a sweep's `sweep`, `summary`).
    void name_next_struct(std::string name) { struct_name_ = std::move(name); }

    // A MATLAB identifier for a CSMP name (at most 63 characters).
    static std::string field_name(const std::string& csmp_name);

  private:
    void fail(const std::string& why);
    void write_run();

    io::AtomicFile file_;
    std::FILE* rows_ = nullptr; // the current run's rows, row-major doubles (scratch)
    int run_ = 0;
    std::string title_;
    std::vector<std::string> names_; // TIME first
    long long count_ = 0;            // rows of the current run
    std::string error_;
    std::string struct_name_;
};

} // namespace csmp::output
