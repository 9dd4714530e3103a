// `--plot` (output/gnuplot_writer.hpp): every accepted step is in the data, so a STEP is drawn as
// a step; piecewise-constant signals (the registry's piecewise_constant blocks) are drawn `with
// steps`; the runs of a PARAMETER family or of reruns share one figure, a legend entry per run;
// a deck with only PRINT gets plots of its PRINT variables. And the print tables of a deck of
// several runs say which run each is, and what differs in it.
#include "api/csmp.hpp"
#include "output/gnuplot_writer.hpp"
#include "stdlib/registry.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using csmp::test::read_file;

// A fresh folder for one test's pictures, removed after it.
struct PlotDir {
    fs::path path;
    explicit PlotDir(const std::string& name)
        : path(fs::temp_directory_path() /
               ("csmp_plot_output_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
    }
    ~PlotDir() { fs::remove_all(path); }
    [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

csmp::Result run_with_plots(const std::string& deck, const PlotDir& dir) {
    const auto model = csmp::Model::translate(deck, "d.csmp");
    EXPECT_TRUE(model.ok()) << model.messages_text();
    csmp::RunOptions o;
    o.plot_dir = dir.path.string();
    auto r = model.run(o);
    EXPECT_EQ(r.status, csmp::RunStatus::Ok);
    for (const auto& m : r.messages)
        ADD_FAILURE() << m.formatted;
    return r;
}

// The rows of a run's data file: TIME, then its columns.
std::vector<std::vector<double>> data_rows(const std::string& path) {
    std::vector<std::vector<double>> rows;
    std::istringstream in(read_file(path));
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream cells(line);
        std::vector<double> row;
        for (double v; cells >> v;)
            row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

// The `plot` clause of a .gp script that draws column `column`.
std::string clause_of(const std::string& script, int column) {
    const std::string key = "using 1:" + std::to_string(column) + " ";
    const auto at = script.find(key);
    if (at == std::string::npos) return "";
    return script.substr(at, script.find('\n', at) - at);
}

#define SKIP_WITHOUT_GNUPLOT()                                                                     \
    if (auto why = csmp::output::GnuplotWriter::check_available(); !why.empty())                   \
    GTEST_SKIP() << "gnuplot missing: " << why

const char* kStepDeck = R"(      Y = STEP(0.5)
      X = INTGRL(0.0, Y)
TIMER FINTIM=1.0, PRDEL=0.25
PRINT X, Y
END
STOP
)";

// Every accepted step is in the data (RKS: 0, 1/64, 3/64, 7/64, 15/64, .25, .5, ...): the
// STEP's rise is between two consecutive steps, the later at TIME 0.5 exactly (RKS lands on the
// switching instant), and it is drawn `with steps`, so the figure has a vertical riser at 0.5,
// not a ramp from the step before it.
TEST(PlotOutput, StepHasAVerticalRiserAtItsTime) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("step");
    const auto r = run_with_plots(kStepDeck, dir);
    const auto rows = data_rows(dir.file("run1.dat"));
    ASSERT_GT(rows.size(), 5u) << "only the print rows (0, .25, ..., 1) were written";
    std::size_t rise = 0;
    while (rise < rows.size() && rows[rise][2] == 0.0)
        ++rise;
    ASSERT_GT(rise, 0u);
    ASSERT_LT(rise, rows.size());
    EXPECT_EQ(rows[rise][0], 0.5); // the first step with Y=1 is the switching instant
    EXPECT_EQ(rows[rise][2], 1.0);
    EXPECT_LT(rows[rise - 1][0], 0.5); // the last with Y=0: the accepted step before it
    // The figures: one per PRINT variable (no OUTPUT card), X drawn with lines, Y with steps.
    EXPECT_EQ(r.files_written,
              (std::vector<std::string>{dir.file("run1_plot1.svg"), dir.file("run1_plot2.svg")}));
    EXPECT_NE(clause_of(read_file(dir.file("run1_plot1.gp")), 2).find("with lines"),
              std::string::npos);
    EXPECT_NE(clause_of(read_file(dir.file("run1_plot2.gp")), 3).find("with steps"),
              std::string::npos)
        << read_file(dir.file("run1_plot2.gp"));
    // The Recorder (RunData, the web page's columns) still has the print rows only.
    ASSERT_EQ(r.runs.size(), 1u);
    EXPECT_EQ(r.runs[0].time.size(), 5u);
}

// A fixed step (RKSFX, DELT 0.01): the rise is one step wide, not one output interval.
TEST(PlotOutput, FixedStepDataHasEveryStep) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("fixed");
    run_with_plots(R"(      Y = STEP(0.505)
TIMER FINTIM=1.0, PRDEL=0.25, DELT=0.01
METHOD RKSFX
PRINT Y
END
STOP
)",
                   dir);
    const auto rows = data_rows(dir.file("run1.dat"));
    ASSERT_EQ(rows.size(), 101u); // TIME 0, 0.01, ..., 1
    for (std::size_t i = 1; i < rows.size(); ++i)
        EXPECT_NEAR(rows[i][0] - rows[i - 1][0], 0.01, 1e-12);
    for (const auto& row : rows)
        EXPECT_EQ(row[1], row[0] >= 0.505 ? 1.0 : 0.0) << row[0];
}

// A long run is thinned between output rows (steps at least min(OUTDEL/16, FINTIM/16384)
// apart), never at a jump of a held variable: 100,000 steps give some 14,000 rows, and the
// STEP's rise is still at the step where it happened.
TEST(PlotOutput, LongRunsAreThinnedButKeepEveryRiser) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("thin");
    run_with_plots(R"(      Y = STEP(2.00037)
      X = INTGRL(0.0, Y)
TIMER FINTIM=10.0, DELT=1.0E-4, PRDEL=5.0
METHOD RKSFX
PRINT X, Y
END
STOP
)",
                   dir);
    const auto rows = data_rows(dir.file("run1.dat"));
    EXPECT_GT(rows.size(), 10000u); // every 7th step: 7E-4 is the first past 10/16384
    EXPECT_LT(rows.size(), 16500u);
    std::size_t rise = 0;
    while (rise < rows.size() && rows[rise][2] == 0.0)
        ++rise;
    ASSERT_LT(rise, rows.size());
    EXPECT_NEAR(rows[rise][0], 2.0004, 1e-9); // the first step past 2.00037
    EXPECT_EQ(rows.back()[0], 10.0);
}

// ZHOLD's output (held between samples) is drawn with steps, the signal it samples with lines.
TEST(PlotOutput, ZholdOutputIsDrawnAsSteps) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("zhold");
    const auto r = run_with_plots(R"(      Y = REALPL(0.0, 0.3, 1.0)
      H = ZHOLD(IMPULS(0.0, 0.25), Y)
      Q = QNTZR(0.2, Y)
TIMER FINTIM=1.0, PRDEL=0.5, OUTDEL=0.05
METHOD RKS
PRINT Y
OUTPUT Y, H, Q
END
STOP
)",
                                  dir);
    ASSERT_EQ(r.files_written, std::vector<std::string>{dir.file("run1_plot1.svg")});
    const std::string gp = read_file(dir.file("run1_plot1.gp"));
    // run1.dat: TIME, Y (PRINT), then H, Q (plotted).
    EXPECT_NE(clause_of(gp, 2).find("with lines"), std::string::npos) << gp;
    EXPECT_NE(clause_of(gp, 3).find("with steps"), std::string::npos) << gp;
    EXPECT_NE(clause_of(gp, 4).find("with steps"), std::string::npos) << gp;
    ASSERT_EQ(r.runs.size(), 1u);
    EXPECT_EQ(r.runs[0].stairs, (std::vector<std::string>{"H", "Q"}));
}

// A PARAMETER family of 3 values: one figure, 3 curves, a legend entry per run.
TEST(PlotOutput, ParameterFamilyIsOneFigureWithALegendPerRun) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("family");
    const auto r = run_with_plots(R"(PARAMETER K=(0.1, 0.3, 0.5)
      Y = INTGRL(1.0, -K*Y)
TIMER FINTIM=2.0, PRDEL=0.5
PRINT Y
LABEL DECAY FOR THREE K
LABEL EXP(-K*TIME)
OUTPUT Y
END
STOP
)",
                                  dir);
    ASSERT_EQ(r.files_written, std::vector<std::string>{dir.file("run1_plot1.svg")});
    EXPECT_FALSE(fs::exists(dir.file("run2_plot1.svg")));
    const std::string gp = read_file(dir.file("run1_plot1.gp"));
    for (int run = 1; run <= 3; ++run)
        EXPECT_NE(gp.find("run" + std::to_string(run) + ".dat"), std::string::npos) << gp;
    const std::string svg = read_file(dir.file("run1_plot1.svg"));
    for (const char* legend : {"run 1: K = .10000", "run 2: K = .30000", "run 3: K = .50000"})
        EXPECT_NE(svg.find(legend), std::string::npos) << legend;
    EXPECT_NE(svg.find("DECAY FOR THREE K"), std::string::npos);
    // Two LABEL cards: a title of two lines.
    // (single-quoted gnuplot strings, the newline spliced in: no_shell_test.cpp)
    EXPECT_NE(gp.find("set title 'DECAY FOR THREE K'.\"\\n\".'EXP(-K*TIME)'"), std::string::npos)
        << gp;
    // And the print tables say which run each is, and its value.
    EXPECT_NE(r.listing.find("\n  RUN 2   K = .30000\n  TIME"), std::string::npos) << r.listing;
}

// Reruns (END cards) asking for the same plot share its figure; each run's legend and print
// table name what differs in it from the run before.
TEST(PlotOutput, RerunsAreOverlaidAndLabelled) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("rerun");
    const auto r = run_with_plots(R"(PARAMETER K=1.0
      Y = INTGRL(1.0, -K*Y)
TIMER FINTIM=2.0, PRDEL=0.5
PRINT Y
OUTPUT Y
END
PARAMETER K=2.0
END
METHOD RKSFX
TIMER DELT=0.01
END
STOP
)",
                                  dir);
    ASSERT_EQ(r.files_written, std::vector<std::string>{dir.file("run1_plot1.svg")});
    const std::string svg = read_file(dir.file("run1_plot1.svg"));
    EXPECT_NE(svg.find(">run 1<"), std::string::npos);
    EXPECT_NE(svg.find("run 2: K = 2.0000"), std::string::npos);
    EXPECT_NE(svg.find("run 3: DELT = 1.0000E-02, METHOD RKSFX"), std::string::npos) << svg;
    EXPECT_NE(r.listing.find("\n  RUN 1\n  TIME"), std::string::npos) << r.listing;
    EXPECT_NE(r.listing.find("\n  RUN 2   K = 2.0000\n  TIME"), std::string::npos);
    ASSERT_EQ(r.runs.size(), 3u);
    EXPECT_EQ(r.runs[1].family, "K = 2.0000");
}

// A deck with only a PRINT card gets a figure per PRINT variable.
TEST(PlotOutput, PrintOnlyDeckGetsPlots) {
    SKIP_WITHOUT_GNUPLOT();
    PlotDir dir("print");
    const auto r = run_with_plots(R"(      X = INTGRL(0.0, V)
      V = INTGRL(1.0, -X)
TIMER FINTIM=3.0, PRDEL=0.5
PRINT X, V
END
STOP
)",
                                  dir);
    EXPECT_EQ(r.files_written,
              (std::vector<std::string>{dir.file("run1_plot1.svg"), dir.file("run1_plot2.svg")}));
    EXPECT_NE(read_file(dir.file("run1_plot2.svg")).find(">V<"), std::string::npos);
}

// The single-run listing has no run label: a deck of one run prints as before.
TEST(PlotOutput, OneRunHasNoRunLabel) {
    const auto r = csmp::Model::translate(kStepDeck, "d.csmp").run();
    EXPECT_EQ(r.listing.find("RUN 1"), std::string::npos) << r.listing;
}

// Which blocks are piecewise constant is the registry's knowledge.
TEST(PlotOutput, RegistrySaysWhichBlocksArePiecewiseConstant) {
    for (const char* held :
         {"ZHOLD", "QNTZR", "IMPULS", "STEP", "PULSE", "RST", "COMPAR", "AND", "NOT"}) {
        const auto* b = csmp::stdlib::find(held);
        ASSERT_NE(b, nullptr) << held;
        EXPECT_TRUE(b->piecewise_constant) << held;
    }
    for (const char* smooth : {"INTGRL", "REALPL", "RAMP", "SINE", "LIMIT", "DELAY", "SIN"}) {
        const auto* b = csmp::stdlib::find(smooth);
        ASSERT_NE(b, nullptr) << smooth;
        EXPECT_FALSE(b->piecewise_constant) << smooth;
    }
}

// Writers that do not ask for every step do not get them.
TEST(PlotOutput, OnlyWritersThatAskGetSteps) {
    struct Counting final : csmp::output::Writer {
        explicit Counting(bool steps) { wants_steps_ = steps; }
        void begin_run(const csmp::output::RunHeader&) override {}
        void row(double, const std::vector<double>&, csmp::output::RowKind) override { ++rows; }
        void step(double, const std::vector<double>&) override { ++steps; }
        void end_run(const csmp::output::RunEnd&) override {}
        int rows = 0, steps = 0;
    };
    Counting plain(false), plots(true);
    std::vector<csmp::output::Writer*> w{&plain};
    EXPECT_FALSE(csmp::output::wants_steps(w));
    w.push_back(&plots);
    EXPECT_TRUE(csmp::output::wants_steps(w));
    csmp::output::send_step(w, 0.5, {1.0});
    EXPECT_EQ(plain.steps, 0);
    EXPECT_EQ(plots.steps, 1);
}

} // namespace
