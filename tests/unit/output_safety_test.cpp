// What csmp writes is whole (issue 12): a failed write, a full disk or a closed pipe ends the run
// with exit 74 naming the file; SIGINT and SIGTERM stop a run at the end of a step and leave
// the CSV and MAT files whole and readable (exit 130/143); --mat's memory does not grow with
// the run's length.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <matio.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using csmp::test::run_cli;
using csmp::test::run_shell;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

const std::string kShort = "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5, DELT=0.25\n"
                           "METHOD RECT\nPRINT X\nEND\nSTOP\n";
// About a minute of RECT steps, printing every 1000th: long enough to interrupt.
const std::string kLong = "      X = INTGRL(1.0, -X)\n      Y = SIN(TIME)\nTIMER FINTIM=1.0E6, "
                          "PRDEL=1.0, DELT=0.001\nMETHOD RECT\nPRINT X, Y\nEND\nSTOP\n";

TEST(OutputSafety, AFullDiskUnderTheCsvEndsTheRunWithExit74) {
    auto r = run_cli("run --csv /dev/full", kShort);
    EXPECT_EQ(r.code, 74) << r.err;
    EXPECT_TRUE(has(r.err, "cannot write '/dev/full': No space left on device")) << r.err;
}

TEST(OutputSafety, AFullDiskUnderStdoutEndsTheRunWithExit74) {
    auto r = run_shell("\"$CSMP\" run d.csmp > /dev/full", kShort);
    EXPECT_EQ(r.code, 74) << r.err;
    EXPECT_TRUE(has(r.err, "cannot write standard output: No space left on device")) << r.err;
    auto sort = run_shell("\"$CSMP\" sort d.csmp > /dev/full", kShort);
    EXPECT_EQ(sort.code, 74) << sort.err;
    EXPECT_TRUE(has(sort.err, "cannot write standard output: No space left on device")) << sort.err;
}

TEST(OutputSafety, AClosedPipeEndsTheRunWithExit74) {
    // `head` leaves after one line; csmp's next writes meet EPIPE, not a silent SIGPIPE death.
    auto r =
        run_shell("\"$CSMP\" run d.csmp | head -c 10 > /dev/null; exit ${PIPESTATUS[0]}", kLong);
    EXPECT_EQ(r.code, 74) << r.err;
    EXPECT_TRUE(has(r.err, "cannot write standard output: Broken pipe")) << r.err;
}

TEST(OutputSafety, AMatFileThatCannotBeMadeIsExit74) {
    auto r = run_cli("run --mat nodir/x.mat", kShort);
    EXPECT_EQ(r.code, 74);
    EXPECT_TRUE(has(r.err, "cannot write 'nodir/x.mat': No such file or directory")) << r.err;
    auto pipe = run_cli("run --mat /dev/stdout", kShort);
    EXPECT_EQ(pipe.code, 74);
    EXPECT_TRUE(has(pipe.err, "needs a regular file")) << pipe.err;
}

TEST(OutputSafety, LinksAndDevicesAreWrittenThroughNotReplaced) {
    auto r = run_shell("ln -s real.csv link.csv && \"$CSMP\" run --csv link.csv d.csmp && "
                       "test -L link.csv && \"$CSMP\" run --csv /dev/stdout d.csmp > piped.csv",
                       kShort, {"real.csv", "piped.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.files["real.csv"], "RUN,TIME,X\n1,0,1\n1,0.5,0.5625\n1,1,0.31640625\n");
    EXPECT_TRUE(has(r.files["piped.csv"], "RUN,TIME,X\n1,0,1\n")) << r.files["piped.csv"];
}

TEST(OutputSafety, AResultFileAppearsOnlyWhole) {
    // Written under a temporary name and renamed at the end: a failed run leaves its rows so
    // far, whole, and no temporary behind.
    auto r = run_shell("\"$CSMP\" run --loop-budget 1000 --csv o.csv d.csmp; echo $?; ls -a",
                       "      Y = F(TIME)\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT Y\nEND\nSTOP\n"
                       "      FUNCTION F(T)\n      F = T\n      IF (T .LT. 0.7) RETURN\n"
                       "   10 GO TO 10\n      END\nENDJOB\n",
                       {"o.csv"});
    EXPECT_TRUE(has(r.out, "70\n")) << r.out << r.err;
    EXPECT_EQ(r.files["o.csv"], "RUN,TIME,Y\n1,0,0\n1,0.5,0.5\n");
    EXPECT_FALSE(has(r.out, ".tmp")) << r.out;
}

// A numeric CSV is whole when every line has the header's cells and the text ends a line.
void expect_whole_csv(const std::string& csv) {
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv.back(), '\n');
    const auto rows = csmp::test::read_csv(csv);
    ASSERT_GE(rows.size(), 2u);
    for (const auto& row : rows)
        EXPECT_EQ(row.size(), rows.front().size());
}

// Reads run1.TIME of a MAT file back with libmatio: its length (or -1).
long mat_rows(const std::string& path) {
    mat_t* mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
    if (!mat) return -1;
    matvar_t* run = Mat_VarRead(mat, "run1");
    long n = -1;
    if (run) {
        matvar_t* t = Mat_VarGetStructFieldByName(run, "TIME", 0);
        matvar_t* x = Mat_VarGetStructFieldByName(run, "X", 0);
        if (t && x && t->dims[0] == x->dims[0]) n = static_cast<long>(t->dims[0]);
        Mat_VarFree(run);
    }
    Mat_Close(mat);
    return n;
}

void interrupt_and_check(const std::string& signal, int code) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("csmp_sig_" + std::to_string(::getpid()) + signal);
    std::filesystem::create_directories(dir);
    auto r = run_shell("\"$CSMP\" run --csv o.csv --mat o.mat d.csmp > /dev/null & pid=$!\n"
                       "sleep 1; kill -" +
                           signal + " $pid; wait $pid; echo $? > code\ncp o.mat '" +
                           (dir / "o.mat").string() + "' 2> /dev/null; ls -a",
                       kLong, {"o.csv", "code"});
    EXPECT_EQ(r.files["code"], std::to_string(code) + "\n") << r.err;
    EXPECT_TRUE(has(r.err, "csmp: interrupted: run 1 stopped at TIME=")) << r.err;
    expect_whole_csv(r.files["o.csv"]);
    const long csv_rows = static_cast<long>(csmp::test::read_csv(r.files["o.csv"]).size()) - 1;
    EXPECT_GT(csv_rows, 1);
    // The MAT file holds the same rows (here every row is a print row).
    EXPECT_EQ(mat_rows((dir / "o.mat").string()), csv_rows);
    EXPECT_FALSE(has(r.out, ".tmp")) << r.out;
    std::filesystem::remove_all(dir);
}

TEST(OutputSafety, SigintStopsTheRunAndLeavesWholeFiles) {
    interrupt_and_check("INT", 130);
}

TEST(OutputSafety, SigtermStopsTheRunAndLeavesWholeFiles) {
    interrupt_and_check("TERM", 143);
}

// The largest resident size of a csmp run (kB), from wait4's rusage.
long max_rss_kb(const std::string& deck_path, const std::string& mat) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (!std::freopen("/dev/null", "w", stdout)) _exit(127);
        // Under the sanitizers, freed memory waits in ASan's quarantine and would count.
        ::setenv("ASAN_OPTIONS", "quarantine_size_mb=0:detect_leaks=0", 1);
        ::execl(CSMP_BINARY, CSMP_BINARY, "run", "--mat", mat.c_str(), deck_path.c_str(),
                static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    rusage use{};
    ::wait4(pid, &status, 0, &use);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return use.ru_maxrss;
}

TEST(OutputSafety, MatMemoryDoesNotGrowWithTheRun) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("csmp_matmem_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    // Eight columns of 8 bytes: 200,000 rows are 12.8 MB that a writer holding its rows would
    // keep (and up to twice that, as vectors grow); 2,000 rows are 0.13 MB.
    auto deck = [&](long rows) {
        const auto path = dir / ("d" + std::to_string(rows) + ".csmp");
        std::ofstream(path) << "      X = INTGRL(1.0, -X)\n      A = X+1.0\n      B = X+2.0\n"
                               "      C = X+3.0\n      D = X+4.0\n      E = X+5.0\n      F = "
                               "X+6.0\nTIMER FINTIM="
                            << rows << ".0, PRDEL=1.0, DELT=1.0\nMETHOD RECT\nPRINT X,A,B,C,D,E,F\n"
                            << "END\nSTOP\n";
        return path.string();
    };
    const long small = max_rss_kb(deck(2000), (dir / "s.mat").string());
    const long large = max_rss_kb(deck(200000), (dir / "l.mat").string());
    EXPECT_GT(std::filesystem::file_size(dir / "l.mat"), 200000u * 8 * 8);
    EXPECT_LT(large - small, 6 * 1024) << "small " << small << " kB, large " << large << " kB";
    std::filesystem::remove_all(dir);
}

} // namespace
