// No deck text and no path the user gives reaches a shell or a command substitution
// (issue 24, part G): TITLE and LABEL text is a literal string in the gnuplot script, and
// gnuplot runs without /bin/sh, in the --plot folder. Each test would create a file named
// PWNED* if the text were run as a command (csmp before this fix did: gnuplot substitutes
// backquotes inside double quotes, and popen handed `$(...)` of --plot DIR to /bin/sh).
#include "io/spawn.hpp"
#include "output/gnuplot_writer.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using csmp::test::run_shell;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

#define SKIP_WITHOUT_GNUPLOT()                                                                     \
    if (auto why = csmp::output::GnuplotWriter::check_available(); !why.empty())                   \
    GTEST_SKIP() << "gnuplot missing, --plot not checked: " << why

// `find` lists every PWNED* file under the working folder (the plot folder included, where
// gnuplot runs) in the file `found`; the script's last line says which plots were drawn.
const char* kFind = "\nfind . -name 'PWNED*' > found; ls -d -- \"$plots\"/*.svg\n";

TEST(NoShell, BackquotesInTitleAndLabelsStayText) {
    SKIP_WITHOUT_GNUPLOT();
    // Two figures: one titled by the two LABEL cards after its OUTPUT card (a title of two
    // lines), one by the TITLE card (no LABEL), each holding a backquoted command, $(...) and
    // quotes of both kinds.
    auto r =
        run_shell(std::string("plots=plots; \"$CSMP\" run --plot plots d.csmp > /dev/null") + kFind,
                  "TITLE T `touch PWNED` $(touch PWNED1) it's \"q\" \\n @X\n"
                  "      X = INTGRL(1.0, -X)\n"
                  "      Y = 2.0*X\n"
                  "TIMER FINTIM=1.0, PRDEL=0.5\n"
                  "PRINT X, Y\n"
                  "OUTPUT X\n"
                  "LABEL L1 `touch PWNED3` 'a'\n"
                  "LABEL L2 ``\n"
                  "OUTPUT Y\n"
                  "END\nSTOP\n",
                  {"found", "plots/run1_plot1.svg", "plots/run1_plot2.svg"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.files["found"], "");
    EXPECT_TRUE(has(r.out, "plots/run1_plot1.svg\nplots/run1_plot2.svg\n")) << r.out << r.err;
    // The titles are drawn as written (SVG escapes & < > only; the quotes stay).
    EXPECT_TRUE(has(r.files["plots/run1_plot2.svg"],
                    "<text>T `touch PWNED` $(touch PWNED1) it's \"q\" \\n @X</text>"))
        << r.files["plots/run1_plot2.svg"];
    const std::string& labels = r.files["plots/run1_plot1.svg"];
    EXPECT_TRUE(has(labels, "<text>L1 `touch PWNED3` 'a'</text>")) << labels;
    EXPECT_TRUE(has(labels, "<text>L2 ``</text>")) << labels;
}

const char* kOddFolder = "$(touch PWNED2)`touch PWNED4`;touch PWNED5;\"x";

TEST(NoShell, APlotFolderNameIsNotRunByAShell) {
    SKIP_WITHOUT_GNUPLOT();
    // The folder name as a shell would run it ($(...), backquotes, a ';' and a quote), and
    // a title whose text ends the old double quote.
    auto r = run_shell(std::string("plots='$(touch PWNED2)`touch PWNED4`;touch PWNED5;\"x'\n"
                                   "\"$CSMP\" run --plot \"$plots\" d.csmp > /dev/null") +
                           kFind,
                       "TITLE END\"; system(\"touch PWNED6\n"
                       "      X = INTGRL(1.0, -X)\n"
                       "TIMER FINTIM=1.0, PRDEL=0.5\n"
                       "PRINT X\nOUTPUT X\nEND\nSTOP\n",
                       {"found", kOddFolder + std::string("/run1_plot1.svg")});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.files["found"], "");
    EXPECT_TRUE(has(r.out, kOddFolder + std::string("/run1_plot1.svg\n"))) << r.out << r.err;
    const std::string& svg = r.files[kOddFolder + std::string("/run1_plot1.svg")];
    EXPECT_TRUE(has(svg, "<text>END\"; system(\"touch PWNED6</text>")) << svg;
}

// The script is left for the user: its files are named relative to the plot folder (no
// folder name in it), and `cd DIR && gnuplot run1_plot1.gp` draws the same picture again.
TEST(NoShell, TheScriptNamesItsFilesInItsFolder) {
    SKIP_WITHOUT_GNUPLOT();
    auto r = run_shell("\"$CSMP\" run --plot 'a b/c' d.csmp > /dev/null && "
                       "cp 'a b/c/run1_plot1.svg' first.svg && rm 'a b/c/run1_plot1.svg' && "
                       "cd 'a b/c' && gnuplot run1_plot1.gp",
                       "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5\n"
                       "PRINT X\nEND\nSTOP\n",
                       {"a b/c/run1_plot1.gp", "a b/c/run1_plot1.svg", "first.svg"});
    EXPECT_EQ(r.code, 0) << r.err;
    const std::string& gp = r.files["a b/c/run1_plot1.gp"];
    EXPECT_TRUE(has(gp, "set output 'run1_plot1.svg'\n")) << gp;
    EXPECT_TRUE(has(gp, "plot 'run1.dat' using 1:2")) << gp;
    EXPECT_FALSE(has(gp, "a b")) << gp;
    EXPECT_FALSE(r.files["first.svg"].empty());
    EXPECT_EQ(r.files["a b/c/run1_plot1.svg"], r.files["first.svg"]);
}

// run_program hands its arguments to the program as they are: what a shell would expand
// comes back unchanged, and a program that does not exist is said to be missing.
TEST(NoShell, RunProgramPassesArgumentsVerbatim) {
    const std::string odd = "$(echo no) `echo no` ; | & > x * '\" \\ $HOME";
    const auto s = csmp::io::run_program({"printf", "%s|%s", odd, ""});
    ASSERT_TRUE(s.started) << s.output;
    EXPECT_EQ(s.exit_code, 0);
    EXPECT_EQ(s.output, odd + "|");
    // Its stderr is kept too, and its exit status.
    const auto f = csmp::io::run_program({"ls", "/no/such/folder/csmp"});
    EXPECT_TRUE(f.started);
    EXPECT_NE(f.exit_code, 0);
    EXPECT_TRUE(has(f.output, "/no/such/folder/csmp")) << f.output;
    const auto m = csmp::io::run_program({"csmp-no-such-program-$(x)"});
    EXPECT_FALSE(m.started);
    EXPECT_TRUE(has(m.output, "cannot run csmp-no-such-program-$(x): No such file or directory"))
        << m.output;
}

TEST(NoShell, RunProgramRunsInTheFolderGiven) {
    const auto s = csmp::io::run_program({"pwd"}, "/usr");
    ASSERT_TRUE(s.ok()) << s.output;
    EXPECT_EQ(s.output, "/usr\n");
    const auto bad = csmp::io::run_program({"pwd"}, "/no/such/folder");
    EXPECT_FALSE(bad.ok());
}

TEST(NoShell, ThePlotWritersFileNames) {
    using csmp::output::GnuplotWriter;
    for (const char* yes : {"run1.dat", "run12.dat", "run1_plot1.svg", "run3_plot10.gp"})
        EXPECT_TRUE(GnuplotWriter::writes_file(yes)) << yes;
    for (const char* no : {"run.dat", "run1.csv", "run1_plot.svg", "run1_plot1.svgz", "xrun1.dat",
                           "run1_plot1", "d.csmp", "run1.dat~"})
        EXPECT_FALSE(GnuplotWriter::writes_file(no)) << no;
}

} // namespace
