// Case outcomes as bytes, for sending them between MPI ranks: the numbers' bits as they are
// (the ranks are one build on one kind of machine: same byte order and doubles), so what
// rank 0 writes equals what the ranks computed, bit for bit.
#pragma once

#include "sweep/runner.hpp"

#include <string>
#include <vector>

namespace csmp::sweep {

void append(std::string& out, const CaseOutcome& c);
// Reads every outcome of `bytes`; false when they are damaged (cut short, a length past the
// end, a status or flag out of range). What it reads, appended again, is the bytes it read.
bool read_all(const std::string& bytes, std::vector<CaseOutcome>& out);

} // namespace csmp::sweep
