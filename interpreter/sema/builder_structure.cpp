// Structure statements: nested blocks hoisted to statements of their own, IMPL loops, and the
// checks of every call (built-in, deck FUNCTION, table).
#include "sema/model_builder.hpp"

namespace csmp::sema::detail {

// `c` gives positions: the card itself, or for an expanded macro statement its body card.
void ModelBuilder::assignment(const ast::Card& c, ast::Assignment&& a) {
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
    model_.owned_exprs.push_back(std::move(a.value));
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
        const stdlib::Builtin* b = block_of(call->function.id); // a built-in, or a MEMORY FUNCTION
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
              std::string(s.block->name) + " is a dynamic block; it may only be used in DYNAMIC");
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
void ModelBuilder::open_implicit_loop(const ast::Card& c, const ast::Call& call, Statement& s,
                                      Section& sec) {
    if (open_group_ >= 0) {
        error(c, call.offset, "IMPL inside another implicit loop (INCORRECT IMPLICIT STATEMENT)");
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
    g.secant = call.function.id == "IMPLSC";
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

void ModelBuilder::close_implicit_loop_at_section_end() {
    if (open_group_ < 0) return;
    sink_.error(open_group_card_.loc,
                "no statement after this IMPL computes its third argument (INCORRECT IMPLICIT "
                "STATEMENT)",
                open_group_card_.card);
    open_group_ = -1;
}

// Replaces every dynamic-block call nested inside an expression by a generated variable
// ZZnnnn with a statement of its own (the CSMP translator does the same), innermost first.
void ModelBuilder::hoist(const ast::Card& c, ast::Expr& e, Section& sec) {
    ast::Call* root = as_single_call(e);
    hoist_expr(c, e, sec, root);
}

void ModelBuilder::hoist_expr(const ast::Card& c, ast::Expr& e, Section& sec,
                              const ast::Call* root) {
    hoist_operand(c, e.first, sec, root);
    for (auto& o : e.rest)
        hoist_operand(c, o.operand, sec, root);
}

void ModelBuilder::hoist_operand(const ast::Card& c, ast::Operand& op, Section& sec,
                                 const ast::Call* root) {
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
    if (is_array(call.function.id)) { // A(I), A(I,J): an element with a computed subscript
        check_subscripts(c, call);
        for (auto& a : call.args)
            hoist_expr(c, a, sec, root);
        return;
    }
    check_call(c, call);
    for (auto& a : call.args)
        hoist_expr(c, a, sec, root);
    const stdlib::Builtin* b = block_of(call.function.id); // a built-in, or a MEMORY FUNCTION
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

// CSMP III functions whose arguments no source available to csmp documents, each with what a
// deck can write instead (docs/language.md section 12).
const std::map<std::string, std::string>& planned_functions() {
    static const std::map<std::string, std::string> planned = {
        {"PIPE", "for a transport delay write DELAY(N, P, X) (X delayed by P, from N points)"},
        {"TWOVAR", "for a function of two variables write a FORTRAN FUNCTION F(X, Y) after STOP "
                   "(it may interpolate in DIMENSIONed tables), or pick between AFGEN tables "
                   "of X with FCNSW/INSW on Y"},
    };
    return planned;
}

bool ModelBuilder::is_planned_function(const std::string& n) {
    return planned_functions().count(n) != 0;
}

std::string ModelBuilder::unknown_function_message(const ast::Call& call) {
    const std::string& n = call.function.id;
    if (auto it = planned_functions().find(n); it != planned_functions().end())
        return n +
               " is a CSMP III function whose arguments no source available to csmp "
               "documents (docs/language.md §12); it is not supported: " +
               it->second;

    std::string m = "unknown function '" + n + "'";
    std::vector<std::string_view> names;
    for (const auto& b : stdlib::all())
        names.push_back(b.name);
    if (auto hint = diag::closest(n, names)) m += "; did you mean " + *hint + "?";
    return m;
}

// AFGEN/NLFGEN name a FUNCTION table with their first argument.
void ModelBuilder::check_table_argument(const ast::Card& c, const ast::Call& call) {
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
void ModelBuilder::check_delay_arguments(const ast::Card& c, const ast::Call& call) {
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
void ModelBuilder::check_call(const ast::Card& c, const ast::Call& call) {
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
        error(c, call.function.offset,
              "the array integrator INTGRL(IC,X,N) is not supported yet by this version of csmp");
        return;
    }

    if (b->table && n >= 1) check_table_argument(c, call);
    if (b->memory && b->memory->cells_per_point > 0 && n == 3) check_delay_arguments(c, call);
    if (n < b->min_args || (b->max_args >= 0 && n > b->max_args)) {
        std::string want = b->min_args == b->max_args ? std::to_string(b->min_args)
                           : b->max_args < 0
                               ? "at least " + std::to_string(b->min_args)
                               : std::to_string(b->min_args) + " to " + std::to_string(b->max_args);
        broken_ = true;
        error(c, call.function.offset,
              std::string(b->name) + " takes " + want + " argument" + (want == "1" ? "" : "s") +
                  ", " + std::to_string(n) + " given");
    }
}

void ModelBuilder::collect_inputs(const ast::Card& c, Statement& s) const {
    std::set<std::string> seen;
    auto add_one = [&](const std::string& id, std::size_t offset) {
        if (!seen.insert(id).second) return;
        s.inputs.push_back(id);
        s.input_locs.push_back(where(c, offset).loc);
    };
    // A whole array (an argument of a FUNCTION) reads every element.
    auto add = [&](const ast::Name& n) {
        if (is_array(n.id)) {
            for (const auto& el : array_elements(n.id))
                add_one(el, n.offset);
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

} // namespace csmp::sema::detail
