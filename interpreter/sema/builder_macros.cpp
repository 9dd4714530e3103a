// MACRO definitions and their expansion at each invocation.
#include "sema/model_builder.hpp"

namespace csmp::sema::detail {

// Renames inside a procedural statement for one macro invocation.
void ModelBuilder::substitute(fortran::FStatement& st, const Substitution& sub) {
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

void ModelBuilder::expand_procedural(const ast::Card& c, const ast::Assignment& a,
                                     const ast::Call& call, const MacroDef& def,
                                     Substitution& sub) {
    // Inputs the code assigns (a filter's stored past values) must be variables.
    std::set<std::string> assigned;
    std::function<void(const fortran::FStatement&)> collect = [&](const fortran::FStatement& st) {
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

void ModelBuilder::macro_header(const ast::Card& c) {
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

void ModelBuilder::macro_body_card(const ast::Card& c) {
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
        error(c, first_offset(c), "MACRO inside MACRO " + open_macro_->name + " (ENDMAC missing?)");
        return;
    }
    error(c, first_offset(c), "only structure statements may stand in a MACRO body");
}

void ModelBuilder::substitute(ast::Operand& op, const Substitution& sub) {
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

void ModelBuilder::substitute(ast::Expr& e, const Substitution& sub) {
    substitute(e.first, sub);
    for (auto& o : e.rest)
        substitute(o.operand, sub);
}

void ModelBuilder::expand_macro(const ast::Card& c, const ast::Assignment& a, const ast::Call& call,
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
    if (std::find(active_macros_.begin(), active_macros_.end(), def.name) != active_macros_.end()) {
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
        assignment(*body, std::move(copy));
    }
    if (def.procedural) expand_procedural(c, a, call, def, sub);
    active_macros_.pop_back();
    record_macro_origin(c, call, def, sub, first_new);
}

// Where the statements of one expansion came from, for `csmp explain`: this call (inner
// calls recorded theirs first, so it goes in front), and the body's name for each ZZnnnn.
void ModelBuilder::record_macro_origin(const ast::Card& c, const ast::Call& call,
                                       const MacroDef& def, const Substitution& sub,
                                       std::size_t first_new) {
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

void ModelBuilder::assignment(ast::Card& c) {
    assignment(c, std::move(std::get<ast::Assignment>(c.body)));
}

} // namespace csmp::sema::detail
