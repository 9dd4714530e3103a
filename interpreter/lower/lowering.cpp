#include "lower/lowering.hpp"
#include "lower/specialise.hpp"

#include "sema/expr_walk.hpp"
#include "sema/user_blocks.hpp"

#include "stdlib/csmp_blocks.hpp"
#include <algorithm>
#include <optional>
#include <tuple>

#include <bit>
#include <cstring>

namespace csmp::lower {

namespace {

// std::bit_cast, which emscripten 3.1.6's libc++ 13 (the WebAssembly build) lacks.
template <class To, class From> To bit_cast(const From& from) {
#if defined(__cpp_lib_bit_cast)
    return std::bit_cast<To>(from);
#else
    static_assert(sizeof(To) == sizeof(From));
    To to;
    std::memcpy(&to, &from, sizeof to);
    return to;
#endif
}

// Temporaries are numbered per statement while lowering and moved above every named slot and
// constant at the end (the final slot count is only known then).
constexpr Slot kTempFlag = 0x80000000u;

class Lowerer;

// Lowers one statement's expressions into one program.
class StatementLowerer final : public stdlib::BlockEmitter {
  public:
    StatementLowerer(Lowerer& l, Program& p, std::uint32_t origin)
        : l_(l), p_(p), origin_(origin) {}

    Slot expr(const ast::Expr& e) { return typed_expr(e).slot; }
    void into(const ast::Expr& e, Slot dest) { retarget(expr(e), dest); }
    void retarget(Slot value, Slot dest);

    // BlockEmitter, for dynamic blocks.
    void begin_block(const ast::Call& call, std::vector<Slot> states, Slot output) {
        call_ = &call;
        states_ = std::move(states);
        output_ = output;
        derivs_.assign(states_.size(), ~0u);
        arg_cache_.assign(call.args.size(), ~0u);
    }
    // The derivative slot of each state, once the block's equations are emitted.
    [[nodiscard]] const std::vector<Slot>& derivatives() const { return derivs_; }
    stdlib::Value arg(int i) override {
        auto k = static_cast<std::size_t>(i);
        if (arg_cache_[k] == ~0u) arg_cache_[k] = expr(call_->args[k]);
        return {arg_cache_[k]};
    }
    stdlib::Value state(int i) override { return {states_[static_cast<std::size_t>(i)]}; }
    stdlib::Value constant(double c) override;
    stdlib::Value add(stdlib::Value a, stdlib::Value b) override {
        return {binary(Op::Add, a.slot, b.slot)};
    }
    stdlib::Value sub(stdlib::Value a, stdlib::Value b) override {
        return {binary(Op::Sub, a.slot, b.slot)};
    }
    stdlib::Value mul(stdlib::Value a, stdlib::Value b) override {
        return {binary(Op::Mul, a.slot, b.slot)};
    }
    stdlib::Value div(stdlib::Value a, stdlib::Value b) override {
        return {binary(Op::Div, a.slot, b.slot)};
    }
    void derivative(int i, stdlib::Value v) override;
    void output(stdlib::Value v) override {
        if (v.slot != output_) retarget(v.slot, output_);
    }
    void init_state_from_input(int i, stdlib::Value v) override {
        emit({Op::InitState, 0, states_[static_cast<std::size_t>(i)], v.slot, 0});
    }
    stdlib::Value pick(stdlib::Value cond, stdlib::Value a, stdlib::Value b) override {
        return {call_slots(stdlib::blocks::pick, {cond.slot, a.slot, b.slot})};
    }
    void reset_state(int i, stdlib::Value when, stdlib::Value to) override {
        emit({Op::ResetState, 0, states_[static_cast<std::size_t>(i)], when.slot, to.slot});
    }

    // A memory function call. In `prologue` form (loop-breaking blocks, D6) it computes the
    // output from the cells at the start of the pass, with the input X given as 0.
    Slot memory_call(const ast::Call& c, const stdlib::Builtin& b, Slot cells, bool prologue);
    // A multi-output call: its values land in consecutive temporaries, the first returned.
    Slot multi_call(const ast::Call& c, const stdlib::Builtin& b);
    void emit_instr(Instr i) { emit(i); }
    // The actual arguments of a deck FUNCTION or SUBROUTINE `f` (by reference, lower::Function)
    // into `list`, and into `after` the stores that bring computed-subscript elements back
    // after the call. False (reported) when an array argument does not fit.
    // `first` is the parameter the first argument goes to (1 for a MEMORY or HISTORY
    // subprogram, whose first parameter is its storage).
    bool deck_arguments(const std::vector<ast::Expr>& args, const Function& f,
                        std::vector<Slot>& list, std::vector<Instr>& after, std::size_t first = 0);
    // The same, every argument by value (a MEMORY FUNCTION's prologue call: whatever it
    // assigns is dropped).
    void value_arguments(const std::vector<ast::Expr>& args, const Function& f,
                         std::vector<Slot>& list, std::size_t first);
    void record_switch(const stdlib::Builtin& b, const std::vector<Slot>& list, Slot cells);
    // A call of a deck subprogram declared MEMORY or HISTORY (subprogram `f`, storage `cells`
    // of `n` slots): it works on a copy of the cells, which a KEEP=1 pass commits (D2) when
    // `commit`; `by_value` passes the other arguments by value. The FUNCTION's value (0 for a
    // SUBROUTINE).
    Slot storage_call(const std::vector<ast::Expr>& args, std::uint32_t f, Slot cells,
                      std::uint32_t n, bool commit, bool by_value);
    // The storage position (1-based) of an element of array `name` with these subscripts,
    // each checked against its dimension at run time.
    Slot element_index(const std::string& name, const std::vector<const ast::Expr*>& subs);

  private:
    Slot temp() { return kTempFlag | next_temp_++; }
    void emit(Instr i) {
        p_.code.push_back(i);
        p_.origin.push_back(origin_);
    }
    Slot binary(Op op, Slot b, Slot c) {
        Slot t = temp();
        emit({op, 0, t, b, c});
        return t;
    }
    // Lowered arguments of a call, with the implicit system inputs its entry asks for.
    std::vector<Slot> call_args(const ast::Call& c, const stdlib::Builtin& b);
    Slot call_slots(stdlib::PureFn fn, const std::vector<Slot>& list);
    std::uint32_t append_args(const std::vector<Slot>& list) {
        auto first = static_cast<std::uint32_t>(p_.args.size());
        p_.args.insert(p_.args.end(), list.begin(), list.end());
        return first;
    }
    // A value and its Fortran type (D8): INTEGER or REAL.
    struct Typed {
        Slot slot = 0;
        bool integer = false;
    };
    Typed typed_expr(const ast::Expr& e);
    Typed typed_operand(const ast::Operand& op);
    Typed typed_call(const ast::Call& c);
    Typed typed_binary(char op, Typed x, Typed y);
    Typed negate(Typed x);

    Lowerer& l_;
    Program& p_;
    std::uint32_t origin_;
    Slot next_temp_ = 0;
    const ast::Call* call_ = nullptr;
    std::vector<Slot> states_;
    Slot output_ = 0;
    std::vector<Slot> derivs_;
    std::vector<Slot> arg_cache_;

  public:
    Slot temps_used() const { return next_temp_; }
};

class Lowerer {
  public:
    Lowerer(const sema::Model& m, const sema::SortedModel& s, const sema::Symbols& sym,
            diag::Sink& sink, const diag::Limits& limits)
        : m_(m), sorted_(s), sink_(sink), limits_(limits) {
        out_.slot_count = kFirstFreeSlot;
        const char* system[] = {"TIME",  "KEEP",   "FINTIM", "DELT",
                                "PRDEL", "OUTDEL", "DELMIN", "DELMAX"};
        for (Slot i = 0; i < kFirstFreeSlot; ++i)
            out_.slots[system[i]] = i;
        // Array elements take consecutive slots, so a computed subscript is base + k - 1.
        // Two-dimensional arrays in Fortran's column-major order (sema/arrays.hpp).
        for (const auto& [name, shape] : m.arrays) {
            model_arrays_[name] = {static_cast<Slot>(out_.slot_count),
                                   static_cast<std::uint32_t>(shape.size),
                                   static_cast<std::uint32_t>(shape.rows)};
            for (int k = 1; k <= shape.size; ++k)
                out_.slots[sema::element_name(name, shape, k)] =
                    static_cast<Slot>(out_.slot_count++);
        }
        for (const auto& [name, symbol] : sym.table) {
            if (!out_.slots.count(name)) out_.slots[name] = static_cast<Slot>(out_.slot_count++);
        }
    }

    LoweredModel run() {
        lower_functions();
        lower_section(sema::SectionKind::Initial, out_.initial);
        in_dynamic_ = true;
        lower_section(sema::SectionKind::Dynamic, out_.dynamic);
        in_dynamic_ = false;
        lower_section(sema::SectionKind::Terminal, out_.terminal);
        relocate_temps();
        if (out_.slot_count > limits_.slots) {
            sink_.error({}, "the lowered program needs " + std::to_string(out_.slot_count) +
                                " slots; csmp allows at most " + std::to_string(limits_.slots));
            return std::move(out_);
        }
        out_.initial_values.assign(out_.slot_count, 0.0);
        for (const auto& [bits, slot] : constants_) {
            out_.initial_values[slot] = bit_cast<double>(bits);
            out_.constants.push_back(slot);
        }
        std::sort(out_.constants.begin(), out_.constants.end());
        return std::move(out_);
    }

    // Inside a FORTRAN FUNCTION every name is local (static storage, Fortran IV); outside, the
    // model's slot of the name.
    Slot named(const std::string& n) {
        if (!scope_) return out_.slots.at(n);
        auto it = scope_->find(n);
        if (it != scope_->end()) return it->second;
        Slot s = fresh(scope_name_ + "." + n);
        scope_->emplace(n, s);
        return s;
    }
    // An array of the current scope (a subprogram's, or the model's): its slots.
    struct ArraySlots {
        Slot base = 0;
        std::uint32_t size = 0;
        std::uint32_t rows = 0; // a two-dimensional array's first extent; 0: one-dimensional
        [[nodiscard]] std::uint32_t dimensions() const { return rows > 0 ? 2 : 1; }
        [[nodiscard]] std::uint32_t extent(int d) const {
            return rows == 0 ? size : d == 0 ? rows : size / rows;
        }
    };
    std::optional<ArraySlots> array_of(const std::string& n) const {
        const auto& arrays = scope_ ? scope_arrays_ : model_arrays_;
        auto it = arrays.find(n);
        if (it == arrays.end()) return std::nullopt;
        return it->second;
    }
    std::uint32_t array_ref(Program& p, const std::string& n, std::uint32_t origin) {
        const ArraySlots a = *array_of(n);
        for (std::size_t i = 0; i < p.arrays.size(); ++i) {
            if (p.arrays[i].base == a.base && p.arrays[i].statement == origin &&
                p.arrays[i].size == a.size && p.arrays[i].name == n)
                return static_cast<std::uint32_t>(i);
        }
        p.arrays.push_back({a.base, a.size, origin, n});
        return static_cast<std::uint32_t>(p.arrays.size() - 1);
    }
    // A reference that only checks one subscript of a two-dimensional array against its
    // dimension: its elements are the first `extent` of the array (loading one is harmless).
    std::uint32_t dimension_ref(Program& p, const std::string& n, int d, std::uint32_t origin) {
        const ArraySlots a = *array_of(n);
        const std::string name = "dimension " + std::to_string(d + 1) + " of " + n;
        for (std::size_t i = 0; i < p.arrays.size(); ++i) {
            if (p.arrays[i].base == a.base && p.arrays[i].statement == origin &&
                p.arrays[i].name == name)
                return static_cast<std::uint32_t>(i);
        }
        p.arrays.push_back({a.base, a.extent(d), origin, name});
        return static_cast<std::uint32_t>(p.arrays.size() - 1);
    }
    void bad_subscript(const std::string& array, std::uint32_t size, long k) {
        error_here("subscript " + std::to_string(k) + " outside " + array + "(1-" +
                   std::to_string(size) + ")");
    }
    void bad_subscripts(const std::string& array, const ArraySlots& a, int d, long k) {
        if (a.rows == 0) {
            bad_subscript(array, a.size, k);
            return;
        }
        error_here(std::string(d == 0 ? "first" : "second") + " subscript " + std::to_string(k) +
                   " outside " + array + "(1-" + std::to_string(a.extent(0)) + ",1-" +
                   std::to_string(a.extent(1)) + ")");
    }
    void bad_subscript_count(const std::string& array, const ArraySlots& a, std::size_t given) {
        error_here(array + " has " + std::to_string(a.dimensions()) + " dimension" +
                   (a.dimensions() == 1 ? "" : "s") + "; " + std::to_string(given) + " subscript" +
                   (given == 1 ? "" : "s") + " given");
    }
    // Constant subscripts: the element's slot, or nothing when one is computed. Reports (and
    // gives the array's first slot) when a constant is outside its dimension.
    std::optional<Slot> constant_element(const std::string& array,
                                         const std::vector<const ast::Expr*>& subs) {
        const ArraySlots a = *array_of(array);
        std::vector<long> k;
        for (const ast::Expr* e : subs) {
            const ast::Number* n = sema::as_single_number(*e);
            if (!n || !n->is_integer) return std::nullopt;
            k.push_back(static_cast<long>(std::max(-1e9, std::min(1e9, n->value))));
        }
        for (std::size_t d = 0; d < k.size(); ++d) {
            if (k[d] < 1 || k[d] > static_cast<long>(a.extent(static_cast<int>(d)))) {
                bad_subscripts(array, a, static_cast<int>(d), k[d]);
                return a.base;
            }
        }
        const long linear = k.size() == 2 ? k[0] + (k[1] - 1) * static_cast<long>(a.rows) : k[0];
        return a.base + static_cast<Slot>(linear) - 1;
    }
    // ---- MEMORY and HISTORY subprograms (docs/semantics.md) ---------------------------------
    // The cells of storage one call of subprogram f keeps (0: f is neither).
    std::uint32_t storage_of(std::uint32_t f) const {
        return f < storage_.size() ? storage_[f] : 0;
    }
    bool storage_is_memory(std::uint32_t f) const { return f < memory_.size() && memory_[f]; }
    Slot fresh_block(std::uint32_t n) {
        const Slot base = static_cast<Slot>(out_.slot_count);
        out_.slot_count += n;
        return base;
    }
    // A MEMORY or HISTORY call is made from the model's DYNAMIC segment only.
    bool storage_call_allowed(std::uint32_t f) {
        if (!scope_ && in_dynamic_) return true;
        const Function& fn = out_.functions[f];
        error_here(std::string(storage_is_memory(f) ? "MEMORY " : "HISTORY ") +
                   (fn.subroutine ? "SUBROUTINE " : "FUNCTION ") + fn.name +
                   " keeps storage that changes in accepted steps (KEEP=1); call it in DYNAMIC");
        return false;
    }
    // The subprogram of this name that CALL reaches, if any.
    std::optional<std::uint32_t> deck_subroutine(const std::string& n) const {
        auto it = out_.function_ids.find(n);
        if (it == out_.function_ids.end() || !out_.functions[it->second].subroutine)
            return std::nullopt;
        return it->second;
    }
    const Function& deck_subprogram(std::uint32_t f) const { return out_.functions[f]; }
    bool is_integer(const std::string& n) const {
        if (!scope_integer_) {
            // Model variables are REAL unless FIXED (D8); an element is typed as its array.
            const auto open = n.find('(');
            return m_.fixed.count(open == std::string::npos ? n : n.substr(0, open)) != 0;
        }
        auto it = scope_integer_->find(n);
        if (it != scope_integer_->end()) return it->second;
        return !n.empty() && n[0] >= 'I' && n[0] <= 'N'; // implicit typing (D8)
    }
    // The deck FUNCTION of this name, if any (it takes precedence over a built-in).
    std::optional<std::uint32_t> deck_function(const std::string& n) const {
        auto it = out_.function_ids.find(n);
        if (it == out_.function_ids.end() || out_.functions[it->second].subroutine)
            return std::nullopt;
        return it->second;
    }
    Slot constant(double c) {
        auto bits = bit_cast<std::uint64_t>(c);
        auto it = constants_.find(bits);
        if (it != constants_.end()) return it->second;
        Slot s = static_cast<Slot>(out_.slot_count++);
        constants_.emplace(bits, s);
        return s;
    }
    Slot fresh_unnamed() { return static_cast<Slot>(out_.slot_count++); }
    void add_switch(SwitchSite s) {
        if (!in_dynamic_) return;
        if (s.cap) out_.step_caps.push_back(s);
        if (s.fn) out_.switches.push_back(std::move(s));
    }
    Slot fresh(const std::string& name) {
        Slot s = static_cast<Slot>(out_.slot_count++);
        out_.slots[name] = s;
        return s;
    }
    std::uint32_t function(Program& p, stdlib::PureFn fn) {
        for (std::size_t i = 0; i < p.fns.size(); ++i) {
            if (p.fns[i] == fn) return static_cast<std::uint32_t>(i);
        }
        p.fns.push_back(fn);
        return static_cast<std::uint32_t>(p.fns.size() - 1);
    }
    template <typename Fn> static std::uint32_t index_of(std::vector<Fn>& list, Fn fn) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (list[i] == fn) return static_cast<std::uint32_t>(i);
        }
        list.push_back(fn);
        return static_cast<std::uint32_t>(list.size() - 1);
    }
    std::uint32_t memory_function(Program& p, stdlib::MemoryFn fn) {
        return index_of(p.memfns, fn);
    }
    std::uint32_t multi_function(Program& p, stdlib::MultiFn fn) {
        return index_of(p.multifns, fn);
    }

    // The cells of one memory-function call (DELAY: plus 2 per point of its constant N).
    Slot cells(const ast::Call& c, const stdlib::Builtin& b) {
        int n = b.memory->cells;
        if (b.memory->cells_per_point > 0) {
            double points = 1;
            if (const auto* num = sema::as_single_number(c.args.front())) points = num->value + 1;
            n += b.memory->cells_per_point * static_cast<int>(points);
        }
        Slot base = static_cast<Slot>(out_.slot_count);
        out_.slot_count += static_cast<std::size_t>(n);
        return base;
    }

    // An AFGEN/NLFGEN call site: its table and the cells recording its first excursion.
    std::uint32_t table_site(Program& p, const ast::Call& c, const stdlib::Builtin& b,
                             std::uint32_t origin) {
        const std::string name = sema::as_single_name(c.args.front())->id; // checked by the builder
        auto id = out_.table_ids.emplace(name, static_cast<std::uint32_t>(out_.table_ids.size()))
                      .first->second;
        TableSite site{id, b.table, 0, 0, origin, name};
        site.side = static_cast<Slot>(out_.slot_count++);
        site.input = static_cast<Slot>(out_.slot_count++);
        p.sites.push_back(site);
        return static_cast<std::uint32_t>(p.sites.size() - 1);
    }

    bool function_is_integer(std::uint32_t f) const { return out_.functions[f].integer_result; }

    // ---- FORTRAN FUNCTION subprograms ------------------------------------------------------
    void lower_functions() {
        if (!subprograms_) return;
        for (const auto& s : *subprograms_) {
            out_.function_ids.emplace(s.name, static_cast<std::uint32_t>(out_.functions.size()));
            Function f;
            f.name = s.name;
            f.integer_result = s.integer_result;
            f.subroutine = s.subroutine;
            f.writes = fortran::assigned_parameters(s, *subprograms_);
            out_.functions.push_back(std::move(f));
            storage_.push_back(static_cast<std::uint32_t>(std::max(s.storage, 0)));
            memory_.push_back(s.memory);
        }
        // COMMON blocks: storage of their own, shared by position (static, D7).
        commons_ = fortran::common_layout(*subprograms_);
        for (const auto& [block, length] : commons_.length)
            common_base_[block] = fresh_block(static_cast<std::uint32_t>(length));
        // Every subprogram's frame first (its arguments' slots and sizes), so a CALL of one
        // written later passes its arguments; then the bodies.
        frames_.resize(subprograms_->size());
        for (std::size_t k = 0; k < subprograms_->size(); ++k)
            declare_frame((*subprograms_)[k], out_.functions[k], frames_[k]);
        for (std::size_t k = 0; k < subprograms_->size(); ++k)
            lower_function((*subprograms_)[k], out_.functions[k], frames_[k]);
    }

    // A subprogram's locals: its arrays (consecutive slots, as in the model), its arguments and
    // its value; every other local is made when first named.
    struct Frame {
        std::map<std::string, Slot> locals;
        std::map<std::string, ArraySlots> arrays;
    };
    void declare_frame(const fortran::Subprogram& s, Function& f, Frame& frame) {
        // Members of COMMON live in their block: at their offset, arrays included.
        for (const auto& [block, c] : s.commons) {
            for (const auto& m : c.members) {
                const Slot at =
                    common_base_.at(block) + static_cast<Slot>(commons_.offset.at({s.name, m}));
                frame.locals[m] = at;
                out_.slots[s.name + "." + m] = at;
                if (auto a = s.arrays.find(m); a != s.arrays.end())
                    frame.arrays[m] = {at, static_cast<std::uint32_t>(a->second.size),
                                       static_cast<std::uint32_t>(a->second.rows)};
            }
        }
        for (const auto& [name, shape] : s.arrays) {
            if (frame.arrays.count(name)) continue; // in COMMON
            frame.arrays[name] = {static_cast<Slot>(out_.slot_count),
                                  static_cast<std::uint32_t>(shape.size),
                                  static_cast<std::uint32_t>(shape.rows)};
            frame.locals[name] = static_cast<Slot>(out_.slot_count);
            for (int k = 1; k <= shape.size; ++k)
                out_.slots[s.name + "." + sema::element_name(name, shape, k)] =
                    static_cast<Slot>(out_.slot_count++);
        }
        auto local = [&](const std::string& n) {
            auto it = frame.locals.find(n);
            if (it != frame.locals.end()) return it->second;
            return frame.locals[n] = fresh(s.name + "." + n);
        };
        for (const auto& p : s.params) {
            f.params.push_back(local(p));
            auto a = s.arrays.find(p);
            f.sizes.push_back(a == s.arrays.end() ? 1u
                                                  : static_cast<std::uint32_t>(a->second.size));
        }
        f.result = s.subroutine ? 0 : local(s.name);
    }

    // Procedural code to lower: a FUNCTION's statements or a procedural block's.
    struct CodeView {
        std::string what; // "FUNCTION F4", "procedural code of ZINT"
        const std::string& name;
        const std::vector<fortran::FStatement>& statements;
        const std::vector<cards::Statement>& cards;
        const std::map<int, std::string>& lines;
    };

    struct OpenDo {
        int label;
        Slot var, to, step;
        std::uint32_t body;
        bool integer;
    };
    using Refs =
        std::vector<std::tuple<std::size_t, int, std::size_t>>; // (where, label, statement)

    void lower_function(const fortran::Subprogram& s, Function& f, Frame& frame) {
        scope_ = &frame.locals;
        scope_integer_ = &s.integer;
        scope_name_ = s.name;
        scope_arrays_ = frame.arrays;

        auto origin = static_cast<std::uint32_t>(out_.statements.size());
        out_.statements.push_back({s.name, s.loc, s.header_card});

        CodeView view{"FUNCTION " + s.name, s.name, s.statements, s.cards, s.lines};
        lower_code(view, f.code, origin);
        scope_ = nullptr;
        scope_arrays_.clear();
        scope_integer_ = nullptr;
    }

    // Procedural code: the statements in written order, labels and jumps resolved within it.
    void lower_code(const CodeView& s, Program& p, std::uint32_t origin) {
        std::map<int, std::uint32_t> label_pc;
        std::map<int, std::size_t> label_statement;
        std::vector<OpenDo> dos;
        std::vector<std::pair<std::size_t, std::size_t>> do_ranges; // statement indices
        std::vector<std::size_t> do_start;
        // Jump and table targets are patched once every label is placed.
        Refs code_refs, table_refs;
        std::vector<std::size_t> return_jumps;

        for (std::size_t k = 0; k < s.statements.size(); ++k) {
            const auto& st = s.statements[k];
            const auto pc = static_cast<std::uint32_t>(p.code.size());
            if (st.label >= 0) {
                if (label_pc.count(st.label))
                    error_at(s, st, "label " + std::to_string(st.label) + " is used twice");
                label_pc[st.label] = pc;
                label_statement[st.label] = k;
            }
            lower_fortran_statement(s, st, k, p, origin, code_refs, table_refs, return_jumps, dos,
                                    do_start);
            // Close every DO loop that ends on this statement's label (innermost first).
            while (st.label >= 0 && !dos.empty() && dos.back().label == st.label) {
                close_do(p, origin, dos.back());
                do_ranges.emplace_back(do_start.back(), k);
                dos.pop_back();
                do_start.pop_back();
            }
        }
        for (const auto& d : dos)
            error_at(s, s.statements.back(),
                     "no statement " + std::to_string(d.label) + " ends this DO loop");
        const auto end_pc = static_cast<std::uint32_t>(p.code.size());
        auto resolve = [&](int label, std::size_t from, std::uint32_t& target) {
            auto it = label_pc.find(label);
            if (it == label_pc.end()) {
                error_at(s, s.statements[from],
                         "statement label " + std::to_string(label) + " is not defined");
                return;
            }
            const std::size_t to = label_statement[label];
            for (const auto& [first, last] : do_ranges) {
                if (to > first && to <= last && !(from > first && from <= last))
                    error_at(s, s.statements[from],
                             "a jump into the range of a DO loop (to label " +
                                 std::to_string(label) + ")");
            }
            target = it->second;
        };
        for (auto [at, label, from] : code_refs)
            resolve(label, from, p.code[at].b);
        for (auto [at, label, from] : table_refs)
            resolve(label, from, p.jumps[at]);
        for (auto at : return_jumps)
            p.code[at].b = end_pc;
        code_view_ = nullptr;
        code_statement_ = nullptr;
    }

    void error_at(const CodeView& s, const fortran::FStatement& st, const std::string& msg) {
        const auto& card = s.cards[st.card];
        const std::size_t first = card.text.find_first_not_of(' ');
        const auto loc = card.loc(first == std::string::npos ? 0 : first);
        auto line = s.lines.find(loc.line);
        sink_.error(loc, s.what + ": " + msg, line == s.lines.end() ? "" : line->second);
    }

    void lower_fortran_statement(const CodeView& s, const fortran::FStatement& st, std::size_t k,
                                 Program& p, std::uint32_t origin, Refs& code_refs,
                                 Refs& table_refs, std::vector<std::size_t>& return_jumps,
                                 std::vector<OpenDo>& dos, std::vector<std::size_t>& do_start) {
        using fortran::Kind;
        StatementLowerer sl(*this, p, origin);
        code_view_ = &s;
        code_statement_ = &st;
        switch (st.kind) {
        case Kind::Assign:
            if (st.index)
                store_element(sl, p, origin, st);
            else
                store(sl, st.target.id, st.value);
            break;
        case Kind::Call: lower_call(s, st, sl, p); break;
        case Kind::Write: lower_write(s, st, sl, p); break;
        case Kind::Format: break; // read by lower_write
        case Kind::If: {
            const Slot cond = sl.expr(st.value);
            const std::size_t at = p.code.size();
            sl.emit_instr({Op::JumpIfFalse, 0, cond, 0, 0});
            note_temps(sl.temps_used());
            lower_fortran_statement(s, *st.then, k, p, origin, code_refs, table_refs, return_jumps,
                                    dos, do_start);
            p.code[at].b = static_cast<std::uint32_t>(p.code.size());
            break;
        }
        case Kind::ArithIf:
        case Kind::ComputedGoto: {
            const Slot value = sl.expr(st.value);
            const auto first = static_cast<Slot>(p.jumps.size());
            for (int label : st.labels) {
                table_refs.emplace_back(p.jumps.size(), label, k);
                p.jumps.push_back(0);
            }
            sl.emit_instr({st.kind == Kind::ArithIf ? Op::ArithIf : Op::ComputedGoto,
                           static_cast<std::uint8_t>(std::min<std::size_t>(st.labels.size(), 255)),
                           value, first, 0});
            break;
        }
        case Kind::Goto:
            code_refs.emplace_back(p.code.size(), st.labels.front(), k);
            sl.emit_instr({Op::Jump, 0, 0, 0, 0});
            break;
        case Kind::Return:
            return_jumps.push_back(p.code.size());
            sl.emit_instr({Op::Jump, 0, 0, 0, 0});
            break;
        case Kind::Do: {
            store(sl, st.target.id, st.from);
            OpenDo d{
                st.labels.front(),       named(st.target.id), fresh_unnamed(), fresh_unnamed(), 0,
                is_integer(st.target.id)};
            sl.into(st.to, d.to);
            if (st.step)
                sl.into(*st.step, d.step);
            else
                sl.emit_instr({Op::Mov, 0, d.step, constant(1.0), 0});
            d.body = static_cast<std::uint32_t>(p.code.size());
            dos.push_back(d);
            do_start.push_back(k);
            break;
        }
        case Kind::Continue:
        case Kind::End:
        case Kind::Declare: break;
        }
        note_temps(sl.temps_used());
    }

    // A(I) = expression, A(I,J) = expression (the second subscript is in st.args): a checked
    // indexed store (an INTEGER array truncates the value).
    void store_element(StatementLowerer& sl, Program& p, std::uint32_t origin,
                       const fortran::FStatement& st) {
        auto a = array_of(st.target.id);
        if (!a) {
            error_here(st.target.id + " is not an array (DIMENSION it)");
            return;
        }
        std::vector<const ast::Expr*> subs{&*st.index};
        for (const auto& e : st.args)
            subs.push_back(&e);
        if (subs.size() != a->dimensions()) {
            bad_subscript_count(st.target.id, *a, subs.size());
            return;
        }
        // A constant subscript outside its dimension (a subprogram's: the model's are named by
        // the builder) is refused here.
        for (std::size_t d = 0; d < subs.size(); ++d) {
            const ast::Number* c = sema::as_single_number(*subs[d]);
            if (c && c->is_integer && (c->value < 1 || c->value > a->extent(static_cast<int>(d)))) {
                bad_subscripts(st.target.id, *a, static_cast<int>(d), static_cast<long>(c->value));
                return;
            }
        }

        if (auto el = constant_element(st.target.id, subs)) { // the element's own slot
            const Slot v = sl.expr(st.value);
            if (is_integer(st.target.id))
                sl.emit_instr({Op::Trunc, 0, *el, v, 0});
            else
                sl.retarget(v, *el);
            return;
        }
        Slot v = sl.expr(st.value);
        if (is_integer(st.target.id)) {
            const Slot t = fresh_unnamed();
            sl.emit_instr({Op::Trunc, 0, t, v, 0});
            v = t;
        }
        const Slot k = sl.element_index(st.target.id, subs);
        sl.emit_instr({Op::StoreIndexed, 0, v, k, array_ref(p, st.target.id, origin)});
    }

    // CALL NAME(args): a deck SUBROUTINE, by reference (copy-in/copy-out), or CALL DEBUG.
    void lower_call(const CodeView& s, const fortran::FStatement& st, StatementLowerer& sl,
                    Program& p) {
        if (st.target.id == "DEBUG" && !scope_) {
            const Slot n = sl.expr(st.args.at(0)), t = sl.expr(st.args.at(1));
            const Slot count = fresh("DEBUG count");
            // N and T are read when the call runs; keep them out of reused temporaries.
            const Slot nk = fresh_unnamed(), tk = fresh_unnamed();
            sl.emit_instr({Op::Mov, 0, nk, n, 0});
            sl.emit_instr({Op::Mov, 0, tk, t, 0});
            sl.emit_instr({Op::Debug, 0, count, nk, tk});
            return;
        }
        if (st.target.id == "RERUN" && !scope_ && !deck_subroutine("RERUN")) {
            // TERMINAL's request for another run: a flag the run loop reads after TERMINAL
            // (0 at every run's start, as every variable without a value).
            auto it = out_.slots.find(kRerunFlag);
            const Slot flag = it != out_.slots.end() ? it->second : fresh(kRerunFlag);
            sl.emit_instr({Op::Mov, 0, flag, constant(1.0), 0});
            return;
        }
        auto f = deck_subroutine(st.target.id);
        if (!f) {
            error_at(s, st, "no SUBROUTINE " + st.target.id + " in the deck");
            return;
        }
        if (const std::uint32_t n = storage_of(*f); n > 0) { // MEMORY or HISTORY
            if (!storage_call_allowed(*f)) return;
            sl.storage_call(st.args, *f, fresh_block(n), n, true, false);
            return;
        }
        std::vector<Slot> list;
        std::vector<Instr> after;
        if (!sl.deck_arguments(st.args, deck_subprogram(*f), list, after)) return;
        const auto first = static_cast<std::uint32_t>(p.args.size());
        p.args.insert(p.args.end(), list.begin(), list.end());
        sl.emit_instr({Op::CallSub, static_cast<std::uint8_t>(list.size()), 0, first, *f});
        for (const auto& i : after)
            sl.emit_instr(i);
    }

    const CodeView* code_view_ = nullptr;                 // procedural code being lowered
    const fortran::FStatement* code_statement_ = nullptr; // and its statement, for errors

    // An error at the statement being lowered: its FORTRAN card, or the model statement.
    void error_here(const std::string& msg) {
        if (code_view_ && code_statement_) {
            error_at(*code_view_, *code_statement_, msg);
            return;
        }
        sink_.error(current_ ? current_->loc : diag::SourceLoc{}, msg,
                    current_ ? current_->card : std::string());
    }

    // WRITE(unit, label) list, formatted by the FORMAT statement with that label.
    void lower_write(const CodeView& s, const fortran::FStatement& st, StatementLowerer& sl,
                     Program& p) {
        const fortran::FStatement* format = nullptr;
        for (const auto& other : s.statements) {
            if (other.kind == fortran::Kind::Format && other.label == st.labels.front())
                format = &other;
        }
        if (!format) {
            error_at(s, st, "no FORMAT statement " + std::to_string(st.labels.front()));
            return;
        }
        std::vector<Slot> list;
        for (const auto& a : st.args) {
            const ast::Name* n = sema::as_single_name(a);
            if (auto arr = n ? array_of(n->id) : std::nullopt) { // every element, in order
                for (Slot k = 0; k < arr->size; ++k)
                    list.push_back(arr->base + k);
                continue;
            }
            const Slot v = sl.expr(a);

            const Slot own = fresh_unnamed();
            sl.emit_instr({Op::Mov, 0, own, v, 0});
            list.push_back(own);
        }
        if (list.size() >= static_cast<std::size_t>(kMaxCallArgs)) {
            error_at(s, st, "more than " + std::to_string(kMaxCallArgs - 1) + " items in a WRITE");
            return;
        }
        const auto first = static_cast<std::uint32_t>(p.args.size());
        p.args.insert(p.args.end(), list.begin(), list.end());
        p.formats.push_back(format->format);
        sl.emit_instr({Op::Write, static_cast<std::uint8_t>(list.size()), 0, first,
                       static_cast<Slot>(p.formats.size() - 1)});
    }

    // VAR = expression, truncated when VAR is INTEGER (Fortran's assignment conversion).

    void store(StatementLowerer& sl, const std::string& var, const ast::Expr& value) {
        const Slot target = named(var);
        const Slot v = sl.expr(value);
        if (is_integer(var))
            sl.emit_instr({Op::Trunc, 0, target, v, 0});
        else
            sl.retarget(v, target);
    }

    // The end of a DO loop (Fortran IV: the body runs at least once):
    //   VAR = VAR + STEP;  while (VAR - LAST)*STEP <= 0, back to the body.
    void close_do(Program& p, std::uint32_t origin, const OpenDo& d) {
        StatementLowerer sl(*this, p, origin);
        const Slot zero = constant(0.0);
        sl.emit_instr({Op::Add, 0, d.var, d.var, d.step});
        if (d.integer) sl.emit_instr({Op::Trunc, 0, d.var, d.var, 0});
        const Slot diff = fresh_unnamed(), scaled = fresh_unnamed(), done = fresh_unnamed();
        sl.emit_instr({Op::Sub, 0, diff, d.var, d.to});
        sl.emit_instr({Op::Mul, 0, scaled, diff, d.step});
        sl.emit_instr({Op::Gt, 0, done, scaled, zero}); // 1 once the loop is done
        sl.emit_instr({Op::JumpIfFalse, 0, done, d.body, 0});
    }

    // A safety net: a call the checks should have refused.
    void cannot_lower(const ast::Call& c) {
        sink_.error(current_ ? current_->loc : diag::SourceLoc{},
                    "internal error: the call of " + c.function.id + " cannot be translated here",
                    current_ ? current_->card : std::string());
    }

    void bad_array_argument(const Function& f, std::size_t k) {
        error_here(f.name + "'s argument " + std::to_string(k + 1) + " is an array of " +
                   std::to_string(f.sizes[k]) + " elements: pass an array at least that long");
    }

    void too_many_args(const ast::Call& c) {
        sink_.error(current_->loc,
                    c.function.id + ": more than " + std::to_string(kMaxCallArgs - 1) +
                        " arguments",
                    current_->card);
    }
    void note_temps(Slot n) { max_temps_ = std::max(max_temps_, n); }

  private:
    void lower_section(sema::SectionKind k, Program& p) {
        const auto& sec = m_.section(k);
        for (std::size_t idx : sorted_.order[static_cast<std::size_t>(k)]) {
            const auto& st = sec.statements[idx];
            current_ = &st;
            auto origin = static_cast<std::uint32_t>(out_.statements.size());
            out_.statements.push_back({st.outputs.front(), st.loc, st.card});
            out_.sequence[static_cast<std::size_t>(k)].push_back(st.outputs.front());
            StatementLowerer sl(*this, p, origin);
            const sema::ImplicitGroup* group =
                st.group >= 0 ? &sec.groups[static_cast<std::size_t>(st.group)] : nullptr;
            if (group && group->first == idx) {
                open_implicit_loop(*group, k, p, sl, origin);
                note_temps(sl.temps_used());
                continue;
            }
            if (st.procedural) {
                const auto& b = *st.procedural;
                CodeView view{"procedural code of " + b.name, b.name, b.statements, b.cards,
                              b.lines};
                lower_code(view, p, origin);
            } else if (st.is_block() && sema::is_user_memory_block(st.block)) {
                lower_user_memory(st, sl, origin);
            } else if (st.is_block() && st.block->memory) {
                lower_loop_breaker(st, sl, origin);
            } else if (st.is_block()) {
                lower_block(st, sl, origin);
            } else if (st.outputs.size() > 1) {
                lower_multi(st, sl);
            } else if (is_integer(st.outputs.front())) { // FIXED: truncated on assignment
                sl.emit_instr({Op::Trunc, 0, named(st.outputs.front()), sl.expr(*st.expr), 0});
            } else {
                sl.into(*st.expr, named(st.outputs.front()));
            }

            note_temps(sl.temps_used());
            if (group && group->last == idx) close_implicit_loop(p, sl);
        }
    }

    // Y = IMPL(IC, ERRB, FOFY): the first guess (in DYNAMIC only at the first pass: afterwards
    // the last solution is the next first guess), the error bound, and the loop's start.
    void open_implicit_loop(const sema::ImplicitGroup& g, sema::SectionKind k, Program& p,
                            StatementLowerer& sl, std::uint32_t origin) {
        ImplicitLoopInfo loop;
        loop.y = named(g.y);
        loop.fofy = named(g.fofy);
        loop.errb = fresh("IMPL " + g.y + " ERRB");
        loop.counter = fresh("IMPL " + g.y + " iterations");
        loop.guess = fresh("IMPL " + g.y + " guess");
        // Y#ITER: csmp trace --vars Y#ITER shows it (a name no deck can write, not dumped)
        loop.iterations = fresh(g.y + "#ITER");
        loop.before_y = fresh("IMPL " + g.y + " previous iterate");
        loop.before_gap = fresh("IMPL " + g.y + " previous residual");
        loop.secant = g.secant;
        loop.fofy_name = g.fofy;
        loop.statement = origin;
        sl.into(*g.errb, loop.errb);
        const Slot ic = sl.expr(*g.ic);
        sl.emit_instr(
            {k == sema::SectionKind::Dynamic ? Op::InitState : Op::Mov, 0, loop.guess, ic, 0});
        sl.emit_instr({Op::Mov, 0, loop.y, loop.guess, 0});
        loop.start = static_cast<std::uint32_t>(p.code.size());
        p.loops.push_back(loop);
    }

    void close_implicit_loop(Program& p, StatementLowerer& sl) {
        sl.emit_instr({Op::ImplicitLoop, 0, 0, 0, static_cast<Slot>(p.loops.size() - 1)});
    }

    // Y1,Y2 = F(...): the values come out in consecutive temporaries and move to the names.
    void lower_multi(const sema::Statement& st, StatementLowerer& sl) {
        const ast::Call& call = *sema::as_single_call(*st.expr);
        Slot first = sl.multi_call(call, *stdlib::find(call.function.id));
        for (std::size_t k = 0; k < st.outputs.size(); ++k)
            sl.retarget(first + static_cast<Slot>(k), named(st.outputs[k]));
    }

    // A loop-breaking memory block (DELAY): its output is computed from its cells in the
    // DYNAMIC prologue, before any statement reads it; in sorted position it records its input.
    void lower_loop_breaker(const sema::Statement& st, StatementLowerer& sl, std::uint32_t origin) {
        const stdlib::Builtin& b = *st.block;
        const Slot cells_base = cells(*st.call, b);
        if (!b.memory->output) { // ZHOLD: evaluated in place, its value to its variable
            sl.retarget(sl.memory_call(*st.call, b, cells_base, false), named(st.outputs.front()));
            return;
        }
        StatementLowerer pro(*this, out_.prologue, origin);
        pro.retarget(pro.memory_call(*st.call, b, cells_base, true), named(st.outputs.front()));
        note_temps(pro.temps_used());
        sl.memory_call(*st.call, b, cells_base, false); // its value (0) is not used
    }

    // Y = F(args), F a deck FUNCTION declared MEMORY: a loop-breaking memory block (D6). Its
    // value is computed in the DYNAMIC prologue, before anything reads it, from its storage and
    // the arguments as they stand at the start of the pass (a MEMORY function's value depends
    // on its storage, the past, only); whatever that call stores is dropped. In sorted position
    // it is called again with this pass's arguments, and what it stores is committed in KEEP=1
    // passes; that call's value is not used.
    void lower_user_memory(const sema::Statement& st, StatementLowerer& sl, std::uint32_t origin) {
        const ast::Call& call = *st.call;
        auto f = deck_function(call.function.id);
        if (!f || storage_of(*f) == 0) { // the builder made it a block only for these
            cannot_lower(call);
            return;
        }
        if (!storage_call_allowed(*f)) return;
        const std::uint32_t n = storage_of(*f);
        const Slot cells = fresh_block(n);
        StatementLowerer pro(*this, out_.prologue, origin);
        pro.retarget(pro.storage_call(call.args, *f, cells, n, false, true),
                     named(st.outputs.front()));
        note_temps(pro.temps_used());
        sl.storage_call(call.args, *f, cells, n, true, false);
    }

    // A dynamic block: its states are slots (the output's own slot when the output is state 0,
    // "NAME#i" otherwise); its equations come from the registry's emit function.
    void lower_block(const sema::Statement& st, StatementLowerer& sl, std::uint32_t origin) {
        const auto& spec = *st.block->dynamic;
        const std::string& out = st.outputs.front();
        std::vector<Slot> states;
        std::vector<std::string> names;
        for (int i = 0; i < spec.states; ++i) {
            const bool is_output = i == 0 && spec.output_is_state;
            names.push_back(is_output ? out : out + "#" + std::to_string(i));
            states.push_back(is_output ? named(out) : fresh(names.back()));
        }
        sl.begin_block(*st.call, states, named(out));
        spec.emit(sl);
        const auto& derivs = sl.derivatives();
        for (std::size_t i = 0; i < states.size(); ++i)
            out_.states.push_back({states[i], derivs[i], names[i], origin});
        // Initial conditions: evaluated after INITIAL, written straight into the state slots.
        for (int i = 0; i < spec.states && i < 2; ++i) {
            if (spec.ic_arg[i] < 0) continue;
            StatementLowerer ic(*this, out_.ic, origin);
            ic.into(st.call->args[static_cast<std::size_t>(spec.ic_arg[i])],
                    states[static_cast<std::size_t>(i)]);
            note_temps(ic.temps_used());
        }
    }

    // Temporaries: the model's programs share one block after the named slots; every
    // subprogram gets a block of its own, because it runs in the middle of its caller's
    // expression while the caller's temporaries are live (no recursion, so one block each).
    void relocate_temps() {
        Slot next = static_cast<Slot>(out_.slot_count + max_temps_);
        relocate({&out_.initial, &out_.ic, &out_.prologue, &out_.dynamic, &out_.terminal},
                 static_cast<Slot>(out_.slot_count));
        for (auto& f : out_.functions) {
            Slot used = 0;
            for (const auto& i : f.code.code) {
                for (Slot s : {i.a, i.b, i.c}) {
                    if (s & kTempFlag) used = std::max(used, (s & ~kTempFlag) + 1);
                }
            }
            for (Slot s : f.code.args) {
                if (s & kTempFlag) used = std::max(used, (s & ~kTempFlag) + 1);
            }
            relocate({&f.code}, next);
            next += used;
        }
        for (auto& st : out_.states) {
            if (st.deriv & kTempFlag)
                st.deriv = static_cast<Slot>(out_.slot_count) + (st.deriv & ~kTempFlag);
        }
        out_.slot_count = next;
    }

    void relocate(const std::vector<Program*>& programs, Slot base) {
        for (Program* p : programs) {
            auto fix = [&](Slot& s) {
                if (s & kTempFlag) s = base + (s & ~kTempFlag);
            };

            for (auto& i : p->code) {
                fix(i.a);
                switch (i.op) {
                case Op::Call:
                case Op::CallMem:
                case Op::CallMulti: break;    // b: argument list, c: function
                case Op::ImplicitLoop: break; // c: the loop
                case Op::CallDeck: break;     // b: argument list, c: function
                case Op::CallSub: break;      // b: argument list, c: function
                case Op::Write: break;        // b: argument list, c: format
                case Op::LoadIndexed:
                case Op::StoreIndexed: fix(i.b); break; // c: the array
                case Op::Jump: break;                   // b: an instruction
                case Op::JumpIfFalse:
                case Op::ArithIf:
                case Op::ComputedGoto: fix(i.a); break; // b: an instruction or jump table
                case Op::CallTable: fix(i.b); break;    // c: table site
                default: fix(i.b); fix(i.c);
                }
            }

            for (auto& s : p->args)
                fix(s);
        }
    }

    const sema::Model& m_;
    const sema::SortedModel& sorted_;
    diag::Sink& sink_;
    const diag::Limits& limits_;
    LoweredModel out_;
    std::map<std::uint64_t, Slot> constants_;
    Slot max_temps_ = 0;
    std::map<std::string, Slot>* scope_ = nullptr; // a FUNCTION's locals, or null
    std::map<std::string, ArraySlots> model_arrays_, scope_arrays_;
    std::vector<Frame> frames_;          // per subprogram
    std::vector<std::uint32_t> storage_; // per subprogram: MEMORY/HISTORY cells per call (or 0)
    std::vector<bool> memory_;           // per subprogram: declared MEMORY
    fortran::CommonLayout commons_;
    std::map<std::string, Slot> common_base_; // each COMMON block's first slot

    const std::map<std::string, bool>* scope_integer_ = nullptr;
    std::string scope_name_;
    const std::vector<fortran::Subprogram>* subprograms_ = nullptr;

  public:
    void set_subprograms(const std::vector<fortran::Subprogram>* s) { subprograms_ = s; }

  private:
    bool in_dynamic_ = false;
    const sema::Statement* current_ = nullptr;
};

stdlib::Value StatementLowerer::constant(double c) {
    return {l_.constant(c)};
}

void StatementLowerer::derivative(int i, stdlib::Value v) {
    // A temporary is reused by the next statement, so the derivative needs a slot of its own;
    // a named slot or a constant keeps its value until the method reads it after the pass.
    Slot s = v.slot;
    if (s & kTempFlag) {
        Slot d = l_.fresh("d/dt " + std::to_string(states_[static_cast<std::size_t>(i)]));
        retarget(s, d);
        s = d;
    }
    derivs_[static_cast<std::size_t>(i)] = s;
}

// Moves a computed value into `dest`: the last instruction is re-aimed when it produced the
// value into a temporary, otherwise a Mov is emitted.
void StatementLowerer::retarget(Slot value, Slot dest) {
    if (value == dest) return;
    if ((value & kTempFlag) && !p_.code.empty() && p_.code.back().a == value &&
        p_.code.back().op != Op::InitState && p_.code.back().op != Op::CallMulti &&
        p_.code.back().op != Op::ResetState) {

        p_.code.back().a = dest;
        return;
    }
    emit({Op::Mov, 0, dest, value, 0});
}

// Fortran typing of structure-statement expressions (decisions.md D8): model variables are
// REAL; a constant written without '.', E or D is INTEGER, and so is the result of an INTEGER
// function (INT, MOD, MIN1, ...). An operation on two INTEGERs is INTEGER: `/` truncates toward
// zero and `**` with a negative exponent gives 0, as the Fortran that CSMP generated did.
StatementLowerer::Typed StatementLowerer::typed_binary(char op, Typed x, Typed y) {
    const bool integer = x.integer && y.integer;
    Op code = Op::Add;
    switch (op) {
    case '+': code = Op::Add; break;
    case '-': code = Op::Sub; break;
    case '*': code = Op::Mul; break;
    case '/': code = integer ? Op::IDiv : Op::Div; break;
    case '^': code = integer ? Op::IPow : Op::Pow; break;
    // Relational and logical operators (procedural Fortran) give LOGICAL 1 or 0.
    case '<': return {binary(Op::Lt, x.slot, y.slot), false};
    case 'l': return {binary(Op::Le, x.slot, y.slot), false};
    case '=': return {binary(Op::Eq, x.slot, y.slot), false};
    case '#': return {binary(Op::Ne, x.slot, y.slot), false};
    case '>': return {binary(Op::Gt, x.slot, y.slot), false};
    case 'g': return {binary(Op::Ge, x.slot, y.slot), false};
    case '&': return {binary(Op::And, x.slot, y.slot), false};
    case '|': return {binary(Op::Or, x.slot, y.slot), false};
    default: break;
    }
    return {binary(code, x.slot, y.slot), integer};
}

StatementLowerer::Typed StatementLowerer::typed_expr(const ast::Expr& e) {
    // `**` chains are right-associative: A**B**C = A**(B**C).
    if (!e.rest.empty() && e.rest.front().op == '^') {
        Typed acc = typed_operand(e.rest.back().operand);
        for (std::size_t k = e.rest.size() - 1; k > 0; --k)
            acc = typed_binary('^', typed_operand(e.rest[k - 1].operand), acc);
        return typed_binary('^', typed_operand(e.first), acc);
    }
    Typed acc = typed_operand(e.first);
    if (e.sign && *e.sign == '-') acc = negate(acc);
    for (const auto& o : e.rest)
        acc = typed_binary(o.op, acc, typed_operand(o.operand));
    return acc;
}

StatementLowerer::Typed StatementLowerer::negate(Typed x) {
    Slot t = temp();
    emit({Op::Neg, 0, t, x.slot, 0});
    return {t, x.integer};
}

StatementLowerer::Typed StatementLowerer::typed_operand(const ast::Operand& op) {
    const auto& v = op.get();
    if (const auto* n = boost::get<ast::Number>(&v)) return {l_.constant(n->value), n->is_integer};
    if (const auto* n = boost::get<ast::Name>(&v)) {
        if (auto a = l_.array_of(n->id)) return {a->base, l_.is_integer(n->id)}; // CALL S(A)
        return {l_.named(n->id), l_.is_integer(n->id)};
    }
    if (const auto* c = boost::get<ast::x3::forward_ast<ast::Call>>(&v))
        return typed_call(c->get());
    if (const auto* s = boost::get<ast::x3::forward_ast<ast::Signed>>(&v)) {
        Typed x = typed_operand(s->get().operand);
        if (s->get().sign == '~') {
            Slot t = temp();
            emit({Op::Not, 0, t, x.slot, 0});
            return {t, false};
        }
        return s->get().sign == '+' ? x : negate(x);
    }
    return typed_expr(boost::get<ast::x3::forward_ast<ast::Expr>>(v).get());
}

std::vector<Slot> StatementLowerer::call_args(const ast::Call& c, const stdlib::Builtin& b) {
    std::vector<Slot> list;
    for (const auto& a : c.args)
        list.push_back(expr(a));
    if (b.implicit & stdlib::kTime) list.push_back(kTimeSlot);
    if (b.implicit & stdlib::kDelt) list.push_back(kDeltSlot);
    if (b.implicit & stdlib::kKeep) list.push_back(kKeepSlot);
    if (list.size() > static_cast<std::size_t>(kMaxCallArgs) - 1) {
        l_.too_many_args(c);
        list.resize(kMaxCallArgs - 1);
    }
    return list;
}

Slot StatementLowerer::call_slots(stdlib::PureFn fn, const std::vector<Slot>& list) {
    Slot t = temp();
    const auto first = append_args(list);
    emit({Op::Call, static_cast<std::uint8_t>(list.size()), t, first, l_.function(p_, fn)});
    return t;
}

StatementLowerer::Typed StatementLowerer::typed_call(const ast::Call& c) {
    if (auto a = l_.array_of(c.function.id)) { // A(K), A(I,J): an element
        const bool integer = l_.is_integer(c.function.id);
        std::vector<const ast::Expr*> subs;
        for (const auto& e : c.args)
            subs.push_back(&e);
        if (subs.size() != a->dimensions()) {
            l_.bad_subscript_count(c.function.id, *a, subs.size());
            return {l_.constant(0.0), integer};
        }
        if (auto el = l_.constant_element(c.function.id, subs)) return {*el, integer};
        const Slot index = element_index(c.function.id, subs);
        Slot t = temp();
        emit({Op::LoadIndexed, 0, t, index, l_.array_ref(p_, c.function.id, origin_)});
        return {t, integer};
    }
    if (auto f = l_.deck_function(c.function.id); f && l_.storage_of(*f) > 0) {
        // A MEMORY or HISTORY FUNCTION: storage of its own for this call.
        if (!l_.storage_call_allowed(*f)) return {l_.constant(0.0), false};
        const std::uint32_t n = l_.storage_of(*f);
        return {storage_call(c.args, *f, l_.fresh_block(n), n, true, false),
                l_.function_is_integer(*f)};
    }
    if (auto f = l_.deck_function(c.function.id)) {
        std::vector<Slot> list;
        std::vector<Instr> after;
        if (!deck_arguments(c.args, l_.deck_subprogram(*f), list, after))
            return {l_.constant(0.0), false};
        Slot t = temp();
        const auto first = append_args(list);
        emit({Op::CallDeck, static_cast<std::uint8_t>(list.size()), t, first, *f});
        for (const auto& i : after)
            emit(i);
        return {t, l_.function_is_integer(*f)};
    }
    const stdlib::Builtin* b = stdlib::find(c.function.id);
    // Dynamic and loop-breaking blocks never reach here: the model builder hoisted them into
    // statements of their own, and refused them (and unknown names) in procedural code.
    if (!b || (!b->fn && !b->table && !b->memory && !b->multi)) {
        l_.cannot_lower(c);
        return {l_.constant(0.0), false};
    }
    if (b->table) {
        Slot x = expr(c.args[1]);
        Slot t = temp();
        emit({Op::CallTable, 0, t, x, l_.table_site(p_, c, *b, origin_)});
        return {t, false};
    }
    if (b->memory) return {memory_call(c, *b, l_.cells(c, *b), false), false};
    if (b->multi) return {multi_call(c, *b), false};
    const std::vector<Slot> list = call_args(c, *b);
    if (b->next_switch) record_switch(*b, list, ~0u);
    return {call_slots(b->fn, list), b->integer_result};
}

// By reference (D8): a variable passes its own slot, an array its first slot, an element with a
// constant subscript its slot; an element with a computed subscript is loaded into a slot of
// its own and, when `f` may assign that argument, stored back after the call; any other
// expression passes its value, through a slot of its own when `f` may assign it (so a constant
// is never overwritten).
bool StatementLowerer::deck_arguments(const std::vector<ast::Expr>& args, const Function& f,
                                      std::vector<Slot>& list, std::vector<Instr>& after,
                                      std::size_t first) {
    for (std::size_t j = 0; j < args.size() && j + first < f.params.size(); ++j) {
        const std::size_t k = j + first; // the parameter
        const ast::Name* n = sema::as_single_name(args[j]);
        const bool writes = f.writes[k];
        if (f.sizes[k] > 1) {
            auto a = n ? l_.array_of(n->id) : std::nullopt;
            if (!a || a->size < f.sizes[k]) {
                l_.bad_array_argument(f, k);
                return false;
            }
            list.push_back(a->base);
            continue;
        }
        if (n && !l_.array_of(n->id)) {
            list.push_back(l_.named(n->id));
            continue;
        }
        const ast::Call* el = sema::as_single_call(args[j]);
        auto arr = el ? l_.array_of(el->function.id) : std::nullopt;
        if (arr && el->args.size() == arr->dimensions()) {
            std::vector<const ast::Expr*> subs;
            for (const auto& e : el->args)
                subs.push_back(&e);
            bool constant = true;
            for (const ast::Expr* e : subs) {
                const ast::Number* c = sema::as_single_number(*e);
                constant = constant && c && c->is_integer;
            }
            if (constant) { // its own slot (a constant outside its dimension is reported)
                list.push_back(*l_.constant_element(el->function.id, subs));
                continue;
            }
            if (writes) {
                const Slot index = l_.fresh_unnamed(), own = l_.fresh_unnamed();
                retarget(element_index(el->function.id, subs), index);
                const auto ref = l_.array_ref(p_, el->function.id, origin_);
                emit({Op::LoadIndexed, 0, own, index, ref});
                list.push_back(own);
                after.push_back({Op::StoreIndexed, 0, own, index, ref});
                continue;
            }
        }
        const Slot v = expr(args[j]);
        if (writes) {
            const Slot own = l_.fresh_unnamed();
            emit({Op::Mov, 0, own, v, 0});
            list.push_back(own);
        } else {
            list.push_back(v);
        }
    }
    return true;
}

void StatementLowerer::value_arguments(const std::vector<ast::Expr>& args, const Function& f,
                                       std::vector<Slot>& list, std::size_t first) {
    for (std::size_t j = 0; j < args.size() && j + first < f.params.size(); ++j) {
        const std::size_t k = j + first;
        const ast::Name* n = sema::as_single_name(args[j]);
        auto a = n ? l_.array_of(n->id) : std::nullopt;
        if (f.sizes[k] > 1 || a) { // a copy of the array
            const std::uint32_t size = a ? a->size : 1;
            if (!a || a->size < f.sizes[k]) {
                l_.bad_array_argument(f, k);
                list.push_back(l_.constant(0.0));
                continue;
            }
            const Slot copy = l_.fresh_block(size);
            for (std::uint32_t i = 0; i < size; ++i)
                emit({Op::Mov, 0, copy + i, a->base + i, 0});
            list.push_back(copy);
            continue;
        }
        const Slot own = l_.fresh_unnamed();
        emit({Op::Mov, 0, own, expr(args[j]), 0});
        list.push_back(own);
    }
}

Slot StatementLowerer::storage_call(const std::vector<ast::Expr>& args, std::uint32_t f, Slot cells,
                                    std::uint32_t n, bool commit, bool by_value) {
    const Function& fn = l_.deck_subprogram(f);
    if (args.size() + 1 != fn.params.size()) {
        l_.error_here(std::string(l_.storage_is_memory(f) ? "MEMORY " : "HISTORY ") +
                      (fn.subroutine ? "SUBROUTINE " : "FUNCTION ") + fn.name + " takes " +
                      std::to_string(fn.params.size() - 1) + " argument" +
                      (fn.params.size() == 2 ? "" : "s") + " besides its storage, " +
                      std::to_string(args.size()) + " given");
        return l_.constant(0.0);
    }
    // The call works on a copy: stage passes never change memory (D2).
    const Slot work = l_.fresh_block(n);
    for (std::uint32_t i = 0; i < n; ++i)
        emit({Op::Mov, 0, work + i, cells + i, 0});
    std::vector<Slot> list{work};
    std::vector<Instr> after;
    if (by_value)
        value_arguments(args, fn, list, 1);
    else if (!deck_arguments(args, fn, list, after, 1))
        return l_.constant(0.0);
    const auto first = append_args(list);
    Slot t = fn.subroutine ? l_.constant(0.0) : temp();
    emit({fn.subroutine ? Op::CallSub : Op::CallDeck, static_cast<std::uint8_t>(list.size()),
          fn.subroutine ? 0 : t, first, f});
    for (const auto& i : after)
        emit(i);
    if (commit) { // only a KEEP=1 pass keeps what the call stored
        const std::size_t skip = p_.code.size();
        emit({Op::JumpIfFalse, 0, kKeepSlot, 0, 0});
        for (std::uint32_t i = 0; i < n; ++i)
            emit({Op::Mov, 0, cells + i, work + i, 0});
        p_.code[skip].b = static_cast<Slot>(p_.code.size());
    }
    return t;
}

Slot StatementLowerer::element_index(const std::string& name,
                                     const std::vector<const ast::Expr*>& subs) {
    const auto a = *l_.array_of(name);
    if (a.rows == 0) return expr(*subs.at(0));
    // Each subscript checked against its dimension, then (i-1) + (j-1)*n1 + 1.
    const Slot i = expr(*subs.at(0)), j = expr(*subs.at(1));
    const Slot scratch = temp();
    emit({Op::LoadIndexed, 0, scratch, i, l_.dimension_ref(p_, name, 0, origin_)});
    emit({Op::LoadIndexed, 0, scratch, j, l_.dimension_ref(p_, name, 1, origin_)});
    const Slot ti = temp(), tj = temp();
    emit({Op::Trunc, 0, ti, i, 0});
    emit({Op::Trunc, 0, tj, j, 0});
    const Slot column = binary(Op::Sub, tj, l_.constant(1.0));
    const Slot offset = binary(Op::Mul, column, l_.constant(static_cast<double>(a.rows)));
    return binary(Op::Add, ti, offset);
}

// Keeps a switching source's explicit arguments in slots of their own (temporaries are reused
// by later statements) and tells the run where to find them.
void StatementLowerer::record_switch(const stdlib::Builtin& b, const std::vector<Slot>& list,
                                     Slot cells) {
    SwitchSite site{b.next_switch, b.max_step, {}, cells, &b, origin_};
    for (std::size_t k = 0; k < static_cast<std::size_t>(b.max_args) && k < list.size(); ++k) {
        Slot s = list[k];
        if (s & kTempFlag) {
            Slot kept = l_.fresh_unnamed();
            emit({Op::Mov, 0, kept, s, 0});
            s = kept;
        }
        site.args.push_back(s);
    }
    l_.add_switch(std::move(site));
}

Slot StatementLowerer::memory_call(const ast::Call& c, const stdlib::Builtin& b, Slot cells,
                                   bool prologue) {
    std::vector<Slot> list;
    if (prologue) {
        // Only the arguments known at the start of a pass; the input (last) is not needed.
        for (std::size_t k = 0; k + 1 < c.args.size(); ++k)
            list.push_back(expr(c.args[k]));
        list.push_back(l_.constant(0.0));
        if (b.implicit & stdlib::kTime) list.push_back(kTimeSlot);
        if (b.implicit & stdlib::kDelt) list.push_back(kDeltSlot);
        if (b.implicit & stdlib::kKeep) list.push_back(kKeepSlot);
    } else {
        list = call_args(c, b);
        if (b.next_switch || b.max_step) record_switch(b, list, cells);
    }
    const auto n = static_cast<std::uint8_t>(list.size());
    list.push_back(cells);
    Slot t = temp();
    const auto first = append_args(list);
    stdlib::MemoryFn fn = prologue ? b.memory->output : b.memory->fn;
    emit({Op::CallMem, n, t, first, l_.memory_function(p_, fn)});
    return t;
}

Slot StatementLowerer::multi_call(const ast::Call& c, const stdlib::Builtin& b) {
    std::vector<Slot> list = call_args(c, b);
    Slot first_out = temp();
    for (int k = 1; k < b.outputs; ++k)
        temp();
    const auto first = append_args(list);
    emit({Op::CallMulti, static_cast<std::uint8_t>(list.size()), first_out, first,
          l_.multi_function(p_, b.multi)});
    return first_out;
}

} // namespace

LoweredModel lower_model(const sema::Model& model, const sema::SortedModel& sorted,
                         const sema::Symbols& symbols, diag::Sink& sink,
                         const std::vector<fortran::Subprogram>* subprograms,
                         const diag::Limits& limits) {
    Lowerer l(model, sorted, symbols, sink, limits);
    l.set_subprograms(subprograms);
    LoweredModel m = l.run();
    specialise(m);
    return m;
}

} // namespace csmp::lower
