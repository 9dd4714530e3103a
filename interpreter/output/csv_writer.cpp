#include "output/csv_writer.hpp"

#include "output/number_format.hpp"

#include <algorithm>

namespace csmp::output {

CsvWriter::CsvWriter(std::unique_ptr<io::Output> file, std::vector<std::string> columns, char sep,
                     Source source, const std::string& time_name)
    : file_(std::move(file)), columns_(std::move(columns)), sep_(sep), source_(source) {
    std::string header = "RUN";
    header += sep_;
    header += time_name;
    for (const auto& n : columns_) {
        header += sep_;
        // A two-dimensional element, A(1,2), holds the separator: quoted, as RFC 4180 does.
        if (n.find(sep_) != std::string::npos)
            header += '"' + n + '"';
        else
            header += n;
    }
    header += '\n';
    file_->write(header);
}

std::vector<std::string> CsvWriter::union_of(const std::vector<std::vector<std::string>>& lists) {
    std::vector<std::string> out;
    for (const auto& l : lists) {
        for (const auto& n : l) {
            if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
        }
    }
    return out;
}

void CsvWriter::begin_run(const RunHeader& h) {
    run_ = h.run;
    where_.assign(columns_.size(), -1);
    // A row holds the PRINT values, then the recorded ones (plotted or prepared, not printed).
    std::vector<std::string> in_row = h.names;
    in_row.insert(in_row.end(), h.recorded.begin(), h.recorded.end());
    const auto& wanted = source_ == Source::Print ? h.names : h.prepar;
    skip_run_ = source_ == Source::Prepar && h.prepar.empty(); // a run without PREPAR
    for (std::size_t c = 0; c < columns_.size(); ++c) {
        if (std::find(wanted.begin(), wanted.end(), columns_[c]) == wanted.end()) continue;
        auto it = std::find(in_row.begin(), in_row.end(), columns_[c]);
        if (it != in_row.end()) where_[c] = static_cast<int>(it - in_row.begin());
    }
}

void CsvWriter::row(double time, const std::vector<double>& values, RowKind kind) {
    if (skip_run_ || !(source_ == Source::Print ? kind.printed : kind.output)) return;

    line_ = std::to_string(run_);
    line_ += sep_;
    line_ += exact(time);
    for (int w : where_) {
        line_ += sep_;
        if (w >= 0) line_ += exact(values[static_cast<std::size_t>(w)]);
    }
    line_ += '\n';
    file_->write(line_);
}

void CsvWriter::end_run(const RunEnd&) {}

} // namespace csmp::output
