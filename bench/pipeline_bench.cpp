// Times each stage of the pipeline on a generated deck (run on demand: `bench/run`).
//
// The deck has N structure statements in shuffled order (so the sort has work): one in ten is
// an integrator, the rest mix gains, sums, LIMIT and SIN over earlier variables. It runs
// RKSFX for 100 steps (400 passes). Usage: csmp_bench [N] [--native]   (default 100000)
//
// --native also writes the lowered DYNAMIC program as straight-line C++ (one statement per
// instruction, the same slot array, the functions called directly), compiles it with g++ -O2
// and times the same number of passes: the interpreter's overhead against native code.
#include "cards/card_reader.hpp"
#include "lower/lowering.hpp"
#include "parse/card_parser.hpp"
#include "run/config.hpp"
#include "run/simulation.hpp"
#include "sema/builder.hpp"
#include "sema/checks.hpp"

#include "run/vm.hpp"
#include "stdlib/registry.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

std::string generate(int n) {
    std::vector<std::string> lines;
    std::mt19937 rng(12345);
    for (int i = 0; i < n; ++i) {
        auto v = [](int k) { return "V" + std::to_string(k); };
        std::string s;
        if (i == 0) {
            s = v(0) + " = SIN(TIME)";
        } else if (i % 10 == 0) {
            s = v(i) + " = INTGRL(0.0, " + v(i - 1) + " - 0.1*" + v(i) + ")";
        } else if (i % 10 == 3) {
            s = v(i) + " = LIMIT(-10.0, 10.0, 0.5*" + v(i - 1) + " + 0.25*" + v(i / 2) + ")";
        } else if (i % 10 == 7) {
            s = v(i) + " = SIN(" + v(i - 1) + ") + 0.001*" + v(i / 3);
        } else {
            s = v(i) + " = 0.9*" + v(i - 1) + " + 0.05*" + v(i / 2) + " - 0.01";
        }
        lines.push_back("      " + s);
    }
    std::shuffle(lines.begin(), lines.end(), rng);
    std::string deck = "* GENERATED BENCHMARK DECK\n";
    for (auto& l : lines)
        deck += l + "\n";
    deck += "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.01\nMETHOD RKSFX\nPRINT V" +
            std::to_string(n - 1) + "\nEND\nSTOP\nENDJOB\n";
    return deck;
}

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

class Discard final : public csmp::output::Writer {
  public:
    void begin_run(const csmp::output::RunHeader&) override {}
    void row(double, const std::vector<double>& v, csmp::output::RowKind) override {
        last = v.empty() ? 0 : v[0];
    }
    void end_run(const csmp::output::RunEnd&) override {}
    double last = 0;
};

} // namespace

// The DYNAMIC program as C++ source, instruction by instruction.
std::string native_source(const csmp::lower::LoweredModel& m, long passes) {
    using csmp::lower::Op;
    const auto& p = m.dynamic;
    std::string body;
    auto slot = [](csmp::lower::Slot s) { return "v[" + std::to_string(s) + "]"; };
    for (const auto& i : p.code) {
        const std::string a = slot(i.a), b = slot(i.b), c = slot(i.c);
        switch (i.op) {
        case Op::Mov: body += a + "=" + b + ";\n"; break;
        case Op::Add: body += a + "=" + b + "+" + c + ";\n"; break;
        case Op::Sub: body += a + "=" + b + "-" + c + ";\n"; break;
        case Op::Mul: body += a + "=" + b + "*" + c + ";\n"; break;
        case Op::Div: body += a + "=" + b + "/" + c + ";\n"; break;
        case Op::Pow: body += a + "=std::pow(" + b + "," + c + ");\n"; break;
        case Op::IDiv: body += a + "=std::trunc(" + b + "/" + c + ");\n"; break;
        case Op::IPow: body += a + "=std::pow(" + b + "," + c + ");\n"; break;
        case Op::Neg: body += a + "=-" + b + ";\n"; break;
        case Op::InitState: break;
        case Op::Call: {
            std::string name;
            for (const auto& f : csmp::stdlib::all()) {
                if (f.fn == p.fns[i.c]) name = std::string(f.name);
            }
            std::string args;
            for (int k = 0; k < i.n; ++k)
                args += (k ? "," : "") + slot(p.args[i.b + static_cast<std::size_t>(k)]);
            if (name == "SIN")
                body += a + "=std::sin(" + args + ");\n";
            else if (name == "LIMIT")
                body += a + "=lim(" + args + ");\n";
            else
                return ""; // the generated deck uses only these two
            break;
        }
        default: return ""; // not in the generated deck
        }
    }
    return "#include <chrono>\n#include <cmath>\n#include <cstdio>\n#include <vector>\n"
           "static inline double lim(double lo,double hi,double x){return x<=lo?lo:(x>=hi?hi:x);}\n"
           "__attribute__((noinline)) void pass(double* v){\n" +
           body +
           "}\n"
           "int main(){std::vector<double> v(" +
           std::to_string(m.slot_count) +
           ",0.5);\n"
           "auto t0=std::chrono::steady_clock::now();\n"
           "for(long k=0;k<" +
           std::to_string(passes) +
           ";++k){v[0]=k*1e-3;pass(v.data());}\n"
           "auto t1=std::chrono::steady_clock::now();\n"
           "std::printf(\"%.3f "
           "%g\\n\",std::chrono::duration<double,std::milli>(t1-t0).count(),v[v.size()/2]);}\n";
}

void compare_with_native(const csmp::lower::LoweredModel& m, int n) {
    const long passes = 402;
    std::string src = native_source(m, passes);
    if (src.empty()) {
        std::puts("native comparison: the program calls a function the generator does not know");
        return;
    }
    {
        std::FILE* f = std::fopen("/tmp/csmp_native.cpp", "w");
        if (!f) return;
        std::fputs(src.c_str(), f);
        std::fclose(f);
    }
    if (std::system("g++ -O2 -o /tmp/csmp_native /tmp/csmp_native.cpp") != 0) {
        std::puts("native comparison: g++ failed");
        return;
    }
    std::vector<double> v = m.initial_values;
    std::vector<csmp::run::RuntimeTable> tables;
    csmp::run::Machine machine{v.data(), &tables, &m.functions, false, false};
    auto t0 = Clock::now();
    for (long k = 0; k < passes; ++k) {
        v[0] = static_cast<double>(k) * 1e-3;
        csmp::run::execute(m.dynamic, machine);
    }

    auto t1 = Clock::now();
    std::FILE* p = popen("/tmp/csmp_native", "r");
    double native_ms = 0, dummy = 0;
    if (!p || std::fscanf(p, "%lf %lf", &native_ms, &dummy) != 2) return;
    pclose(p);
    const double vm_ms = ms(t0, t1);
    std::printf("VM, %ld passes         %8.1f ms  (%.1f ns per statement)\n", passes, vm_ms,
                vm_ms * 1e6 / (passes * n));
    std::printf("native C++, same       %8.1f ms  (%.1f ns per statement)  VM/native = %.1fx\n",
                native_ms, native_ms * 1e6 / (passes * n), vm_ms / native_ms);
}

int main(int argc, char** argv) {
    const int n = argc > 1 && argv[1][0] != '-' ? std::stoi(argv[1]) : 100000;
    bool native = false;
    for (int i = 1; i < argc; ++i)
        native = native || std::string(argv[i]) == "--native";
    const std::string deck = generate(n);
    csmp::diag::Sink sink("bench.csmp");

    auto t0 = Clock::now();
    auto cards = csmp::cards::read_cards(deck, "bench.csmp", sink);
    auto t1 = Clock::now();
    auto parsed = csmp::parse::parse_cards(cards, sink);
    auto t2 = Clock::now();
    auto model = csmp::sema::build_model(cards, parsed, csmp::diag::Limits{},
                                         csmp::sema::DeckSubprograms{}, sink);
    csmp::sema::Symbols symbols;
    auto t3 = Clock::now();
    auto sorted = csmp::sema::check_model(model, symbols, sink);
    auto t4 = Clock::now();
    auto lowered = csmp::lower::lower_model(model, sorted, symbols, sink);
    auto runs = csmp::run::plan_runs(model, sink);
    auto t5 = Clock::now();
    if (sink.has_errors() || runs.empty()) {
        std::fputs(csmp::diag::format_all(sink).c_str(), stderr);
        return 1;
    }
    Discard out;
    csmp::run::Simulator sim(lowered);
    auto t6 = Clock::now();
    auto outcome = sim.run(runs.front(), {&out});
    auto t7 = Clock::now();

    const double statement_evals = static_cast<double>(outcome.stats.passes) * n;
    std::printf("statements            %d (%zu instructions per pass)\n", n,
                lowered.dynamic.code.size());
    std::printf("read cards            %8.1f ms\n", ms(t0, t1));
    std::printf("parse (X3)            %8.1f ms\n", ms(t1, t2));
    std::printf("build model           %8.1f ms\n", ms(t2, t3));
    std::printf("checks + sort         %8.1f ms\n", ms(t3, t4));
    std::printf("lower + plan          %8.1f ms\n", ms(t4, t5));
    std::printf("run                   %8.1f ms  (%ld passes, %.1f ns per statement)\n", ms(t6, t7),
                outcome.stats.passes, ms(t6, t7) * 1e6 / statement_evals);
    std::printf("total                 %8.1f ms   (last value %.6g)\n", ms(t0, t7), out.last);
    // The front end per statement: read, parse, build, check, sort, lower and plan.
    struct rusage ru {};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("front end             %8.2f us per statement, peak memory %.0f bytes per "
                "statement\n",
                ms(t0, t5) * 1000.0 / n, static_cast<double>(ru.ru_maxrss) * 1024.0 / n);
    if (native) compare_with_native(lowered, n);

    return 0;
}
