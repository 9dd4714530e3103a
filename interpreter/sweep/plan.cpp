#include "sweep/plan.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>
#include <set>

namespace csmp::sweep {

namespace {

std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a])))
        ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1])))
        --b;
    return s.substr(a, b - a);
}

bool number(const std::string& text, double& v) {
    const std::string t = trim(text);
    if (t.empty()) return false;
    // strtod, not from_chars: the WebAssembly build's libc++ has no floating from_chars.
    // (csmp never changes the C locale, so the decimal point is '.'.)
    char* end = nullptr;
    v = std::strtod(t.c_str(), &end);
    return end == t.c_str() + t.size() && std::isfinite(v) &&
           (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '+' || t[0] == '-' ||
            t[0] == '.');
}

bool whole(const std::string& text, std::size_t& v) {
    const std::string t = trim(text);
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out(1);
    for (char c : s) {
        if (c == sep)
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

bool valid_name(const std::string& n) {
    if (n.empty() || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
    for (char c : n) { // a name, or an element as --set takes it: A(3), T(1,2)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '(' && c != ')' && c != ',')
            return false;
    }
    return true;
}

// SplitMix64 (Steele, Lea, Flood 2014): a 64-bit state stepped by the golden gamma and
// mixed; case i starts from mix(seed) ^ mix(i) so every case has a stream of its own.
struct SplitMix {
    std::uint64_t state;
    static std::uint64_t mix(std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    std::uint64_t next() { return mix(state += 0x9e3779b97f4a7c15ULL); }
    // Uniform on [0, 1) with 53 random bits.
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// One draw. Normal: Box-Muller, u1 in (0, 1] so the logarithm is finite.
double draw(const Axis& a, SplitMix& g) {
    if (a.kind == Axis::Kind::Uniform) return a.a + (a.b - a.a) * g.unit();
    const double u1 = 1.0 - g.unit(), u2 = g.unit();
    return a.a + a.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// The largest |z| Box-Muller gives: u1 = 1 - unit() is at least 2^-53 and |cos| <= 1, so
// |z| <= sqrt(-2 ln 2^-53) = sqrt(106 ln 2) = 8.5718...; 8.6 bounds it with room for rounding.
constexpr double kMaxNormalDeviate = 8.6;

// The decimal digits of n * f, n given as digits (schoolbook multiplication): the real case
// count of a sweep too large for any integer type, for the message that refuses it.
std::string times(const std::string& n, std::uint64_t f) {
    std::string out;
    unsigned __int128 carry = 0;
    for (std::size_t k = n.size(); k-- > 0;) {
        carry += static_cast<unsigned __int128>(n[k] - '0') * f;
        out += static_cast<char>('0' + static_cast<int>(carry % 10));
        carry /= 10;
    }
    for (; carry > 0; carry /= 10)
        out += static_cast<char>('0' + static_cast<int>(carry % 10));
    while (out.size() > 1 && out.back() == '0')
        out.pop_back();
    return {out.rbegin(), out.rend()};
}

} // namespace

std::string parse_axis(const std::string& text_in, Axis& out) {
    const std::string text = trim(text_in);
    out = Axis{};
    const auto eq = text.find('='), tilde = text.find('~');
    const auto at = std::min(eq, tilde);
    if (at == std::string::npos)
        return "'" + text + "': want NAME=VALUES (K=0.1:1:10, K=1,2,5) or NAME~U(a,b) / N(m,s)";
    for (char c : trim(text.substr(0, at)))
        out.name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (!valid_name(out.name)) return "'" + text + "': '" + out.name + "' is not a name";
    const std::string rest = trim(text.substr(at + 1));
    if (at == tilde) {
        // NAME~U(a,b) or NAME~N(m,s)
        const char kind =
            rest.empty() ? '\0'
                         : static_cast<char>(std::toupper(static_cast<unsigned char>(rest[0])));
        const auto open = rest.find('(');
        if ((kind != 'U' && kind != 'N') || open != 1 || rest.back() != ')')
            return "'" + text + "': a distribution is U(low,high) or N(mean,sd)";
        const auto args = split(rest.substr(2, rest.size() - 3), ',');
        if (args.size() != 2 || !number(args[0], out.a) || !number(args[1], out.b))
            return "'" + text + "': " + (kind == 'U' ? "U(low,high)" : "N(mean,sd)") +
                   " wants two finite numbers";
        out.kind = kind == 'U' ? Axis::Kind::Uniform : Axis::Kind::Normal;
        if (out.kind == Axis::Kind::Uniform && !(out.a < out.b))
            return "'" + text + "': U(low,high) wants low < high";
        if (out.kind == Axis::Kind::Normal && !(out.b > 0))
            return "'" + text + "': N(mean,sd) wants sd > 0";
        // Every draw must be a finite number: a + (b - a) u for u in [0, 1) is within [a, b]
        // when b - a is finite; m + s z with |z| < 8.6 (kMaxNormalDeviate) when |m| + 8.6 s is.
        if (out.kind == Axis::Kind::Uniform && !std::isfinite(out.b - out.a))
            return fmt::format("'{}': U({},{}) is wider than the largest number ({}): its "
                               "draws would overflow",
                               text, out.a, out.b, std::numeric_limits<double>::max());
        if (out.kind == Axis::Kind::Normal &&
            !std::isfinite(std::fabs(out.a) + kMaxNormalDeviate * out.b))
            return fmt::format("'{}': N({},{}) can draw beyond the largest number ({}): |mean| "
                               "+ {} sd must be finite",
                               text, out.a, out.b, std::numeric_limits<double>::max(),
                               kMaxNormalDeviate);
        return "";
    }
    if (const auto parts = split(rest, ':'); parts.size() == 3) {
        // FIRST:LAST:COUNT, evenly spaced, both ends included exactly.
        double first = 0, last = 0;
        std::size_t n = 0;
        if (!number(parts[0], first) || !number(parts[1], last) || !whole(parts[2], n) || n < 1)
            return "'" + text + "': FIRST:LAST:COUNT wants two numbers and a count >= 1";
        if (n > kMaxAxisValues)
            return "'" + text + "': more than " + std::to_string(kMaxAxisValues) +
                   " values on one axis";
        if (n == 1 && first != last)
            return "'" + text + "': one value between two different ends; give COUNT >= 2";
        for (std::size_t i = 0; i < n; ++i)
            out.values.push_back(i + 1 == n ? last
                                            : first + (last - first) * static_cast<double>(i) /
                                                          static_cast<double>(n - 1));
        return "";
    } else if (parts.size() != 1) {
        return "'" + text + "': a range is FIRST:LAST:COUNT";
    }
    for (const auto& v : split(rest, ',')) {
        double x = 0;
        if (!number(v, x)) return "'" + text + "': '" + trim(v) + "' is not a finite number";
        out.values.push_back(x);
    }
    return "";
}

std::string make_plan(const Spec& spec, Plan& plan, std::size_t max_cases) {
    plan = Plan{};
    if (spec.axes.empty()) return "nothing to sweep: give --set NAME=VALUES or NAME~DIST";
    std::set<std::string> seen;
    std::vector<const Axis*> grid, random;
    for (const auto& a : spec.axes) {
        if (!seen.insert(a.name).second) return a.name + " is swept twice";
        if (a.kind == Axis::Kind::Grid && a.values.empty()) return a.name + " has no values";
        (a.kind == Axis::Kind::Grid ? grid : random).push_back(&a);
        plan.names.push_back(a.name);
    }
    if (!random.empty() && spec.samples == 0)
        return random.front()->name + " has a distribution: say how many draws with --sample N";
    if (random.empty() && spec.samples > 0)
        return "--sample " + std::to_string(spec.samples) +
               " without a distribution (NAME~U(a,b) or NAME~N(m,s))";
    // The count: samples times every grid axis' size, multiplied with an overflow check; past
    // 2^64 - 1 (or the limit) it is refused with its real value, multiplied out in decimal.
    const std::size_t limit = std::min(max_cases, kMaxPlanCases);
    std::vector<std::uint64_t> factors;
    if (!random.empty()) factors.push_back(spec.samples);
    for (const auto* a : grid)
        factors.push_back(a->values.size());
    std::uint64_t n64 = 1;
    bool overflow = false;
    for (const auto f : factors)
        overflow = overflow || __builtin_mul_overflow(n64, f, &n64);
    if (overflow || n64 > limit) {
        std::string digits = "1";
        for (const auto f : factors)
            digits = times(digits, f);
        return "the sweep has " + digits + " cases, more than the limit of " +
               std::to_string(limit) +
               (limit < max_cases ? " (the most a plan holds, whatever --max-cases)" : "");
    }
    const auto n = static_cast<std::size_t>(n64);
    const std::size_t per_point = random.empty() ? 1 : std::max<std::size_t>(1, spec.samples);
    plan.cases.assign(n, std::vector<double>(spec.axes.size()));
    for (std::size_t i = 0; i < n; ++i) {
        // The grid point (first axis slowest), then the draws of case i.
        std::size_t point = i / per_point;
        for (std::size_t j = spec.axes.size(); j-- > 0;) {
            const Axis& a = spec.axes[j];
            if (a.kind != Axis::Kind::Grid) continue;
            plan.cases[i][j] = a.values[point % a.values.size()];
            point /= a.values.size();
        }
        SplitMix g{SplitMix::mix(spec.seed) ^ SplitMix::mix(i + 1)};
        for (std::size_t j = 0; j < spec.axes.size(); ++j) {
            if (spec.axes[j].kind == Axis::Kind::Grid) continue;
            plan.cases[i][j] = draw(spec.axes[j], g);
            // (parse_axis refuses parameters that could draw past DBL_MAX; a hand-made Axis
            // is checked here)
            if (!std::isfinite(plan.cases[i][j])) {
                const auto bad = plan.cases[i][j];
                plan = Plan{};
                return fmt::format("case {}: {} drew {}, not a finite number", i + 1,
                                   spec.axes[j].name, bad);
            }
        }
    }
    return "";
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t cases, std::size_t k, std::size_t n) {
    const std::size_t base = cases / n, extra = cases % n, i = k - 1;
    const std::size_t first = i * base + std::min(i, extra);
    return {first, first + base + (i < extra ? 1 : 0)};
}

std::string parse_shard(const std::string& text, std::size_t& k, std::size_t& n) {
    const auto slash = text.find('/');
    if (slash == std::string::npos || !whole(text.substr(0, slash), k) ||
        !whole(text.substr(slash + 1), n) || k < 1 || n < 1 || k > n)
        return "--shard wants K/N with 1 <= K <= N, not '" + text + "'";
    return "";
}

} // namespace csmp::sweep
