#include "output/gnuplot_writer.hpp"

#include "io/spawn.hpp"
#include "output/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <string_view>

namespace csmp::output {

namespace {
// Text as a gnuplot string. Deck text (TITLE, LABEL) is the user's, not commands: gnuplot
// substitutes `...` (a shell command) inside double quotes and processes escapes there, but
// inside single quotes it does neither and '' stands for one quote (gnuplot's "help quotes";
// tests/unit/no_shell_test.cpp). A control character cannot stand inside a quoted string (a
// newline would end the command), so each is spliced in as its own double-quoted octal escape,
// which holds no backquote: 'A'."\n".'B' is a title of two lines (LABEL cards), the `.` being
// gnuplot's string concatenation.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            out += u == '\n' ? std::string("'.\"\\n\".'") : fmt::format("'.\"\\{:03o}\".'", u);
            continue;
        }
        if (c == '\'') out += '\'';
        out += c;
    }
    return out + "'";
}

std::string file_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The shortest text that reads back as `v`, appended without allocating (the data lines are
// written at every step).
void append_number(std::string& out, double v) {
#if defined(__cpp_lib_to_chars)
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0); // "0", never "-0"
    out.append(buf, r.ptr);
#else
    out += exact(v);
#endif
}

std::string figure_key(const std::string& x, const std::vector<PlotVariable>& ys,
                       const std::vector<std::string>& labels) {
    std::string key = x;
    for (const auto& y : ys) {
        key += "|" + y.name;
        if (y.limits)
            key += fmt::format("({},{})", exact(y.limits->first), exact(y.limits->second));
    }
    for (const auto& l : labels)
        key += "\n" + l;
    return key;
}
} // namespace

GnuplotWriter::GnuplotWriter(std::string dir, std::set<std::string> stairs)
    : dir_(std::move(dir)), stairs_(std::move(stairs)) {
    wants_steps_ = true;
    line_.reserve(256);
}

GnuplotWriter::~GnuplotWriter() {
    if (data_) std::fclose(data_);
}

bool GnuplotWriter::writes_file(const std::string& name) {
    // run<R>.dat, run<R>_plot<K>.svg, run<R>_plot<K>.gp: R and K decimal numbers.
    std::size_t at = 0;
    auto word = [&](const char* w) {
        const std::string_view v(w);
        if (name.compare(at, v.size(), v) != 0) return false;
        at += v.size();
        return true;
    };
    auto number = [&] {
        const std::size_t from = at;
        while (at < name.size() && name[at] >= '0' && name[at] <= '9')
            ++at;
        return at > from;
    };
    auto rest = [&](const char* w) { return name.compare(at, std::string::npos, w) == 0; };
    if (!word("run") || !number()) return false;
    if (rest(".dat")) return true;
    return word("_plot") && number() && (rest(".svg") || rest(".gp"));
}

std::string GnuplotWriter::check_available() {
    if (!io::run_program({"gnuplot", "--version"}).ok())
        return "gnuplot is not installed (tools/setup installs Debian's gnuplot-nox)";
    return "";
}

void GnuplotWriter::add_figure(const std::string& stem, const std::string& title,
                               const std::string& x, const std::vector<PlotVariable>& ys,
                               const std::string& name) {
    // The same figure as an earlier run's (a PARAMETER family, a rerun that keeps its OUTPUT
    // cards): this run is one more set of curves in it.
    const std::string key = figure_key(x, ys, {title});
    const std::size_t run = runs_.size() - 1;
    for (auto& f : figures_) {
        if (f.key == key && std::find(f.runs.begin(), f.runs.end(), run) == f.runs.end()) {
            f.runs.push_back(run);
            return;
        }
    }
    figures_.push_back({key, stem, title, x, name, ys, {run}});
}

void GnuplotWriter::begin_run(const RunHeader& h) {
    if (data_) std::fclose(data_); // a run that never ended (not expected)
    Run r;
    r.number = h.run;
    r.label = "run " + std::to_string(h.run) + (h.family.empty() ? "" : ": " + h.family);
    r.title = h.title;
    r.data = fmt::format("{}/run{}.dat", dir_, h.run);
    r.columns = h.names;
    r.columns.insert(r.columns.end(), h.recorded.begin(), h.recorded.end());
    held_.clear();
    for (std::size_t i = 0; i < r.columns.size(); ++i)
        if (stairs_.count(r.columns[i])) held_.push_back(i);
    last_held_.assign(held_.size(), 0.0);
    gap_ = std::min(h.outdel / 16, h.fintim / 16384);
    if (!(gap_ > 0)) gap_ = 0;
    runs_.push_back(r);

    data_ = std::fopen(r.data.c_str(), "w");
    if (!data_) {
        problems_.push_back("cannot write " + r.data);
    } else {
        std::string header = "# " + r.label + "\n# TIME";
        for (const auto& n : r.columns)
            header += " " + n;
        std::fputs((header + "\n").c_str(), data_);
    }

    int k = 0;
    auto stem = [&] { return fmt::format("run{}_plot{}", h.run, ++k); };
    for (const auto& p : h.plots) {
        std::string title;
        for (const auto& l : p.labels)
            title += (title.empty() ? "" : "\n") + l;
        if (p.keyword == "PRTPLT") {
            for (const auto& v : p.vars)
                add_figure(stem(), title, "TIME", {v}, v.name);
            continue;
        }
        std::vector<PlotVariable> ys;
        std::string x = "TIME";
        for (std::size_t i = 0; i < p.vars.size(); ++i) {
            if (p.xyplot && i == 0) {
                x = p.vars[0].name;
                continue;
            }
            if (p.vars[i].name != "TIME") ys.push_back(p.vars[i]);
        }
        if (!ys.empty()) add_figure(stem(), title, x, ys);
    }
    // No OUTPUT or PRTPLT request: the PRINT variables, each in a figure of its own.
    if (h.plots.empty()) {
        for (const auto& n : h.names)
            add_figure(stem(), "", "TIME", {PlotVariable{n, std::nullopt, {}}}, n);
    }
}

void GnuplotWriter::write(double time, const std::vector<double>& values) {
    if (!data_) return;
    line_.clear();
    append_number(line_, time);
    for (double v : values) {
        line_ += ' ';
        append_number(line_, v);
    }
    line_ += '\n';
    std::fwrite(line_.data(), 1, line_.size(), data_);
    written_at_ = time;
    ++runs_.back().rows;
}

bool GnuplotWriter::held_changed(const std::vector<double>& values) {
    bool changed = false;
    for (std::size_t k = 0; k < held_.size(); ++k) {
        const double v = held_[k] < values.size() ? values[held_[k]] : 0.0;
        if (!(v == last_held_[k]) && !(std::isnan(v) && std::isnan(last_held_[k]))) changed = true;
        last_held_[k] = v;
    }
    return changed;
}

void GnuplotWriter::row(double time, const std::vector<double>& values, RowKind) {
    held_changed(values);
    write(time, values); // every row is an accepted step too
}

void GnuplotWriter::step(double time, const std::vector<double>& values) {
    // Every jump of a held variable, and otherwise steps at least gap_ apart.
    if (held_changed(values) || !(time - written_at_ < gap_)) write(time, values);
}

void GnuplotWriter::end_run(const RunEnd&) {
    if (!data_) return;
    const bool bad = std::ferror(data_) != 0;
    if (std::fclose(data_) != 0 || bad) problems_.push_back("cannot write " + runs_.back().data);
    data_ = nullptr;
}

int GnuplotWriter::column(const Run& r, const std::string& name) const {
    if (name == "TIME") return 1;
    auto it = std::find(r.columns.begin(), r.columns.end(), name);
    return it == r.columns.end() ? 0 : 2 + static_cast<int>(it - r.columns.begin());
}

bool GnuplotWriter::close() {
    if (drawn_) return true;
    drawn_ = true;
    if (data_) end_run({});
    for (const auto& f : figures_)
        draw(f);
    return true;
}

void GnuplotWriter::draw(const Figure& f) {
    // The runs with data: a run that failed before its first row has nothing to draw.
    std::vector<const Run*> runs;
    for (std::size_t i : f.runs) {
        if (runs_[i].rows > 0) runs.push_back(&runs_[i]);
    }
    if (runs.empty()) return;
    // The script names its files relative to DIR, where gnuplot runs: no folder name (the
    // user's --plot text) is in it, and `cd DIR && gnuplot run1_plot1.gp` redraws.
    const std::string base = dir_ + "/" + f.stem;
    std::string title = f.title.empty() ? runs.front()->title : f.title;
    if (title.empty()) title = f.name;
    if (title.empty()) title = "CSMP run " + std::to_string(runs.front()->number);

    std::string gp = "set terminal svg size 800,500 dynamic font 'Helvetica,12'\n";
    gp += "set output " + quoted(f.stem + ".svg") + "\n";
    gp += "set title " + quoted(title) + " noenhanced\n";
    gp += "set xlabel " + quoted(f.x) + " noenhanced\n";
    gp += "set grid\nset key outside right top noenhanced\n";
    for (const auto& y : f.ys) {
        if (y.limits) {
            gp += fmt::format("set yrange [{}:{}]\n", exact(y.limits->first),
                              exact(y.limits->second));
            break;
        }
    }
    std::string ylabel;
    for (const auto& y : f.ys)
        ylabel += (ylabel.empty() ? "" : ", ") + y.name;
    gp += "set ylabel " + quoted(ylabel) + " noenhanced\n";

    // One run: a colour per variable, the variables' names in the legend. Several: a colour
    // per run, a dash pattern per variable, "run 2: K = .50000" (with the name when several).
    const bool several = runs.size() > 1;
    std::string plot = "plot ";
    bool first = true;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        for (std::size_t i = 0; i < f.ys.size(); ++i) {
            const int xc = column(*runs[r], f.x), yc = column(*runs[r], f.ys[i].name);
            if (xc == 0 || yc == 0) continue;
            const bool stairs = f.x == "TIME" && stairs_.count(f.ys[i].name) > 0;
            std::string legend = f.ys[i].name;
            if (several)
                legend = f.ys.size() > 1 ? f.ys[i].name + ", " + runs[r]->label : runs[r]->label;
            plot += fmt::format("{}{} using {}:{} with {} lw 2 lc {} dt {} title {}",
                                first ? "" : ", \\\n     ", quoted(file_name(runs[r]->data)), xc,
                                yc, stairs ? "steps" : "lines", several ? r + 1 : i + 1,
                                several ? i + 1 : 1, quoted(legend));
            first = false;
        }
    }
    if (first) return; // no variable of the figure in any run's data
    gp += plot + "\n";
    std::FILE* script = std::fopen((base + ".gp").c_str(), "w");
    if (!script) {
        problems_.push_back("cannot write " + base + ".gp");
        return;
    }
    std::fputs(gp.c_str(), script);
    if (std::fclose(script) != 0) {
        problems_.push_back("cannot write " + base + ".gp");
        return;
    }
    // No shell: the folder and the script's name go to gnuplot as they are.
    const auto ran = io::run_program({"gnuplot", f.stem + ".gp"}, dir_);
    if (!ran.ok())
        problems_.push_back("gnuplot failed on " + base + ".gp: " + ran.output);
    else
        written_.push_back(base + ".svg");
}

} // namespace csmp::output
