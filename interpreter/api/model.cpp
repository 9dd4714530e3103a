// Model: translation, and what it found (messages, data values, the sort, FUNCTION values).
#include "api/bundled_modules.hpp"
#include "api/csmp.hpp"
#include "api/messages.hpp"
#include "io/files.hpp"
#include "output/csv_writer.hpp"
#include "output/number_format.hpp"
#include "pipeline/pipeline.hpp"
#include "run/vm.hpp"
#include "stdlib/native_loader.hpp"
#include "stdlib/registry.hpp"

#include <cctype>
#include <filesystem>

namespace csmp {

namespace {

std::string upper(std::string s) {
    for (auto& c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string normal(const std::string& path) {
    return std::filesystem::path(path).lexically_normal().string();
}

pipeline::Options stage_options(const TranslateOptions& o) {
    pipeline::Options p;
    std::map<std::string, std::string> files;
    for (const auto& [path, text] : o.files)
        files[normal(path)] = text;
    const bool disk = o.read_disk;
    p.read = [files = std::move(files), disk](const std::string& path,
                                              std::string& why) -> std::optional<std::string> {
        if (auto it = files.find(normal(path)); it != files.end()) return it->second;
        if (disk) return io::read_text_file(path, why);
        why = "No such file in the deck's file set";
        return std::nullopt;
    };
    p.fortran = o.fortran;
    p.exact_samples = o.exact_samples;
    for (const auto& [name, value] : o.set)
        p.set[upper(name)] = value;
    p.limits = o.limits;
    p.native = api::bundled_module;
    p.compile = o.compile;
    p.compile_options.cache_dir = o.compile_cache;
    p.compile_options.cancel = o.compile_cancel;
    return p;
}

} // namespace

Model Model::translate(const std::string& text, const std::string& file,
                       const TranslateOptions& options) {
    std::shared_ptr<const pipeline::Translation> t =
        pipeline::translate(text, file, stage_options(options));
    Model m(t);
    for (const auto& d : t->sink.all())
        m.messages_.push_back(api::to_message(d, t->sink));
    return m;
}

Model Model::load(const std::string& path, TranslateOptions options) {
    std::string why;
    const auto text = io::read_text_file(path, why);
    if (!text) {
        auto t = std::make_shared<pipeline::Translation>(path, options.limits.diagnostics);
        t->sink.error({}, "cannot read deck '" + path + "': " + why);
        Model m(t);
        m.messages_.push_back(api::to_message(t->sink.all().back(), t->sink));
        return m;
    }
    options.read_disk = true;
    return translate(*text, path, options);
}

bool Model::ok() const {
    return t_->ok;
}
const std::string& Model::file() const {
    return t_->model.file;
}
const std::vector<Message>& Model::messages() const {
    return messages_;
}
std::size_t Model::error_count() const {
    return t_->sink.error_count();
}
std::size_t Model::run_count() const {
    return t_->runs.size();
}

std::string Model::messages_text(bool notes) const {
    std::string out;
    for (const auto& m : messages_) {
        if (m.severity == Severity::Note && !notes) continue;
        out += m.formatted;
    }
    return out + diag::dropped_line(t_->sink);
}

CompileReport Model::compiled() const {
    CompileReport r;
    if (!t_->native) return r;
    const auto& n = *t_->native;
    r.compiled = true;
    r.cached = n.cached;
    r.milliseconds = n.milliseconds;
    r.library = n.library_path;
    r.programs = n.programs;
    r.instructions = n.instructions;
    return r;
}

std::vector<DataValue> Model::parameters() const {
    std::vector<DataValue> out;
    if (t_->model.runs.empty()) return out;
    // A name given twice (an INCLUDEd listing's value, then the deck's own) is listed once,
    // at its first place, with the value and card that take effect: the last.
    std::map<std::string, std::size_t> index;
    for (const auto& d : t_->model.runs.front().data) {
        if (d.values.empty()) continue;
        const auto where = t_->sink.origin(d.loc.line);
        DataValue v{d.name,   d.keyword,  d.values.front(),
                    d.values, where.file, d.loc.line > 0 ? where.line : 0,
                    d.loc.col};
        if (auto it = index.find(d.name); it != index.end()) {
            out[it->second] = std::move(v);
            continue;
        }
        index.emplace(d.name, out.size());
        out.push_back(std::move(v));
    }
    return out;
}

std::vector<std::string> Model::print_variables() const {
    std::vector<std::vector<std::string>> lists;
    for (const auto& rc : t_->runs)
        lists.push_back(rc.print);
    return output::CsvWriter::union_of(lists);
}

std::vector<std::string> Model::range_variables() const {
    std::vector<std::vector<std::string>> lists;
    for (const auto& rc : t_->runs)
        lists.push_back(rc.range);
    return output::CsvWriter::union_of(lists);
}

std::vector<Message> Model::check_overrides(const std::map<std::string, double>& set_in) const {
    std::vector<Message> out;
    if (!t_->ok) return out;
    diag::Sink sink(t_->model.file, t_->limits.diagnostics);
    std::map<std::string, double> set = t_->set;
    for (const auto& [name, value] : set_in)
        set[upper(name)] = value;
    (void)run::plan_runs(t_->model, sink, set, t_->limits);
    for (const auto& d : sink.all()) {
        if (d.severity == diag::Severity::Error) out.push_back(api::to_message(d, t_->sink));
    }
    return out;
}

std::string Model::sort_listing() const {
    if (!t_->ok) return "";
    return pipeline::output_variable_sequence(*t_);
}

Evaluation Model::evaluate(const std::string& name_in, const std::vector<double>& args) const {
    Evaluation e;
    auto refuse = [&e](std::string why, bool runtime = false) {
        e.why = std::move(why);
        e.runtime_failure = runtime;
        return e;
    };
    if (!t_->ok) return refuse("the deck did not translate");
    const std::string name = upper(name_in);
    const auto& lowered = t_->lowered;
    if (auto it = lowered.function_ids.find(name); it != lowered.function_ids.end()) {
        const auto& f = lowered.functions[it->second];
        if (args.size() != f.params.size())
            return refuse("FUNCTION " + name + " takes " + std::to_string(f.params.size()) +
                          " arguments, " + std::to_string(args.size()) + " given");
        std::vector<double> v = lowered.initial_values;
        for (std::size_t k = 0; k < args.size(); ++k)
            v[f.params[k]] = args[k];
        std::vector<run::RuntimeTable> tables;
        run::Machine m{v.data(), &tables, &lowered.functions, false, false};
        m.budget = t_->limits.loop_instructions;
        run::execute(f.code, m);
        if (m.runaway)
            return refuse("FUNCTION " + name + " ran past " +
                              std::to_string(t_->limits.loop_instructions) +
                              " instructions in loops; it looks endless (a loop that needs more "
                              "may be given it with --loop-budget N)",
                          true);
        if (m.bad_array)
            return refuse("FUNCTION " + name + ": subscript " + output::exact(m.bad_index) +
                              " is outside " + m.bad_array->name + "(1-" +
                              std::to_string(m.bad_array->size) + ")",
                          true);
        e.value = v[f.result];
        return e;
    }
    const stdlib::Builtin* b = stdlib::find(name);
    const int n = static_cast<int>(args.size());
    if (!b || !b->fn || b->implicit != stdlib::kNone)
        return refuse("'" + name + "' is not a FUNCTION of the deck nor a pure built-in");
    if (n < b->min_args || (b->max_args >= 0 && n > b->max_args))
        return refuse(name + ": wrong number of arguments (" + std::to_string(n) + ")");
    e.value = b->fn(args.data(), n);
    return e;
}

std::string load_native_module(const std::string& path) {
    return stdlib::load_module(path);
}

} // namespace csmp
