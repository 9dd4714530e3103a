#include "sema/checks.hpp"

#include "sort/sort.hpp"

#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace csmp::sema {

namespace {

class Checker {
  public:
    Checker(const Model& m, Symbols& s, diag::Sink& sink) : m_(m), sym_(s), sink_(sink) {}

    SortedModel run() {
        // Every element of a declared array is a model variable, used or not (TABLE, PRINT).
        for (const auto& [array, size] : m_.arrays) {
            for (int k = 1; k <= size; ++k)
                used_.insert(element_name(array, k));
        }
        define_symbols();

        check_uses();
        check_run_blocks();
        SortedModel sorted;
        for (const auto& sec : m_.sections)
            sorted.order.push_back(sort(sec));
        sorted.loops = std::move(loops_);
        return sorted;
    }

  private:
    void error(const diag::SourceLoc& loc, const std::string& card, std::string msg) {
        sink_.error(loc, std::move(msg), card);
    }
    void warning(const diag::SourceLoc& loc, const std::string& card, std::string msg) {
        sink_.warning(loc, std::move(msg), card);
    }
    static std::string at_line(const diag::SourceLoc& l) {
        return "line " + std::to_string(l.line);
    }

    void define_symbols() {
        for (const char* n :
             {"TIME", "KEEP", "FINTIM", "DELT", "PRDEL", "OUTDEL", "DELMIN", "DELMAX"}) {
            auto& s = sym_.table[n];
            s.name = n;
            s.system = true;
        }
        for (const auto& run : m_.runs) {
            for (const auto& d : run.data) {
                auto& s = sym_.table[d.name];
                if (s.name.empty()) s.defined = d.loc;
                s.name = d.name;
                s.data = true;
            }
        }
        for (const auto& sec : m_.sections) {
            std::unordered_map<std::string, const Statement*> here; // looked up, never listed
            here.reserve(sec.statements.size());
            for (const auto& st : sec.statements) {
                for (const auto& out : st.outputs)
                    define_output(sec, st, out, here);
            }
        }
    }

    void define_output(const Section& sec, const Statement& st, const std::string& out,
                       std::unordered_map<std::string, const Statement*>& here) {
        auto& s = sym_.table[out];
        if (s.system) {
            error(st.loc, st.card,
                  out + (out == "TIME" || out == "KEEP"
                             ? " is a system variable and cannot be assigned"
                             : " is a TIMER variable; set it on a TIMER card"));
            return;
        }
        if (sec.sorted) {
            if (auto prev = here.find(out); prev != here.end()) {
                error(st.loc, st.card,
                      out + " is defined twice in " + section_name(sec.kind) + " (first at " +
                          at_line(prev->second->loc) + ")");
                return;
            }
            here.emplace(out, &st);
            if (s.computed && sec.kind == SectionKind::Dynamic &&
                first_def_section_[out] == SectionKind::Initial) {
                warning(st.loc, st.card,
                        out + " was already computed in INITIAL (" + at_line(s.defined) +
                            "); DYNAMIC recomputes it (OUTPUT NAME HAS ALREADY BEEN SPECIFIED)");
            }
        }
        if (s.data && !s.computed && sec.kind != SectionKind::Terminal) {
            warning(st.loc, st.card,
                    out + " is given on a data card (" + at_line(s.defined) +
                        ") and also computed here; the computed value replaces it");
        }
        if (!s.computed) {
            s.defined = st.loc;
            first_def_section_[out] = sec.kind;
        }
        s.name = out;
        s.computed = true;
        if (st.outputs_are_states()) s.state = true;
        if (st.block && st.block->dynamic && st.block->dynamic->states > 0) s.has_states = true;
    }

    void check_uses() {
        std::unordered_set<std::string> reported;
        for (const auto& sec : m_.sections) {
            for (const auto& st : sec.statements) {
                for (std::size_t k = 0; k < st.inputs.size(); ++k) {
                    const auto& in = st.inputs[k];
                    auto* s = sym_.find(in);
                    used_.insert(in);
                    if (s && (s->system || s->data || s->computed)) continue;
                    auto& ns = sym_.table[in];
                    ns.name = in;
                    if (m_.is_table(in) || m_.unparsed_cards > 0) continue;
                    if (!reported.insert(in).second) continue;
                    const auto& at = st.input_locs[k];
                    warning(at, at.line != st.loc.line && at.line > 0 ? m_.card(at.line) : st.card,

                            in + " is used but never defined; CSMP sets it to zero (PARAMETERS NOT "
                                 "INPUT OR OUTPUTS NOT AVAILABLE TO SORT SECTION)");
                }
            }
        }
    }

    // Unknown names are only reported once every card parsed: a card that failed may be the
    // one defining them.
    bool is_variable(const std::string& n) const {
        auto* s = sym_.find(n);
        return m_.unparsed_cards > 0 ||
               (s && (s->system || s->data || s->computed || used_.count(n)));
    }

    void check_run_blocks() {
        for (std::size_t r = 0; r < m_.runs.size(); ++r) {
            const auto& run = m_.runs[r];
            int multi = 0;
            for (const auto& d : run.data) {
                if (d.multi && ++multi == 2) {
                    error(d.loc, d.card, "only one multi-valued PARAMETER is allowed per run");
                }
                auto* s = sym_.find(d.name);
                bool known = s && (s->computed || used_.count(d.name));
                if (known || m_.unparsed_cards > 0) continue;
                if (r == 0) {
                    warning(d.loc, d.card,
                            d.name + " is given a value but the model never uses it");
                } else {
                    error(d.loc, d.card,
                          d.name + " is not a name of this model (SYMBOLIC NAME NOT DEFINED)");
                }
            }
            if (run.print) {
                for (const auto& [name, where] : *run.print) {
                    if (!is_variable(name))
                        error(where.loc, where.card,
                              "PRINT: " + name + " is not a variable of this model");
                }
            }
            for (const auto& p : run.plots) {
                const diag::SourceLoc at{p.line, p.col};
                for (const auto& n : output::recorded_names({p})) {
                    if (!is_variable(n))
                        error(at, m_.card(p.line),
                              p.keyword + ": " + n + " is not a variable of this model");
                }
            }
            for (const auto& [list, keyword, at] :
                 {std::tuple{&run.range, "RANGE", run.range_at},
                  std::tuple{&run.prepar, "PREPAR", run.prepar_at}}) {
                if (!*list) continue;
                for (const auto& n : **list) {
                    if (!is_variable(n))
                        error(at, m_.card(at.line),
                              std::string(keyword) + ": " + n + " is not a variable of this model");
                }
            }
            if (run.finish) {
                for (const auto& f : *run.finish) {

                    if (!is_variable(f.variable))
                        error(f.loc, f.card,
                              "FINISH: " + f.variable + " is not a variable of this model");
                    if (f.other && !is_variable(*f.other))
                        error(f.loc, f.card,
                              "FINISH: " + *f.other + " is not a variable of this model");
                }
            }
            for (const auto* list : {&run.relerr, &run.abserr}) {
                for (const auto& e : *list) {
                    auto* s = e.name.empty() ? nullptr : sym_.find(e.name);
                    if (!e.name.empty() && (!s || !s->has_states)) {
                        error(e.loc, e.card,
                              e.name +
                                  " is not the output of an integrator or of a block with "
                                  "integrator states (INTGRL, MODINT, REALPL, LEDLAG, CMPXPL); "
                                  "RELERR and ABSERR bound those");
                    }
                    if (e.value < 0) error(e.loc, e.card, "error bounds must not be negative");
                }
            }
        }
    }

    std::vector<std::size_t> sort(const Section& sec) {
        std::vector<std::size_t> order;
        if (!sec.sorted) {
            for (std::size_t i = 0; i < sec.statements.size(); ++i)
                order.push_back(i);
            return order;
        }
        // One node per statement, except that an IMPL loop is one node: its inputs are what its
        // statements read from outside it, its outputs everything they compute.
        std::vector<sort::Node> nodes;
        std::vector<std::vector<std::size_t>> members;
        std::vector<int> group_node(sec.groups.size(), -1);
        for (std::size_t i = 0; i < sec.statements.size(); ++i) {
            const auto& st = sec.statements[i];
            if (st.group >= 0) {
                int& gn = group_node[static_cast<std::size_t>(st.group)];
                if (gn < 0) {
                    gn = static_cast<int>(nodes.size());
                    nodes.emplace_back();
                    members.emplace_back();
                }
                auto& node = nodes[static_cast<std::size_t>(gn)];
                members[static_cast<std::size_t>(gn)].push_back(i);
                node.outputs.insert(node.outputs.end(), st.outputs.begin(), st.outputs.end());
                if (!st.broken)
                    node.inputs.insert(node.inputs.end(), st.inputs.begin(), st.inputs.end());
                continue;
            }
            sort::Node n;
            n.outputs = st.outputs;
            if (!st.broken) n.inputs = st.inputs; // a broken statement is reported already
            n.outputs_are_states = st.outputs_are_states();
            n.reads_own_outputs = st.procedural != nullptr;
            nodes.push_back(std::move(n));
            members.push_back({i});
        }
        for (int gn : group_node) {
            if (gn < 0) continue;
            auto& node = nodes[static_cast<std::size_t>(gn)];
            std::set<std::string> inside(node.outputs.begin(), node.outputs.end()), seen;
            std::vector<std::string> outside;
            for (const auto& in : node.inputs) {
                if (!inside.count(in) && seen.insert(in).second) outside.push_back(in);
            }
            node.inputs = std::move(outside);
        }
        auto res = sort::sort_section(nodes);
        for (const auto& loop : res.loops) {
            std::vector<std::size_t> statements;
            for (auto node : loop)
                statements.push_back(members[node].front());
            report_loop(sec, statements);
            loops_.push_back({sec.kind, std::move(statements)});
        }
        std::vector<std::size_t> sequence;
        for (auto node : res.order)
            sequence.insert(sequence.end(), members[node].begin(), members[node].end());
        if (res.loops.empty()) warn_memory_order(sec, sequence);
        return sequence;
    }

    void report_loop(const Section& sec, const std::vector<std::size_t>& loop) {
        const Statement& first = sec.statements[loop.front()];
        if (loop.size() == 1) {
            error(first.loc, first.card,
                  first.outputs.front() +
                      " is computed from itself (INPUT NAME SAME AS OUTPUT NAME)");
            note_loop_remedies(first);
            return;
        }
        // A loop through thousands of statements is named by its first few: the rest are
        // counted, so the message stays readable.
        constexpr std::size_t kShown = 10;
        std::string names;
        for (std::size_t k = 0; k < loop.size() && k < kShown; ++k)
            names += (names.empty() ? "" : ", ") + sec.statements[loop[k]].outputs.front();
        if (loop.size() > kShown)
            names += ", ... and " + std::to_string(loop.size() - kShown) + " more";
        error(first.loc, first.card,
              "algebraic loop in " + std::string(section_name(sec.kind)) + ": " + names +
                  " (SIMULATION INVOLVES AN ALGEBRAIC LOOP CONTAINING THE FOLLOWING ELEMENTS)");
        for (std::size_t k = 0; k < loop.size() && k < kShown; ++k) {
            const Statement& st = sec.statements[loop[k]];
            sink_.note(st.loc, st.outputs.front() + " is computed here", st.card);
        }
        note_loop_remedies(first);
    }

    // What CSMP's manuals offer for an algebraic loop.
    void note_loop_remedies(const Statement& first) {
        sink_.note(first.loc,
                   "to break the loop: solve it with IMPL (Y = IMPL(IC, ERRB, FOFY) iterates the "
                   "statements up to FOFY), put an integrator or a memory block (ZHOLD, DELAY) "
                   "in it, or write it as procedural code (NOSORT ... SORT, or a PROCEDURE) in "
                   "the order it is to be computed",
                   first.card);
    }

    // Memory blocks whose outputs are known at the start of a pass (ZHOLD, DELAY) break loops,
    // but a ZHOLD gives its new sample at once to the statements sorted after it. When two of
    // them read each other's output (directly or through ordinary statements), the one sorted
    // first hands its new value to the other within the same pass: the result depends on the
    // order of the cards. Warned once per pair, at the second.
    void warn_memory_order(const Section& sec, const std::vector<std::size_t>& sequence) {
        std::vector<std::size_t> memory;
        std::unordered_map<std::string, std::size_t> producer;
        for (std::size_t i = 0; i < sec.statements.size(); ++i) {
            const auto& st = sec.statements[i];
            for (const auto& o : st.outputs)
                producer.emplace(o, i);
            if (st.block && st.block->breaks_loops()) memory.push_back(i);
        }
        if (memory.size() < 2) return;
        std::vector<std::size_t> position(sec.statements.size(), 0);
        for (std::size_t k = 0; k < sequence.size(); ++k)
            position[sequence[k]] = k;
        // The loop-breaking blocks that statement m reads, through ordinary statements only.
        constexpr std::size_t kBudget = 1'000'000; // statements visited in all, then give up
        std::size_t visited = 0;
        auto reads = [&](std::size_t m) {
            std::set<std::size_t> found, seen{m};
            std::vector<std::size_t> todo{m};
            while (!todo.empty() && visited < kBudget) {
                const std::size_t i = todo.back();
                todo.pop_back();
                ++visited;
                for (const auto& in : sec.statements[i].inputs) {
                    auto p = producer.find(in);
                    if (p == producer.end() || !seen.insert(p->second).second) continue;
                    const auto& st = sec.statements[p->second];
                    if (st.block && st.block->breaks_loops())
                        found.insert(p->second);
                    else if (!st.outputs_are_states())
                        todo.push_back(p->second);
                }
            }
            return found;
        };
        std::map<std::size_t, std::set<std::size_t>> read_by;
        for (auto m : memory)
            read_by[m] = reads(m);
        if (visited >= kBudget) return;
        for (auto a : memory) {
            for (auto b : read_by[a]) {
                if (b <= a || !read_by[b].count(a)) continue;
                const auto& first = sec.statements[position[a] < position[b] ? a : b];
                const auto& second = sec.statements[position[a] < position[b] ? b : a];
                warning(second.loc, second.card,
                        first.block->name.data() + std::string(" ") + first.outputs.front() +
                            " and " + second.block->name.data() + " " + second.outputs.front() +
                            " read each other's output: " + first.outputs.front() +
                            ", computed first, passes its new value to " + second.outputs.front() +
                            " within the same pass, so the result depends on the order of the "
                            "cards");
            }
        }
    }

    const Model& m_;
    Symbols& sym_;
    diag::Sink& sink_;
    std::unordered_set<std::string> used_;
    std::unordered_map<std::string, SectionKind> first_def_section_;
    std::vector<AlgebraicLoop> loops_;
};

} // namespace

SortedModel check_model(const Model& model, Symbols& symbols, diag::Sink& sink) {
    return Checker(model, symbols, sink).run();
}

} // namespace csmp::sema
