// explain_text: the sort explained in words (explain.hpp). Lines stay under 80 columns where
// the deck's own cards allow: a student reads it in a terminal.
#include "explain/dependency_graph.hpp"
#include "explain/explain.hpp"
#include "explain/statement_text.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>

namespace csmp::explain {

namespace {

constexpr std::size_t kWhereColumn = 52; // "line N" of a statement's first line starts here
constexpr std::size_t kWidth = 78;       // lists wrap here
const std::string kIndent(7, ' ');       // a statement's detail lines

std::string number(int node) {
    return "#" + std::to_string(node + 1);
}

// `left`, then `right` at kWhereColumn (two blanks after a long `left`; under it when the
// line would pass 80 columns).
std::string with_where(const std::string& left, const std::string& right) {
    if (left.size() + 2 + right.size() > 80) return left + "\n" + kIndent + right + "\n";
    const std::size_t pad = left.size() + 2 > kWhereColumn ? 2 : kWhereColumn - left.size();
    return left + std::string(pad, ' ') + right + "\n";
}

// "head item, item, ..." wrapped at kWidth under the first item.
std::string wrapped(const std::string& head, const std::vector<std::string>& items) {
    std::string out = head;
    const std::string under(head.size(), ' ');
    std::string cur = head;
    for (std::size_t k = 0; k < items.size(); ++k) {
        const std::string item = items[k] + (k + 1 < items.size() ? "," : "");
        if (cur.size() > under.size() && cur.size() + 1 + item.size() > kWidth) {
            out += "\n" + under;
            cur = under;
        } else if (cur.size() > under.size()) {
            out += " ";
            cur += " ";
        }
        out += item;
        cur += item;
    }
    return out + "\n";
}

class Writer {
  public:
    Writer(const pipeline::Translation& t, const Graph& g) : t_(t), g_(g) {}

    std::string run() {
        out_ += fmt::format("THE SORT EXPLAINED: {}\n\n", t_.sink.file());
        out_ += "csmp runs INITIAL once, then DYNAMIC in every pass, each in the order below\n"
                "(the OUTPUT VARIABLE SEQUENCE). A statement stands after every statement that\n"
                "computes a name it reads. Integrator states and memory-block outputs are\n"
                "known at the start of a pass, so nothing waits for them: they break loops.\n";
        if (g_.nodes.empty()) {
            out_ += "\nThe deck has no INITIAL or DYNAMIC statements to sort.\n";
            return out_;
        }
        if (!g_.loops.empty())
            out_ += fmt::format("\nThe deck has {} algebraic loop{} (below): it cannot run until "
                                "{} broken.\n",
                                g_.loops.size(), g_.loops.size() == 1 ? "" : "s",
                                g_.loops.size() == 1 ? "it is" : "they are");
        for (std::size_t n = 0; n < g_.nodes.size(); ++n) {
            const auto section = g_.nodes[n].section;
            if (n == 0 || g_.nodes[n - 1].section != section)
                out_ += fmt::format("\n{}\n", sema::section_name(section));
            statement(static_cast<int>(n));
        }
        for (std::size_t k = 0; k < g_.loops.size(); ++k)
            loop(k);
        if (!g_.loops.empty()) remedies();
        generated_names();
        return out_;
    }

  private:
    const Node& node(int n) const { return g_.nodes[static_cast<std::size_t>(n)]; }
    std::string at(int n) const { return where(t_, node(n).st->loc); }

    void statement(int n) {
        const Node& nd = node(n);
        const auto& st = *nd.st;
        out_ += with_where(fmt::format("{:>5}  {}", number(n), statement_text(st)), at(n));
        notes(n);
        inputs(nd);
        if (!st.outputs_are_states()) {
            std::vector<std::string> by;
            for (int c : nd.consumers)
                by.push_back(number(c) + " " + statement_name(*node(c).st));
            if (by.empty()) by.push_back("nothing");
            out_ += wrapped(kIndent + "needed by ", by);
        }
    }

    // What kind of statement it is, where csmp made it, and why the sort treats it so.
    void notes(int n) {
        const Node& nd = node(n);
        const auto& st = *nd.st;
        if (st.generated && st.call)
            out_ += kIndent + "made by csmp: the " + st.call->function.id + " call inside\n" +
                    kIndent + "  " + card_text(st) + "\n";
        if (!st.macros.empty()) out_ += kIndent + "from " + macro_origin(t_, st) + "\n";
        if (st.broken) out_ += kIndent + "not sorted by its inputs: the card has errors\n";
        if (st.procedural) {
            if (st.procedural->name == "NOSORT")
                out_ += kIndent + "NOSORT section: its statements run as written, after all\n" +
                        kIndent + "written before it and before all written after it\n";
            else
                out_ += kIndent + "procedural: its statements run as written, as one unit\n";
            out_ += wrapped(kIndent + "computes ", st.outputs);
        }
        if (st.group >= 0) implicit_note(nd);
        if (st.outputs_are_states()) {
            const bool memory = st.block && st.block->memory;
            out_ += kIndent + st.outputs.front() +
                    (memory ? " is memory, known" : " is a state, known") +
                    " at the start of every pass:\n" + kIndent +
                    "nothing waits for this statement\n";
        }
        if (nd.loop >= 0)
            out_ += kIndent + fmt::format("in ALGEBRAIC LOOP {} (below)\n", nd.loop + 1);
    }

    void implicit_note(const Node& nd) {
        const auto& sec = t_.model.section(nd.section);
        const auto& g = sec.groups[static_cast<std::size_t>(nd.st->group)];
        if (g.first == nd.statement) {
            out_ += kIndent + "IMPL: from here to the statement computing " + g.fofy + ",\n" +
                    kIndent + "iterated (" + g.y + " = " + g.fofy + ") until they agree\n";
            return;
        }
        out_ += kIndent + "in the IMPL loop of " + g.y + ": runs in written order\n";
    }

    void inputs(const Node& nd) {
        if (nd.inputs.empty()) {
            out_ += kIndent + "reads  nothing\n";
            return;
        }
        std::size_t width = 0;
        for (const auto& in : nd.inputs)
            width = std::max(width, in.name.size());
        for (std::size_t k = 0; k < nd.inputs.size(); ++k) {
            const auto& in = nd.inputs[k];
            out_ += kIndent + (k == 0 ? "reads  " : "       ") +
                    fmt::format("{:<{}}  {}\n", in.name, width, source_text(nd, in));
        }
    }

    std::string source_text(const Node& reader, const Input& in) const {
        const int p = in.producer;
        switch (in.source) {
        case Source::Computed:
            // Not read: the NOSORT section keeps its written place (dependency_graph.hpp).
            if (in.order_only && reader.st->procedural && reader.st->procedural->name == "NOSORT")
                return fmt::format("order only: computed by {} ({}), written above", number(p),
                                   at(p));
            if (in.order_only)
                return fmt::format("order only: the NOSORT section {} ({}) is written above",
                                   number(p), at(p));
            if (&node(p) == &reader) return "computed by itself: an algebraic loop";
            if (node(p).loop >= 0 && node(p).loop == reader.loop)
                return fmt::format("computed by {} ({}): in the same loop", number(p), at(p));
            return fmt::format("computed by {} ({})", number(p), at(p));
        case Source::State:
            return fmt::format("state of {} {} ({}): known at the start", in.what, number(p),
                               at(p));
        case Source::Memory:
            return fmt::format("memory: {} {} ({}), known at the start", in.what, number(p), at(p));
        case Source::OwnMemory: return "its own output: the value from the last pass (memory)";
        case Source::Initial:
            return fmt::format("computed in INITIAL by {} ({}): known before DYNAMIC", number(p),
                               at(p));
        case Source::OtherSection:
            return fmt::format("computed only in {} ({}), later: its last value, else 0", in.what,
                               where(t_, in.loc));
        case Source::Data: return fmt::format("{} ({})", in.what, where(t_, in.loc));
        case Source::Table: return fmt::format("FUNCTION table ({})", where(t_, in.loc));
        case Source::System:
            if (in.name == "TIME") return "system variable: the time of this pass";
            if (in.name == "KEEP") return "system variable: 1 in an accepted point's pass, else 0";
            return "TIMER variable";
        case Source::Undefined: return "defined nowhere: CSMP sets it to zero";
        }
        return {};
    }

    void loop(std::size_t k) {
        const Loop& l = g_.loops[k];
        out_ += fmt::format("\nALGEBRAIC LOOP {} in {}: each statement waits for the next,\n"
                            "the last for the first\n",
                            k + 1, sema::section_name(l.section));
        for (std::size_t i = 0; i < l.nodes.size(); ++i) {
            const int n = l.nodes[i];
            if (n < 0) continue;
            const int next = l.nodes[(i + 1) % l.nodes.size()];
            out_ +=
                with_where(fmt::format("{:>5}  {}", number(n), statement_text(*node(n).st)), at(n));
            const std::string link = l.links[i].empty() ? "?" : l.links[i];
            out_ += kIndent + (next == n ? "waits for " + link + ": itself\n"
                                         : "waits for " + link + " from " + number(next) + "\n");
        }
        out_ += "  No order gives each of them its inputs first.\n";
    }

    void remedies() {
        out_ += "\nTo break a loop, CSMP offers three remedies:\n"
                "  - IMPL: solve the loop by iteration. Y = IMPL(YIC, ERRB, FOFY) opens it,\n"
                "    the loop's statements compute from Y, and the last one computes FOFY,\n"
                "    the new estimate of Y; they are repeated until FOFY and Y agree.\n"
                "  - a memory block in the loop: an integrator (INTGRL) where the model has\n"
                "    a lag, or ZHOLD or DELAY, whose output is known at the start of a pass.\n"
                "  - NOSORT (or a PROCEDURE): the statements run in the order written; a\n"
                "    name computed further down is read from the previous pass.\n";
    }

    // Every ZZnnnn name csmp made: its statement, card, and why; continuation lines (the card
    // a call was hoisted out of, the MACRO call) under the reason.
    void generated_names() {
        struct Row {
            std::string name, number, where;
            std::vector<std::string> lines;
        };
        std::vector<Row> rows;
        std::size_t name_w = 0, number_w = 0, where_w = 0;
        for (std::size_t n = 0; n < g_.nodes.size(); ++n) {
            const auto& st = *g_.nodes[n].st;
            for (const auto& name : st.outputs) {
                const std::string why = generated_reason(t_, st, name);
                if (why.empty()) continue;
                Row r{name, number(static_cast<int>(n)), where(t_, st.loc), {why}};
                const auto internal = t_.model.macro_internals.find(name);
                if (st.macros.size() > 1) {
                    // Nested: the same body line serves every call of the outer MACRO, so
                    // only the whole chain of calls tells this name's expansion apart.
                    if (internal != t_.model.macro_internals.end())
                        r.lines.front() += " called at " + where(t_, internal->second.call.loc);
                    r.lines.front() += ", by the expansion";
                    const auto chain = chain_lines(st);
                    r.lines.insert(r.lines.end(), chain.begin(), chain.end());
                } else if (internal != t_.model.macro_internals.end()) {
                    r.lines.front() += " called at " + where(t_, internal->second.call.loc);
                } else if (st.generated && st.call) {
                    r.lines.front() += " inside";
                    r.lines.push_back(card_text(st));
                    if (!st.macros.empty()) r.lines.push_back("from " + macro_origin(t_, st));
                }
                name_w = std::max(name_w, r.name.size());
                number_w = std::max(number_w, r.number.size());
                where_w = std::max(where_w, r.where.size());
                rows.push_back(std::move(r));
            }
        }
        if (rows.empty()) return;
        std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
            return a.name.size() != b.name.size() ? a.name.size() < b.name.size() : a.name < b.name;
        });
        out_ += "\nGENERATED NAMES (csmp names them ZZnnnn, as CSMP III's translator does)\n";
        const std::string under(2 + name_w + 2 + number_w + 2 + where_w + 2, ' ');
        for (const auto& r : rows) {
            out_ += fmt::format("  {:<{}}  {:<{}}  {:<{}}  {}\n", r.name, name_w, r.number,
                                number_w, r.where, where_w, r.lines.front());
            for (std::size_t k = 1; k < r.lines.size(); ++k)
                out_ += under + r.lines[k] + "\n";
        }
    }

    // The chain of MACRO calls that made `st`, one line per call, outermost first, then the
    // body card that became `st` and what it became:
    //   line 22  A=AREA(S2)           calls MACRO AREA
    //   line 16  Z=TWICE(X)           calls MACRO TWICE
    //   line 13  Y=2.0*X              gives ZZ1006 = 2.0*S2
    std::vector<std::string> chain_lines(const sema::Statement& st) const {
        const auto chain = expansion_chain(t_, st);
        std::vector<std::array<std::string, 3>> cells;
        for (const auto& e : chain)
            cells.push_back({e.where, e.card, "calls MACRO " + e.macro});
        cells.push_back({where(t_, st.loc), card_text(st), "gives " + statement_text(st)});
        std::size_t where_w = 0, card_w = 0;
        for (const auto& c : cells) {
            where_w = std::max(where_w, c[0].size());
            card_w = std::max(card_w, c[1].size());
        }
        std::vector<std::string> lines;
        for (const auto& c : cells)
            lines.push_back(fmt::format("{:<{}}  {:<{}}  {}", c[0], where_w, c[1], card_w, c[2]));
        return lines;
    }

    const pipeline::Translation& t_;
    const Graph& g_;
    std::string out_;
};

} // namespace

std::string explain_text(const pipeline::Translation& t) {
    const Graph g = build_graph(t);
    return Writer(t, g).run();
}

} // namespace csmp::explain
