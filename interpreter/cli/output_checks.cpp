#include "cli/output_checks.hpp"

#include "cli/common.hpp"
#include "output/gnuplot_writer.hpp"
#include "pipeline/pipeline.hpp"

#include <cstdio>
#include <set>

namespace csmp::cli {

void ResultPaths::add_translated(const Model& model, const std::string& prepar_default) {
    const auto& t = model.translation();
    // Every line of the expanded deck knows the file it came from (Sink::origin).
    std::set<std::string> files;
    for (std::size_t line = 1; line <= t.deck.lines.size(); ++line)
        files.insert(t.sink.origin(static_cast<int>(line)).file);
    for (const auto& f : files) {
        if (f != model.file()) inputs.push_back({"the INCLUDEd file", f});
    }
    if (!prepar_default.empty()) {
        for (const auto& r : t.runs) {
            if (r.prepar.empty()) continue;
            outputs.push_back({"PREPAR's data set", prepar_default});
            break;
        }
    }
}

std::string ResultPaths::clash() const {
    std::vector<io::OutputFolder> folders;
    if (!plot_dir.empty())
        folders.push_back({{"--plot", plot_dir}, &output::GnuplotWriter::writes_file});
    return io::clashing_paths(inputs, outputs, folders);
}

int refuse_clashes(const ResultPaths& paths, bool quiet) {
    const auto why = paths.clash();
    if (why.empty()) return kOk;
    if (!quiet) std::fprintf(stderr, "csmp: error: %s; nothing was run or written\n", why.c_str());
    return kUsage;
}

} // namespace csmp::cli
