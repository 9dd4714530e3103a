// The `csmp run` options README.md documents: --set, --stats, --tsv, --mat (read back with
// libmatio), --plot (the SVG's curve).
#include "output/gnuplot_writer.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

using csmp::test::run_cli;

const std::string kDeck = "PARAMETER K=1.0\n      X = INTGRL(1.0, -K*X)\nTIMER FINTIM=1.0, "
                          "PRDEL=0.5, DELT=0.25\nMETHOD RECT\nPRINT X\nOUTPUT X\nEND\nSTOP\n";

TEST(Cli, SetOverridesDataAndTimerValuesInEveryRun) {
    auto r = run_cli("run --set K=2 --set fintim=0.5 --csv o.csv", kDeck, {"o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    // RECT, DELT 0.25: X = (1 - 2*0.25)^2 at TIME 0.5, and FINTIM 0.5 ends the run there.
    EXPECT_EQ(r.files["o.csv"], "RUN,TIME,X\n1,0,1\n1,0.5,0.25\n");
    auto unknown = run_cli("run --set NOPE=1", kDeck);
    EXPECT_EQ(unknown.code, 65);
    EXPECT_NE(unknown.err.find("--set NOPE: not a PARAMETER"), std::string::npos) << unknown.err;
    auto malformed = run_cli("run --set K=two", kDeck);
    EXPECT_EQ(malformed.code, 64);
}

TEST(Cli, StatsReportMethodStepsAndPasses) {
    auto r = run_cli("run --stats", kDeck);
    ASSERT_EQ(r.code, 0) << r.err;
    // RECT: 4 steps of 0.25, one KEEP=1 pass each, plus the two passes at TIME 0.
    EXPECT_NE(r.err.find("csmp: run 1: METHOD RECT, 4 steps (0 rejected), 6 passes, "),
              std::string::npos)
        << r.err;
}

TEST(Cli, TsvHasTheCsvRowsTabSeparated) {
    auto r = run_cli("run --tsv o.tsv", kDeck, {"o.tsv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.files["o.tsv"], "RUN\tTIME\tX\n1\t0\t1\n1\t0.5\t0.5625\n1\t1\t0.31640625\n");
}

// kDeck with OUTDEL 0.25 beside PRDEL 0.5: --mat has the rows of both grids, --csv only PRDEL's.
// RECT, DELT 0.25, K 1: X(n) = 0.75^n exactly (every power of 0.75 up to n = 4 is a double).
const std::string kTwoGrids = "PARAMETER K=1.0\n      X = INTGRL(1.0, -K*X)\nTIMER FINTIM=1.0, "
                              "PRDEL=0.5, OUTDEL=0.25, DELT=0.25\nMETHOD RECT\nPRINT X\n"
                              "OUTPUT X\nEND\nSTOP\n";

// The MAT file read back with libmatio: struct run1 of column vectors TIME and X (docs/
// language.md "--mat"), every row of both grids; the PRDEL rows equal the CSV's numbers exactly
// (the CSV prints shortest round-trip digits) and every row is RECT's closed form.
TEST(Cli, MatFileHoldsTheRunsColumns) {
    auto r = run_cli("run --mat o.mat --csv o.csv", kTwoGrids, {"o.mat", "o.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.files["o.csv"], "RUN,TIME,X\n1,0,1\n1,0.5,0.5625\n1,1,0.31640625\n");
    const auto path = std::filesystem::temp_directory_path() /
                      ("csmp_cli_mat_" + std::to_string(::getpid()) + ".mat");
    std::ofstream(path, std::ios::binary) << r.files["o.mat"];
    mat_t* mat = Mat_Open(path.string().c_str(), MAT_ACC_RDONLY);
    ASSERT_NE(mat, nullptr) << "not a MAT file libmatio can open";
    matvar_t* run1 = Mat_VarRead(mat, "run1");
    ASSERT_NE(run1, nullptr);
    EXPECT_EQ(Mat_VarRead(mat, "run2"), nullptr); // one run, one struct
    auto column = [&](const char* field) {
        std::vector<double> out;
        matvar_t* f = Mat_VarGetStructFieldByName(run1, field, 0);
        EXPECT_NE(f, nullptr) << field;
        if (!f) return out;
        EXPECT_EQ(f->class_type, MAT_C_DOUBLE) << field;
        const auto* d = static_cast<const double*>(f->data);
        out.assign(d, d + f->dims[0]);
        return out;
    };
    const auto time = column("TIME"), x = column("X");
    EXPECT_EQ(time, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
    ASSERT_EQ(x.size(), 5u);
    for (std::size_t n = 0; n < x.size(); ++n)
        EXPECT_EQ(x[n], std::pow(0.75, double(n))) << "TIME " << time[n];
    const auto csv = csmp::test::read_numeric_csv(r.files["o.csv"]);
    ASSERT_EQ(csv.rows.size(), 3u);
    for (std::size_t k = 0; k < csv.rows.size(); ++k) { // CSV row k is MAT row 2k
        EXPECT_EQ(time[2 * k], csv.rows[k][1]);
        EXPECT_EQ(x[2 * k], csv.rows[k][2]);
    }
    Mat_VarFree(run1);
    Mat_Close(mat);
    std::filesystem::remove(path);
}

// The points of the first polyline after `from` in gnuplot's SVG ("M x,y L x,y L ..."), each
// subpath of the path's d attribute as a list of (x, y).
std::vector<std::vector<std::pair<double, double>>> subpaths_after(const std::string& svg,
                                                                   std::size_t from) {
    std::vector<std::vector<std::pair<double, double>>> out;
    const auto path = from == std::string::npos ? from : svg.find("<path", from);
    const auto d = path == std::string::npos ? path : svg.find(" d='", path);
    if (d == std::string::npos) return out;
    std::istringstream in(svg.substr(d + 4, svg.find('\'', d + 4) - d - 4));
    std::string op;
    while (in >> op) { // tokens "M740.65,63.01" or "L783.21,63.01"
        if (op[0] == 'M') out.emplace_back();
        if ((op[0] != 'M' && op[0] != 'L') || out.empty()) continue;
        const auto comma = op.find(',');
        out.back().emplace_back(std::stod(op.substr(1, comma - 1)),
                                std::stod(op.substr(comma + 1)));
    }
    return out;
}

// --plot draws X through every accepted step (docs/language.md): RECT's 4 steps make a curve of
// 5 points, at equal spacing in TIME, whose heights are those of 0.75^n. gnuplot prints the
// coordinates to 0.01 px on a plot some 400 px high, so the ratios of heights are compared to
// 1e-3 (the rounding alone is below 1e-4).
TEST(Cli, PlotFileDrawsTheCurve) {
    if (!csmp::output::GnuplotWriter::check_available().empty())
        GTEST_SKIP() << "gnuplot missing: --plot not checked";
    auto p = run_cli("run --plot pl", kDeck, {"pl/run1_plot1.svg"});
    ASSERT_EQ(p.code, 0) << p.err;
    const std::string& svg = p.files["pl/run1_plot1.svg"];
    ASSERT_NE(svg.find("<svg"), std::string::npos) << svg;
    EXPECT_NE(svg.find("<text>CSMP run 1</text>"), std::string::npos); // the title
    EXPECT_NE(svg.find("<text>TIME</text>"), std::string::npos);       // the x label
    const auto curve = svg.find("<g id=\"gnuplot_plot_1\" ><title>X</title>");
    ASSERT_NE(curve, std::string::npos) << "no plotted curve titled X:\n" << svg;
    const auto parts = subpaths_after(svg, curve);
    ASSERT_FALSE(parts.empty()) << svg.substr(curve, 800);
    const auto& pts = parts.back(); // the first subpath is the key's sample line
    ASSERT_EQ(pts.size(), 5u) << svg.substr(curve, 800);
    const double x0 = pts.front().first, dx = (pts.back().first - x0) / 4;
    const double y0 = pts.front().second, dy = pts.back().second - y0;
    ASSERT_GT(dx, 0);
    ASSERT_GT(dy, 0); // X falls, and SVG's y grows downwards
    for (std::size_t n = 0; n < pts.size(); ++n) {
        EXPECT_NEAR((pts[n].first - x0) / dx, double(n), 1e-3) << "point " << n;
        const double height = (1.0 - std::pow(0.75, double(n))) / (1.0 - std::pow(0.75, 4.0));
        EXPECT_NEAR((pts[n].second - y0) / dy, height, 1e-3) << "point " << n;
    }
}

} // namespace

#include "output/progress.hpp"

namespace {
// The progress line: rewritten in place (carriage return), erased at the end of the run.
TEST(Cli, ProgressLineShowsTimeOfFintimAndIsErased) {
    char* buf = nullptr;
    std::size_t len = 0;
    std::FILE* f = open_memstream(&buf, &len);
    {
        csmp::output::Progress p(f, std::chrono::milliseconds(0));
        csmp::output::RunHeader h;
        h.run = 2;
        h.fintim = 4.0;
        p.begin_run(h);
        p.row(1.0, {}, {});
        p.end_run({});
    }
    std::fclose(f);
    const std::string s(buf, len);
    std::free(buf);
    EXPECT_EQ(s.rfind("\rcsmp: run 2: TIME 1 of FINTIM 4 (25%)", 0), 0u) << s;
    EXPECT_EQ(s.substr(s.size() - 1), "\r"); // erased: blanks, then back to column 1
}

// RANGE looks at every accepted step, not only at the print times: Y = X(2-X) peaks at TIME 1
// between the two printed points (TIME 0 and 2, where Y = 0).
TEST(Cli, RangeSeesExtremesBetweenPrintTimes) {
    auto r = run_cli("run", "      X = INTGRL(0.0, 1.0)\n      Y = X*(2.0-X)\nTIMER FINTIM=2.0, "
                            "PRDEL=2.0, DELT=0.25\nMETHOD RECT\nPRINT Y\nRANGE Y\nEND\nSTOP\n");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("  Y          0.0000E+00  0.0000E+00   1.0000E+00  1.0000E+00"),
              std::string::npos)
        << r.out;
}
} // namespace

namespace {
// Output requests persist into later runs (D9) until RESET drops them.
TEST(Cli, ResetDropsARequestForTheFollowingRuns) {
    const std::string model = "      X = INTGRL(0.0, 1.0)\nTIMER FINTIM=1.0, PRDEL=0.5\n"
                              "PRINT X\nRANGE X\nEND\n";
    auto kept = run_cli("run", model + "END\nSTOP\n");
    ASSERT_EQ(kept.code, 0) << kept.err;
    auto count = [](const std::string& s) {
        std::size_t n = 0;
        for (auto at = s.find("PROBLEM DURATION"); at != std::string::npos;
             at = s.find("PROBLEM DURATION", at + 1))
            ++n;
        return n;
    };
    EXPECT_EQ(count(kept.out), 2u) << kept.out;
    auto reset = run_cli("run", model + "RESET RANGE\nEND\nSTOP\n");
    ASSERT_EQ(reset.code, 0) << reset.err;
    EXPECT_EQ(count(reset.out), 1u) << reset.out;
}
} // namespace
