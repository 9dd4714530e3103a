// Helpers shared by the unit tests: run the front end on deck text held in a string.
#pragma once

#include "ast/card.hpp"
#include "cards/card_reader.hpp"
#include "diag/diagnostics.hpp"

#include <functional>
#include <map>
#include <string>

#include <vector>

namespace csmp::test {

struct Parsed {
    diag::Sink sink{"test.csmp"};
    cards::Deck deck;
    std::vector<ast::Card> cards;
    [[nodiscard]] std::string diagnostics() const { return diag::format_all(sink); }
};

Parsed parse(const std::string& text);

// One output row of a run, as the writers see it.
struct Row {
    int run = 0;
    double time = 0;
    std::vector<double> values;
};

// Translates and runs a deck in-process; `diagnostics` gets every message (empty when clean).
struct RunResult {
    bool translated = false;
    bool failed = false;
    std::string diagnostics;
    std::vector<Row> rows;            // at print times (k*PRDEL) and the run's end
    std::vector<double> output_times; // output times (k*OUTDEL) and the run's end
    std::vector<std::string> names;
    long passes = 0, steps = 0, rejected = 0;
    long restarts = 0; // CVODE re-initialisations (METHOD STIFF, CVADAMS)
    // Value of column `name` in the last row.
    [[nodiscard]] double last(const std::string& name) const;
};
RunResult run_deck(const std::string& text);
// run_deck, insisting (as a test expectation) that the deck translated and ran to the end.
RunResult run_ok(const std::string& text);
// run_deck, insisting that translation failed with `message` among the diagnostics.
void expect_error(const std::string& text, const std::string& message);
// What `fn` writes on stdout (WRITE records, DEBUG dumps of an in-process run).
std::string captured_stdout(const std::function<void()>& fn);

// The csmp binary run on `deck` (written as d.csmp in a fresh working folder) with `args`
// before the deck's name; `files` are read back from that folder (missing ones read as "").
struct CliResult {
    int code = -1;
    std::string out, err;
    std::map<std::string, std::string> files;
};
CliResult run_cli(const std::string& args, const std::string& deck,
                  const std::vector<std::string>& files = {});
// A bash `script` run in a fresh working folder holding `deck` as d.csmp, with $CSMP the csmp
// binary (for pipes, redirections and signals run_cli cannot express). `code` is the script's
// exit status; out and err what it wrote on stdout and stderr; `files` are read back.
CliResult run_shell(const std::string& script, const std::string& deck,
                    const std::vector<std::string>& files = {});

// A deck's path as a test name: "FOLDER_STEM" with every other character than a letter or digit
// as '_' (decks/analytic/decay_rect.csmp: "analytic_decay_rect").
std::string deck_test_name(const std::string& path);

// Reads a whole file; throws std::runtime_error when it cannot.
std::string read_file(const std::string& path);
// CSV text as rows of cells (a trailing comma is an empty last cell; blank lines are skipped).
std::vector<std::vector<std::string>> read_csv(const std::string& text);
// A csmp --csv file: its header, and its rows as numbers (an empty cell is NaN).
struct NumericCsv {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
};
NumericCsv read_numeric_csv(const std::string& text);

} // namespace csmp::test
