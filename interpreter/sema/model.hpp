// The semantic model of a deck: its sections of structure statements (after hoisting nested
// dynamic blocks into generated ZZnnnn statements, as the CSMP translator does) and its run
// blocks (the data and control cards in force for each END).
#pragma once

#include "ast/ast.hpp"
#include "cards/card_reader.hpp"
#include "diag/diagnostics.hpp"
#include "fortran/subprogram.hpp"
#include "output/plot_request.hpp"
#include "sema/arrays.hpp"
#include "stdlib/registry.hpp"

#include <deque>
#include <map>
#include <optional>
#include <set>

#include <string>
#include <vector>

namespace csmp::sema {

enum class SectionKind { Initial, Dynamic, Terminal };
const char* section_name(SectionKind k);

// Procedural code in the model (a PROCEDURE block, or the expansion of a PROCEDURAL macro):
// FORTRAN statements run in written order as one node of the sort.
struct ProceduralBlock {
    std::string name;
    std::vector<fortran::FStatement> statements;
    std::vector<cards::Statement> cards; // positions of the statements
    std::map<int, std::string> lines;
    // The physical card of a line, for diagnostics ("" when not one of the block's).
    [[nodiscard]] std::string card(int line) const {
        auto it = lines.find(line);
        return it == lines.end() ? std::string() : it->second;
    }
};

// A MACRO call that a statement was expanded from (`csmp explain` names it).
struct MacroCall {
    std::string name;    // the MACRO
    diag::SourceLoc loc; // the call (its card: the deck's, or an enclosing MACRO's body)
    std::string card;
};

// One structure statement: `outputs = expr`, or `output = BLOCK(args)` for a dynamic block.
struct Statement {
    std::vector<std::string> outputs;
    const ast::Expr* expr = nullptr;        // right-hand side (plain statements)
    const ast::Call* call = nullptr;        // the dynamic block call (block statements)
    const stdlib::Builtin* block = nullptr; // the dynamic block, or nullptr
    std::vector<std::string> inputs;        // names read, in order of first occurrence
    diag::SourceLoc loc;                    // where the statement (its first output) is
    std::string card;                       // the card text, for diagnostics
    bool generated = false;                 // a ZZnnnn statement made by hoisting
    bool broken = false; // calls an unknown function or has bad arguments: not sorted
    const ProceduralBlock* procedural = nullptr; // a procedural block (outputs/inputs by D6)
    int group = -1; // index into Section::groups when the statement is in an IMPL loop
    std::vector<diag::SourceLoc> input_locs; // where each input is first read
    std::vector<MacroCall> macros; // the MACRO calls it came from, outermost first (or none)

    [[nodiscard]] bool is_block() const { return block != nullptr; }
    // True when the outputs are integrator states (known at the start of a pass, D6).
    [[nodiscard]] bool outputs_are_states() const {
        if (!block) return false;
        return block->dynamic ? block->dynamic->output_is_state : block->breaks_loops();
    }
};

// Y = IMPL(IC, ERRB, FOFY) and the statements after it up to the one computing FOFY: one block,
// sorted as a unit and iterated until it converges (csmp-language.md §7.4).
struct ImplicitGroup {
    std::size_t first = 0, last = 0; // statement indices (the IMPL statement is `first`)
    std::string y, fofy;
    const ast::Expr* ic = nullptr;
    const ast::Expr* errb = nullptr;
    bool closed = false;
    bool secant = false; // Y = IMPLSC(...): solved by the secant method, not plain substitution
};

struct Section {
    SectionKind kind = SectionKind::Dynamic;
    bool sorted = true;
    std::vector<Statement> statements; // source order; the sorter gives the execution order
    std::vector<ImplicitGroup> groups;
};

// Anything written on a data or control card keeps its card for diagnostics.
struct Located {
    diag::SourceLoc loc;
    std::string card;
};

struct DataAssignment : Located {
    std::string name;
    std::vector<double> values; // one value, or the expanded multi-valued list
    bool multi = false;
    std::string keyword; // PARAMETER, CONSTANT or INCON
};

struct NamedValue : Located {
    std::string name;
    double value = 0.0;
};

struct FinishCondition : Located {
    std::string variable;
    std::optional<double> value;      // FINISH X=5.0
    std::optional<std::string> other; // FINISH X=Y
};

struct FunctionTable : Located {
    std::string name;
    std::vector<double> x, y;
};

// The data and control cards read before one END card.
struct RunBlock {
    // OUTPUT/PRTPLT requests of this block (they add to those in force), LABEL cards before
    // the first of them (headings for all), RANGE, and RESET's list.
    std::vector<output::PlotRequest> plots;
    std::vector<std::string> labels_for_all;
    output::PlotRequest page_for_all; // PAGE options given before the first OUTPUT

    std::optional<std::vector<std::string>> range;
    std::optional<std::vector<std::string>> prepar; // PREPAR (its cards add up in a block)
    diag::SourceLoc range_at, prepar_at;            // their (last) cards, for diagnostics
    std::vector<std::string> reset;

    std::vector<DataAssignment> data;
    std::vector<NamedValue> timer;
    std::optional<std::pair<std::string, Located>> method;
    std::optional<std::vector<std::pair<std::string, Located>>> print;
    std::optional<std::string> title;
    std::optional<std::vector<FinishCondition>> finish;
    bool finish_locate = false; // FINISH ..., LOCATE: end the run at the crossing
    std::vector<NamedValue> relerr, abserr;
    std::map<std::string, FunctionTable> tables; // FUNCTION cards (they persist like data)
    Located end;                                 // the END card (loc.line == 0 when implied)
    bool continues = false; // ended by CONTINUE: the run goes on from the last run's end
};

struct Model {
    std::string file;
    std::vector<Section> sections; // INITIAL, DYNAMIC, TERMINAL (each may be empty)
    std::vector<RunBlock> runs;
    std::map<std::string, Located> table_refs; // FUNCTION tables named by AFGEN/NLFGEN calls
    [[nodiscard]] bool is_table(const std::string& name) const {
        for (const auto& r : runs) {
            if (r.tables.count(name)) return true;
        }
        return false;
    }
    std::deque<ast::Expr> owned_exprs;
    // expressions rewritten by hoisting
    std::deque<ast::Call> owned_calls;
    std::deque<ProceduralBlock> procedural_blocks;
    // The block entries of deck FUNCTIONs declared MEMORY (sema/user_blocks.hpp), with the
    // names they view; a deque, so Statement::block pointers stay valid.
    std::deque<std::pair<std::string, stdlib::Builtin>> user_blocks;
    ArraySizes arrays; // STORAGE and array-integrator arrays (sema/arrays.hpp)
    // Each ZZnnnn a MACRO expansion gave an internal variable: the body's name for it, and the
    // call (`csmp explain`).
    struct MacroInternal {
        std::string name;
        MacroCall call;
    };
    std::map<std::string, MacroInternal> macro_internals;
    std::set<std::string> fixed; // FIXED: INTEGER model variables (decisions.md D8)
    const std::vector<std::string>* lines = nullptr; // the deck's cards, for diagnostics
    [[nodiscard]] std::string card(int line) const {
        if (!lines || line < 1 || static_cast<std::size_t>(line) > lines->size()) return {};
        return (*lines)[static_cast<std::size_t>(line) - 1];
    }
    // Cards that did not parse. Their names are unknown, so checks that would only repeat the
    // damage (undefined names, missing FINTIM, ...) are held back until they parse.
    std::size_t unparsed_cards = 0;
    // A budget of diag::Limits was spent while building (macros, arrays): the model is cut
    // short, so later stages would only report the consequences; translation stops here.
    bool over_budget = false;
    // `*CSMP SAMPLES EXACT` or --exact-samples: fixed steps land on every switching instant
    // (RunConfig::exact_samples; docs/semantics.md, "Sampled data").
    bool exact_samples = false;

    Section& section(SectionKind k) { return sections[static_cast<std::size_t>(k)]; }
    [[nodiscard]] const Section& section(SectionKind k) const {
        return sections[static_cast<std::size_t>(k)];
    }
};

// System variables readable by the model (D5 timer names plus TIME and KEEP).
bool is_system_variable(const std::string& name);
// Timer variables settable on a TIMER card.
bool is_timer_variable(const std::string& name);

} // namespace csmp::sema
