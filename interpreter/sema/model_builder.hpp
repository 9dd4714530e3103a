// The model builder's state while it reads a deck's cards (internal to sema/). One class; its
// member functions live in the builder*.cpp files by card family:
//   builder.cpp            dispatch by card kind, segment cards, the deck's end
//   builder_arrays.cpp     STORAGE and FIXED, array integrators, element names
//   builder_procedural.cpp NOSORT, PROCEDURE, TERMINAL's FORTRAN, checks of procedural code
//   builder_macros.cpp     MACRO definitions and their expansion
//   builder_structure.cpp  structure statements: hoisting, IMPL loops, checks of calls
//   builder_data.cpp       data and control cards of each run
#pragma once

#include "diag/suggest.hpp"
#include "sema/builder.hpp"
#include "sema/expr_walk.hpp"
#include "sema/output_cards.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <set>

namespace csmp::sema::detail {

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

    // The cards' expressions are moved into the model (no copy of each tree).
    // An exception escaping a card (a bug) is reported at that card as an internal error, and
    // translation stops after the model (over_budget): the builder's state is not trusted after.
    Model build(std::vector<ast::Card>& cards) {
        const ast::Card* at = nullptr;
        try {
            reserve_deck_names(cards);
            declare_arrays(cards);
            for (auto& c : cards) {
                at = &c;
                card(c);
            }
            at = nullptr;
            finish_deck();
        } catch (const std::exception& e) {
            internal_error(at, e.what());
        }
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
    void internal_error(const ast::Card* c, const std::string& what) {
        const std::string msg = "internal error: " + what + " (please report)";
        if (c)
            error(*c, first_offset(*c), msg);
        else
            sink_.error({}, msg);
        model_.over_budget = true;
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
    void reserve_deck_names(const std::vector<ast::Card>& cards);
    std::string generated_name();
    void card(ast::Card& c);
    void declare_arrays(const std::vector<ast::Card>& cards);
    bool is_array(const std::string& n) const;
    void array_integrator(const ast::Card& c, const ast::Assignment& a, const ast::Call& call);
    std::vector<std::string> elements(const ast::Card& c, const ast::Name& n, bool range);
    void name_elements(const ast::Card& c, ast::Expr& e);
    void name_elements(const cards::Statement& st, ast::Expr& e);
    std::vector<std::string> indexed_elements(const ast::Expr& e) const;
    std::vector<std::string> array_elements(const std::string& array) const;
    bool check_subscripts(const ast::Card& c, const ast::Call& call);
    // MEMORY and HISTORY (builder_arrays.cpp): deck subprograms with storage per call.
    void storage_declaration(const ast::Card& c);
    const stdlib::Builtin* block_of(const std::string& name) const;
    void model_common_card(const ast::Card& c);
    void segment(const ast::Card& c, SectionKind k);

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
    void follow_barrier(Statement& s) const;
    void open_nosort(const ast::Card& c);
    void close_nosort();
    void procedure_header(const ast::Card& c);
    bool read_procedural(const ast::Card& c, std::vector<fortran::FStatement>& code,
                         std::vector<cards::Statement>& card_list);
    void name_elements(const cards::Statement& st, fortran::FStatement& fs);
    void procedure_body_card(const ast::Card& c);
    void check_procedural_calls(const ProceduralBlock& block);
    void check_call_statement(const ProceduralBlock& block, const fortran::FStatement& st);
    bool add_procedural(ProceduralBlock block, const Located& at,
                        const std::string& first_output = "");
    void substitute(fortran::FStatement& st, const Substitution& sub);
    void expand_procedural(const ast::Card& c, const ast::Assignment& a, const ast::Call& call,
                           const MacroDef& def, Substitution& sub);
    void macro_header(const ast::Card& c);
    void macro_body_card(const ast::Card& c);
    void substitute(ast::Operand& op, const Substitution& sub);
    void substitute(ast::Expr& e, const Substitution& sub);
    void expand_macro(const ast::Card& c, const ast::Assignment& a, const ast::Call& call,
                      const MacroDef& def);
    void record_macro_origin(const ast::Card& c, const ast::Call& call, const MacroDef& def,
                             const Substitution& sub, std::size_t first_new);
    void assignment(ast::Card& c); // moves the card's expression into the model
    void assignment(const ast::Card& c, ast::Assignment&& a);
    void open_implicit_loop(const ast::Card& c, const ast::Call& call, Statement& s, Section& sec);
    void close_implicit_loop_at_section_end();
    void hoist(const ast::Card& c, ast::Expr& e, Section& sec);
    void hoist_expr(const ast::Card& c, ast::Expr& e, Section& sec, const ast::Call* root);
    void hoist_operand(const ast::Card& c, ast::Operand& op, Section& sec, const ast::Call* root);
    static bool is_planned_function(const std::string& n);
    static std::string unknown_function_message(const ast::Call& call);
    void check_table_argument(const ast::Card& c, const ast::Call& call);
    void check_delay_arguments(const ast::Card& c, const ast::Call& call);
    void check_call(const ast::Card& c, const ast::Call& call);
    void collect_inputs(const ast::Card& c, Statement& s) const;
    void data_card(const ast::Card& c);
    void element_data(const ast::Card& c, const ast::DataItem& it);
    void expand_list(const ast::Card& c, const std::vector<ast::ListEntry>& list,
                     std::vector<double>& out);
    void table_card(const ast::Card& c);
    void settings(const ast::Card& c, std::vector<NamedValue>& into);
    void method_card(const ast::Card& c);
    void print_card(const ast::Card& c);
    void finish_card(const ast::Card& c);
    void end_card(const ast::Card& c);
    void stop_card(const ast::Card& c);
    void finish_deck();

    const cards::Deck& deck_;
    diag::Sink& sink_;
    // The deck's subprograms as the model calls them: a MEMORY or HISTORY one without the
    // storage argument it is given (storage_declaration).
    std::map<std::string, int> functions_;
    std::map<std::string, std::vector<bool>> subroutines_;
    struct UserStorage {
        int cells = 0;
        bool memory = false; // MEMORY (a loop-breaking block), else HISTORY
        Located where;
        const stdlib::Builtin* block = nullptr; // a MEMORY FUNCTION's entry in the sort
    };
    std::map<std::string, UserStorage> user_storage_;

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

} // namespace csmp::sema::detail
