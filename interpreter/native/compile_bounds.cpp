#include "native/compile_bounds.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace csmp::native {

namespace {

// `name`'s value as a number in (0, max]: true and `out` set, or true and `out` unchanged when
// the variable is unset or empty; false (with `why`) when it is not such a number.
bool positive(const char* name, double max, bool whole, const char* unit, double& out,
              std::string& why) {
    const char* v = std::getenv(name);
    if (!v || !*v) return true;
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(v, &end);
    const bool ok = end != v && *end == '\0' && errno == 0 && std::isfinite(x) && x > 0 &&
                    x <= max && (!whole || x == std::floor(x));
    if (!ok) {
        why = whole ? fmt::format("{}='{}' is not a whole number of {} from 1 to {:.0f}", name, v,
                                  unit, max)
                    : fmt::format("{}='{}' is not a number of {} above 0 and at most {:.0f}", name,
                                  v, unit, max);
        return false;
    }
    out = x;
    return true;
}

} // namespace

std::optional<CompileBounds> compile_bounds(std::string& why) {
    CompileBounds b;
    double seconds = b.seconds;
    auto megabytes = static_cast<double>(b.megabytes);
    auto instructions = static_cast<double>(b.instructions);
    // The maxima keep the conversions exact: a day of compiling; 2^40 MB (shifted into bytes
    // it still fits 64 bits); 2^31 instructions.
    if (!positive("CSMP_COMPILE_TIMEOUT", 86400, false, "seconds", seconds, why) ||
        !positive("CSMP_COMPILE_MEMORY", 1099511627776.0, true, "megabytes", megabytes, why) ||
        !positive("CSMP_COMPILE_MAX_INSTRUCTIONS", 2147483648.0, true, "instructions", instructions,
                  why)) {
        return std::nullopt;
    }
    b.seconds = seconds;
    b.megabytes = static_cast<std::size_t>(megabytes);
    b.instructions = static_cast<std::size_t>(instructions);
    return b;
}

} // namespace csmp::native
