#include "output/fortran_format.hpp"

#include <cmath>
#include <cstdio>

namespace csmp::output {

namespace {

std::string fit(const std::string& s, int w) {
    if (static_cast<int>(s.size()) > w) return std::string(static_cast<std::size_t>(w), '*');
    return std::string(static_cast<std::size_t>(w) - s.size(), ' ') + s;
}

std::string edit_i(double x, int w) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.0f", std::trunc(x));
    return fit(std::string(buf) == "-0" ? "0" : buf, w);
}

// Drops the optional leading zero of "0.xxx" / "-0.xxx" when that is what it takes to fit.
std::string fit_number(std::string s, int w) {
    if (static_cast<int>(s.size()) > w) {
        const std::size_t z = s[0] == '-' ? 1 : 0;
        if (s.compare(z, 2, "0.") == 0) s.erase(z, 1);
    }
    return fit(s, w);
}

std::string edit_f(double x, int w, int d) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.*f", d, x);
    std::string s = buf;
    if (d == 0) s += '.'; // Fw.0 still writes the point
    return fit_number(s, w);
}

// x = 0.d1d2...dd * 10**e, rounded to d digits (d >= 1); digits "d1...dd".
void decimal_form(double x, int d, std::string& digits, int& e) {
    if (x == 0) {
        digits.assign(static_cast<std::size_t>(d), '0');
        e = 0;
        return;
    }
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.*e", d - 1, std::fabs(x)); // correctly rounded
    const std::string s = buf;
    const std::size_t ep = s.find('e');
    digits.clear();
    for (std::size_t i = 0; i < ep; ++i) {
        if (s[i] != '.') digits += s[i];
    }
    e = std::stoi(s.substr(ep + 1)) + 1;
}

// Fortran's E: a mantissa in [0.1, 1), d digits, the exponent as E+xx.
std::string edit_e(double x, int w, int d) {
    if (!std::isfinite(x)) return fit(std::isnan(x) ? "NaN" : (x > 0 ? "Inf" : "-Inf"), w);
    std::string digits;
    int e = 0;
    if (d == 0) {
        decimal_form(x, 1, digits, e);
        digits.clear();
    } else {
        decimal_form(x, d, digits, e);
    }
    char ex[16];
    std::snprintf(ex, sizeof ex, "E%c%02d", e < 0 ? '-' : '+', std::abs(e));
    return fit_number(std::string(x < 0 ? "-" : "") + "0." + digits + ex, w);
}

// G: F when the value rounded to d digits has 0..d digits before the point, else E.
std::string edit_g(double x, int w, int d) {
    if (!std::isfinite(x) || d < 1) return edit_e(x, w, d);
    std::string digits;
    int e = 0;
    decimal_form(x, d, digits, e);
    if (x == 0 || (e >= 0 && e <= d)) return edit_f(x, w - 4, d - (x == 0 ? 1 : e)) + "    ";
    return edit_e(x, w, d);
}

bool is_edit(char k) {
    return k == 'I' || k == 'F' || k == 'E' || k == 'G';
}

} // namespace

std::string format_record(const std::vector<fortran::FormatItem>& format, const double* values,
                          int n) {
    std::vector<std::string> records(1);
    bool any_edit = false;
    for (const auto& it : format)
        any_edit = any_edit || is_edit(it.kind);
    int next = 0;
    for (bool first = true; first || (next < n && any_edit); first = false) {
        if (!first) records.emplace_back(); // format reversion: a new record
        for (const auto& it : format) {
            std::string& r = records.back();
            if (is_edit(it.kind)) {
                if (next >= n) break;
                const double x = values[next++];
                switch (it.kind) {
                case 'I': r += edit_i(x, it.width); break;
                case 'F': r += edit_f(x, it.width, it.decimals); break;
                case 'E': r += edit_e(x, it.width, it.decimals); break;
                default: r += edit_g(x, it.width, it.decimals); break;
                }
            } else if (it.kind == 'L') {
                r += it.text;
            } else if (it.kind == 'X') {
                r.append(static_cast<std::size_t>(it.width), ' ');
            } else if (it.kind == '/') {
                records.emplace_back();
            }
        }
    }
    std::string out;
    for (const auto& r : records) {
        const char control = r.empty() ? ' ' : r[0];
        if (control == '0' || control == '1') out += '\n';
        out += r.empty() ? r : r.substr(1);
        out += '\n';
    }
    return out;
}

void write_formatted(ListingStream& out, const std::vector<fortran::FormatItem>& format,
                     const double* values, int n) {
    out.put(format_record(format, values, n));
}

} // namespace csmp::output
