#include "native/codegen.hpp"

#include "native/prelude.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace csmp::native {

namespace {

using lower::Instr;
using lower::Op;
using lower::Program;
using lower::Slot;

// The C++ name of each inline block's function, by its instruction.
const char* block_function(Op op) {
    switch (op) {
#define CSMP_BLOCK_FN(name, function, arity)                                                       \
    case Op::name: return "csmp::stdlib::blocks::" #function;
        CSMP_INLINE_BLOCKS(CSMP_BLOCK_FN)
#undef CSMP_BLOCK_FN
    default: return nullptr;
    }
}

class ProgramWriter {
  public:
    ProgramWriter(const Program& p, std::string& out) : p_(p), out_(out) {}

    void write(const std::string& name) {
        collect_targets();
        out_ += fmt::format("extern \"C\" void {}(csmp::native::Context* cx) {{\n", name);
        out_ += "  double* const v = cx->v;\n"
                "  const csmp::stdlib::Pass pass{cx->first, cx->commit};\n"
                "  (void)pass;\n";
        const std::size_t size = p_.code.size();
        for (std::size_t pc = 0; pc < size; ++pc) {
            if (targets_.count(pc)) out_ += fmt::format("L{}:\n", pc);
            instruction(pc, p_.code[pc]);
        }
        out_ += fmt::format("L{}:\n  return;\n}}\n\n", size);
    }

  private:
    static std::string s(Slot k) { return fmt::format("v[{}]", k); }

    // Where a jump to `target` goes: a target past the end ends the pass, as in the VM.
    [[nodiscard]] std::size_t label(std::uint32_t target) const {
        return std::min<std::size_t>(target, p_.code.size());
    }

    void collect_targets() {
        auto add = [&](std::uint32_t t) { targets_.insert(label(t)); };
        for (const Instr& i : p_.code) {
            switch (i.op) {
            case Op::Jump:
            case Op::JumpIfFalse: add(i.b); break;
            case Op::ArithIf:
                for (std::uint32_t k = 0; k < 3; ++k)
                    add(p_.jumps[i.b + k]);
                break;
            case Op::ComputedGoto:
                for (std::uint32_t k = 0; k < i.n; ++k)
                    add(p_.jumps[i.b + k]);
                break;
            case Op::ImplicitLoop: add(p_.loops[i.c].start); break;
            default: break;
            }
        }
    }

    // A jump from `pc`: a backward one charges the instructions it repeats to the loop budget
    // (vm.cpp jump()).
    [[nodiscard]] std::string jump(std::size_t pc, std::uint32_t target) const {
        if (target <= pc) {
            return fmt::format("{{ if ((*cx->budget -= {}) < 0) {{ cx->out_of_budget(cx, {}); "
                               "return; }} goto L{}; }}",
                               pc - target + 1, pc, label(target));
        }
        return fmt::format("goto L{};", label(target));
    }

    // `const double a_[n] = {v[..], ...};` for a call's arguments.
    [[nodiscard]] std::string gather(const Instr& i) const {
        std::string list;
        for (std::uint32_t k = 0; k < i.n; ++k)
            list += (k ? ", " : "") + s(p_.args[i.b + k]);
        return fmt::format("const double a_[{}] = {{{}}};", std::max<unsigned>(i.n, 1), list);
    }

    void line(const std::string& text) { out_ += "  " + text + "\n"; }

    void binary(const Instr& i, const char* op) {
        line(fmt::format("{} = {} {} {};", s(i.a), s(i.b), op, s(i.c)));
    }
    void compare(const Instr& i, const char* op) {
        line(fmt::format("{} = {} {} {} ? 1.0 : 0.0;", s(i.a), s(i.b), op, s(i.c)));
    }
    // An instruction the VM runs for us; `loop_start`: it may jump back there (IMPL).
    void slow(std::size_t pc, const std::uint32_t* loop_start = nullptr) {
        if (loop_start) {
            line(fmt::format("{{ const long r_ = cx->slow(cx, {}); if (r_ < 0) return; if (r_ != "
                             "{}) goto L{}; }}",
                             pc, pc + 1, label(*loop_start)));
        } else {
            line(fmt::format("if (cx->slow(cx, {}) < 0) return;", pc));
        }
    }

    void instruction(std::size_t pc, const Instr& i) {
        switch (i.op) {
        case Op::Mov: line(fmt::format("{} = {};", s(i.a), s(i.b))); break;
        case Op::Add: binary(i, "+"); break;
        case Op::Sub: binary(i, "-"); break;
        case Op::Mul: binary(i, "*"); break;
        case Op::Div: binary(i, "/"); break;
        case Op::Pow: line(fmt::format("{} = std::pow({}, {});", s(i.a), s(i.b), s(i.c))); break;
        case Op::IDiv:
            line(fmt::format("{} = std::trunc({} / {});", s(i.a), s(i.b), s(i.c)));
            break;
        case Op::IPow:
            line(fmt::format("{} = csmp::stdlib::blocks::integer_power({}, {});", s(i.a), s(i.b),
                             s(i.c)));
            break;
        case Op::Lt: compare(i, "<"); break;
        case Op::Le: compare(i, "<="); break;
        case Op::Eq: compare(i, "=="); break;
        case Op::Ne: compare(i, "!="); break;
        case Op::Gt: compare(i, ">"); break;
        case Op::Ge: compare(i, ">="); break;
        case Op::And:
            line(fmt::format("{} = {} != 0.0 && {} != 0.0 ? 1.0 : 0.0;", s(i.a), s(i.b), s(i.c)));
            break;
        case Op::Or:
            line(fmt::format("{} = {} != 0.0 || {} != 0.0 ? 1.0 : 0.0;", s(i.a), s(i.b), s(i.c)));
            break;
        case Op::Not: line(fmt::format("{} = {} == 0.0 ? 1.0 : 0.0;", s(i.a), s(i.b))); break;
        case Op::Trunc: line(fmt::format("{} = std::trunc({});", s(i.a), s(i.b))); break;
        case Op::Neg: line(fmt::format("{} = -{};", s(i.a), s(i.b))); break;
        case Op::Jump: line(jump(pc, i.b)); break;
        case Op::JumpIfFalse: line(fmt::format("if ({} == 0.0) {}", s(i.a), jump(pc, i.b))); break;
        case Op::ArithIf:
            line(fmt::format("if ({0} < 0.0) {1} else if ({0} == 0.0) {2} else {3}", s(i.a),
                             jump(pc, p_.jumps[i.b]), jump(pc, p_.jumps[i.b + 1]),
                             jump(pc, p_.jumps[i.b + 2])));
            break;
        case Op::ComputedGoto: {
            std::string cases;
            for (std::uint32_t k = 0; k < i.n; ++k)
                cases += fmt::format(" case {}: {}", k + 1, jump(pc, p_.jumps[i.b + k]));
            line(fmt::format("{{ const double k_ = std::trunc({}); if (k_ >= 1 && k_ <= {}) "
                             "switch (static_cast<int>(k_)) {{{} default: break; }} }}",
                             s(i.a), static_cast<unsigned>(i.n), cases));
            break;
        }
        case Op::Call:
            line(fmt::format("{{ {} {} = cx->fns[{}](a_, {}); }}", gather(i), s(i.a), i.c,
                             static_cast<unsigned>(i.n)));
            break;
        case Op::CallMem:
            line(fmt::format("{{ {} {} = cx->memfns[{}](a_, {}, v + {}, pass); }}", gather(i),
                             s(i.a), i.c, static_cast<unsigned>(i.n), p_.args[i.b + i.n]));
            break;
        case Op::CallMulti:
            line(fmt::format("{{ {} cx->multifns[{}](a_, {}, v + {}); }}", gather(i), i.c,
                             static_cast<unsigned>(i.n), i.a));
            break;
        case Op::Zhold:
            line(fmt::format("{{ {} {} = csmp::stdlib::blocks::zhold(a_, 2, v + {}, pass); }}",
                             gather(i), s(i.a), p_.args[i.b + 2]));
            break;
        case Op::InitState: line(fmt::format("if (cx->first) {} = {};", s(i.a), s(i.b))); break;
        case Op::ResetState:
            line(fmt::format("if (cx->commit && {} > 0.0) {} = {};", s(i.b), s(i.a), s(i.c)));
            break;
        case Op::ImplicitLoop: slow(pc, &p_.loops[i.c].start); break;
        case Op::CallDeck:
        case Op::CallSub:
        case Op::LoadIndexed:
        case Op::StoreIndexed:
        case Op::Debug:
        case Op::Write:
        case Op::CallTable: slow(pc); break;
        default:
            if (const char* fn = block_function(i.op)) {
                line(fmt::format("{{ {} {} = {}(a_, {}); }}", gather(i), s(i.a), fn,
                                 static_cast<unsigned>(i.n)));
            } else {
                slow(pc); // an instruction this writer does not know: the VM's own
            }
        }
    }

    const Program& p_;
    std::string& out_;
    std::set<std::size_t> targets_;
};

} // namespace

std::string entry_name(std::size_t k) {
    return fmt::format("csmp_program_{}", k);
}

const char* stamp_symbol() {
    return "csmp_library_stamp";
}

std::string stamp_definition(const std::string& stamp) {
    // The stamp is csmp's own text (letters, digits, spaces): no escaping is needed.
    return fmt::format("extern \"C\" const char {}[] = \"{}\";\n", stamp_symbol(), stamp);
}

GeneratedSource generate_source(lower::LoweredModel& m) {
    GeneratedSource g;
    std::vector<Program*> all{&m.initial, &m.ic, &m.dynamic, &m.terminal, &m.prologue};
    for (auto& f : m.functions)
        all.push_back(&f.code);
    g.text = "// Generated by csmp's compile mode from a lowered deck: one function per program.\n";
    g.text += prelude_text();
    g.text += "\n#include <cmath>\n\n";
    for (Program* p : all) {
        if (p->code.empty()) continue;
        ProgramWriter(*p, g.text).write(entry_name(g.programs.size()));
        g.programs.push_back(p);
        g.instructions += p->code.size();
    }
    return g;
}

} // namespace csmp::native
