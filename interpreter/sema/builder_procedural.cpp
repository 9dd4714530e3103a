// Procedural code in the model builder: NOSORT sections, PROCEDURE blocks, TERMINAL's FORTRAN,
// and the checks of what such code may call.
#include "sema/model_builder.hpp"

namespace csmp::sema::detail {

// NOSORT ... SORT: procedural code kept in its written place. It is one node of the sort
// whose first output is a generated name (as CSMP III lists it); every statement written
// before it in the section is among its inputs, and it is among the inputs of every
// statement written after it, so the sort keeps the order the deck gives.
void ModelBuilder::follow_barrier(Statement& s) const {
    if (barrier_.empty()) return;
    s.inputs.push_back(barrier_);
    s.input_locs.push_back(s.loc);
}

void ModelBuilder::open_nosort(const ast::Card& c) {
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

void ModelBuilder::close_nosort() {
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

void ModelBuilder::procedure_header(const ast::Card& c) {
    const auto& a = std::get<ast::Assignment>(c.body);
    const ast::Call* call = as_single_call(a.value);
    open_procedure_ = std::make_unique<OpenProcedure>();
    open_procedure_->block.name = call ? call->function.id : "PROCEDURE";
    open_procedure_->where = where(c, first_offset(c));
}

// One procedural statement: parsed by the FORTRAN reader, positions kept.
bool ModelBuilder::read_procedural(const ast::Card& c, std::vector<fortran::FStatement>& code,
                                   std::vector<cards::Statement>& card_list) {
    card_list.push_back(stmt(c));
    fortran::FStatement fs;
    if (!fortran::parse_procedural(deck_, card_list.back(), card_list.size() - 1, fs, sink_))
        return false;
    if (fs.kind == fortran::Kind::End || fs.kind == fortran::Kind::Declare) {
        error(c, first_offset(c), "END and declarations do not belong in procedural model code");
        return false;
    }
    name_elements(card_list.back(), fs);
    code.push_back(std::move(fs));
    return true;
}

// Constant subscripts of model arrays in procedural code become element names.
void ModelBuilder::name_elements(const cards::Statement& st, fortran::FStatement& fs) {
    for (ast::Expr* e : {&fs.value, &fs.from, &fs.to})
        name_elements(st, *e);
    if (fs.step) name_elements(st, *fs.step);
    for (auto& a : fs.args)
        name_elements(st, a);
    if (fs.index) { // A(I) = ..., A(I,J) = ... (the second subscript is in args)
        name_elements(st, *fs.index);
        auto it = model_.arrays.find(fs.target.id);
        std::vector<const ast::Expr*> subs{&*fs.index};
        for (const auto& a : fs.args)
            subs.push_back(&a);
        std::vector<int> k;
        for (const ast::Expr* e : subs) {
            const ast::Number* n = as_single_number(*e);
            if (n && n->is_integer && n->value >= -1e9 && n->value <= 1e9)
                k.push_back(static_cast<int>(n->value));
        }
        std::size_t which = 0;
        if (it == model_.arrays.end()) {
            deck_.report(sink_, diag::Severity::Error, st, fs.target.offset,
                         fs.target.id + " is not an array; declare it with STORAGE " +
                             fs.target.id + "(size)");
        } else if (auto count = subscript_count_error(fs.target.id, it->second, subs.size())) {
            deck_.report(sink_, diag::Severity::Error, st, fs.target.offset, *count);
        } else if (k.size() == subs.size()) { // constant subscripts: the element itself
            if (auto range = subscript_range_error(fs.target.id, it->second, k, which))
                deck_.report(sink_, diag::Severity::Error, st, subs[which]->offset, *range);
            else
                fs.target.id = element_name(fs.target.id, it->second, linear_index(it->second, k));
            fs.index.reset();
            fs.args.clear();
        }
    } else if ((fs.kind == fortran::Kind::Assign || fs.kind == fortran::Kind::Do) &&
               is_array(fs.target.id)) {
        deck_.report(sink_, diag::Severity::Error, st, fs.target.offset,
                     fs.target.id + " is an array: assign one element, e.g. " +
                         element_name(fs.target.id, 1));
    }
    if (fs.then) name_elements(st, *fs.then);
}

void ModelBuilder::procedure_body_card(const ast::Card& c) {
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
void ModelBuilder::check_procedural_calls(const ProceduralBlock& block) {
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
                    if (auto msg = subscript_count_error(n, model_.arrays.at(n),
                                                         static_cast<std::size_t>(args)))
                        sink_.error(loc, *msg, text);
                } else if (subroutines_.count(n)) {
                    sink_.error(loc, n + " is a SUBROUTINE: CALL it", text);
                } else if (!b) {
                    sink_.error(loc, "unknown function '" + n + "' in procedural code", text);
                } else if (b->is_dynamic() || b->breaks_loops() || b->implicit_loop || b->multi) {
                    sink_.error(loc,
                                n + " cannot be used in procedural code; write it as a "
                                    "structure statement",
                                text);
                } else if (args < b->min_args || (b->max_args >= 0 && args > b->max_args)) {
                    sink_.error(loc,
                                n + ": wrong number of arguments (" + std::to_string(args) + ")",
                                text);
                } else if (b->table && !as_single_name(call.args.front())) {
                    sink_.error(loc, n + "'s first argument must be the name of a FUNCTION table",
                                text);
                } else if (b->table) {
                    model_.table_refs.emplace(as_single_name(call.args.front())->id,
                                              Located{loc, text});
                }
            });
        };
        fortran::for_each_own_expression(st, in);
        if (st.kind == fortran::Kind::Call) check_call_statement(block, st);
        if (st.then) check(*st.then);
    };

    for (const auto& st : block.statements)
        check(st);
}

// CALL in procedural code: a SUBROUTINE of the deck with its argument count, or
// CALL DEBUG(N, T) (csmp-language.md §5.6).
void ModelBuilder::check_call_statement(const ProceduralBlock& block,
                                        const fortran::FStatement& st) {
    const auto loc = block.cards[st.card].loc(st.target.offset);
    const std::string text = block.card(loc.line);
    const std::string& n = st.target.id;
    if (n == "DEBUG") {
        if (st.args.size() != 2)
            sink_.error(loc, "CALL DEBUG(N, T): dump N passes from TIME T on", text);
        return;
    }
    // CALL RERUN (csmp-language.md §1.1): TERMINAL asks for another run (api/run.cpp), unless
    // the deck has a SUBROUTINE of that name.
    if (n == "RERUN" && !subroutines_.count(n)) {
        if (block.name != "TERMINAL")
            sink_.error(loc,
                        "\"CALL RERUN\" CAN ONLY BE USED IN A TERMIN SEGMENT: it asks, at the "
                        "end of a run, for another run with the values TERMINAL left",
                        text);
        else if (!st.args.empty())
            sink_.error(loc, "CALL RERUN takes no arguments", text);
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
bool ModelBuilder::add_procedural(ProceduralBlock block, const Located& at,
                                  const std::string& first_output) {
    if (after_first_end_) {
        sink_.error(at.loc, "the model structure cannot change after the first END card", at.card);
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
            for (const auto& el : array_elements(array))
                each(el);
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
                 sub != subroutines_.end() && k < st.args.size() && k < sub->second.size(); ++k) {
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

} // namespace csmp::sema::detail
