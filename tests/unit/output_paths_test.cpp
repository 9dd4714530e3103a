// No result file is the deck, a file the deck INCLUDEs, a --load module or another result
// (issue 24, part G): `csmp run d.csmp --csv d.csmp` replaced the deck with its table, and
// `sweep --csv X --summary X` kept only the last. Such a command is refused with exit 64
// before anything runs, and no file changes; the same file is found by device and inode (also
// through symbolic and hard links), a file not made yet by its normalised absolute path.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using csmp::test::run_shell;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

const std::string kDeck = "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5, DELT=0.25\n"
                          "METHOD RECT\nPRINT X\nEND\nSTOP\n";
// RECT, DELT 0.25: X = 0.75^(4 TIME), exact in binary.
const std::string kCsv = "RUN,TIME,X\n1,0,1\n1,0.5,0.5625\n1,1,0.31640625\n";

// Runs `setup`, then csmp with `args`; every file's checksum (the deck's too) is taken before
// and after, and a line "CHANGED" printed when any file was made, removed or changed.
csmp::test::CliResult csmp_in(const std::string& setup, const std::string& args,
                              const std::string& deck = kDeck) {
    return run_shell(setup +
                         "\nsums() { find . -path ./out -prune -o -path ./err -prune -o -type f "
                         "-exec cksum {} + | sort; find . | sort; }\n"
                         "before=$(sums)\n\"$CSMP\" " +
                         args +
                         " > /dev/null; code=$?\n"
                         "[ \"$before\" = \"$(sums)\" ] || echo CHANGED\nexit $code\n",
                     deck);
}

void expect_refused(const std::string& setup, const std::string& args, const std::string& why,
                    const std::string& deck = kDeck) {
    const auto r = csmp_in(setup, args, deck);
    EXPECT_EQ(r.code, 64) << args << "\n" << r.err;
    EXPECT_TRUE(has(r.err, "csmp: error: ")) << r.err;
    EXPECT_TRUE(has(r.err, why + "; nothing was run or written")) << r.err;
    EXPECT_FALSE(has(r.out, "CHANGED")) << args << ": a file was written";
}

TEST(OutputPaths, EveryRunResultOptionIsRefusedOnTheDeck) {
    for (const char* option : {"--csv", "--tsv", "--mat", "--prepar"})
        expect_refused("", std::string("run ") + option + " d.csmp d.csmp",
                       std::string(option) + " 'd.csmp' is the same file as the deck 'd.csmp'");
    expect_refused("", "run --plot d.csmp d.csmp",
                   "--plot 'd.csmp' is the same file as the deck 'd.csmp'");
}

TEST(OutputPaths, TheDeckThroughLinksAndOtherSpellings) {
    expect_refused("ln -s d.csmp soft.csmp", "run --csv soft.csmp d.csmp",
                   "--csv 'soft.csmp' is the same file as the deck 'd.csmp'");
    expect_refused("ln d.csmp hard.csmp", "run --tsv hard.csmp d.csmp",
                   "--tsv 'hard.csmp' is the same file as the deck 'd.csmp'");
    expect_refused("mkdir sub", "run --mat sub/../d.csmp d.csmp",
                   "--mat 'sub/../d.csmp' is the same file as the deck 'd.csmp'");
    expect_refused("", "run --csv \"$PWD/d.csmp\" d.csmp", "is the same file as the deck 'd.csmp'");
}

TEST(OutputPaths, TwoResultsOfOneRunMayNotBeOneFile) {
    expect_refused("", "run --csv o.csv --tsv ./o.csv d.csmp",
                   "--tsv './o.csv' is the same file as --csv 'o.csv'");
    // Not made yet: the same normalised path, also through a folder's symbolic link.
    expect_refused("mkdir a && ln -s a b", "run --csv a/o.csv --mat b/o.csv d.csmp",
                   "--mat 'b/o.csv' is the same file as --csv 'a/o.csv'");
    expect_refused("mkdir a", "run --csv a/../o.csv --prepar o.csv d.csmp",
                   "--prepar 'o.csv' is the same file as --csv 'a/../o.csv'");
    // An existing result through a link.
    expect_refused("echo old > o.csv && ln -s o.csv l.csv", "run --csv o.csv --tsv l.csv d.csmp",
                   "--tsv 'l.csv' is the same file as --csv 'o.csv'");
    // A dangling link leads to the file a write would create.
    expect_refused("ln -s new.csv l.csv", "run --csv new.csv --tsv l.csv d.csmp",
                   "--tsv 'l.csv' is the same file as --csv 'new.csv'");
}

TEST(OutputPaths, PreparsDefaultDataSetIsAResultToo) {
    const std::string prepar = "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5, "
                               "DELT=0.25\nMETHOD RECT\nPRINT X\nPREPAR X\nEND\nSTOP\n";
    expect_refused("", "run --csv d.prepar.csv d.csmp",
                   "PREPAR's data set 'd.prepar.csv' is the same file as --csv 'd.prepar.csv'",
                   prepar);
    // Without a PREPAR card that name is free.
    const auto r = csmp_in("", "run --csv d.prepar.csv d.csmp");
    EXPECT_EQ(r.code, 0) << r.err;
}

TEST(OutputPaths, TheFilesThePlotFolderGets) {
    expect_refused("", "run --plot p --csv p/run1.dat d.csmp",
                   "--csv 'p/run1.dat' is a file --plot 'p' writes");
    expect_refused("mkdir p q && ln -s q r", "run --plot p --tsv r/../p/run2_plot1.svg d.csmp",
                   "--tsv 'r/../p/run2_plot1.svg' is a file --plot 'p' writes");
    // A link in the folder under a name the plots get would write through to the deck.
    expect_refused("mkdir p && ln -s ../d.csmp p/run1.dat", "run --plot p d.csmp",
                   "the deck 'd.csmp' is the file p/run1.dat that --plot 'p' writes");
    expect_refused("mkdir p && ln d.csmp p/run1_plot1.gp", "run --plot p d.csmp",
                   "the deck 'd.csmp' is the file p/run1_plot1.gp that --plot 'p' writes");
    expect_refused("", "run --plot o.csv --csv o.csv d.csmp",
                   "--plot 'o.csv' is the same file as --csv 'o.csv'");
}

TEST(OutputPaths, IncludedFilesAndModulesAreInputs) {
    expect_refused("printf '      X = INTGRL(1.0, -X)\\nEND\\n' > model.csmp",
                   "run --csv model.csmp d.csmp",
                   "--csv 'model.csmp' is the same file as the INCLUDEd file 'model.csmp'",
                   "INCLUDE model.csmp\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT X\nEND\nSTOP\n");
    expect_refused("cp '" CSMP_EXAMPLE_MODULE "' m.so", "run --load ./m.so --csv m.so d.csmp",
                   "--csv 'm.so' is the same file as the --load module './m.so'");
}

TEST(OutputPaths, EverySweepResultOptionIsChecked) {
    const std::string sweep = "sweep --set K=1,2 --quiet ";
    expect_refused("", sweep + "--csv s.csv --summary s.csv d.csmp",
                   "--summary 's.csv' is the same file as --csv 's.csv'");
    expect_refused("", sweep + "--csv s.csv --mat ./s.csv d.csmp",
                   "--mat './s.csv' is the same file as --csv 's.csv'");
    for (const char* option : {"--csv", "--summary", "--mat"})
        expect_refused("", sweep + option + " d.csmp d.csmp",
                       std::string(option) + " 'd.csmp' is the same file as the deck 'd.csmp'");
    expect_refused("printf '      X = INTGRL(1.0, -K*X)\\nEND\\n' > model.csmp",
                   sweep + "--summary model.csmp d.csmp",
                   "--summary 'model.csmp' is the same file as the INCLUDEd file 'model.csmp'",
                   "PARAMETER K=1.0\nINCLUDE model.csmp\nTIMER FINTIM=1.0, PRDEL=0.5\nPRINT "
                   "X\nEND\nSTOP\n");
}

TEST(OutputPaths, MergeMayNotWriteOverAShard) {
    expect_refused("echo 'CASE,X' > s1.csv && echo 'CASE,X' > s2.csv",
                   "merge -o ./s1.csv s1.csv s2.csv",
                   "--output './s1.csv' is the same file as the shard 's1.csv'");
}

// What is not a clash: distinct files, and devices shared (written through, never replaced).
TEST(OutputPaths, DistinctFilesAndSharedDevicesRun) {
    const auto r = csmp_in("mkdir a", "run --csv a/o.csv --tsv o.csv d.csmp");
    EXPECT_EQ(r.code, 0) << r.err;
    auto dev = run_shell("\"$CSMP\" run --csv /dev/null --tsv /dev/null d.csmp > /dev/null && "
                         "\"$CSMP\" run --csv o.csv d.csmp > /dev/null",
                         kDeck, {"o.csv"});
    EXPECT_EQ(dev.code, 0) << dev.err;
    EXPECT_EQ(dev.files["o.csv"], kCsv);
}

} // namespace
