// One fixed-step deck three ways, as ratios in one alternating run (bench/run runs it on the
// F/A-18 listing for 60 s and on Van der Pol):
//
//   straight-line  the deck's DYNAMIC program compiled to C++ (compile mode's own code
//                  generator: one C++ statement per instruction), driven by the shortest loop
//                  that does the same work: the method's Runge-Kutta stages, the KEEP=1 pass
//                  after each step, the PRINT variables copied out at each print time. No
//                  simulator, no writers, no checks. Its values are compared with the
//                  simulator's, bit for bit, so it is known to do the same arithmetic.
//   compiled       Model::run of the deck translated with compile mode
//   interpreted    Model::run of the deck as bytecode
//
// Both Model::run timings record every PRINT variable at every print time as columns (what a
// sweep or the Python module asks for) and format no listing. Also reports compile mode's
// cold (empty cache) and cached compile times.
//
// Usage: csmp_run_bench DECK [--set NAME=VALUE ...] [--reps N]
#include "api/csmp.hpp"
#include "pipeline/pipeline.hpp"
#include "run/methods.hpp"
#include "run/output_clock.hpp"
#include "run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The straight-line run: the state at TIME 0 (after INITIAL, the initial conditions and the
// first passes, taken from the simulator), then every step by hand.
class StraightLine {
  public:
    StraightLine(const csmp::pipeline::Translation& t, const csmp::run::RunConfig& rc)
        : m_(t.lowered), rc_(rc), tab_(*rc.method->tableau), clock_(rc.timing) {
        // The slot array at the TIME 0 accepted pass, as the simulator made it.
        csmp::run::Simulator sim(m_);
        sim.set_pass_observer([this](const csmp::run::PassInfo& info, const double* v) {
            if (info.kind != csmp::run::PassKind::Accepted) return true;
            start_.assign(v, v + m_.slot_count);
            return false;
        });
        sim.run(rc, {});
        for (const auto& name : rc.print)
            print_.push_back(m_.slot(name));
        const std::size_t n = m_.states.size();
        y0_.resize(n);
        k_.assign(tab_.c.size(), std::vector<double>(n));
    }

    // One run; the PRINT values at every print time (TIME 0 first) into `rows`.
    void run(std::vector<double>& rows) {
        std::vector<double> v = start_;
        csmp::run::Machine machine{v.data(), nullptr, &m_.functions, false, false};
        rows.clear();
        record(v, rows);
        const auto& t = rc_.timing;
        const csmp::run::Simulator::FixedGrid grid(t, clock_); // the simulator's own times
        const std::size_t n = y0_.size();
        for (long step = 1; step <= grid.steps; ++step) {
            const double t0 = v[csmp::lower::kTimeSlot], h = t.delt;
            for (std::size_t i = 0; i < n; ++i) {
                y0_[i] = v[m_.states[i].state];
                k_[0][i] = v[m_.states[i].deriv];
            }
            for (std::size_t s = 1; s < tab_.c.size(); ++s) {
                for (std::size_t i = 0; i < n; ++i) {
                    double acc = 0;
                    for (std::size_t j = 0; j < s; ++j)
                        acc += tab_.a[s][j] * k_[j][i];
                    v[m_.states[i].state] = y0_[i] + h * acc;
                }
                pass(v, machine, t0 + tab_.c[s] * h, false);
                for (std::size_t i = 0; i < n; ++i)
                    k_[s][i] = v[m_.states[i].deriv];
            }
            for (std::size_t i = 0; i < n; ++i) {
                double acc = 0;
                for (std::size_t s = 0; s < tab_.b.size(); ++s)
                    acc += tab_.b[s] * k_[s][i];
                v[m_.states[i].state] = y0_[i] + h * acc;
            }
            pass(v, machine, grid.time(step), true);
            if (const auto row = grid.row(step); row.printed || row.output) record(v, rows);
        }
    }

  private:
    void pass(std::vector<double>& v, csmp::run::Machine& machine, double time, bool keep) {
        v[csmp::lower::kTimeSlot] = time;
        v[csmp::lower::kKeepSlot] = keep ? 1.0 : 0.0;
        machine.budget = 1'000'000'000;
        csmp::run::execute(m_.prologue, machine);
        csmp::run::execute(m_.dynamic, machine);
    }
    void record(const std::vector<double>& v, std::vector<double>& rows) const {
        for (auto s : print_)
            rows.push_back(v[s]);
    }

    const csmp::lower::LoweredModel& m_;
    const csmp::run::RunConfig& rc_;
    const csmp::run::Tableau& tab_;
    csmp::run::OutputClock clock_;
    std::vector<double> start_, y0_;
    std::vector<std::vector<double>> k_;
    std::vector<csmp::lower::Slot> print_;
};

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fputs("usage: csmp_run_bench DECK [--set NAME=VALUE ...] [--reps N]\n", stderr);
        return 64;
    }
    csmp::TranslateOptions opt;
    int reps = 21;
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string flag = argv[i], value = argv[i + 1];
        if (flag == "--set" && value.find('=') != std::string::npos) {
            opt.set[value.substr(0, value.find('='))] =
                std::stod(value.substr(value.find('=') + 1));
        } else if (flag == "--reps") {
            reps = std::max(1, std::stoi(value));
        } else {
            std::fprintf(stderr, "csmp_run_bench: unknown option %s\n", flag.c_str());
            return 64;
        }
    }

    // Compile mode's own cost: into an empty cache, then from it.
    const auto cache =
        std::filesystem::temp_directory_path() / ("csmp_run_bench_" + std::to_string(::getpid()));
    opt.compile_cache = cache.string();
    opt.compile = true;
    const auto cold = csmp::Model::load(argv[1], opt);
    const auto compiled = csmp::Model::load(argv[1], opt);
    opt.compile = false;
    const auto interpreted = csmp::Model::load(argv[1], opt);
    if (!interpreted.ok() || !compiled.compiled().compiled) {
        std::fputs(interpreted.messages_text().c_str(), stderr);
        std::fputs(compiled.messages_text().c_str(), stderr);
        std::fputs("csmp_run_bench: the deck did not translate and compile\n", stderr);
        return 65;
    }
    const auto& t = compiled.translation();
    const auto& rc = t.runs.front();
    if (!rc.method->tableau || rc.method->kind != csmp::run::StepKind::Fixed ||
        rc.method->scheme != csmp::run::Scheme::RungeKutta || !rc.finish.empty() ||
        !t.lowered.table_ids.empty()) {
        std::fputs("csmp_run_bench: needs a fixed-step Runge-Kutta deck without FINISH or "
                   "FUNCTION tables\n",
                   stderr);
        return 65;
    }

    csmp::RunOptions ro;
    ro.listing_text = false;
    ro.csv_text = false;
    StraightLine line(t, rc);

    // The straight-line values against the simulator's, bit for bit.
    std::vector<double> rows;
    line.run(rows);
    const auto check = compiled.run(ro);
    const auto& run = check.runs.front();
    bool same = run.time.size() * rc.print.size() == rows.size();
    for (std::size_t r = 0; same && r < run.time.size(); ++r) {
        for (std::size_t c = 0; c < rc.print.size(); ++c)
            same = same && run.columns[c][r] == rows[r * rc.print.size() + c];
    }

    ro.columns = true;
    std::vector<double> ts, tc, ti;
    for (int r = 0; r < reps; ++r) { // alternating, so drift and noise hit all three alike
        auto t0 = Clock::now();
        line.run(rows);
        ts.push_back(ms_since(t0));
        t0 = Clock::now();
        const auto a = compiled.run(ro);
        tc.push_back(ms_since(t0));
        t0 = Clock::now();
        const auto b = interpreted.run(ro);
        ti.push_back(ms_since(t0));
        if (a.status != csmp::RunStatus::Ok || b.status != csmp::RunStatus::Ok) return 70;
    }
    const double s = median(ts), c = median(tc), i = median(ti);
    std::printf("deck %s: %ld steps, %ld passes, %zu instructions in DYNAMIC\n", argv[1], run.steps,
                run.passes, t.lowered.dynamic.code.size());
    std::printf("compile mode: %.0f ms into an empty cache, %.1f ms from the cache\n",
                cold.compiled().milliseconds, compiled.compiled().milliseconds);
    std::printf("straight-line values equal the simulator's at every print time: %s\n",
                same ? "yes" : "NO");
    std::printf("%-14s %10s %8s   (median of %d, alternating)\n", "", "ms", "ratio", reps);
    std::printf("%-14s %10.2f %7.2fx\n", "straight-line", s, 1.0);
    std::printf("%-14s %10.2f %7.2fx\n", "compiled", c, c / s);
    std::printf("%-14s %10.2f %7.2fx\n", "interpreted", i, i / s);
    std::filesystem::remove_all(cache);
    return same ? 0 : 1;
}
