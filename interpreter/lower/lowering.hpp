// Lowering: the sorted model becomes flat register programs over one slot array.
//
//   INITIAL  (sorted)  once per run
//   IC                 the integrators' initial conditions, after INITIAL
//   DYNAMIC  (sorted)  every pass; writes each state's derivative slot
//   TERMINAL (written order) once per run
#pragma once

#include "diag/diagnostics.hpp"
#include "diag/limits.hpp"
#include "fortran/subprogram.hpp"
#include "lower/program.hpp"
#include "sema/checks.hpp"
#include "sema/model.hpp"

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace csmp::lower {

struct StateInfo {
    Slot state = 0;
    Slot deriv = 0;
    std::string name;          // the block's output name (internal states: "Y'")
    std::size_t statement = 0; // index into LoweredModel::statements
};

// A source with switching instants (STEP, IMPULS, PULSE, ...): its arguments live in stable
// slots so the run can ask, between steps, when it switches next.
struct SwitchSite {
    stdlib::NextSwitchFn fn = nullptr; // its next switching instant (LoweredModel::switches)
    stdlib::MaxStepFn cap = nullptr;   // the step it allows (LoweredModel::step_caps)
    std::vector<Slot> args;
    Slot cells = ~0u; // memory functions (PULSE): their cells; else ~0u
    // Which source, in which statement (index into LoweredModel::statements): `csmp trace`
    // says when it fires.
    const stdlib::Builtin* block = nullptr;
    std::uint32_t statement = 0;
};

struct StatementInfo {
    std::string name; // first output
    diag::SourceLoc loc;
    std::string card;
};

struct LoweredModel {
    std::unordered_map<std::string, Slot> slots; // every model name
    std::vector<double> initial_values;          // slot values before data is applied (constants)
    std::vector<Slot> constants;                 // the slots of numbers written in the deck, sorted
    std::size_t slot_count = 0;
    Program initial, ic, dynamic, terminal;
    Program prologue; // runs before DYNAMIC each pass: outputs of loop-breaking memory blocks
    std::map<std::string, std::uint32_t> table_ids; // FUNCTION tables the program reads
    std::vector<SwitchSite> switches;               // in DYNAMIC
    std::vector<SwitchSite> step_caps;              // in DYNAMIC: blocks that bound the step
    std::vector<Function> functions;                // the deck's FORTRAN FUNCTIONs
    std::map<std::string, std::uint32_t> function_ids;

    std::vector<StateInfo> states;
    std::vector<StatementInfo> statements;
    std::vector<std::string> sequence[3]; // output names in execution order, per section

    [[nodiscard]] Slot slot(const std::string& name) const { return slots.at(name); }
    [[nodiscard]] bool has(const std::string& name) const { return slots.count(name) != 0; }
};

LoweredModel lower_model(const sema::Model& model, const sema::SortedModel& sorted,
                         const sema::Symbols& symbols, diag::Sink& sink,
                         const std::vector<fortran::Subprogram>* subprograms = nullptr,
                         const diag::Limits& limits = {});

} // namespace csmp::lower
