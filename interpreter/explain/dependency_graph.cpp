#include "explain/dependency_graph.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace csmp::explain {

namespace {

using sema::SectionKind;

constexpr SectionKind kSorted[] = {SectionKind::Initial, SectionKind::Dynamic};

// Who computes each name in one section, as the sort sees it (sort/sort.hpp): the first
// statement computing it, apart from states (and loop-breaking memory outputs), which nobody
// waits for.
struct Producers {
    std::map<std::string, std::size_t> computed, state;
};

Producers producers_of(const sema::Section& sec) {
    Producers p;
    for (std::size_t i = 0; i < sec.statements.size(); ++i) {
        const auto& st = sec.statements[i];
        auto& into = st.outputs_are_states() ? p.state : p.computed;
        for (const auto& o : st.outputs)
            into.emplace(o, i);
    }
    return p;
}

bool contains(const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

class Builder {
  public:
    explicit Builder(const pipeline::Translation& t) : t_(t), m_(t.model) {}

    Graph build() {
        // An over-budget model stops before the sort: nothing to explain.
        if (m_.sections.size() < 3 || t_.sorted.order.size() < 3) return std::move(g_);
        for (SectionKind k : kSorted) {
            const auto& sec = m_.section(k);
            producers_[k] = producers_of(sec);
            for (std::size_t idx : t_.sorted.order[static_cast<std::size_t>(k)]) {
                node_at_[{k, idx}] = static_cast<int>(g_.nodes.size());
                g_.nodes.push_back(Node{k, idx, &sec.statements[idx], {}, {}, -1});
            }
        }
        for (std::size_t n = 0; n < g_.nodes.size(); ++n)
            classify_inputs(static_cast<int>(n));
        for (const auto& loop : t_.sorted.loops)
            add_loop(loop);
        return std::move(g_);
    }

  private:
    int node(SectionKind k, std::size_t statement) const {
        auto it = node_at_.find({k, statement});
        return it == node_at_.end() ? -1 : it->second;
    }

    void classify_inputs(int n) {
        Node& nd = g_.nodes[static_cast<std::size_t>(n)];
        std::set<std::string> seen;
        const auto& st = *nd.st;
        for (std::size_t k = 0; k < st.inputs.size(); ++k) {
            const std::string& name = st.inputs[k];
            if (!seen.insert(name).second) continue;
            Input in = classify(nd, name);
            in.order_only = keeps_order(nd, k, in);
            if (in.producer >= 0) {
                const bool start_known = in.source == Source::State || in.source == Source::Memory;
                g_.edges.push_back({in.producer, n, name, start_known, false});
                if (!start_known) {
                    auto& c = g_.nodes[static_cast<std::size_t>(in.producer)].consumers;
                    if (std::find(c.begin(), c.end(), n) == c.end()) c.push_back(n);
                }
            }
            nd.inputs.push_back(std::move(in)); // (only other nodes' consumers changed)
        }
    }

    // The sema builder adds these inputs (sema/builder.cpp, NOSORT): to a NOSORT section
    // every name written before it, at the NOSORT card; to every later statement the
    // section's generated name.
    bool keeps_order(const Node& nd, std::size_t k, const Input& in) const {
        const auto& st = *nd.st;
        if (is_nosort(st) && k < st.input_locs.size() && st.input_locs[k].line == st.loc.line &&
            st.input_locs[k].col == st.loc.col)
            return true;
        if (in.producer < 0) return false;
        const auto& producer = *g_.nodes[static_cast<std::size_t>(in.producer)].st;
        return is_nosort(producer) && in.name == producer.outputs.front();
    }
    static bool is_nosort(const sema::Statement& st) {
        return st.procedural && st.procedural->name == "NOSORT";
    }

    Input classify(const Node& nd, const std::string& name) const {
        Input in;
        in.name = name;
        const auto& st = *nd.st;
        if (st.procedural && contains(st.outputs, name)) {
            in.source = Source::OwnMemory;
            return in;
        }
        const Producers& here = producers_.at(nd.section);
        if (auto p = here.computed.find(name); p != here.computed.end()) {
            in.source = Source::Computed;
            in.producer = node(nd.section, p->second);
            return in;
        }
        if (auto p = here.state.find(name); p != here.state.end()) {
            const auto& producer = m_.section(nd.section).statements[p->second];
            in.source = producer.block && producer.block->memory ? Source::Memory : Source::State;
            in.what = producer.block ? std::string(producer.block->name) : std::string();
            in.producer = node(nd.section, p->second);
            return in;
        }
        if (nd.section == SectionKind::Dynamic) {
            const Producers& initial = producers_.at(SectionKind::Initial);
            if (auto p = initial.computed.find(name); p != initial.computed.end()) {
                in.source = Source::Initial;
                in.producer = node(SectionKind::Initial, p->second);
                return in;
            }
        }
        const sema::Symbol* sym = t_.symbols.find(name);
        if (sym && sym->system) {
            in.source = Source::System;
            return in;
        }
        if (sym && sym->data) {
            in.source = Source::Data;
            in.loc = sym->defined;
            in.what = "data";
            data_card(name, in);
            return in;
        }
        for (const auto& run : m_.runs) {
            if (auto tab = run.tables.find(name); tab != run.tables.end()) {
                in.source = Source::Table;
                in.loc = tab->second.loc;
                return in;
            }
        }
        for (const auto& sec : m_.sections) {
            for (const auto& other : sec.statements) {
                if (!contains(other.outputs, name)) continue;
                in.source = Source::OtherSection;
                in.what = sema::section_name(sec.kind);
                in.loc = other.loc;
                return in;
            }
        }
        in.source = Source::Undefined;
        return in;
    }

    // The data card in force for the first run (later cards win, decisions.md D9): its keyword
    // (PARAMETER, CONSTANT, INCON, TABLE) and place. Names only later runs give keep the first.
    void data_card(const std::string& name, Input& in) const {
        for (const auto& run : m_.runs) {
            for (const auto& d : run.data) {
                if (d.name != name) continue;
                in.what = d.keyword;
                in.loc = d.loc;
            }
            if (in.what != "data") return;
        }
    }

    // The statements the sort treats as one node with statement `s` (an IMPL loop's).
    std::vector<int> members(SectionKind k, std::size_t s) const {
        const auto& sec = m_.section(k);
        const int group = sec.statements[s].group;
        if (group < 0) return {node(k, s)};
        std::vector<int> out;
        for (std::size_t i = 0; i < sec.statements.size(); ++i) {
            if (sec.statements[i].group == group) out.push_back(node(k, i));
        }
        return out;
    }

    void add_loop(const sema::AlgebraicLoop& found) {
        Loop loop;
        loop.section = found.section;
        const int index = static_cast<int>(g_.loops.size());
        std::vector<std::vector<int>> groups;
        for (std::size_t s : found.statements) {
            loop.nodes.push_back(node(found.section, s));
            groups.push_back(members(found.section, s));
            for (int member : groups.back()) {
                if (member >= 0) g_.nodes[static_cast<std::size_t>(member)].loop = index;
            }
        }
        for (std::size_t i = 0; i < groups.size(); ++i) {
            const auto& waiting = groups[i];
            const auto& next = groups[(i + 1) % groups.size()];
            loop.links.push_back(link(waiting, next));
        }
        g_.loops.push_back(std::move(loop));
    }

    // The first name a statement of `waiting` reads from one of `next`; its edges join the loop.
    std::string link(const std::vector<int>& waiting, const std::vector<int>& next) {
        for (auto& e : g_.edges) {
            if (e.start_known) continue;
            if (std::find(waiting.begin(), waiting.end(), e.to) == waiting.end()) continue;
            if (std::find(next.begin(), next.end(), e.from) == next.end()) continue;
            e.loop = true;
            return e.name;
        }
        return {};
    }

    const pipeline::Translation& t_;
    const sema::Model& m_;
    Graph g_;
    std::map<std::pair<SectionKind, std::size_t>, int> node_at_;
    std::map<SectionKind, Producers> producers_;
};

} // namespace

Graph build_graph(const pipeline::Translation& t) {
    return Builder(t).build();
}

} // namespace csmp::explain
