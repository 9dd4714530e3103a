#include "cli/sweep_command.hpp"

#include "io/files.hpp"
#include "sweep/files.hpp"
#include "sweep/merge.hpp"
#include "sweep/mpi.hpp"
#include "sweep/runner.hpp"
#include "sweep/tables.hpp"
#include "sweep/wire.hpp"

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace csmp::cli {

namespace {

// The cases' outcomes, in case order: into the files, the table and the failure messages.
class Report {
  public:
    Report(const sweep::Plan& plan, sweep::Layout layout, std::vector<std::string> shown,
           bool table, sweep::FileNames names)
        : plan_(plan), layout_(std::move(layout)), shown_(std::move(shown)), table_(table),
          files_(layout_, std::move(names)) {}

    bool open(std::string& why) {
        if (!files_.open(why)) return false;
        if (table_) std::fputs(sweep::table_header(layout_, shown_).c_str(), stdout);
        return true;
    }

    // On the worker thread that ran the case: its rows for the files and the table, as text.
    // `numbers`: keep the case's values too (the MAT file needs them; the text is enough for
    // anything else an MPI rank sends to rank 0).
    void render(sweep::CaseOutcome& c, bool numbers) const {
        const auto rows = sweep::summarise(layout_, c);
        c.rendered = files_.render(c, rows);
        if (table_) {
            for (const auto& r : rows)
                c.rendered.table += sweep::table_line(layout_, shown_, r);
        }
        c.csv.clear(); // rendered
        if (!numbers) c.runs.clear();
    }

    void take(sweep::CaseOutcome&& c) {
        files_.take(c);
        if (table_) std::fputs(c.rendered.table.c_str(), stdout);
        if (c.status == sweep::CaseStatus::Failed) {
            ++failed_;
            std::fprintf(stderr, "csmp: case %zu (%s) failed: %s\n", c.index + 1,
                         sweep::describe(plan_, c.values).c_str(), c.failure.c_str());
        } else if (c.status == sweep::CaseStatus::Cancelled) {
            ++cancelled_;
        } else {
            ++ok_;
        }
        progress();
    }

    void set_total(std::size_t n) {
        total_ = n;
        tty_ = isatty(fileno(stderr)) != 0;
    }

    bool close(std::string& why) {
        if (tty_ && shown_progress_) std::fputs("\r\033[K", stderr);
        return files_.close(why);
    }

    std::size_t ok_ = 0, failed_ = 0, cancelled_ = 0;

  private:
    void progress() {
        if (!tty_) return;
        const auto now = std::chrono::steady_clock::now();
        if (shown_progress_ && now - last_ < std::chrono::milliseconds(100)) return;
        last_ = now;
        shown_progress_ = true;
        std::fprintf(stderr, "\rcsmp: sweep: %zu of %zu cases done", ok_ + failed_ + cancelled_,
                     total_);
        std::fflush(stderr);
    }

    const sweep::Plan& plan_;
    sweep::Layout layout_;
    std::vector<std::string> shown_;
    bool table_;
    sweep::Files files_;
    std::size_t total_ = 0;
    bool tty_ = false, shown_progress_ = false;
    std::chrono::steady_clock::time_point last_;
};

} // namespace

int sweep_command(const SweepArgs& args, Loading how, ResultPaths paths) {
    sweep::Spec spec;
    for (const auto& text : args.axes) {
        sweep::Axis a;
        if (auto why = sweep::parse_axis(text, a); !why.empty()) {
            std::fprintf(stderr, "csmp: error: --set %s\n", why.c_str());
            return kUsage;
        }
        spec.axes.push_back(std::move(a));
    }
    spec.samples = args.samples;
    spec.seed = args.seed;
    sweep::Plan plan;
    if (auto why = sweep::make_plan(spec, plan, args.max_cases); !why.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        return kUsage;
    }
    std::size_t first = 0, last = plan.cases.size();
    sweep::FileNames names{args.csv, args.summary, args.mat, {}};
    if (!args.shard.empty()) {
        std::size_t k = 0, n = 0;
        if (auto why = sweep::parse_shard(args.shard, k, n); !why.empty()) {
            std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
            return kUsage;
        }
        std::tie(first, last) = sweep::shard_range(plan.cases.size(), k, n);
        // What csmp merge checks the shard's files against (FILE.shard).
        names.shard =
            sweep::ShardRecord{k, n, plan.cases.size(), sweep::plan_hash(plan), first, last, 0, 0};
    }

    // Under mpirun: this rank's slice of the cases (of the shard's, with --shard).
    std::string why;
    auto mpi = sweep::Mpi::attach(why);
    if (!why.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        return kUsage;
    }
    const bool root = !mpi || mpi->rank() == 0;
    const std::size_t total = last - first; // the cases of this sweep (or shard), every rank's
    if (mpi) {
        const auto [a, b] =
            sweep::shard_range(last - first, static_cast<std::size_t>(mpi->rank()) + 1,
                               static_cast<std::size_t>(mpi->size()));
        last = first + b;
        first += a;
    }
    auto finish = [&](int code) { return mpi ? mpi->max(code) : code; };

    how.quiet = !root;
    int code = kOk;
    auto model = load(args.deck, how, code);
    if (!model) return finish(code);
    paths.add_translated(*model); // its INCLUDEd files
    if (int refused = refuse_clashes(paths, !root); refused != kOk) return finish(refused);
    {
        const auto errors = sweep::refusal(*model, plan);
        if (!errors.empty()) {
            if (root) {
                for (const auto& m : errors)
                    std::fputs(m.formatted.c_str(), stderr);
                std::fputs("csmp: no case of the sweep can run (the errors of case 1 above); "
                           "nothing was run\n",
                           stderr);
            }
            return finish(kModelError);
        }
    }

    auto layout = sweep::Layout::of(*model, plan);
    std::vector<std::string> shown = args.show;
    if (shown.empty()) {
        for (std::size_t i = 0; i < layout.variables.size() && i < 3; ++i)
            shown.push_back(layout.variables[i]);
    }
    Report report(plan, layout, shown, !args.quiet, std::move(names));
    if (root && !report.open(why)) {
        std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
        if (mpi) mpi->abort(kIoError);
        return kIoError;
    }
    report.set_total(total);

    sweep::RunnerOptions ro;
    ro.jobs = args.jobs_given ? args.jobs : (mpi ? 1u : 0u);
    ro.first = first;
    ro.last = last;
    ro.cancel = &g_stop;
    ro.loop_budget = how.limits.loop_instructions;
    ro.locate_finish = args.locate_finish;
    ro.csv = !args.csv.empty();
    std::string outgoing; // a rank's outcomes, for rank 0
    // Rank 0 writes the table for every rank, so the ranks render it too; they send the
    // case's numbers only when rank 0 writes a MAT file.
    const bool keep_numbers = root || !args.mat.empty();
    ro.prepare = [&](sweep::CaseOutcome& c) { report.render(c, keep_numbers); };
    if (root)
        ro.deliver = [&](sweep::CaseOutcome&& c) { report.take(std::move(c)); };
    else
        ro.deliver = [&](sweep::CaseOutcome&& c) { sweep::append(outgoing, c); };
    sweep::run_cases(*model, plan, ro);

    int result = kOk;
    if (mpi && !root && !mpi->send_to_root(outgoing)) {
        std::fprintf(stderr, "csmp: error: rank %d could not send its cases to rank 0\n",
                     mpi->rank());
        result = kIoError;
    }
    if (mpi && root) {
        for (int r = 1; r < mpi->size(); ++r) {
            std::string bytes;
            std::vector<sweep::CaseOutcome> cases;
            if (!mpi->receive(r, bytes) || !sweep::read_all(bytes, cases)) {
                std::fprintf(stderr, "csmp: error: the cases of rank %d did not arrive whole\n", r);
                result = kIoError;
                continue;
            }
            for (auto& c : cases)
                report.take(std::move(c));
        }
    }
    if (root) {
        if (!report.close(why)) {
            std::fprintf(stderr, "csmp: error: %s\n", why.c_str());
            result = kIoError;
        }
        if (report.failed_ > 0 && result == kOk) result = kRuntimeFailure;
        if (report.failed_ > 0 || report.cancelled_ > 0)
            std::fprintf(stderr, "csmp: sweep: %zu case%s ran, %zu failed, %zu not run\n",
                         report.ok_, report.ok_ == 1 ? "" : "s", report.failed_, report.cancelled_);
        if (auto e = io::stream_error(stdout, "standard output"); !e.empty()) {
            std::fprintf(stderr, "csmp: error: %s\n", e.c_str());
            result = kIoError;
        }
    }
    if (g_stop.load() && result != kIoError) result = kInterrupted + g_signal;
    return finish(result);
}

int merge_command(const std::string& output, const std::vector<std::string>& inputs) {
    ResultPaths paths;
    for (const auto& in : inputs)
        paths.inputs.push_back({"the shard", in});
    paths.outputs.push_back({"--output", output});
    if (int refused = refuse_clashes(paths); refused != kOk) return refused;
    bool io_error = false;
    if (auto why = sweep::merge_files(inputs, output, io_error); !why.empty()) {
        std::fprintf(stderr, "csmp: error: merge: %s\n", why.c_str());
        // 74: a file could not be read or written; 65: what the files hold does not make the
        // whole sweep (a short row, a shard missing or cut short, shards of two sweeps).
        return io_error ? kIoError : kModelError;
    }
    return kOk;
}

} // namespace csmp::cli
