#include "output/number_format.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace csmp::output {

namespace {

// Fixed point with `digits` significant digits when 0.1 <= |v| < 10**digits... as CSMP's
// G-style edit; the decimal exponent is taken after rounding so 99999.7 becomes 1.0000E+05.
std::string g_style(double v, int digits, double upper) {
    if (v == 0.0) return ".0";
    if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "Inf" : "-Inf");
    std::string e = fmt::format("{:.{}E}", v, digits - 1);
    int exp10 = std::stoi(e.substr(e.find('E') + 1));
    double mag = std::fabs(v);
    if (mag >= 0.1 && exp10 >= -1 && std::pow(10.0, exp10) < upper) {
        int decimals = digits - 1 - exp10;
        std::string f = fmt::format("{:.{}f}", v, decimals < 0 ? 0 : decimals);
        if (decimals <= 0) f += '.';
        // Suppress the leading zero: 0.73770 -> .73770, -0.5 -> -.50000
        if (f.rfind("0.", 0) == 0)
            f.erase(0, 1);
        else if (f.rfind("-0.", 0) == 0)
            f.erase(1, 1);
        return f;
    }
    // E-format: mantissa with digits-1 decimals, exponent sign and at least two digits.
    return fmt::format("{:.{}E}", v, digits - 1);
}

} // namespace

std::string csmp_value(double v) {
    return g_style(v, 5, 1.0e5);
}

std::string csmp_time(double t) {
    return g_style(t, 6, 1.0e6);
}

std::string csmp_dformat(double v) {
    std::string e = fmt::format("{:.4E}", v);
    auto p = e.find('E');
    if (p != std::string::npos) e[p] = 'D';
    return e;
}

std::string exact(double v) {
    // A negative zero (QNTZR(0.01, 0), -X at X=0) is written as 0: it compares equal to 0 and
    // reads back equal, and "-0" in a table only misleads.
    v += 0.0;
#if defined(__cpp_lib_to_chars)
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
#else
    // The WebAssembly build: emscripten 3.1.6's libc++ 13 has no std::to_chars for double. The
    // same text from fmt's shortest digits, laid out as to_chars lays them out: fixed or with an
    // exponent, whichever is shorter (fixed on a tie; an integer in fixed with all its digits,
    // as %f), the exponent signed, two digits at least. (Checked against libstdc++'s to_chars
    // on 15 million doubles: no difference.)
    if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
    if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
    if (v == 0) return std::signbit(v) ? "-0" : "0";
    const std::string s = fmt::format("{}", std::fabs(v));
    const std::size_t e = s.find('e');
    const std::string mantissa = s.substr(0, e);
    const std::size_t dot = mantissa.find('.');
    std::string digits = mantissa;
    int point = static_cast<int>(dot == std::string::npos ? mantissa.size() : dot);
    if (dot != std::string::npos) digits.erase(dot, 1);
    const std::size_t lead = digits.find_first_not_of('0');
    digits.erase(0, lead);
    point -= static_cast<int>(lead);
    digits.erase(digits.find_last_not_of('0') + 1);
    const int x = point - 1 + (e == std::string::npos ? 0 : std::stoi(s.substr(e + 1)));
    const int n = static_cast<int>(digits.size()); // v = d.ddd * 10^x, n digits
    std::string sci = digits.substr(0, 1) + (n > 1 ? "." + digits.substr(1) : "") +
                      fmt::format("e{}{:02}", x < 0 ? '-' : '+', x < 0 ? -x : x);
    std::string fixed;
    if (x < 0)
        fixed = "0." + std::string(static_cast<std::size_t>(-x - 1), '0') + digits;
    else if (n <= x + 1)
        fixed = fmt::format("{:.0f}", std::fabs(v));
    else
        fixed = digits.substr(0, static_cast<std::size_t>(x + 1)) + "." +
                digits.substr(static_cast<std::size_t>(x + 1));
    return (v < 0 ? "-" : "") + (fixed.size() <= sci.size() ? fixed : sci);
#endif
}

} // namespace csmp::output
