#include "sweep/wire.hpp"

#include <cstdint>
#include <cstring>

namespace csmp::sweep {

namespace {

struct Put {
    std::string& out;
    template <class T> void raw(const T& v) {
        out.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void size(std::size_t n) { raw(static_cast<std::uint64_t>(n)); }
    void text(const std::string& s) {
        size(s.size());
        out += s;
    }
    void numbers(const std::vector<double>& v) {
        size(v.size());
        if (!v.empty()) // (an empty vector's data() may be null)
            out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
    }
};

struct Get {
    const char* p;
    const char* end;
    bool ok = true;
    template <class T> void raw(T& v) {
        if (static_cast<std::size_t>(end - p) < sizeof v) {
            ok = false;
            return;
        }
        std::memcpy(&v, p, sizeof v);
        p += sizeof v;
    }
    std::size_t size() {
        std::uint64_t n = 0;
        raw(n);
        if (n > static_cast<std::uint64_t>(end - p)) ok = false; // no element is under a byte
        return ok ? static_cast<std::size_t>(n) : 0;
    }
    void text(std::string& s) {
        const std::size_t n = size();
        if (!ok) return;
        s.assign(p, n);
        p += n;
    }
    void numbers(std::vector<double>& v) {
        const std::size_t n = size();
        // (n <= the bytes left, so n * 8 cannot overflow)
        if (!ok || n * sizeof(double) > static_cast<std::size_t>(end - p)) {
            ok = false;
            return;
        }
        v.resize(n);
        // memcpy of nothing from or to a null pointer is still undefined: an empty vector's
        // data() may be null.
        if (n > 0) std::memcpy(v.data(), p, n * sizeof(double));
        p += n * sizeof(double);
    }
    // An enumerator's or flag's code: anything else marks the bytes as damaged.
    std::int32_t code(std::int32_t most) {
        std::int32_t v = 0;
        raw(v);
        if (v < 0 || v > most) ok = false;
        return ok ? v : 0;
    }
};

} // namespace

void append(std::string& out, const CaseOutcome& c) {
    Put w{out};
    w.raw(static_cast<std::uint64_t>(c.index));
    w.numbers(c.values);
    w.raw(static_cast<std::int32_t>(c.status));
    w.text(c.failure);
    w.size(c.runs.size());
    for (const auto& r : c.runs) {
        w.raw(static_cast<std::int32_t>(r.number));
        w.text(r.title);
        w.text(r.family);
        w.text(r.method);
        w.size(r.names.size());
        for (const auto& n : r.names)
            w.text(n);
        w.numbers(r.time);
        for (const auto& col : r.columns)
            w.numbers(col);
        w.text(r.finish_variable);
        w.raw(r.finish_value);
        w.raw(r.end_time);
        w.size(r.ranges.size());
        for (const auto& x : r.ranges) {
            w.text(x.name);
            w.raw(x.min);
            w.raw(x.min_time);
            w.raw(x.max);
            w.raw(x.max_time);
        }
        w.raw(static_cast<std::int64_t>(r.steps));
        w.raw(static_cast<std::int64_t>(r.passes));
    }
    w.raw(static_cast<std::int32_t>(c.rendered.done));
    w.text(c.rendered.csv);
    w.text(c.rendered.summary);
    w.text(c.rendered.table);
}

bool read_all(const std::string& bytes, std::vector<CaseOutcome>& out) {
    Get g{bytes.data(), bytes.data() + bytes.size()};
    while (g.ok && g.p < g.end) {
        CaseOutcome c;
        std::uint64_t index = 0; // (a number, not a size: not bounded by the bytes left)
        g.raw(index);
        c.index = static_cast<std::size_t>(index);
        g.numbers(c.values);
        c.status =
            static_cast<CaseStatus>(g.code(static_cast<std::int32_t>(CaseStatus::Cancelled)));
        g.text(c.failure);
        const std::size_t runs = g.size();
        for (std::size_t k = 0; g.ok && k < runs; ++k) {
            RunData r;
            std::int32_t number = 0;
            g.raw(number);
            r.number = number;
            g.text(r.title);
            g.text(r.family);
            g.text(r.method);
            const std::size_t names = g.size();
            for (std::size_t i = 0; g.ok && i < names; ++i)
                g.text(r.names.emplace_back());
            r.printed = r.names.size();
            g.numbers(r.time);
            r.columns.resize(r.names.size());
            for (auto& col : r.columns)
                g.numbers(col);
            r.print_row.assign(r.time.size(), true);
            g.text(r.finish_variable);
            g.raw(r.finish_value);
            g.raw(r.end_time);
            const std::size_t ranges = g.size();
            for (std::size_t i = 0; g.ok && i < ranges; ++i) {
                RangeValue x;
                g.text(x.name);
                g.raw(x.min);
                g.raw(x.min_time);
                g.raw(x.max);
                g.raw(x.max_time);
                r.ranges.push_back(std::move(x));
            }
            std::int64_t steps = 0, passes = 0;
            g.raw(steps);
            g.raw(passes);
            r.steps = static_cast<long>(steps);
            r.passes = static_cast<long>(passes);
            c.runs.push_back(std::move(r));
        }
        c.rendered.done = g.code(1) != 0;
        g.text(c.rendered.csv);
        g.text(c.rendered.summary);
        g.text(c.rendered.table);
        if (g.ok) out.push_back(std::move(c));
    }
    return g.ok;
}

} // namespace csmp::sweep
