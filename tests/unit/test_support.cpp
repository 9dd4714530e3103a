#include "test_support.hpp"

#include "parse/card_parser.hpp"
#include "pipeline/pipeline.hpp"
#include "run/simulation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace csmp::test {

Parsed parse(const std::string& text) {
    Parsed p;
    p.deck = cards::read_cards(text, "test.csmp", p.sink);
    p.cards = parse::parse_cards(p.deck, p.sink);
    return p;
}

namespace {
class Capture final : public output::Writer {
  public:
    explicit Capture(RunResult& r) : r_(r) {}
    void begin_run(const output::RunHeader& h) override {
        run_ = h.run;
        r_.names = h.names;
    }
    // Print rows as `rows` (what the CSV holds); the times of every output row as `output_times`.
    void row(double t, const std::vector<double>& v, output::RowKind kind) override {
        if (kind.printed) r_.rows.push_back({run_, t, v});
        if (kind.output) r_.output_times.push_back(t);
    }
    void end_run(const output::RunEnd&) override {}

  private:
    RunResult& r_;
    int run_ = 0;
};
} // namespace

double RunResult::last(const std::string& name) const {
    auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end() || rows.empty()) throw std::runtime_error("no column " + name);
    return rows.back().values[static_cast<std::size_t>(it - names.begin())];
}

RunResult run_deck(const std::string& text) {
    RunResult r;
    auto t = pipeline::translate(text, "test.csmp");
    r.diagnostics = diag::format_all(t->sink);
    if (!t->ok) return r;
    r.translated = true;
    Capture cap(r);
    std::vector<output::Writer*> writers{&cap};
    run::Simulator sim(t->lowered);
    for (const auto& rc : t->runs) {
        auto out = sim.run(rc, writers);
        r.passes += out.stats.passes;
        r.steps += out.stats.steps;
        r.rejected += out.stats.rejected;
        if (out.stats.cvode) r.restarts += out.stats.cvode->restarts;
        if (out.failure) {
            r.failed = true;
            r.diagnostics += out.failure->message;
            break;
        }
    }
    return r;
}

RunResult run_ok(const std::string& text) {
    auto r = run_deck(text);
    EXPECT_TRUE(r.translated) << r.diagnostics << "\n--- deck:\n" << text;
    EXPECT_FALSE(r.failed) << r.diagnostics << "\n--- deck:\n" << text;
    return r;
}

void expect_error(const std::string& text, const std::string& message) {
    auto r = run_deck(text);
    EXPECT_FALSE(r.translated) << "expected: " << message;
    EXPECT_NE(r.diagnostics.find(message), std::string::npos)
        << "expected: " << message << "\ngot:\n"
        << r.diagnostics;
}

std::string captured_stdout(const std::function<void()>& fn) {
    std::fflush(stdout);
    char path[] = "/tmp/csmp_test_stdoutXXXXXX";
    const int fd = ::mkstemp(path);
    if (fd < 0) return "(mkstemp failed)";
    const int saved = ::dup(1);
    ::dup2(fd, 1);
    fn();
    std::fflush(stdout);
    ::dup2(saved, 1);
    ::close(saved);
    ::close(fd);
    std::string out = read_file(path);
    ::unlink(path);
    return out;
}

CliResult run_cli(const std::string& args, const std::string& deck,
                  const std::vector<std::string>& files) {
    return run_shell("\"$CSMP\" " + args + " d.csmp", deck, files);
}

CliResult run_shell(const std::string& script, const std::string& deck,
                    const std::vector<std::string>& files) {
    static int serial = 0;
    const auto dir = std::filesystem::temp_directory_path() /
                     ("csmp_sh_" + std::to_string(::getpid()) + "_" + std::to_string(++serial));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "d.csmp") << deck;
    std::ofstream(dir / "script.sh") << script;
    const std::string cmd =
        "cd '" + dir.string() + "' && CSMP='" CSMP_BINARY "' bash script.sh > out 2> err";
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file((dir / "out").string());
    r.err = read_file((dir / "err").string());
    for (const auto& f : files)
        r.files[f] = std::filesystem::exists(dir / f) ? read_file((dir / f).string()) : "";
    std::filesystem::remove_all(dir);
    return r;
}

std::string deck_test_name(const std::string& path) {
    const std::filesystem::path p(path);
    std::string name = p.parent_path().filename().string() + "_" + p.stem().string();
    for (auto& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

std::string read_file(const std::string& path) {

    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::vector<std::string>> read_csv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream ls(line);
        while (std::getline(ls, cell, ','))
            cells.push_back(cell);
        if (line.back() == ',') cells.emplace_back();
        rows.push_back(cells);
    }
    return rows;
}

NumericCsv read_numeric_csv(const std::string& text) {
    NumericCsv c;
    auto cells = read_csv(text);
    if (cells.empty()) return c;
    c.header = cells.front();
    for (std::size_t r = 1; r < cells.size(); ++r) {
        std::vector<double> row;
        for (const auto& cell : cells[r])
            row.push_back(cell.empty() ? NAN : std::stod(cell));
        c.rows.push_back(std::move(row));
    }
    return c;
}

} // namespace csmp::test
