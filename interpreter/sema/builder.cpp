#include "sema/builder.hpp"

#include "diag/suggest.hpp"
#include "sema/expr_walk.hpp"
#include "sema/output_cards.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>

namespace csmp::sema {

namespace {

using ast::CardKind;

class ModelBuilder {
  public:
    ModelBuilder(const cards::Deck& deck, const DeckSubprograms& subprograms, diag::Sink& sink,
                 const diag::Limits& limits)
        : deck_(deck), sink_(sink), functions_(subprograms.functions),
          subroutines_(subprograms.subroutines), limits_(limits) {
        model_.file = deck.file;
        model_.lines = &deck.lines;

        model_.sections = {Section{SectionKind::Initial, true, {}, {}},
                           Section{SectionKind::Dynamic, true, {}, {}},
                           Section{SectionKind::Terminal, false, {}, {}}};
        model_.runs.emplace_back();
    }

    Model build(const std::vector<ast::Card>& cards) {
        reserve_deck_names(cards);
        declare_arrays(cards);
        for (const auto& c : cards)
            card(c);
        finish_deck();
        return std::move(model_);
    }

  private:
    // ---- positions ----------------------------------------------------------------------
    const cards::Statement& stmt(const ast::Card& c) const { return deck_.statements[c.statement]; }
    Located where(const ast::Card& c, std::size_t offset) const {
        auto loc = stmt(c).loc(offset);
        return Located{loc, deck_.card(loc.line)};
    }
    void error(const ast::Card& c, std::size_t offset, std::string msg) {
        deck_.report(sink_, diag::Severity::Error, stmt(c), offset, std::move(msg));
    }
    void warning(const ast::Card& c, std::size_t offset, std::string msg) {
        deck_.report(sink_, diag::Severity::Warning, stmt(c), offset, std::move(msg));
    }
    std::size_t first_offset(const ast::Card& c) const {
        const auto& t = stmt(c).text;
        std::size_t i = 0;
        while (i < t.size() && t[i] == ' ')
            ++i;
        return i;
    }

    RunBlock& run() { return model_.runs.back(); }

    // Generated names (ZZ1000, ZZ1001, ... as CSMP III numbers them) skip every name the deck
    // itself writes, so a deck's own ZZ1000 never collides with one.
    void reserve_deck_names(const std::vector<ast::Card>& cards) {
        for (const auto& c : cards) {
            if (const auto* a = std::get_if<ast::Assignment>(&c.body)) {
                for (const auto& t : a->targets)
                    reserved_.insert(t.id);
                for_each_name(a->value, [&](const ast::Name& n) { reserved_.insert(n.id); });
            } else if (const auto* d = std::get_if<std::vector<ast::DataItem>>(&c.body)) {
                for (const auto& item : *d)
                    reserved_.insert(item.name.id);
            }
        }
    }
    std::string generated_name() {
        std::string n;
        do
            n = "ZZ" + std::to_string(next_generated_++);
        while (reserved_.count(n));
        return n;
    }

    // ---- cards --------------------------------------------------------------------------
    void card(const ast::Card& c) {
        if (stopped_) {
            if (c.kind != CardKind::Endjob) {
                error(c, first_offset(c),
                      "statement after STOP (only FORTRAN subprograms and ENDJOB may follow STOP)");
            }
            return;
        }
        if (open_macro_) {
            macro_body_card(c);
            return;
        }
        if (open_procedure_) {
            procedure_body_card(c);
            return;
        }
        if (open_nosort_) {
            if (c.kind == CardKind::Fortran) {
                read_procedural(c, open_nosort_->block.statements, open_nosort_->block.cards);
                return;
            }
            close_nosort();
        }
        switch (c.kind) {
        case CardKind::Assignment: assignment(c); break;
        case CardKind::Macro: macro_header(c); break;
        case CardKind::Procedure: procedure_header(c); break;
        case CardKind::Procedural:
            error(c, first_offset(c), "a bare PROCEDURAL card belongs inside a MACRO body");
            break;
        case CardKind::Endpro: error(c, first_offset(c), "ENDPRO without PROCEDURE"); break;
        case CardKind::Fortran:
            // FORTRAN among TERMINAL's statements, or a NOSORT section going on after a data or
            // control card: a procedural run of its own.
            open_nosort_ = std::make_unique<OpenProcedure>();
            open_nosort_->block.name = current_ == SectionKind::Terminal ? "TERMINAL" : "NOSORT";

            open_nosort_->where = where(c, first_offset(c));
            read_procedural(c, open_nosort_->block.statements, open_nosort_->block.cards);
            break;

        case CardKind::Endmac: error(c, first_offset(c), "ENDMAC without MACRO"); break;
        case CardKind::Initial: segment(c, SectionKind::Initial); break;
        case CardKind::Dynamic: segment(c, SectionKind::Dynamic); break;
        case CardKind::Terminal: segment(c, SectionKind::Terminal); break;
        case CardKind::Nosort: open_nosort(c); break;
        case CardKind::Sort: break; // the NOSORT section (if any) was closed by this card
        case CardKind::End: end_card(c); break;
        case CardKind::Stop: stop_card(c); break;
        case CardKind::Endjob: break;
        case CardKind::Parameter:
        case CardKind::Constant:
        case CardKind::Incon: data_card(c); break;
        case CardKind::Function: table_card(c); break;
        case CardKind::Timer: settings(c, run().timer); break;
        case CardKind::Relerr: settings(c, run().relerr); break;
        case CardKind::Abserr: settings(c, run().abserr); break;
        case CardKind::Method: method_card(c); break;
        case CardKind::Print: print_card(c); break;
        case CardKind::Title: run().title = std::get<std::string>(c.body); break;
        case CardKind::Finish: finish_card(c); break;
        case CardKind::OutputRequest:
            if (const auto* text = std::get_if<std::string>(&c.body)) {
                read_output_card(c.keyword, *text, run(), deck_, stmt(c),
                                 stmt(c).text.size() - text->size(), sink_);
            }
            break;

        case CardKind::Storage:
        case CardKind::Fixed: break; // read before the first card (declare_arrays)
        case CardKind::Table: data_card(c); break;
        }
    }

    // ---- arrays (sema/arrays.hpp) -----------------------------------------------------------
    // STORAGE and FIXED declare for the whole deck, wherever they stand; so does an array
    // integrator Y=INTGRL(IC,X,N), which creates Y, IC and X with N elements each.
    void declare_arrays(const std::vector<ast::Card>& cards) {
        std::size_t total = 0;
        auto declare = [&](const ast::Card& c, const std::string& name, int size,
                           std::size_t offset) {
            // Every element is a variable of the sort: the budget keeps a typing slip
            // (STORAGE K(2000000000)) from taking the machine.
            if (static_cast<std::size_t>(size) > limits_.array_elements) {
                error(c, offset,
                      "array " + name + " has " + std::to_string(size) +
                          " elements; csmp allows at most " +
                          std::to_string(limits_.array_elements) + " in one array");
                model_.over_budget = true;
                return;
            }
            auto [it, fresh] = model_.arrays.emplace(name, size);
            if (fresh && (total += static_cast<std::size_t>(size)) > limits_.total_array_elements) {
                error(c, offset,
                      "the deck's arrays have more than " +
                          std::to_string(limits_.total_array_elements) +
                          " elements together (array " + name + " passes the limit)");
                model_.arrays.erase(it);
                total -= static_cast<std::size_t>(size);
                model_.over_budget = true;
                return;
            }
            if (!fresh && it->second != size)
                error(c, offset,
                      "array " + name + " has " + std::to_string(it->second) +
                          " elements elsewhere; here " + std::to_string(size));
        };
        for (const auto& c : cards) {
            if (c.kind == CardKind::Storage) {
                for (const auto& n : std::get<std::vector<ast::Name>>(c.body)) {
                    auto e = split_element(n.id);
                    if (!e || !e->subscripted || e->first <= 0 || e->first != e->last) {
                        error(c, n.offset, "STORAGE declares arrays as NAME(size), e.g. C(10)");
                        continue;
                    }
                    declare(c, e->array, e->first, n.offset);
                }
            } else if (c.kind == CardKind::Fixed) {
                for (const auto& n : std::get<std::vector<ast::Name>>(c.body)) {
                    if (n.id.find('(') != std::string::npos)
                        error(c, n.offset, "FIXED takes variable names");
                    else
                        model_.fixed.insert(n.id);
                }
            } else if (const auto* a = std::get_if<ast::Assignment>(&c.body);
                       a && c.kind == CardKind::Assignment) {
                const ast::Call* call = as_single_call(a->value);
                if (!call || call->function.id != "INTGRL" || call->args.size() != 3) continue;
                const ast::Number* n = as_single_number(call->args[2]);
                const ast::Name* ic = as_single_name(call->args[0]);
                const ast::Name* x = as_single_name(call->args[1]);
                if (!n || !n->is_integer || n->value < 1 || n->value > 100000 || !ic || !x ||
                    a->targets.size() != 1 || a->targets[0].id.find('(') != std::string::npos) {
                    error(c, call->function.offset,
                          "the array integrator reads Y=INTGRL(IC,X,N): Y, IC and X array names, "
                          "N a whole number from 1 to 100000");
                    continue;
                }
                const int size = static_cast<int>(n->value);
                declare(c, a->targets[0].id, size, a->targets[0].offset);
                declare(c, ic->id, size, ic->offset);
                declare(c, x->id, size, x->offset);
            }
        }
    }

    bool is_array(const std::string& n) const { return model_.arrays.count(n) != 0; }

    // Y=INTGRL(IC,X,N): one integrator per element, Y(k)=INTGRL(IC(k),X(k)).
    void array_integrator(const ast::Card& c, const ast::Assignment& a, const ast::Call& call) {
        const std::string y = a.targets.front().id;
        const std::string ic = as_single_name(call.args[0])->id;
        const std::string x = as_single_name(call.args[1])->id;
        const int n = model_.arrays.at(y);
        for (int k = 1; k <= n; ++k) {
            ast::Assignment e;
            ast::Name target(element_name(y, k));
            target.offset = a.targets.front().offset;
            e.targets.push_back(target);
            ast::Call one;
            one.offset = call.offset;
            one.function = call.function;
            for (const auto& [name, at] :
                 {std::pair{ic, call.args[0].offset}, std::pair{x, call.args[1].offset}}) {
                ast::Name arg(element_name(name, k));
                arg.offset = at;
                ast::Expr ex;
                ex.offset = at;
                ex.first = arg;
                one.args.push_back(ex);
            }
            e.value.offset = call.offset;
            e.value.first = ast::x3::forward_ast<ast::Call>(one);
            assignment(c, e);
        }
    }

    // An element name written on the left of a statement or on a data/output card.
    // Ranges `A(1-5)` are allowed where `range` is; a plain array name means every element.
    std::vector<std::string> elements(const ast::Card& c, const ast::Name& n, bool range) {
        auto e = split_element(n.id);
        if (!e) {
            error(c, n.offset, "malformed element name " + n.id);
            return {};
        }
        auto it = model_.arrays.find(e->array);
        if (it == model_.arrays.end()) {
            if (!e->subscripted) return {n.id};
            error(c, n.offset,
                  e->array + " is not an array; declare it with STORAGE " + e->array + "(size)");
            return {};
        }
        if (!e->subscripted) {
            if (!range) {
                error(c, n.offset,
                      e->array + " is an array: name one element, e.g. " +
                          element_name(e->array, 1));
                return {};
            }
            e->first = 1;
            e->last = it->second;
        }
        if (e->first != e->last && !range) {
            error(c, n.offset, "a range of elements is not allowed here");
            return {};
        }
        if (e->first < 1 || e->last > it->second || e->first > e->last) {
            error(c, n.offset,
                  "subscript outside " + e->array + "(1-" + std::to_string(it->second) + ")");
            return {};
        }
        std::vector<std::string> out;
        for (int k = e->first; k <= e->last; ++k)
            out.push_back(element_name(e->array, k));
        return out;
    }

    // Constant subscripts become element names; computed ones are checked for one argument.
    void name_elements(const ast::Card& c, ast::Expr& e) {
        name_constant_elements(e, model_.arrays, [&](const ast::Call& call, int size) {
            broken_ = true;
            error(c, call.args.front().offset,
                  "subscript outside " + call.function.id + "(1-" + std::to_string(size) + ")");
        });
    }
    void name_elements(const cards::Statement& st, ast::Expr& e) {
        name_constant_elements(e, model_.arrays, [&](const ast::Call& call, int size) {
            deck_.report(sink_, diag::Severity::Error, st, call.args.front().offset,
                         "subscript outside " + call.function.id + "(1-" + std::to_string(size) +
                             ")");
        });
    }
    // Every element of the arrays an expression indexes with a computed subscript.
    std::vector<std::string> indexed_elements(const ast::Expr& e) const {
        std::vector<std::string> out;
        for_each_indexed(e, model_.arrays, [&](const ast::Call& call) {
            for (int k = 1; k <= model_.arrays.at(call.function.id); ++k)
                out.push_back(element_name(call.function.id, k));
        });
        return out;
    }

    // Segment order INITIAL -> DYNAMIC -> TERMINAL (csmp-language.md §1.1).
    void segment(const ast::Card& c, SectionKind k) {
        if (after_first_end_) {
            error(c, first_offset(c), "the model structure cannot change after the first END card");
            return;
        }
        const bool statements_before =
            !seen_segment_ && structure_statements_ > 0 && k == SectionKind::Initial;
        if (statements_before ||
            (seen_segment_ && static_cast<int>(k) <= static_cast<int>(current_))) {
            error(c, first_offset(c),
                  c.keyword +
                      " is out of sequence (CSMP STATEMENT OUT OF SEQUENCE): segments come in "
                      "the order INITIAL, DYNAMIC, TERMINAL, each once");
            return;
        }
        if (k == SectionKind::Terminal && current_ == SectionKind::Initial && seen_segment_) {
            // INITIAL directly followed by TERMINAL: there is no DYNAMIC segment.
            warning(c, first_offset(c),
                    "TERMINAL follows INITIAL: the deck has no DYNAMIC segment");
        }
        close_implicit_loop_at_section_end();
        barrier_.clear();
        current_ = k;
        seen_segment_ = true;
    }

    // ---- MACRO ... ENDMAC (csmp-language.md §2.2) ---------------------------------------------
    // A macro is a template: every invocation `outs = NAME(args)` is replaced by the body's
    // statements with the header's dummy outputs and inputs replaced positionally by the
    // invocation's names and argument expressions, and every other variable the body assigns
    // renamed to a fresh ZZnnnn of its own; names the body only reads stay global.
    // Replaces the names of one body statement for one invocation.
    struct Substitution {
        std::map<std::string, const ast::Expr*> inputs; // dummy -> argument expression
        std::map<std::string, std::string> renames;     // dummy output or internal -> name
    };

    struct MacroDef {
        std::string name;
        std::vector<std::string> outputs, inputs;
        std::vector<const ast::Card*> body;
        bool procedural = false;               // a PROCEDURAL card was read
        std::vector<fortran::FStatement> code; // the procedural part
        std::vector<cards::Statement> code_cards;
        Located where;
    };

    // ---- procedural code (PROCEDURE ... ENDPRO, PROCEDURAL macro bodies) -------------------
    struct OpenProcedure {
        ProceduralBlock block;
        Located where;
    };

    // NOSORT ... SORT: procedural code kept in its written place. It is one node of the sort
    // whose first output is a generated name (as CSMP III lists it); every statement written
    // before it in the section is among its inputs, and it is among the inputs of every
    // statement written after it, so the sort keeps the order the deck gives.
    void follow_barrier(Statement& s) const {
        if (barrier_.empty()) return;
        s.inputs.push_back(barrier_);
        s.input_locs.push_back(s.loc);
    }

    void open_nosort(const ast::Card& c) {
        if (current_ == SectionKind::Terminal) return; // TERMINAL is procedural already
        if (after_first_end_) {
            error(c, first_offset(c), "the model structure cannot change after the first END card");
            return;
        }
        if (!seen_segment_) current_ = SectionKind::Dynamic;
        open_nosort_ = std::make_unique<OpenProcedure>();
        open_nosort_->block.name = "NOSORT";
        open_nosort_->where = where(c, first_offset(c));
    }

    void close_nosort() {
        auto open = std::move(open_nosort_);
        ProceduralBlock block = std::move(open->block);
        for (const auto& cs : block.cards)
            for (const auto& piece : cs.pieces)
                block.lines[piece.line] = deck_.card(piece.line);
        Section& sec = model_.section(current_);
        std::vector<std::string> before;
        for (const auto& st : sec.statements)
            if (!st.outputs_are_states())
                before.insert(before.end(), st.outputs.begin(), st.outputs.end());
        const std::string name = generated_name();
        if (!add_procedural(std::move(block), open->where, name)) return;
        auto& s = sec.statements.back();
        for (const auto& b : before) {
            s.inputs.push_back(b);
            s.input_locs.push_back(open->where.loc);
        }
        barrier_ = name;
    }

    void procedure_header(const ast::Card& c) {
        const auto& a = std::get<ast::Assignment>(c.body);
        const ast::Call* call = as_single_call(a.value);
        open_procedure_ = std::make_unique<OpenProcedure>();
        open_procedure_->block.name = call ? call->function.id : "PROCEDURE";
        open_procedure_->where = where(c, first_offset(c));
    }

    // One procedural statement: parsed by the FORTRAN reader, positions kept.
    bool read_procedural(const ast::Card& c, std::vector<fortran::FStatement>& code,
                         std::vector<cards::Statement>& card_list) {
        card_list.push_back(stmt(c));
        fortran::FStatement fs;
        if (!fortran::parse_procedural(deck_, card_list.back(), card_list.size() - 1, fs, sink_))
            return false;
        if (fs.kind == fortran::Kind::End || fs.kind == fortran::Kind::Declare) {
            error(c, first_offset(c),
                  "END and declarations do not belong in procedural model code");
            return false;
        }
        name_elements(card_list.back(), fs);
        code.push_back(std::move(fs));
        return true;
    }

    // Constant subscripts of model arrays in procedural code become element names.
    void name_elements(const cards::Statement& st, fortran::FStatement& fs) {
        for (ast::Expr* e : {&fs.value, &fs.from, &fs.to})
            name_elements(st, *e);
        if (fs.step) name_elements(st, *fs.step);
        for (auto& a : fs.args)
            name_elements(st, a);
        if (fs.index) {
            name_elements(st, *fs.index);
            const ast::Number* k = as_single_number(*fs.index);
            auto it = model_.arrays.find(fs.target.id);
            if (it == model_.arrays.end()) {
                deck_.report(sink_, diag::Severity::Error, st, fs.target.offset,
                             fs.target.id + " is not an array; declare it with STORAGE " +
                                 fs.target.id + "(size)");
            } else if (k && k->is_integer) {
                if (k->value < 1 || k->value > it->second)
                    deck_.report(sink_, diag::Severity::Error, st, fs.index->offset,
                                 "subscript outside " + fs.target.id + "(1-" +
                                     std::to_string(it->second) + ")");
                else
                    fs.target.id = element_name(fs.target.id, static_cast<int>(k->value));
                fs.index.reset();
            }
        } else if ((fs.kind == fortran::Kind::Assign || fs.kind == fortran::Kind::Do) &&
                   is_array(fs.target.id)) {
            deck_.report(sink_, diag::Severity::Error, st, fs.target.offset,
                         fs.target.id + " is an array: assign one element, e.g. " +
                             element_name(fs.target.id, 1));
        }
        if (fs.then) name_elements(st, *fs.then);
    }

    void procedure_body_card(const ast::Card& c) {
        auto& open = *open_procedure_;
        if (c.kind == CardKind::Endpro) {
            ProceduralBlock block = std::move(open.block);
            for (const auto& cs : block.cards)
                for (const auto& piece : cs.pieces)
                    block.lines[piece.line] = deck_.card(piece.line);
            auto where_at = open.where;
            open_procedure_.reset();
            add_procedural(std::move(block), where_at);
            return;
        }
        read_procedural(c, open.block.statements, open.block.cards);
    }

    // Calls in procedural code: known functions with the right argument counts, and no block
    // that needs the sort's placement (integrators, ZHOLD/DELAY, IMPL, OUTSW).
    void check_procedural_calls(const ProceduralBlock& block) {
        std::function<void(const fortran::FStatement&)> check = [&](const fortran::FStatement& st) {
            auto in = [&](const ast::Expr& e) {
                for_each_call(e, [&](const ast::Call& call) {
                    const auto& card = block.cards[st.card];
                    const auto loc = card.loc(call.function.offset);
                    const std::string text = block.card(loc.line);
                    const std::string& n = call.function.id;
                    if (functions_.count(n)) return; // a FORTRAN FUNCTION
                    const stdlib::Builtin* b = stdlib::find(n);
                    const int args = static_cast<int>(call.args.size());
                    if (is_array(n)) {
                        if (args != 1)
                            sink_.error(loc, n + " is a one-dimensional array: one subscript",
                                        text);
                    } else if (subroutines_.count(n)) {
                        sink_.error(loc, n + " is a SUBROUTINE: CALL it", text);
                    } else if (!b) {
                        sink_.error(loc, "unknown function '" + n + "' in procedural code", text);
                    } else if (b->is_dynamic() || b->breaks_loops() || b->implicit_loop ||
                               b->multi) {
                        sink_.error(loc,
                                    n + " cannot be used in procedural code; write it as a "
                                        "structure statement",
                                    text);
                    } else if (args < b->min_args || (b->max_args >= 0 && args > b->max_args)) {
                        sink_.error(
                            loc, n + ": wrong number of arguments (" + std::to_string(args) + ")",
                            text);
                    } else if (b->table && !as_single_name(call.args.front())) {
                        sink_.error(loc,
                                    n + "'s first argument must be the name of a FUNCTION table",
                                    text);
                    } else if (b->table) {
                        model_.table_refs.emplace(as_single_name(call.args.front())->id,
                                                  Located{loc, text});
                    }
                });
            };
            fortran::for_each_own_expression(st, in);
            if (st.kind == fortran::Kind::Call) check_call_statement(block, st);
            if (st.kind == fortran::Kind::Write || st.kind == fortran::Kind::Format) {
                const auto loc = block.cards[st.card].loc(0);
                sink_.error(loc,
                            "WRITE and FORMAT belong in FORTRAN subprograms after STOP; CALL a "
                            "SUBROUTINE that writes",
                            block.card(loc.line));
            }
            if (st.then) check(*st.then);
        };

        for (const auto& st : block.statements)
            check(st);
    }

    // CALL in procedural code: a SUBROUTINE of the deck with its argument count, or
    // CALL DEBUG(N, T) (csmp-language.md §5.6).
    void check_call_statement(const ProceduralBlock& block, const fortran::FStatement& st) {
        const auto loc = block.cards[st.card].loc(st.target.offset);
        const std::string text = block.card(loc.line);
        const std::string& n = st.target.id;
        if (n == "DEBUG") {
            if (st.args.size() != 2)
                sink_.error(loc, "CALL DEBUG(N, T): dump N passes from TIME T on", text);
            return;
        }
        auto s = subroutines_.find(n);
        if (s == subroutines_.end()) {
            sink_.error(loc,
                        "no SUBROUTINE " + n + " in the deck (subprograms go after STOP)" +
                            (functions_.count(n) ? "; " + n + " is a FUNCTION" : ""),
                        text);
            return;
        }
        if (st.args.size() != s->second.size())
            sink_.error(loc,
                        "SUBROUTINE " + n + " takes " + std::to_string(s->second.size()) +
                            " arguments, " + std::to_string(st.args.size()) + " given",
                        text);
        for (std::size_t k = 0; k < st.args.size() && k < s->second.size(); ++k) {
            if (s->second[k] && !as_single_name(st.args[k]) &&
                !(sema::as_single_call(st.args[k]) &&
                  is_array(sema::as_single_call(st.args[k])->function.id)))
                sink_.error(block.cards[st.card].loc(st.args[k].offset),
                            "SUBROUTINE " + n + " assigns argument " + std::to_string(k + 1) +
                                ": give a variable here",
                            text);
        }
    }

    // Adds a procedural block as one statement. D6: its inputs are the names it reads before

    // writing them (in written order), its outputs every name it writes.
    // False (reported) when the block cannot be added.
    bool add_procedural(ProceduralBlock block, const Located& at,
                        const std::string& first_output = "") {
        if (after_first_end_) {
            sink_.error(at.loc, "the model structure cannot change after the first END card",
                        at.card);
            return false;
        }
        check_procedural_calls(block);
        Statement s;
        std::set<std::string> written, read;
        std::function<void(const fortran::FStatement&)> scan = [&](const fortran::FStatement& st) {
            auto read_name = [&](const std::string& id, std::size_t offset) {
                if (!written.count(id) && read.insert(id).second) {
                    s.inputs.push_back(id);
                    s.input_locs.push_back(block.cards[st.card].loc(offset));
                }
            };
            auto write_name = [&](const std::string& id) {
                if (written.insert(id).second) s.outputs.push_back(id);
            };
            // A whole array (a computed subscript, or an array passed to a SUBROUTINE).
            auto whole = [&](const std::string& array, auto&& each) {
                for (int k = 1; k <= model_.arrays.at(array); ++k)
                    each(element_name(array, k));
            };
            auto reads = [&](const ast::Expr& e) {
                for_each_name(e, [&](const ast::Name& n) {
                    if (is_array(n.id))
                        whole(n.id, [&](const std::string& el) { read_name(el, n.offset); });
                    else
                        read_name(n.id, n.offset);
                });
                for (const auto& el : indexed_elements(e))
                    read_name(el, e.offset);
            };
            fortran::for_each_own_expression(st, reads);
            if (st.then) scan(*st.then);
            if (st.kind == fortran::Kind::Assign && st.index && is_array(st.target.id)) {
                whole(st.target.id, write_name);
            } else if (st.kind == fortran::Kind::Assign || st.kind == fortran::Kind::Do) {
                write_name(st.target.id);
            }
            if (st.kind == fortran::Kind::Call) {
                auto sub = subroutines_.find(st.target.id);
                for (std::size_t k = 0;
                     sub != subroutines_.end() && k < st.args.size() && k < sub->second.size();
                     ++k) {
                    const ast::Name* n = as_single_name(st.args[k]);
                    if (!sub->second[k]) continue;
                    const ast::Call* el = sema::as_single_call(st.args[k]);
                    if (!n && el && is_array(el->function.id)) { // A(I): any element
                        whole(el->function.id, write_name);
                        continue;
                    }
                    if (!n) continue;
                    if (is_array(n->id))
                        whole(n->id, write_name);
                    else
                        write_name(n->id);
                }
            }
        };

        for (const auto& st : block.statements)
            scan(st);
        if (!first_output.empty()) {
            // A NOSORT section's generated name leads; a macro's header output moves to the
            // front, so `csmp sort` lists the expansion by the name the deck wrote.
            auto it = std::find(s.outputs.begin(), s.outputs.end(), first_output);
            if (it == s.outputs.end())
                s.outputs.insert(s.outputs.begin(), first_output);
            else
                std::rotate(s.outputs.begin(), it, it + 1);
        }
        if (s.outputs.empty()) s.outputs.push_back(generated_name()); // CSMP names it ZZnnnn too
        follow_barrier(s);
        s.loc = at.loc;
        s.card = at.card;
        model_.procedural_blocks.push_back(std::move(block));
        s.procedural = &model_.procedural_blocks.back();
        s.group = open_group_;
        model_.section(current_).statements.push_back(std::move(s));
        ++structure_statements_;
        return true;
    }

    // Renames inside a procedural statement for one macro invocation.
    void substitute(fortran::FStatement& st, const Substitution& sub) {
        if (st.kind == fortran::Kind::Assign || st.kind == fortran::Kind::Do) {
            if (auto r = sub.renames.find(st.target.id); r != sub.renames.end())
                st.target.id = r->second;
        }
        if (st.index) substitute(*st.index, sub);
        for (auto& a : st.args)
            substitute(a, sub);
        substitute(st.value, sub);
        substitute(st.from, sub);

        substitute(st.to, sub);
        if (st.step) substitute(*st.step, sub);
        if (st.then) substitute(*st.then, sub);
    }

    void expand_procedural(const ast::Card& c, const ast::Assignment& a, const ast::Call& call,
                           const MacroDef& def, Substitution& sub) {
        // Inputs the code assigns (a filter's stored past values) must be variables.
        std::set<std::string> assigned;
        std::function<void(const fortran::FStatement&)> collect =
            [&](const fortran::FStatement& st) {
                if (st.kind == fortran::Kind::Assign || st.kind == fortran::Kind::Do)
                    assigned.insert(st.target.id);
                if (st.then) collect(*st.then);
            };
        for (const auto& st : def.code)
            collect(st);
        for (std::size_t k = 0; k < def.inputs.size(); ++k) {
            const ast::Name* actual = as_single_name(call.args[k]);
            if (actual) {
                sub.inputs.erase(def.inputs[k]);
                sub.renames[def.inputs[k]] = actual->id;
            } else if (assigned.count(def.inputs[k])) {
                error(c, call.args[k].offset,
                      "MACRO " + def.name + " assigns its input " + def.inputs[k] +
                          ": give a variable here");
            }
        }
        for (const auto& n : assigned) {
            if (!sub.renames.count(n) && !sub.inputs.count(n)) sub.renames[n] = generated_name();
        }
        ProceduralBlock block;
        block.name = def.name;
        block.cards = def.code_cards;
        for (const auto& cs : block.cards)
            for (const auto& piece : cs.pieces)
                block.lines[piece.line] = deck_.card(piece.line);
        for (const auto& st : def.code) {
            block.statements.push_back(st);
            substitute(block.statements.back(), sub);
        }
        add_procedural(std::move(block), where(c, call.function.offset),
                       a.targets.empty() ? std::string() : a.targets.front().id);
    }

    void macro_header(const ast::Card& c) {
        const auto& a = std::get<ast::Assignment>(c.body);
        const ast::Call* call = as_single_call(a.value);
        if (!call) {
            error(c, a.value.offset,
                  "a MACRO header reads OUTPUTS=NAME(INPUTS) (INCORRECT MACRO STATEMENT)");
            return;
        }
        MacroDef def;
        def.name = call->function.id;
        def.where = where(c, call->function.offset);
        for (const auto& t : a.targets)
            def.outputs.push_back(t.id);
        for (const auto& arg : call->args) {
            const ast::Name* n = as_single_name(arg);
            if (!n) {
                error(c, arg.offset, "macro dummy arguments are names (INCORRECT MACRO STATEMENT)");
                return;
            }
            def.inputs.push_back(n->id);
        }
        if (stdlib::find(def.name)) {
            error(c, call->function.offset,
                  "MACRO " + def.name + " has the name of a built-in function");
            return;
        }
        if (structure_statements_ > 0) {
            warning(c, first_offset(c),
                    "MACRO definitions belong before the structure statements (CSMP STATEMENT OUT "
                    "OF SEQUENCE)");
        }
        open_macro_ = std::make_unique<MacroDef>(std::move(def));
    }

    void macro_body_card(const ast::Card& c) {
        if (c.kind == CardKind::Endmac) {
            auto def = std::move(open_macro_);
            if (def->body.empty() && def->code.empty())
                warning(c, first_offset(c), "MACRO " + def->name + " has no statements");
            macros_[def->name] = std::move(*def);
            return;
        }
        if (c.kind == CardKind::Procedural) {
            open_macro_->procedural = true;
            return;
        }
        if (c.kind == CardKind::Fortran && open_macro_->procedural) {
            read_procedural(c, open_macro_->code, open_macro_->code_cards);
            return;
        }
        if (c.kind == CardKind::Assignment) {
            open_macro_->body.push_back(&c);
            return;
        }
        if (c.kind == CardKind::Macro) {
            error(c, first_offset(c),
                  "MACRO inside MACRO " + open_macro_->name + " (ENDMAC missing?)");
            return;
        }
        error(c, first_offset(c), "only structure statements may stand in a MACRO body");
    }

    void substitute(ast::Operand& op, const Substitution& sub) {
        auto& v = op.get();
        if (auto* n = boost::get<ast::Name>(&v)) {
            if (auto in = sub.inputs.find(n->id); in != sub.inputs.end()) {
                op = ast::x3::forward_ast<ast::Expr>(*in->second); // as if parenthesised
            } else if (auto r = sub.renames.find(n->id); r != sub.renames.end()) {
                n->id = r->second;
            }
        } else if (auto* c = boost::get<ast::x3::forward_ast<ast::Call>>(&v)) {
            for (auto& a : c->get().args)
                substitute(a, sub);
        } else if (auto* s = boost::get<ast::x3::forward_ast<ast::Signed>>(&v)) {
            substitute(s->get().operand, sub);
        } else if (auto* e = boost::get<ast::x3::forward_ast<ast::Expr>>(&v)) {
            substitute(e->get(), sub);
        }
    }
    void substitute(ast::Expr& e, const Substitution& sub) {
        substitute(e.first, sub);
        for (auto& o : e.rest)
            substitute(o.operand, sub);
    }

    void expand_macro(const ast::Card& c, const ast::Assignment& a, const ast::Call& call,
                      const MacroDef& def) {
        if (a.targets.size() != def.outputs.size() || call.args.size() != def.inputs.size()) {
            error(c, call.function.offset,
                  "MACRO " + def.name + " has " + std::to_string(def.outputs.size()) +
                      " output(s) and " + std::to_string(def.inputs.size()) +
                      " input(s); this call gives " + std::to_string(a.targets.size()) + " and " +
                      std::to_string(call.args.size()) + " (INCORRECT MACRO STATEMENT)");
            return;
        }
        if (macro_budget_spent_) return; // reported once, at the call that spent it
        if (std::find(active_macros_.begin(), active_macros_.end(), def.name) !=
            active_macros_.end()) {
            std::string chain;
            for (const auto& m : active_macros_)
                chain += m + " -> ";
            error(c, call.function.offset,
                  "MACRO " + def.name + " is called inside its own expansion (" + chain + def.name +
                      "): a macro may call other macros, but not call itself");
            return;
        }
        if (active_macros_.size() >= kMaxMacroDepth) {
            error(c, call.function.offset,
                  "macros nested more than " + std::to_string(kMaxMacroDepth) + " deep");
            return;
        }
        macro_statements_ += def.body.size() + def.code.size();
        if (macro_statements_ > limits_.macro_statements) {
            error(c, call.function.offset,
                  "expanding MACRO " + def.name + " passes " +
                      std::to_string(limits_.macro_statements) +
                      " statements made by macro calls in this deck (do macros call each other "
                      "many times over?)");
            macro_budget_spent_ = model_.over_budget = true;
            return;
        }
        active_macros_.push_back(def.name);
        const std::size_t first_new = model_.section(current_).statements.size();
        Substitution sub;
        for (std::size_t k = 0; k < def.inputs.size(); ++k)
            sub.inputs[def.inputs[k]] = &call.args[k];
        for (std::size_t k = 0; k < def.outputs.size(); ++k)
            sub.renames[def.outputs[k]] = a.targets[k].id;
        for (const ast::Card* body : def.body) {
            for (const auto& t : std::get<ast::Assignment>(body->body).targets) {
                if (sub.inputs.count(t.id)) {
                    error(*body, t.offset, "MACRO " + def.name + " assigns its input " + t.id);
                } else if (!sub.renames.count(t.id)) {
                    sub.renames[t.id] = generated_name();
                }
            }
        }
        for (const ast::Card* body : def.body) {
            ast::Assignment copy = std::get<ast::Assignment>(body->body);
            for (auto& t : copy.targets)
                if (auto r = sub.renames.find(t.id); r != sub.renames.end()) t.id = r->second;
            substitute(copy.value, sub);
            assignment(*body, copy);
        }
        if (def.procedural) expand_procedural(c, a, call, def, sub);
        active_macros_.pop_back();
        record_macro_origin(c, call, def, sub, first_new);
    }

    // Where the statements of one expansion came from, for `csmp explain`: this call (inner
    // calls recorded theirs first, so it goes in front), and the body's name for each ZZnnnn.
    void record_macro_origin(const ast::Card& c, const ast::Call& call, const MacroDef& def,
                             const Substitution& sub, std::size_t first_new) {
        const Located at = where(c, call.function.offset);
        const MacroCall here{def.name, at.loc, at.card};
        auto& statements = model_.section(current_).statements;
        for (std::size_t i = first_new; i < statements.size(); ++i) {
            auto& m = statements[i].macros;
            m.insert(m.begin(), here);
        }
        for (const auto& [dummy, name] : sub.renames) {
            // (dummy by an init-capture: clang 14, the WebAssembly build's, cannot capture a
            // structured binding.)
            const auto is = [&d = dummy](const std::vector<std::string>& l) {
                return std::find(l.begin(), l.end(), d) != l.end();
            };
            if (!is(def.outputs) && !is(def.inputs))
                model_.macro_internals.emplace(name, Model::MacroInternal{dummy, here});
        }
    }

    void assignment(const ast::Card& c) { assignment(c, std::get<ast::Assignment>(c.body)); }

    // `c` gives positions: the card itself, or for an expanded macro statement its body card.
    void assignment(const ast::Card& c, const ast::Assignment& a) {
        if (after_first_end_) {
            error(c, first_offset(c), "the model structure cannot change after the first END card");
            return;
        }
        if (seen_segment_ == false) current_ = SectionKind::Dynamic; // no labels: all DYNAMIC
        if (const ast::Call* call = as_single_call(a.value)) {
            if (auto m = macros_.find(call->function.id); m != macros_.end()) {
                expand_macro(c, a, *call, m->second);
                return;
            }
            if (call->function.id == "INTGRL" && call->args.size() == 3) {
                if (is_array(a.targets.front().id)) array_integrator(c, a, *call);
                return; // else reported by declare_arrays
            }
        }
        model_.owned_exprs.push_back(a.value);
        ast::Expr& rhs = model_.owned_exprs.back();
        Section& sec = model_.section(current_);

        broken_ = false;
        name_elements(c, rhs);
        hoist(c, rhs, sec);

        Statement s;
        for (const auto& t : a.targets) {
            auto names = elements(c, t, false);
            if (names.size() != 1) return;
            s.outputs.push_back(names.front());
        }

        s.loc = where(c, a.targets.front().offset).loc;
        s.card = deck_.card(s.loc.line);
        s.expr = &rhs;
        if (ast::Call* call = as_single_call(rhs)) {
            const stdlib::Builtin* b = stdlib::find(call->function.id);
            if (b && (b->is_dynamic() || b->breaks_loops())) {
                s.call = call;
                s.block = b;
            }
        }
        const ast::Call* root = as_single_call(rhs);
        const stdlib::Builtin* root_fn = root ? stdlib::find(root->function.id) : nullptr;
        const std::size_t gives = root_fn ? static_cast<std::size_t>(root_fn->outputs) : 1;
        if (s.outputs.size() != gives && !(root && !root_fn)) {
            std::string what = root ? root->function.id : std::string("an expression");
            error(c, a.targets[s.outputs.size() > 1 ? 1 : 0].offset,
                  std::to_string(s.outputs.size()) + (s.outputs.size() == 1 ? " name" : " names") +
                      " on the left, but " + what + " gives " + std::to_string(gives) +
                      (gives == 1 ? " value" : " values"));
        }
        if (s.block && sec.kind != SectionKind::Dynamic) {
            error(c, s.call->offset,
                  std::string(s.block->name) +
                      " is a dynamic block; it may only be used in DYNAMIC");
        }
        s.broken = broken_;
        if (root_fn && root_fn->implicit_loop) {
            open_implicit_loop(c, *root, s, sec);
        } else {
            collect_inputs(c, s);
            s.group = open_group_;
        }
        follow_barrier(s);
        sec.statements.push_back(std::move(s));
        ++structure_statements_;
        if (open_group_ >= 0) {
            auto& g = sec.groups[static_cast<std::size_t>(open_group_)];
            const auto& outs = sec.statements.back().outputs;
            if (std::find(outs.begin(), outs.end(), g.fofy) != outs.end()) {
                g.last = sec.statements.size() - 1;
                g.closed = true;
                open_group_ = -1;
            }
        }
    }

    // Y = IMPL(IC, ERRB, FOFY) starts an implicit loop that ends at the statement computing FOFY.
    void open_implicit_loop(const ast::Card& c, const ast::Call& call, Statement& s, Section& sec) {
        if (open_group_ >= 0) {
            error(c, call.offset,
                  "IMPL inside another implicit loop (INCORRECT IMPLICIT STATEMENT)");
            return;
        }
        const ast::Name* fofy = call.args.size() == 3 ? as_single_name(call.args[2]) : nullptr;
        if (!fofy) {
            if (call.args.size() == 3)
                error(c, call.args[2].offset,
                      "IMPL's third argument must name the variable of the loop's last statement "
                      "(INCORRECT IMPLICIT STATEMENT)");
            return;
        }
        if (fofy->id == s.outputs.front()) {
            error(c, call.args[2].offset,
                  "IMPL's third argument must be computed by a later statement, not by IMPL itself "
                  "(INCORRECT IMPLICIT STATEMENT)");
            return;
        }
        ImplicitGroup g;
        g.first = sec.statements.size();
        g.y = s.outputs.front();
        g.fofy = fofy->id;
        g.ic = &call.args[0];
        g.errb = &call.args[1];
        s.group = static_cast<int>(sec.groups.size());
        open_group_ = s.group;
        open_group_card_ = where(c, call.offset);
        std::set<std::string> seen;
        for (std::size_t k = 0; k < 2; ++k) {
            for_each_name(call.args[k], [&](const ast::Name& n) {
                if (!seen.insert(n.id).second) return;
                s.inputs.push_back(n.id);
                s.input_locs.push_back(where(c, n.offset).loc);
            });
        }
        sec.groups.push_back(g);
    }

    void close_implicit_loop_at_section_end() {
        if (open_group_ < 0) return;
        sink_.error(open_group_card_.loc,
                    "no statement after this IMPL computes its third argument (INCORRECT IMPLICIT "
                    "STATEMENT)",
                    open_group_card_.card);
        open_group_ = -1;
    }

    // Replaces every dynamic-block call nested inside an expression by a generated variable
    // ZZnnnn with a statement of its own (the CSMP translator does the same), innermost first.
    void hoist(const ast::Card& c, ast::Expr& e, Section& sec) {
        ast::Call* root = as_single_call(e);
        hoist_expr(c, e, sec, root);
    }
    void hoist_expr(const ast::Card& c, ast::Expr& e, Section& sec, const ast::Call* root) {
        hoist_operand(c, e.first, sec, root);
        for (auto& o : e.rest)
            hoist_operand(c, o.operand, sec, root);
    }
    void hoist_operand(const ast::Card& c, ast::Operand& op, Section& sec, const ast::Call* root) {
        auto& v = op.get();
        if (auto* s = boost::get<ast::x3::forward_ast<ast::Signed>>(&v)) {
            hoist_operand(c, s->get().operand, sec, root);
            return;
        }
        if (auto* e = boost::get<ast::x3::forward_ast<ast::Expr>>(&v)) {
            hoist_expr(c, e->get(), sec, root);
            return;
        }
        auto* fc = boost::get<ast::x3::forward_ast<ast::Call>>(&v);
        if (!fc) return;
        ast::Call& call = fc->get();
        if (is_array(call.function.id)) { // A(I): an element with a computed subscript
            if (call.args.size() != 1) {
                broken_ = true;
                error(c, call.function.offset,
                      call.function.id + " is a one-dimensional array: one subscript");
            }
            for (auto& a : call.args)
                hoist_expr(c, a, sec, root);
            return;
        }
        check_call(c, call);
        for (auto& a : call.args)
            hoist_expr(c, a, sec, root);
        const stdlib::Builtin* b = stdlib::find(call.function.id);
        if (b && b->implicit_loop && &call != root) {
            error(c, call.function.offset, "IMPL must stand alone: Y = IMPL(IC, ERRB, FOFY)");
        }
        if (b && b->outputs > 1 && &call != root) {
            error(c, call.function.offset,
                  std::string(b->name) + " gives " + std::to_string(b->outputs) +
                      " values; write it alone on the right of " + std::to_string(b->outputs) +
                      " names (Y1,Y2=" + std::string(b->name) + "(...))");
        }
        if (&call == root || !b || !(b->is_dynamic() || b->breaks_loops())) return;

        model_.owned_calls.push_back(call);
        Statement s;
        s.outputs.push_back(generated_name());
        s.call = &model_.owned_calls.back();
        s.block = b;
        s.loc = where(c, call.offset).loc;
        s.card = deck_.card(s.loc.line);
        s.generated = true;
        if (sec.kind != SectionKind::Dynamic) {
            error(c, call.offset,
                  std::string(b->name) + " is a dynamic block; it may only be used in DYNAMIC");
        }
        collect_inputs(c, s);
        s.group = open_group_;
        follow_barrier(s);
        ast::Name ref(s.outputs.front());
        ref.offset = call.offset;
        sec.statements.push_back(std::move(s));
        op = ref;
    }

    // CSMP functions this version does not have yet.
    static bool is_planned_function(const std::string& n) {
        static const std::set<std::string> planned = {"PIPE", "TWOVAR"};
        return planned.count(n) != 0;
    }

    static std::string unknown_function_message(const ast::Call& call) {
        const std::string& n = call.function.id;
        if (is_planned_function(n))
            return n + " is a CSMP III function whose arguments no source available to csmp "
                       "documents (csmp-language.md §6); it is not supported";

        std::string m = "unknown function '" + n + "'";
        std::vector<std::string_view> names;
        for (const auto& b : stdlib::all())
            names.push_back(b.name);
        if (auto hint = diag::closest(n, names)) m += "; did you mean " + *hint + "?";
        return m;
    }

    // AFGEN/NLFGEN name a FUNCTION table with their first argument.
    void check_table_argument(const ast::Card& c, const ast::Call& call) {
        const ast::Expr& first = call.args.front();
        const ast::Name* name = nullptr;
        name = as_single_name(first);
        if (!name) {
            broken_ = true;
            error(c, first.offset,
                  call.function.id + "'s first argument must be the name of a FUNCTION table");
            return;
        }
        model_.table_refs.emplace(name->id, where(c, name->offset));
    }

    // DELAY(N, P, X): N, the number of points, is a whole constant; P > 0 when written.
    void check_delay_arguments(const ast::Card& c, const ast::Call& call) {
        const ast::Number* n = as_single_number(call.args[0]);
        if (!n || !n->is_integer || n->value < 1 || n->value > 100000) {
            broken_ = true;
            error(c, call.args[0].offset,
                  "DELAY's first argument N must be a whole number from 1 to 100000");
        }
        if (const ast::Number* p = as_single_number(call.args[1]); p && p->value <= 0) {
            broken_ = true;
            error(c, call.args[1].offset, "DELAY's delay P must be positive");
        }
    }

    // Unknown functions and wrong argument counts.
    void check_call(const ast::Card& c, const ast::Call& call) {
        const int n = static_cast<int>(call.args.size());
        // A deck FUNCTION replaces a built-in of the same name (as a Fortran subprogram
        // replaces the library's).
        if (auto f = functions_.find(call.function.id); f != functions_.end()) {
            if (const stdlib::Builtin* other = stdlib::find(f->first);
                other && shadow_noted_.insert(f->first).second) {
                sink_.note(where(c, call.function.offset).loc,
                           "the deck's FUNCTION " + f->first + " is used, not the " +
                               (other->native ? "native" : "built-in") + " " + f->first,
                           deck_.card(where(c, call.function.offset).loc.line));
            }
            if (n != f->second) {
                broken_ = true;
                error(c, call.function.offset,
                      "FUNCTION " + f->first + " takes " + std::to_string(f->second) + " argument" +
                          (f->second == 1 ? "" : "s") + ", " + std::to_string(n) + " given");
            }
            return;
        }
        const stdlib::Builtin* b = stdlib::find(call.function.id);
        if (!b && macros_.count(call.function.id)) {
            broken_ = true;
            error(c, call.function.offset,
                  "MACRO " + call.function.id +
                      " must stand alone on the right: OUTPUTS = " + call.function.id + "(INPUTS)");
            return;
        }
        if (!b && subroutines_.count(call.function.id)) {
            broken_ = true;
            error(c, call.function.offset,
                  call.function.id +
                      " is a SUBROUTINE: CALL it from procedural code (NOSORT, PROCEDURE)");
            return;
        }
        if (!b) {
            broken_ = true;
            error(c, call.function.offset, unknown_function_message(call));
            return;
        }

        if (b->name == "INTGRL" && n == 3) {
            broken_ = true;
            error(
                c, call.function.offset,
                "the array integrator INTGRL(IC,X,N) is not supported yet by this version of csmp");
            return;
        }

        if (b->table && n >= 1) check_table_argument(c, call);
        if (b->memory && b->memory->cells_per_point > 0 && n == 3) check_delay_arguments(c, call);
        if (n < b->min_args || (b->max_args >= 0 && n > b->max_args)) {
            std::string want = b->min_args == b->max_args ? std::to_string(b->min_args)
                               : b->max_args < 0 ? "at least " + std::to_string(b->min_args)
                                                 : std::to_string(b->min_args) + " to " +
                                                       std::to_string(b->max_args);
            broken_ = true;
            error(c, call.function.offset,
                  std::string(b->name) + " takes " + want + " argument" + (want == "1" ? "" : "s") +
                      ", " + std::to_string(n) + " given");
        }
    }

    void collect_inputs(const ast::Card& c, Statement& s) const {
        std::set<std::string> seen;
        auto add_one = [&](const std::string& id, std::size_t offset) {
            if (!seen.insert(id).second) return;
            s.inputs.push_back(id);
            s.input_locs.push_back(where(c, offset).loc);
        };
        // A whole array (an argument of a FUNCTION) reads every element.
        auto add = [&](const ast::Name& n) {
            if (auto a = model_.arrays.find(n.id); a != model_.arrays.end()) {
                for (int k = 1; k <= a->second; ++k)
                    add_one(element_name(n.id, k), n.offset);
            } else {
                add_one(n.id, n.offset);
            }
        };

        std::vector<const ast::Expr*> exprs;
        if (s.call && s.generated) {
            for (const auto& a : s.call->args)
                exprs.push_back(&a);
        } else {
            exprs.push_back(s.expr);
        }
        for (const ast::Expr* e : exprs) {
            for_each_name(*e, add);
            for (const auto& el : indexed_elements(*e)) {
                ast::Name n(el);
                n.offset = e->offset;
                add(n);
            }
        }
    }

    // ---- data and control cards -------------------------------------------------------------
    void data_card(const ast::Card& c) {
        const auto& items = std::get<std::vector<ast::DataItem>>(c.body);
        for (const auto& it : items) {
            if (it.name.id.find('(') != std::string::npos || is_array(it.name.id)) {
                element_data(c, it);
                continue;
            }
            if (c.kind == CardKind::Table) {
                error(c, it.name.offset, "TABLE gives array elements: NAME(k)=value");
                continue;
            }
            DataAssignment d;
            static_cast<Located&>(d) = where(c, it.name.offset);
            d.name = it.name.id;
            d.keyword = c.keyword;
            if (const auto* v = boost::get<double>(&it.value)) {
                d.values.push_back(*v);
            } else {
                d.multi = true;
                expand_list(c, boost::get<std::vector<ast::ListEntry>>(it.value), d.values);
                if (d.values.empty()) continue; // every entry was refused (reported)
            }
            run().data.push_back(std::move(d));
        }
    }

    // Array elements on a data card: `A(3)=v`, `A(1-5)=v` (every element v) or
    // `A(1-3)=(v1,v2,v3)`, where `n*v` stands for n copies of v as in a Fortran DATA list.
    void element_data(const ast::Card& c, const ast::DataItem& it) {
        const auto names = elements(c, it.name, true);
        if (names.empty()) return;
        std::vector<double> values;
        if (const auto* v = boost::get<double>(&it.value)) {
            values.assign(names.size(), *v);
        } else {
            for (const auto& e : boost::get<std::vector<ast::ListEntry>>(it.value))
                values.insert(values.end(), e.count ? static_cast<std::size_t>(*e.count) : 1,
                              e.value);
            if (values.size() != names.size()) {
                error(c, it.name.offset,
                      it.name.id + " has " + std::to_string(names.size()) + " elements but " +
                          std::to_string(values.size()) + " values (ERROR IN TABLE ENTRY)");
                return;
            }
        }
        for (std::size_t k = 0; k < names.size(); ++k) {
            DataAssignment d;
            static_cast<Located&>(d) = where(c, it.name.offset);
            d.name = names[k];
            d.keyword = c.keyword;
            d.values.push_back(values[k]);
            run().data.push_back(std::move(d));
        }
    }

    // `(v1, v2, n*d)`: n further values, each d more than the last (decisions.md D9).
    void expand_list(const ast::Card& c, const std::vector<ast::ListEntry>& list,
                     std::vector<double>& out) {
        for (const auto& e : list) {
            if (!e.count) {
                out.push_back(e.value);
                continue;
            }
            if (out.empty()) {
                error(c, e.offset, "a list may not start with n*d: there is no value to increment");
                continue;
            }
            if (*e.count <= 0) {
                error(c, e.offset, "the count in n*d must be positive");
                continue;
            }
            const double base = out.back();
            for (int k = 1; k <= *e.count; ++k)
                out.push_back(base + k * e.value);
        }
    }

    void table_card(const ast::Card& c) {
        const auto& t = std::get<ast::FunctionTable>(c.body);
        FunctionTable tab;
        static_cast<Located&>(tab) = where(c, t.name.offset);
        tab.name = t.name.id;
        if (t.values.size() % 2 != 0 || t.values.size() < 4) {
            error(c, t.name.offset,
                  "FUNCTION " + t.name.id + " needs x,y pairs (at least two); it has " +
                      std::to_string(t.values.size()) + " numbers (ERROR IN COORDINATE ENTRIES)");
            return;
        }
        for (std::size_t i = 0; i < t.values.size(); i += 2) {
            if (!tab.x.empty() && !(t.values[i] > tab.x.back())) {
                error(c, t.name.offset,
                      "FUNCTION " + t.name.id + ": x values must increase (pair " +
                          std::to_string(i / 2 + 1) + ") (ERROR IN COORDINATE ENTRIES)");
                return;
            }
            tab.x.push_back(t.values[i]);
            tab.y.push_back(t.values[i + 1]);
        }
        run().tables[tab.name] = std::move(tab);
    }

    void settings(const ast::Card& c, std::vector<NamedValue>& into) {
        for (const auto& s : std::get<std::vector<ast::Setting>>(c.body)) {
            if (c.kind != CardKind::Timer) { // RELERR/ABSERR: an array means all its elements
                for (const auto& e : elements(c, s.name, true)) {
                    NamedValue v;
                    static_cast<Located&>(v) = where(c, s.name.offset);
                    v.name = e;
                    v.value = s.value;
                    into.push_back(std::move(v));
                }
                continue;
            }
            NamedValue v;
            static_cast<Located&>(v) = where(c, s.name.offset);
            v.name = s.name.id;
            v.value = s.value;
            if (!is_timer_variable(v.name)) {
                warning(c, s.name.offset,
                        "'" + v.name +
                            "' is not a TIMER variable (FINTIM, DELT, PRDEL, OUTDEL, DELMIN, "
                            "DELMAX); ignored (INCORRECT TIMER VAR. NAME**WARNING ONLY)");
                continue;
            }
            into.push_back(std::move(v));
        }
    }

    void method_card(const ast::Card& c) {
        const auto& n = std::get<ast::Name>(c.body);
        run().method = std::make_pair(n.id, where(c, n.offset));
    }

    void print_card(const ast::Card& c) {
        std::vector<std::pair<std::string, Located>> list;
        for (const auto& n : std::get<std::vector<ast::Name>>(c.body)) {
            for (const auto& e : elements(c, n, true))
                list.emplace_back(e, where(c, n.offset));
        }
        run().print = std::move(list); // in CSMP III only the last PRINT card counts
    }

    void finish_card(const ast::Card& c) {
        std::vector<FinishCondition> list;
        for (const auto& f : std::get<std::vector<ast::FinishItem>>(c.body)) {
            FinishCondition fc;
            static_cast<Located&>(fc) = where(c, f.variable.offset);
            auto names = elements(c, f.variable, false);
            if (names.size() != 1) continue;
            fc.variable = names.front();

            if (const auto* num = boost::get<ast::Number>(&f.limit.get()))
                fc.value = num->value;
            else
                fc.other = boost::get<ast::Name>(f.limit.get()).id;
            list.push_back(std::move(fc));
        }
        run().finish = std::move(list);
    }

    void end_card(const ast::Card& c) {
        run().end = where(c, first_offset(c));
        model_.runs.emplace_back();
        after_first_end_ = true;
    }

    void stop_card(const ast::Card& c) {
        stopped_ = true;
        stop_ = where(c, first_offset(c));
    }

    void finish_deck() {
        if (open_nosort_) close_nosort();
        close_implicit_loop_at_section_end();
        if (open_macro_) {
            sink_.error(open_macro_->where.loc, "MACRO " + open_macro_->name + " has no ENDMAC",
                        open_macro_->where.card);
            open_macro_.reset();
        }
        if (open_procedure_) {
            sink_.error(open_procedure_->where.loc,
                        "PROCEDURE " + open_procedure_->block.name + " has no ENDPRO",
                        open_procedure_->where.card);
            open_procedure_.reset();
        }
        RunBlock& last = model_.runs.back();
        const bool last_has_cards =
            !last.data.empty() || !last.timer.empty() || last.method || last.print || last.title ||
            last.finish || !last.relerr.empty() || !last.abserr.empty() || !last.tables.empty();

        if (!after_first_end_) {
            // No END at all: run the deck once, as if END stood at its end.
            if (deck_.statements.empty()) {
                sink_.error({}, "the deck has no statements");
                model_.runs.clear();

            } else if (structure_statements_ > 0 || last_has_cards) {
                sink_.warning(
                    stop_.loc,
                    stopped_
                        ? "the deck has no END card; it is run once as if END stood before STOP"
                        : "the deck has no END card; it is run once as if END stood at its end",
                    stop_.card);
            }

        } else if (last_has_cards) {
            sink_.warning(last.data.empty() ? diag::SourceLoc{} : last.data.front().loc,
                          "data or control cards after the last END are not followed by an END; "
                          "they are ignored",
                          last.data.empty() ? std::string() : last.data.front().card);
            model_.runs.pop_back();
        } else {
            model_.runs.pop_back();
        }
    }

    const cards::Deck& deck_;
    diag::Sink& sink_;
    const std::map<std::string, int>& functions_;
    const std::map<std::string, std::vector<bool>>& subroutines_;

    Model model_;
    SectionKind current_ = SectionKind::Dynamic;
    bool seen_segment_ = false;
    bool after_first_end_ = false;
    bool stopped_ = false;
    Located stop_;
    int next_generated_ = 1000;            // CSMP III numbers generated names from ZZ1000
    bool broken_ = false;                  // the statement being built has a bad call
    int open_group_ = -1;                  // the IMPL loop being read, or -1
    std::set<std::string> reserved_;       // names the deck writes itself
    std::unique_ptr<MacroDef> open_macro_; // the MACRO being read
    std::unique_ptr<OpenProcedure> open_procedure_;
    std::unique_ptr<OpenProcedure> open_nosort_;
    std::set<std::string> shadow_noted_; // deck FUNCTIONs named like a built-in, noted once
    std::string
        barrier_; // the last NOSORT section of the current section: later statements follow it
    std::map<std::string, MacroDef> macros_;
    const diag::Limits& limits_;
    std::vector<std::string> active_macros_; // the macro calls being expanded, outermost first
    static constexpr std::size_t kMaxMacroDepth = 50;
    std::size_t macro_statements_ = 0; // statements made by macro calls so far
    bool macro_budget_spent_ = false;
    Located open_group_card_;

    int structure_statements_ = 0;
};

} // namespace

Model build_model(const cards::Deck& deck, const std::vector<ast::Card>& cards,
                  const diag::Limits& limits, const DeckSubprograms& subprograms,
                  diag::Sink& sink) {
    return ModelBuilder(deck, subprograms, sink, limits).build(cards);
}

} // namespace csmp::sema
