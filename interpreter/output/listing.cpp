#include "output/listing.hpp"

namespace csmp::output {

void Listing::begin_run(const RunHeader& h) {
    table_.begin_run(h);
    plots_.begin_run(h);
}

void Listing::row(double time, const std::vector<double>& values, RowKind kind) {
    table_.row(time, values, kind);
    plots_.row(time, values, kind);
}

void Listing::end_run(const RunEnd& e) {
    table_.end_rows(); // the last partial block of a transposed table, before the plots
    plots_.end_run(e);
    table_.end_run(e); // the closing line (end_rows left no block for it to print)
}

bool Listing::failed() const {
    return table_.failed() || plots_.failed();
}

std::string Listing::error() const {
    return table_.failed() ? table_.error() : plots_.error();
}

bool Listing::close() {
    const bool table_ok = table_.close();
    return plots_.close() && table_ok;
}

} // namespace csmp::output
