// libFuzzer target: any bytes as a deck, through the whole translation and a bounded run of
// every run it plans, with every writer the CLI has (print table, printer plots, CSV, MAT).
// Built by tools/fuzz with clang, ASan and UBSan; a crash, a sanitizer report, a leak or a
// time-out (a hang) is a finding. The budgets are small so one input costs milliseconds: a
// deck that needs more is refused with a diagnostic, which is itself the path under test.
#include "api/bundled_modules.hpp"
#include "io/files.hpp"
#include "output/csv_writer.hpp"
#include "output/mat_writer.hpp"
#include "output/print_table.hpp"
#include "output/printer_plot.hpp"
#include "pipeline/pipeline.hpp"
#include "run/simulation.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <unistd.h>

namespace {

// A run longer than this is cancelled (the cancel path under test too); translation is bounded
// by the budgets below.
constexpr auto kRunTime = std::chrono::milliseconds(100);

std::atomic<bool> g_cancel{false};
std::atomic<std::int64_t> g_deadline{0}; // steady_clock ticks; 0 = none

std::int64_t now() {
    return std::chrono::steady_clock::now().time_since_epoch().count();
}

// Sets the cancel flag when the current input's run passes its deadline.
void watchdog() {
    for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const auto d = g_deadline.load();
        if (d != 0 && now() > d) g_cancel.store(true);
    }
}

std::string& scratch_dir() {
    static std::string dir = [] {
        char t[] = "/tmp/csmp_fuzz_XXXXXX";
        const char* d = ::mkdtemp(t);
        return std::string(d ? d : "/tmp");
    }();
    return dir;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // WRITE, DEBUG and the listing go to stdout: into /dev/null, at full speed.
    if (!std::freopen("/dev/null", "w", stdout)) return 0;
    std::thread(watchdog).detach();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string deck(reinterpret_cast<const char*>(data), size);
    csmp::pipeline::Options options;
    // Every INCLUDE reads the deck itself (cycles, depth and repeated splices are under test).
    options.read = [&deck](const std::string& path,
                           std::string& why) -> std::optional<std::string> {
        if (path.find("missing") != std::string::npos) {
            why = "No such file or directory";
            return std::nullopt;
        }
        return deck;
    };
    options.native = csmp::api::bundled_module;
    options.set = {};
    // Budgets a fifth to a tenth of what they were (24 inputs a second): a deck's cost grows with
    // its cards, slots, steps (output rows: each written by four writers) and loop instructions, so
    // these bound one input to a few milliseconds; the limits' own refusals are paths under test as
    // much as the runs.
    options.limits.macro_statements = 2'000;
    options.limits.included_cards = 2'000;
    options.limits.array_elements = 500;
    options.limits.total_array_elements = 2'000;
    options.limits.slots = 100'000;
    options.limits.steps = 1'000;
    options.limits.loop_instructions = 200'000;
    options.limits.diagnostics = 10;
    auto t = csmp::pipeline::translate(deck, "fuzz.csmp", options);
    std::string listing = csmp::diag::format_all(t->sink); // formatting is under test too
    if (!t->ok) return 0;
    (void)csmp::pipeline::output_variable_sequence(*t);

    csmp::output::PrinterPlots plots(stdout);
    csmp::output::PrintTable table(stdout);
    std::vector<std::vector<std::string>> lists;
    for (const auto& rc : t->runs)
        lists.push_back(rc.print);
    auto csv_file = std::make_unique<csmp::io::AtomicFile>(scratch_dir() + "/out.csv");
    if (!csv_file->open()) return 0;
    csmp::output::CsvWriter csv(std::move(csv_file), csmp::output::CsvWriter::union_of(lists));
    csmp::output::MatWriter mat(scratch_dir() + "/out.mat");
    if (!mat.open()) return 0;
    std::vector<csmp::output::Writer*> writers{&plots, &table, &csv, &mat};

    csmp::run::Simulator sim(t->lowered);
    sim.on_warning([&](const csmp::diag::Diagnostic& d) { listing += d.message; });
    sim.set_cancel(&g_cancel);
    sim.set_loop_budget(options.limits.loop_instructions);
    g_cancel.store(false);
    g_deadline.store(
        now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(kRunTime).count());
    for (const auto& rc : t->runs) {
        auto outcome = sim.run(rc, writers);
        if (outcome.failure || outcome.interrupted || outcome.output_error) break;
    }
    g_deadline.store(0);
    for (auto* w : writers)
        w->close();
    return 0;
}
