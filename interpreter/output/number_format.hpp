// Number formats of CSMP's printed output and of the data files.
#pragma once

#include <string>

namespace csmp::output {

// A variable in a CSMP III print table: 5 significant digits, fixed point for
// 0.1 <= |v| < 1e5 with the leading zero suppressed (.73770, 1.5000, 10436.), otherwise
// E-format with a 4-decimal mantissa (9.6464E-02); zero prints as ".0".
std::string csmp_value(double v);

// TIME in a print table: 6 significant digits (.500000, 1.00000, 14.5000), zero as ".0".
std::string csmp_time(double t);

// D-format of the TIMER header (1.5625D-02).
std::string csmp_dformat(double v);

// Shortest text that reads back as exactly `v` (std::to_chars), for CSV and TSV files; a
// negative zero is written "0".
std::string exact(double v);

} // namespace csmp::output
