// Data and control cards: PARAMETER/CONSTANT/INCON and TABLE values, FUNCTION tables, TIMER,
// RELERR/ABSERR, METHOD, PRINT, FINISH, END and STOP.
#include "sema/model_builder.hpp"

namespace csmp::sema::detail {

// ---- data and control cards -------------------------------------------------------------
void ModelBuilder::data_card(const ast::Card& c) {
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
void ModelBuilder::element_data(const ast::Card& c, const ast::DataItem& it) {
    const auto names = elements(c, it.name, true);
    if (names.empty()) return;
    std::vector<double> values;
    if (const auto* v = boost::get<double>(&it.value)) {
        values.assign(names.size(), *v);
    } else {
        for (const auto& e : boost::get<std::vector<ast::ListEntry>>(it.value))
            values.insert(values.end(), e.count ? static_cast<std::size_t>(*e.count) : 1, e.value);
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
void ModelBuilder::expand_list(const ast::Card& c, const std::vector<ast::ListEntry>& list,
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

void ModelBuilder::table_card(const ast::Card& c) {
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

void ModelBuilder::settings(const ast::Card& c, std::vector<NamedValue>& into) {
    for (const auto& s : std::get<std::vector<ast::Setting>>(c.body)) {
        if (c.kind != CardKind::Timer) { // RELERR/ABSERR: an array means all its elements
            if (s.name.id.empty()) {     // a bare bound: every integrator of the run
                NamedValue v;
                static_cast<Located&>(v) = where(c, s.name.offset);
                v.value = s.value;
                into.push_back(std::move(v));
                continue;
            }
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

void ModelBuilder::method_card(const ast::Card& c) {
    const auto& n = std::get<ast::Name>(c.body);
    run().method = std::make_pair(n.id, where(c, n.offset));
}

void ModelBuilder::print_card(const ast::Card& c) {
    std::vector<std::pair<std::string, Located>> list;
    for (const auto& n : std::get<std::vector<ast::Name>>(c.body)) {
        for (const auto& e : elements(c, n, true))
            list.emplace_back(e, where(c, n.offset));
    }
    run().print = std::move(list); // in CSMP III only the last PRINT card counts
}

void ModelBuilder::finish_card(const ast::Card& c) {
    std::vector<FinishCondition> list;
    bool locate = false;
    std::size_t locate_at = 0;
    for (const auto& f : std::get<std::vector<ast::FinishItem>>(c.body)) {
        if (!f.limit) { // csmp's option: end the run at the crossing (docs/language.md 5.4)
            if (f.variable.id == "LOCATE") {
                locate = true;
                locate_at = f.variable.offset;
            } else {
                error(c, f.variable.offset,
                      "FINISH " + f.variable.id + " needs a limit (" + f.variable.id +
                          "=value or " + f.variable.id +
                          "=VARIABLE); the only word FINISH takes alone is LOCATE");
            }
            continue;
        }
        FinishCondition fc;
        static_cast<Located&>(fc) = where(c, f.variable.offset);
        auto names = elements(c, f.variable, false);
        if (names.size() != 1) continue;
        fc.variable = names.front();

        if (const auto* num = boost::get<ast::Number>(&f.limit->get()))
            fc.value = num->value;
        else
            fc.other = boost::get<ast::Name>(f.limit->get()).id;
        list.push_back(std::move(fc));
    }
    if (locate && list.empty())
        error(c, locate_at,
              "FINISH LOCATE needs a condition on the same card (FINISH H=0.0, LOCATE): a "
              "FINISH card replaces the conditions of the earlier ones");
    run().finish = std::move(list);
    run().finish_locate = locate;
}

void ModelBuilder::end_card(const ast::Card& c) {
    if (c.keyword == "CONTINUE") {
        // CONTINUE goes on from the final state of the run before it: there must be one.
        if (!after_first_end_) {
            error(c, first_offset(c),
                  "CONTINUE takes the place of an END card after the first run: it continues "
                  "the run before it, and there is none yet (end the first run with END)");
            return;
        }
        run().continues = true;
    }
    run().end = where(c, first_offset(c));
    model_.runs.emplace_back();
    after_first_end_ = true;
}

void ModelBuilder::stop_card(const ast::Card& c) {
    stopped_ = true;
    stop_ = where(c, first_offset(c));
}

} // namespace csmp::sema::detail
