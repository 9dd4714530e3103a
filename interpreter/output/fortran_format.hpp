// Formatted WRITE (Fortran IV FORMAT) for the deck's subprograms: enough for TERMINAL reports.
#pragma once

#include "fortran/subprogram.hpp"
#include "output/listing_stream.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace csmp::output {

// One record list of `values` through `format` (FORMAT items, fortran::FormatItem):
//  - 'text' and nH literals, nX blanks, / a new record;
//  - Iw (INTEGER part, right-justified), Fw.d, Ew.d (0.ddddE+xx), Gw.d (F when 0.1 <= |x| <
//    10**d, else E); a value that does not fit its width prints as w asterisks;
//  - when values remain at the end of the format, the record ends and the format starts again
//    (format reversion, without groups); output stops at the first edit descriptor after the
//    last value.
// The first character of every record is line-printer carriage control, as on the 1403: blank
// (one line), '0' (a blank line first), '1' (a new page, shown as a blank line), '+' (read as
// blank).
std::string format_record(const std::vector<fortran::FormatItem>& format, const double* values,
                          int n);
void write_formatted(ListingStream& out, const std::vector<fortran::FormatItem>& format,
                     const double* values, int n);

} // namespace csmp::output
