// Arrays in the model builder: STORAGE and FIXED declarations, the array integrator, the names
// of array elements (sema/arrays.hpp); and the MEMORY and HISTORY declarations of FORTRAN
// subprograms that keep storage per call (docs/semantics.md, "MEMORY and HISTORY").
#include "sema/model_builder.hpp"

#include "sema/user_blocks.hpp"

namespace csmp::sema::detail {

// ---- arrays (sema/arrays.hpp) -----------------------------------------------------------
// STORAGE and FIXED declare for the whole deck, wherever they stand; so does an array
// integrator Y=INTGRL(IC,X,N), which creates Y, IC and X with N elements each (or uses them,
// declared with N elements in any shape).
void ModelBuilder::declare_arrays(const std::vector<ast::Card>& cards) {
    std::size_t total = 0;
    // `integrator`: the array integrator's N elements fit an array of any shape of N elements.
    auto declare = [&](const ast::Card& c, const std::string& name, ArrayShape shape,
                       std::size_t offset, bool integrator) {
        // Every element is a variable of the sort: the budget keeps a typing slip
        // (STORAGE K(2000000000)) from taking the machine.
        if (static_cast<std::size_t>(shape.size) > limits_.array_elements) {
            error(c, offset,
                  "array " + name + " has " + std::to_string(shape.size) +
                      " elements; csmp allows at most " + std::to_string(limits_.array_elements) +
                      " in one array");
            model_.over_budget = true;
            return;
        }
        auto [it, fresh] = model_.arrays.emplace(name, shape);
        if (fresh &&
            (total += static_cast<std::size_t>(shape.size)) > limits_.total_array_elements) {
            error(c, offset,
                  "the deck's arrays have more than " +
                      std::to_string(limits_.total_array_elements) + " elements together (array " +
                      name + " passes the limit)");
            model_.arrays.erase(it);
            total -= static_cast<std::size_t>(shape.size);
            model_.over_budget = true;
            return;
        }
        if (fresh) return;
        if (integrator ? it->second.size == shape.size : it->second.same(shape)) return;
        if (it->second.dimensions() == 1 && shape.dimensions() == 1)
            error(c, offset,
                  "array " + name + " has " + std::to_string(it->second.size) +
                      " elements elsewhere; here " + std::to_string(shape.size));
        else
            error(c, offset,
                  "array " + name + " is " + bounds_text(name, it->second) + " elsewhere; here " +
                      (integrator ? std::to_string(shape.size) + " elements"
                                  : bounds_text(name, shape)));
    };
    for (const auto& c : cards) {
        if (c.kind == CardKind::Storage && c.keyword == "COMMON") {
            model_common_card(c);
        } else if (c.kind == CardKind::Storage &&
                   (c.keyword == "MEMORY" || c.keyword == "HISTORY")) {
            storage_declaration(c);
        } else if (c.kind == CardKind::Storage) {
            for (const auto& n : std::get<std::vector<ast::Name>>(c.body)) {
                auto e = split_element(n.id);
                bool ok = e && e->subscripted && !e->is_range();
                for (std::size_t d = 0; ok && d < e->subs.size(); ++d)
                    ok = e->subs[d].first > 0;
                if (!ok) {
                    error(c, n.offset,
                          "STORAGE declares arrays as NAME(size) or NAME(n1,n2), e.g. C(10), "
                          "A(3,4)");
                    continue;
                }
                // The elements counted before they are multiplied in an int.
                const long long count =
                    e->subs.size() == 1
                        ? e->subs[0].first
                        : static_cast<long long>(e->subs[0].first) * e->subs[1].first;
                if (count > static_cast<long long>(limits_.array_elements)) {
                    error(c, n.offset,
                          "array " + e->array + " has " + std::to_string(count) +
                              " elements; csmp allows at most " +
                              std::to_string(limits_.array_elements) + " in one array");
                    model_.over_budget = true;
                    continue;
                }
                const ArrayShape shape = e->subs.size() == 1
                                             ? ArrayShape(e->subs[0].first)
                                             : ArrayShape(e->subs[0].first, e->subs[1].first);
                declare(c, e->array, shape, n.offset, false);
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
            declare(c, a->targets[0].id, size, a->targets[0].offset, true);
            declare(c, ic->id, size, ic->offset, true);
            declare(c, x->id, size, x->offset, true);
        }
    }
}

bool ModelBuilder::is_array(const std::string& n) const {
    return model_.arrays.count(n) != 0;
}

// Y=INTGRL(IC,X,N): one integrator per element, Y(k)=INTGRL(IC(k),X(k)), k in storage order
// (so Y, IC and X may have different shapes of N elements, as Fortran's storage association).
void ModelBuilder::array_integrator(const ast::Card& c, const ast::Assignment& a,
                                    const ast::Call& call) {
    // Y names an array, but this card need not be a well-formed array integrator: Y may have
    // been declared by another card (C=INTGRL(IC,X,5) then C=INTGRL(IC,Y,0)). declare_arrays
    // reported this card's fault (bad N, IC or X not a name, a size that disagrees, an array
    // over the budget); here the card is only dropped, so nothing looks up an undeclared array.
    const ast::Name* ic_name = as_single_name(call.args[0]);
    const ast::Name* x_name = as_single_name(call.args[1]);
    const ast::Number* count = as_single_number(call.args[2]);
    if (!ic_name || !x_name || !count || a.targets.size() != 1) return;
    const std::string y = a.targets.front().id;
    const std::string ic = ic_name->id;
    const std::string x = x_name->id;
    for (const auto* name : {&y, &ic, &x}) {
        auto it = model_.arrays.find(*name);
        if (it == model_.arrays.end() || it->second.size != count->value) return;
    }
    const int n = model_.arrays.at(y).size;
    for (int k = 1; k <= n; ++k) {
        ast::Assignment e;
        ast::Name target(element_name(y, model_.arrays.at(y), k));
        target.offset = a.targets.front().offset;
        e.targets.push_back(target);
        ast::Call one;
        one.offset = call.offset;
        one.function = call.function;
        for (const auto& [name, at] :
             {std::pair{ic, call.args[0].offset}, std::pair{x, call.args[1].offset}}) {
            ast::Name arg(element_name(name, model_.arrays.at(name), k));
            arg.offset = at;
            ast::Expr ex;
            ex.offset = at;
            ex.first = arg;
            one.args.push_back(ex);
        }
        e.value.offset = call.offset;
        e.value.first = ast::x3::forward_ast<ast::Call>(one);
        assignment(c, std::move(e));
    }
}

// An element name written on the left of a statement or on a data/output card.
// Ranges `A(1-5)`, `A(1-2,3)` are allowed where `range` is; a plain array name means every
// element. Elements come in storage order (the first subscript varies fastest).
std::vector<std::string> ModelBuilder::elements(const ast::Card& c, const ast::Name& n,
                                                bool range) {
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
    const ArrayShape& shape = it->second;
    if (!e->subscripted) {
        if (!range) {
            error(c, n.offset,
                  e->array + " is an array: name one element, e.g. " +
                      element_name(e->array, shape, 1));
            return {};
        }
        return element_names(e->array, shape);
    }
    if (auto msg = subscript_count_error(e->array, shape, e->subs.size())) {
        error(c, n.offset, *msg);
        return {};
    }
    if (e->is_range() && !range) {
        error(c, n.offset, "a range of elements is not allowed here");
        return {};
    }
    for (std::size_t d = 0; d < e->subs.size(); ++d) {
        const auto [first, last] = e->subs[d];
        if (first < 1 || last > shape.extent(static_cast<int>(d)) || first > last) {
            error(c, n.offset,
                  std::string(shape.dimensions() == 1 ? ""
                              : d == 0                ? "first "
                                                      : "second ") +
                      "subscript outside " + bounds_text(e->array, shape));
            return {};
        }
    }
    std::vector<std::string> out;
    if (shape.dimensions() == 1) {
        for (int k = e->subs[0].first; k <= e->subs[0].second; ++k)
            out.push_back(element_name(e->array, k));
        return out;
    }
    for (int j = e->subs[1].first; j <= e->subs[1].second; ++j)
        for (int i = e->subs[0].first; i <= e->subs[0].second; ++i)
            out.push_back(element_name(e->array, i, j));
    return out;
}

// Constant subscripts become element names; computed ones are checked for their number.
void ModelBuilder::name_elements(const ast::Card& c, ast::Expr& e) {
    name_constant_elements(e, model_.arrays,
                           [&](const ast::Call&, const std::string& msg, std::size_t offset) {
                               broken_ = true;
                               error(c, offset, msg);
                           });
}

void ModelBuilder::name_elements(const cards::Statement& st, ast::Expr& e) {
    name_constant_elements(e, model_.arrays,
                           [&](const ast::Call&, const std::string& msg, std::size_t offset) {
                               deck_.report(sink_, diag::Severity::Error, st, offset, msg);
                           });
}

// Every element of the arrays an expression indexes with a computed subscript.
std::vector<std::string> ModelBuilder::indexed_elements(const ast::Expr& e) const {
    std::vector<std::string> out;
    for_each_indexed(e, model_.arrays, [&](const ast::Call& call) {
        auto all = element_names(call.function.id, model_.arrays.at(call.function.id));
        out.insert(out.end(), all.begin(), all.end());
    });
    return out;
}

// Every element of a model array, in storage order.
std::vector<std::string> ModelBuilder::array_elements(const std::string& array) const {
    return element_names(array, model_.arrays.at(array));
}

// The number of subscripts of an array reference left with computed subscripts; false
// (reported) when it does not fit the array.
bool ModelBuilder::check_subscripts(const ast::Card& c, const ast::Call& call) {
    auto msg = subscript_count_error(call.function.id, model_.arrays.at(call.function.id),
                                     call.args.size());
    if (!msg) return true;
    broken_ = true;
    error(c, call.function.offset, *msg);
    return false;
}

// ---- MEMORY and HISTORY ------------------------------------------------------------------
// `MEMORY NAME(n), ...` / `HISTORY NAME(n), ...`: the deck's FUNCTION or SUBROUTINE NAME keeps
// n storage cells per call, given to it as its first argument (docs/semantics.md).
void ModelBuilder::storage_declaration(const ast::Card& c) {
    const bool memory = c.keyword == "MEMORY";
    for (const auto& n : std::get<std::vector<ast::Name>>(c.body)) {
        auto e = split_element(n.id);
        int cells = 1; // MEMORY GADGET: one cell
        if (!e || (e->subscripted && (e->subs.size() != 1 || e->is_range() ||
                                      e->subs[0].first < 1 || e->subs[0].first > 100000))) {
            error(c, n.offset,
                  c.keyword + " names FUNCTIONs or SUBROUTINEs with their storage: NAME(n), n "
                              "a whole number from 1 to 100000");
            continue;
        }
        if (e->subscripted) cells = e->subs[0].first;
        const std::string& name = e->array;
        const bool function = functions_.count(name) != 0;
        const bool subroutine = subroutines_.count(name) != 0;
        if (!function && !subroutine) {
            std::string m = c.keyword + " " + name + ": no FUNCTION or SUBROUTINE " + name +
                            " in the deck (subprograms go after STOP)";
            if (stdlib::find(name)) m += "; " + name + " is a built-in function";
            error(c, n.offset, m);
            continue;
        }
        if (auto prev = user_storage_.find(name); prev != user_storage_.end()) {
            error(c, n.offset,
                  name + " is declared " + (prev->second.memory ? "MEMORY" : "HISTORY") +
                      " already (line " + std::to_string(prev->second.where.loc.line) + ")");
            continue;
        }
        const int params =
            function ? functions_.at(name) : static_cast<int>(subroutines_.at(name).size());
        if (params < 1) {
            error(c, n.offset,
                  std::string(function ? "FUNCTION " : "SUBROUTINE ") + name +
                      " has no argument to receive its storage: its first argument is the " +
                      std::to_string(cells) + " cell" + (cells == 1 ? "" : "s") + " " + c.keyword +
                      " gives it, e.g. " + (function ? "FUNCTION " : "SUBROUTINE ") + name +
                      "(S, X)");
            continue;
        }
        // The calls in the model leave the storage out: they give one argument fewer.
        if (function)
            functions_[name] -= 1;
        else
            subroutines_[name].erase(subroutines_[name].begin());
        user_storage_[name] = UserStorage{
            cells, memory, where(c, n.offset),
            memory && function ? add_user_memory_block(model_.user_blocks, name) : nullptr};
    }
}

// The block a call to `name` is in the sort: a built-in dynamic or memory block, or a deck
// FUNCTION declared MEMORY (its output is known at the start of a pass, like ZHOLD's).
const stdlib::Builtin* ModelBuilder::block_of(const std::string& name) const {
    if (auto u = user_storage_.find(name); u != user_storage_.end()) return u->second.block;
    return stdlib::find(name);
}

// A FORTRAN specification card in the model (`COMMON /NAME/ A(10,10)`): CSMP passed it to the
// generated FORTRAN so that the model shared storage with its subprograms. csmp's model
// variables are not FORTRAN storage; this is refused with what to do instead.
void ModelBuilder::model_common_card(const ast::Card& c) {
    error(c, first_offset(c),
          "COMMON in the model (shared storage between the model and its FORTRAN subprograms) "
          "is not supported by this version of csmp: pass the variables as arguments (CALL "
          "S(A, B)); COMMON between the deck's subprograms is supported");
}

} // namespace csmp::sema::detail
