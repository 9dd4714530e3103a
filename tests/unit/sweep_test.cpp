// Sweeps (interpreter/sweep, `csmp sweep`, `csmp merge`): the plan's cases and draws, a case's
// rows equal to `csmp run --set ... --csv`, threads and shards giving the same bytes, a
// failing case reported without stopping the others, and the MAT file read back by matio.
#include "sweep/merge.hpp"
#include "sweep/plan.hpp"
#include "sweep/wire.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

using csmp::test::run_cli;
using csmp::test::run_shell;
namespace sw = csmp::sweep;

sw::Axis axis(const std::string& text) {
    sw::Axis a;
    EXPECT_EQ(sw::parse_axis(text, a), "") << text;
    return a;
}

TEST(SweepPlan, AxesReadAsTheCliWritesThem) {
    auto r = axis("k=0.1:1.0:10");
    EXPECT_EQ(r.name, "K");
    ASSERT_EQ(r.values.size(), 10u);
    EXPECT_EQ(r.values.front(), 0.1);
    EXPECT_EQ(r.values.back(), 1.0); // the end exactly, not 0.1 + 9*0.1
    EXPECT_DOUBLE_EQ(r.values[4], 0.5);
    EXPECT_EQ(axis("M=1,2,5").values, (std::vector<double>{1, 2, 5}));
    EXPECT_EQ(axis("M=3").values, (std::vector<double>{3}));
    EXPECT_EQ(axis("A(2)=+1e-3").name, "A(2)");
    const auto u = axis("K~U(0.1,1)");
    EXPECT_EQ(u.kind, sw::Axis::Kind::Uniform);
    EXPECT_EQ(u.a, 0.1);
    EXPECT_EQ(u.b, 1.0);
    EXPECT_EQ(axis("K~n(0.5, 0.1)").kind, sw::Axis::Kind::Normal);
    sw::Axis bad;
    for (const char* t : {"K", "K=", "K=1:2", "K=1:2:0", "K=a,b", "K~U(1,0)", "K~N(0,0)",
                          "K~X(0,1)", "K~U(1)", "=3", "K=inf", "1K=2", "K=0:1:100000000000"})
        EXPECT_NE(sw::parse_axis(t, bad), "") << t;
}

TEST(SweepPlan, TheGridIsEveryCombinationFirstAxisSlowest) {
    sw::Spec spec{{axis("A=1,2"), axis("B=10,20,30")}, 0, 1};
    sw::Plan plan;
    ASSERT_EQ(sw::make_plan(spec, plan, 100), "");
    EXPECT_EQ(plan.names, (std::vector<std::string>{"A", "B"}));
    const std::vector<std::vector<double>> want{{1, 10}, {1, 20}, {1, 30},
                                                {2, 10}, {2, 20}, {2, 30}};
    EXPECT_EQ(plan.cases, want);
    EXPECT_NE(sw::make_plan(spec, plan, 5), ""); // more than the limit
    EXPECT_NE(sw::make_plan({{axis("A=1"), axis("A=2")}, 0, 1}, plan, 10), "");
    EXPECT_NE(sw::make_plan({{axis("A~U(0,1)")}, 0, 1}, plan, 10), ""); // no --sample
    EXPECT_NE(sw::make_plan({{axis("A=1")}, 5, 1}, plan, 10), "");      // nothing to draw
}

TEST(SweepPlan, DrawsAreReproducibleInRangeAndCrossTheGrid) {
    sw::Spec spec{{axis("G=1,2"), axis("U~U(2,3)"), axis("N~N(10,2)")}, 2000, 42};
    sw::Plan a, b;
    ASSERT_EQ(sw::make_plan(spec, a, 10000), "");
    ASSERT_EQ(sw::make_plan(spec, b, 10000), "");
    EXPECT_EQ(a.cases, b.cases); // the same seed, the same cases
    ASSERT_EQ(a.cases.size(), 4000u);
    double sum_u = 0, sum_n = 0, sq_n = 0;
    for (std::size_t i = 0; i < a.cases.size(); ++i) {
        EXPECT_EQ(a.cases[i][0], i < 2000 ? 1.0 : 2.0); // each grid point with its samples
        EXPECT_GE(a.cases[i][1], 2.0);
        EXPECT_LT(a.cases[i][1], 3.0);
        sum_u += a.cases[i][1];
        sum_n += a.cases[i][2];
        sq_n += a.cases[i][2] * a.cases[i][2];
    }
    // Sample moments of 4000 draws: the mean of U(2,3) within 4 standard errors (0.29/63),
    // N(10,2)'s mean within 4*2/63 and its standard deviation within 5%.
    const double n = 4000, mean_n = sum_n / n;
    EXPECT_NEAR(sum_u / n, 2.5, 4 * 0.2887 / std::sqrt(n));
    EXPECT_NEAR(mean_n, 10.0, 4 * 2.0 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sq_n / n - mean_n * mean_n), 2.0, 0.1);
    spec.seed = 43;
    ASSERT_EQ(sw::make_plan(spec, b, 10000), "");
    EXPECT_NE(a.cases[0][1], b.cases[0][1]);
}

TEST(SweepPlan, ShardsAreContiguousAndCoverEveryCaseOnce) {
    for (std::size_t cases : {0u, 1u, 7u, 100u, 1001u}) {
        for (std::size_t n : {1u, 2u, 3u, 8u}) {
            std::size_t next = 0;
            for (std::size_t k = 1; k <= n; ++k) {
                const auto [first, last] = sw::shard_range(cases, k, n);
                EXPECT_EQ(first, next);
                EXPECT_LE(last - first, cases / n + 1);
                next = last;
            }
            EXPECT_EQ(next, cases);
        }
    }
    std::size_t k = 0, n = 0;
    EXPECT_EQ(sw::parse_shard("2/5", k, n), "");
    EXPECT_EQ(k, 2u);
    EXPECT_EQ(n, 5u);
    for (const char* t : {"0/5", "6/5", "2", "a/b", "1/0"})
        EXPECT_NE(sw::parse_shard(t, k, n), "") << t;
}

// What MPI ranks send: every field back, bit for bit; a late case without its numbers (an
// index larger than the bytes that follow it) too; a buffer cut short is refused.
TEST(SweepWire, OutcomesRoundTrip) {
    sw::CaseOutcome a;
    a.index = 999999;
    a.values = {0.1, -0.0};
    a.status = sw::CaseStatus::Failed;
    a.failure = "d.csmp:3:1: error: run 2: it failed";
    csmp::RunData r;
    r.number = 2;
    r.names = {"X", "Y"};
    r.printed = 2;
    r.time = {0, 0.5};
    r.columns = {{1, 2}, {3, std::nan("")}};
    r.finish_variable = "TIME";
    r.end_time = 0.5;
    r.ranges = {{"X", 1, 0, 2, 0.5}};
    a.runs = {r};
    a.rendered = {true, "1,0.1,-0,2,0,1,3\n", "", "table\n"};
    sw::CaseOutcome b;
    b.index = 1234567;
    b.values = {7};
    b.rendered.done = true;
    std::string bytes;
    sw::append(bytes, a);
    sw::append(bytes, b);
    std::vector<sw::CaseOutcome> back;
    ASSERT_TRUE(sw::read_all(bytes, back));
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].index, a.index);
    EXPECT_TRUE(std::signbit(back[0].values[1]));
    EXPECT_EQ(back[0].failure, a.failure);
    EXPECT_EQ(back[0].status, a.status);
    ASSERT_EQ(back[0].runs.size(), 1u);
    EXPECT_EQ(back[0].runs[0].names, r.names);
    EXPECT_EQ(back[0].runs[0].columns[0], r.columns[0]);
    EXPECT_TRUE(std::isnan(back[0].runs[0].columns[1][1]));
    EXPECT_EQ(back[0].runs[0].ranges[0].max_time, 0.5);
    EXPECT_EQ(back[0].rendered.csv, a.rendered.csv);
    EXPECT_EQ(back[0].rendered.table, a.rendered.table);
    EXPECT_EQ(back[1].index, b.index);
    EXPECT_TRUE(back[1].runs.empty());
    back.clear();
    EXPECT_FALSE(sw::read_all(bytes.substr(0, bytes.size() - 3), back));
}

// dX/dt = -K*X, X(0) = X0: two runs (the second with FINTIM 2), RANGE X.
const std::string kDeck = "PARAMETER K=1.0, X0=1.0\n      X = INTGRL(X0, -K*X)\n"
                          "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.125\nMETHOD RKSFX\nPRINT X\n"
                          "RANGE X\nEND\nTIMER FINTIM=2.0\nEND\nSTOP\n";

std::string rows_of_case(const std::string& csv, const std::string& lead) {
    std::string out;
    for (const auto& row : csmp::test::read_csv(csv)) {
        std::string line;
        for (std::size_t i = 0; i < row.size(); ++i)
            line += (i ? "," : "") + row[i];
        if (line.rfind(lead, 0) == 0) out += line.substr(lead.size()) + "\n";
    }
    return out;
}

TEST(SweepCli, EachCaseHasTheRowsOfCsmpRunWithItsValues) {
    auto s = run_cli("sweep --set K=0.5:2:4 --set X0=1,3 --csv s.csv --summary m.csv -q", kDeck,
                     {"s.csv", "m.csv"});
    ASSERT_EQ(s.code, 0) << s.err;
    EXPECT_EQ(s.out, "");
    EXPECT_EQ(s.files["s.csv"].substr(0, s.files["s.csv"].find('\n')), "CASE,K,X0,RUN,TIME,X");
    // Case 6 is K=1.5, X0=3 (K slowest); its rows are `csmp run --set K=1.5 --set X0=3`'s.
    auto r = run_cli("run --set K=1.5 --set X0=3 --csv r.csv", kDeck, {"r.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string run_rows = r.files["r.csv"].substr(r.files["r.csv"].find('\n') + 1);
    EXPECT_EQ(rows_of_case(s.files["s.csv"], "6,1.5,3,"), run_rows);
    // The summary: a row per case and run; X's final value and RANGE extremes.
    const auto m = csmp::test::read_csv(s.files["m.csv"]);
    ASSERT_EQ(m.size(), 1u + 8 * 2);
    EXPECT_EQ(m[0], (std::vector<std::string>{"CASE", "K", "X0", "RUN", "STATUS", "FINISH",
                                              "END_TIME", "X", "X_MIN", "X_MAX", "MESSAGE"}));
    EXPECT_EQ(m[12][0], "6");
    EXPECT_EQ(m[12][3], "2");
    EXPECT_EQ(m[12][4], "ok");
    EXPECT_EQ(m[12][5], "TIME");
    EXPECT_EQ(m[12][6], "2");
    const auto last_row = csmp::test::read_csv(r.files["r.csv"]).back();
    EXPECT_EQ(m[12][7], last_row[2]); // the final X of run 2
    EXPECT_EQ(m[12][9], "3");         // X's maximum is X0
    // RKSFX: X(2) = 3 exp(-3) to the method's 4th order (h = 0.125, K h = 0.19).
    EXPECT_NEAR(std::stod(m[12][7]), 3 * std::exp(-3.0), 1e-5);
}

TEST(SweepCli, ThreadsShardsAndMergeGiveTheSameBytes) {
    auto r = run_shell(R"(set -e
$CSMP sweep d.csmp --set K=0.5:2:7 --set X0=1,3 -j 1 --csv a.csv --summary a.sum -q
$CSMP sweep d.csmp --set K=0.5:2:7 --set X0=1,3 -j 2 --csv b.csv --summary b.sum > table.txt
for k in 1 2 3; do
  $CSMP sweep d.csmp --set K=0.5:2:7 --set X0=1,3 --shard $k/3 --csv s$k.csv --summary s$k.sum -q
done
$CSMP merge -o m.csv s3.csv s1.csv s2.csv
$CSMP merge -o m.sum s2.sum s1.sum s3.sum
cmp a.csv b.csv && cmp a.sum b.sum && cmp a.csv m.csv && cmp a.sum m.sum
$CSMP merge -o x.sum s1.sum s3.sum 2> gap.err || echo $? >> codes
$CSMP merge -o x.csv s1.csv s1.csv 2> twice.err || echo $? >> codes
$CSMP merge -o x.csv s1.csv absent.csv 2> absent.err || echo $? >> codes
)",
                       kDeck, {"table.txt", "gap.err", "twice.err", "absent.err", "codes"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.files["table.txt"].find("  CASE  K             X0            RUN  STATUS"),
              std::string::npos)
        << r.files["table.txt"];
    EXPECT_NE(r.files["gap.err"].find("shard 2/3 (cases 6-10) is in none of the files"),
              std::string::npos)
        << r.files["gap.err"];
    EXPECT_NE(r.files["twice.err"].find("are both shard 1/3"), std::string::npos);
    EXPECT_NE(r.files["absent.err"].find("cannot read 'absent.csv'"), std::string::npos);
    // Files that do not make the sweep are a data error (65); a file that cannot be read, I/O
    // (74). (More in sweep_checks_test.)
    EXPECT_EQ(r.files["codes"], "65\n65\n74\n");
}

// A case that fails (its loop never ends for N > 0) is reported with its values; the others
// run; the exit status is 70 and the summary has the failure.
TEST(SweepCli, AFailingCaseIsReportedAndTheOthersRun) {
    const std::string deck = R"(PARAMETER N=0.0
NOSORT
      I = 0.0
   10 I = I + 1.0
      IF (N .GT. 0.0 .AND. I .GT. 0.0) GO TO 10
      Y = I + N
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
)";
    auto r = run_cli("sweep --set N=0,1,2,0 --summary m.csv --csv s.csv -q --loop-budget 10000",
                     deck, {"m.csv", "s.csv"});
    EXPECT_EQ(r.code, 70) << r.err;
    EXPECT_NE(r.err.find("csmp: case 2 (N=1) failed: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("csmp: case 3 (N=2) failed: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2 cases ran, 2 failed"), std::string::npos) << r.err;
    const auto m = csmp::test::read_csv(r.files["m.csv"]);
    ASSERT_EQ(m.size(), 5u);
    EXPECT_EQ(m[1][3], "ok");
    EXPECT_EQ(m[2][3], "failed");
    // (MESSAGE holds commas: quoted, RFC 4180)
    EXPECT_NE(r.files["m.csv"].find("\n2,1,1,failed,,0,,\"d.csmp:"), std::string::npos)
        << r.files["m.csv"];
    EXPECT_NE(r.files["m.csv"].find("error: run 1: "), std::string::npos);
    EXPECT_EQ(m[4][3], "ok");
    EXPECT_EQ(m[4][0], "4");
    // Unknown names refuse the sweep before it runs.
    auto unknown = run_cli("sweep --set NOPE=1,2", deck);
    EXPECT_EQ(unknown.code, 65);
    EXPECT_NE(unknown.err.find("--set NOPE: not a PARAMETER"), std::string::npos) << unknown.err;
    EXPECT_EQ(run_cli("sweep --set N=1:2", deck).code, 64);
}

// SIGINT stops the sweep: the cases running end at their step, no other starts (each is in the
// summary as cancelled), the files are written whole, and the exit status is 130.
TEST(SweepCli, AnInterruptStopsTheSweepAndKeepsWhatIsDone) {
    // 400 cases of 160,000 steps each: many seconds of work, interrupted once case 1 is done.
    // A case is handed to the files before its lines of the table are printed, so a table line
    // of CASE 1 on stdout (line-buffered by stdbuf, not the block buffering of a file) is the
    // event to wait for: polled for up to 60 s, however slow the machine, never a fixed sleep.
    // (stdbuf preloads its library before the AddressSanitizer runtime, which ASan refuses unless
    // told not to check the order: harmless for a library that only calls setvbuf.)
    auto r = run_shell(
        R"(ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"   stdbuf -oL $CSMP sweep d.csmp --set K=0.5:2:400 --set FINTIM=20000 -j 1 \
  --csv s.csv --summary m.csv > table & pid=$!
for i in $(seq 600); do grep -q '^ *1  ' table && break; sleep 0.1; done
grep -q '^ *1  ' table && echo yes > case1_done
kill -INT $pid; wait $pid; echo $? > code
)",
        kDeck, {"code", "s.csv", "m.csv", "case1_done", "table"});
    ASSERT_EQ(r.files["case1_done"], "yes\n") << "case 1 not done within 60 s; table:\n"
                                              << r.files["table"] << r.err;
    EXPECT_EQ(r.files["code"], "130\n") << r.err;
    EXPECT_NE(r.err.find(" failed, "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(" not run"), std::string::npos) << r.err;
    const auto m = csmp::test::read_csv(r.files["m.csv"]);
    ASSERT_GE(m.size(), 1u + 400);            // a row for every case, run or not
    EXPECT_EQ(m[1][4], "ok");                 // case 1 ran whole (its two runs)
    EXPECT_EQ(m.back()[4], "cancelled");      // the last never started
    EXPECT_EQ(m.back()[3], "");               // (no run of it)
    EXPECT_EQ(r.files["s.csv"].back(), '\n'); // whole rows only
}

TEST(SweepCli, MatHoldsTheTableAndTheSummary) {
    auto r = run_cli("sweep --set K=1,2 --mat s.mat --csv s.csv -q", kDeck, {"s.mat", "s.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("csmp_sweep_" + std::to_string(::getpid()) + ".mat"))
                                 .string();
    std::ofstream(path, std::ios::binary) << r.files["s.mat"];
    mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
    ASSERT_NE(mat, nullptr);
    matvar_t* sweep = Mat_VarRead(mat, "sweep");
    ASSERT_NE(sweep, nullptr);
    matvar_t* x = Mat_VarGetStructFieldByName(sweep, "X", 0);
    matvar_t* c = Mat_VarGetStructFieldByName(sweep, "CASE", 0);
    ASSERT_NE(x, nullptr);
    ASSERT_NE(c, nullptr);
    // 2 cases x (3 + 5 print rows).
    ASSERT_EQ(x->dims[0], 16u);
    const auto* xs = static_cast<const double*>(x->data);
    const auto* cs = static_cast<const double*>(c->data);
    EXPECT_EQ(cs[0], 1.0);
    EXPECT_EQ(cs[15], 2.0);
    const auto csv = csmp::test::read_csv(r.files["s.csv"]);
    EXPECT_EQ(xs[15], std::stod(csv.back().back()));
    matvar_t* summary = Mat_VarRead(mat, "summary");
    ASSERT_NE(summary, nullptr);
    matvar_t* status = Mat_VarGetStructFieldByName(summary, "STATUS", 0);
    ASSERT_NE(status, nullptr);
    EXPECT_EQ(status->dims[0], 4u);
    Mat_VarFree(summary);
    Mat_VarFree(sweep);
    Mat_Close(mat);
    std::filesystem::remove(path);
}

} // namespace
