#include "cli/analysis_command.hpp"

#include "api/analysis.hpp"
#include "cli/output_checks.hpp"
#include "io/files.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>

namespace csmp::cli {

AnalysisCommands::AnalysisCommands(CLI::App& app) {
    linearize_ = app.add_subcommand(
        "linearize", "linearize a continuous deck at TIME --at: A, B, C, D and the poles");
    linearize_->add_option("DECK", deck_, "the CSMP deck")->required();
    linearize_->add_option("--input", inputs_, "a variable a perturbation is added to")
        ->required()
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    linearize_->add_option("--output", outputs_, "a variable read")
        ->required()
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    margins_ = app.add_subcommand(
        "margins", "gain, phase, delay and stability margins of the loop opened at a variable");
    margins_->add_option("DECK", deck_, "the CSMP deck")->required();
    margins_->add_option("--open", open_, "the variable the loop is broken at")->required();
    for (auto* sub : {linearize_, margins_}) {
        sub->add_option("--at", at_, "the operating point: the deck run to this TIME (default 0)")
            ->type_name("T");
        sub->add_option("--json", json_, "also write the answer as JSON to FILE");
    }
}

bool AnalysisCommands::chosen() const {
    return linearize_->parsed() || margins_->parsed();
}

namespace {

std::string row(const std::vector<double>& v) {
    std::string s;
    for (double x : v)
        s += fmt::format(" {:>13.6g}", x);
    return s;
}

std::string matrix_text(const char* name, const analysis::Matrix& m,
                        const std::vector<std::string>& rows,
                        const std::vector<std::string>& cols) {
    std::string s = fmt::format("{} ({} x {}):\n{:>10}", name, rows.size(), cols.size(), "");
    for (const auto& c : cols)
        s += fmt::format(" {:>13}", c);
    s += "\n";
    for (std::size_t i = 0; i < rows.size(); ++i)
        s += fmt::format("{:>10}{}\n", rows[i], row(m[i]));
    return s;
}

std::string opt(const std::optional<double>& x, const char* unit) {
    return x ? fmt::format("{:.6g}{}", *x, unit) : std::string("none");
}

int write_json(const std::string& path, const std::string& text) {
    if (path.empty()) return kOk;
    io::AtomicFile f(path);
    if (!f.open()) {
        std::fprintf(stderr, "csmp: error: %s\n", f.error().c_str());
        return kIoError;
    }
    f.write(text);
    if (!f.commit()) {
        std::fprintf(stderr, "csmp: error: %s\n", f.error().c_str());
        return kIoError;
    }
    return kOk;
}

} // namespace

int AnalysisCommands::run(const Loading& how) const {
    // --json may not replace the deck or a file it INCLUDEs (exit 64, nothing written).
    ResultPaths paths;
    paths.inputs.push_back({"the deck", deck_});
    paths.outputs.push_back({"--json", json_});
    if (int refused = refuse_clashes(paths); refused != kOk) return refused;
    int code = kOk;
    auto model = load(deck_, how, code);
    if (!model) return code;
    paths.add_translated(*model);
    if (int refused = refuse_clashes(paths); refused != kOk) return refused;
    if (linearize_->parsed()) {
        const auto a = csmp::linearize(*model, {inputs_, outputs_, {}, at_});
        if (!a.error.empty()) {
            std::fprintf(stderr, "csmp: error: %s\n", a.error.c_str());
            return kUsage;
        }
        const auto& l = a.lin;
        std::string s = fmt::format("LINEARIZATION AT TIME = {} (continuous)\n", l.time);
        s += matrix_text("A", l.A, l.states, l.states) + matrix_text("B", l.B, l.states, l.inputs) +
             matrix_text("C", l.C, l.outputs, l.states) +
             matrix_text("D", l.D, l.outputs, l.inputs);
        double worst = 0;
        for (double r : l.residual)
            worst = std::fmax(worst, std::fabs(r));
        s += fmt::format("derivative residual max |x'| = {:.3g}{}\n", worst,
                         worst > 1e-6 ? " (not an equilibrium)" : "");
        s += fmt::format("EIGENVALUES\n{:>13} {:>13} {:>13} {:>13} {:>13}\n", "Re s", "Im s", "wn",
                         "zeta", "tau");
        for (const auto& e : l.eigenvalues)
            s += fmt::format("{:>13.6g} {:>13.6g} {:>13.6g} {:>13.6g} {:>13.6g}\n", e.re, e.im,
                             e.wn, e.zeta, e.tau);
        std::fputs(s.c_str(), stdout);
        return write_json(json_, csmp::linearization_json(l));
    }
    const auto a = csmp::margins(*model, open_, at_);
    if (!a.error.empty()) {
        std::fprintf(stderr, "csmp: error: %s\n", a.error.c_str());
        return kUsage;
    }
    const auto& m = a.margins;
    std::string s = fmt::format(
        "MARGINS OF THE LOOP OPENED AT {} (TIME = {}; L = -(injection -> computed {}))\n",
        a.lin.inputs[0], a.lin.time, a.lin.inputs[0]);
    s += fmt::format("gain margin       {} ({}) at {}\n", opt(m.gain_margin, ""),
                     opt(m.gain_margin_db, " dB"), opt(m.phase_crossover, " rad/s"));
    s += fmt::format("phase margin      {} at {}\n", opt(m.phase_margin_deg, " deg"),
                     opt(m.gain_crossover, " rad/s"));
    s += fmt::format("delay margin      {}\n", opt(m.delay_margin, " s"));
    s += fmt::format("stability margin  {} at {}\n", opt(m.stability_margin, ""),
                     opt(m.stability_margin_frequency, " rad/s"));
    std::fputs(s.c_str(), stdout);
    return write_json(json_, csmp::margins_json(a));
}

void print_step_info(const Result& result, double from, std::FILE* to) {
    std::fputs(step_info_text(step_info(result, from)).c_str(), to);
}

} // namespace csmp::cli
