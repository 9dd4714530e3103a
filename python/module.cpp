// _csmp: the Python binding of csmp's library API (interpreter/api/csmp.hpp and the sweep
// runner). The package csmp (python/csmp/__init__.py) wraps it: models, runs and their
// arrays, deck errors as exceptions, sweeps as DataFrames, Dask. Every translation and run
// releases the GIL, so threads run models at once; the objects returned own their data.
#include "api/csmp.hpp"
#include "deck_files.hpp"
#include "sweep/plan.hpp"
#include "sweep/runner.hpp"
#include "sweep/tables.hpp"
#include "worker.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <memory>

namespace py = pybind11;

namespace {

py::array_t<double> array(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

py::array_t<bool> mask(const std::vector<bool>& v) {
    py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
    auto* p = a.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i)
        p[i] = v[i];
    return a;
}

// A run's values as a (rows, names) matrix.
py::array_t<double> matrix(const csmp::RunData& r) {
    const std::size_t rows = r.time.size(), cols = r.columns.size();
    py::array_t<double> a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t c = 0; c < cols; ++c)
        for (std::size_t k = 0; k < rows; ++k)
            m(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(c)) =
                k < r.columns[c].size() ? r.columns[c][k] : NAN;
    return a;
}

// A CancelToken: set from any thread, it stops the runs and sweeps given it (worker.hpp).
struct CancelToken {
    std::shared_ptr<std::atomic<bool>> flag = std::make_shared<std::atomic<bool>>(false);
};

const std::atomic<bool>* flag_of(const std::optional<CancelToken>& token) {
    return token ? token->flag.get() : nullptr;
}

const char* status_name(csmp::RunStatus s) {
    switch (s) {
    case csmp::RunStatus::Ok: return "ok";
    case csmp::RunStatus::ModelError: return "model_error";
    case csmp::RunStatus::Failed: return "failed";
    case csmp::RunStatus::Interrupted: return "interrupted";
    case csmp::RunStatus::OutputError: return "output_error";
    }
    return "?";
}

csmp::TranslateOptions options(const std::map<std::string, std::string>& files, bool read_disk,
                               bool fortran, const std::map<std::string, double>& set, bool compile,
                               const std::string& compile_cache, std::optional<double> max_steps,
                               std::optional<std::int64_t> loop_budget) {
    csmp::TranslateOptions o;
    o.files = files;
    o.read_disk = read_disk;
    o.fortran = fortran;
    o.set = set;
    o.compile = compile;
    o.compile_cache = compile_cache;
    if (max_steps) o.limits.steps = *max_steps;
    if (loop_budget) o.limits.loop_instructions = *loop_budget;
    return o;
}

// The case values of a plan as a (cases, names) matrix, and back.
py::array_t<double> cases_matrix(const csmp::sweep::Plan& p) {
    py::array_t<double> a(
        {static_cast<py::ssize_t>(p.cases.size()), static_cast<py::ssize_t>(p.names.size())});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < p.cases.size(); ++i)
        for (std::size_t j = 0; j < p.names.size(); ++j)
            m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = p.cases[i][j];
    return a;
}

py::tuple plan(const std::vector<std::string>& axes, std::size_t samples, std::uint64_t seed,
               std::size_t max_cases) {
    csmp::sweep::Spec spec;
    for (const auto& text : axes) {
        csmp::sweep::Axis a;
        if (auto why = csmp::sweep::parse_axis(text, a); !why.empty()) throw py::value_error(why);
        spec.axes.push_back(std::move(a));
    }
    spec.samples = samples;
    spec.seed = seed;
    csmp::sweep::Plan p;
    if (auto why = csmp::sweep::make_plan(spec, p, max_cases); !why.empty())
        throw py::value_error(why);
    return py::make_tuple(p.names, cases_matrix(p));
}

// Runs cases [first, last) of (names, cases) on `jobs` threads: the long table and the
// summary as matrices, with the summary's text columns as lists.
py::dict sweep_table(const csmp::Model& model, const std::vector<std::string>& names,
                     py::array_t<double, py::array::c_style | py::array::forcecast> cases,
                     std::size_t first, std::size_t last, unsigned jobs,
                     const std::optional<CancelToken>& token) {
    if (cases.ndim() != 2 || static_cast<std::size_t>(cases.shape(1)) != names.size())
        throw py::value_error("cases must be a (cases, names) matrix");
    csmp::sweep::Plan p;
    for (const auto& n : names) {
        std::string u;
        for (char c : n)
            u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        p.names.push_back(u);
    }
    const auto c = cases.unchecked<2>();
    p.cases.assign(static_cast<std::size_t>(cases.shape(0)), std::vector<double>(names.size()));
    for (std::size_t i = 0; i < p.cases.size(); ++i)
        for (std::size_t j = 0; j < names.size(); ++j)
            p.cases[i][j] = c(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j));
    if (!model.ok()) throw py::value_error("the model did not translate");
    if (auto errors = csmp::sweep::refusal(model, p); !errors.empty())
        throw py::value_error(errors.front().formatted);
    const auto layout = csmp::sweep::Layout::of(model, p);
    std::vector<double> table;
    std::size_t rows = 0;
    std::vector<std::vector<double>> summary;
    std::vector<std::string> status, finish, message;
    std::atomic<bool> cancel{false};
    csmp::python::without_gil(cancel, flag_of(token), [&] {
        csmp::sweep::RunnerOptions o;
        o.cancel = &cancel;
        o.jobs = jobs;
        o.first = first;
        o.last = last;
        o.deliver = [&](csmp::sweep::CaseOutcome&& oc) {
            rows += csmp::sweep::long_rows(layout, oc, table);
            for (const auto& s : csmp::sweep::summarise(layout, oc)) {
                summary.push_back(s.numeric());
                status.emplace_back(csmp::sweep::status_name(s.status));
                finish.push_back(s.finish);
                message.push_back(s.message);
            }
        };
        csmp::sweep::run_cases(model, p, o);
    });
    const auto columns = layout.long_columns();
    py::array_t<double> data(
        {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns.size())});
    std::copy(table.begin(), table.end(), data.mutable_data());
    const auto scols = layout.summary_numeric_columns();
    py::array_t<double> sdata(
        {static_cast<py::ssize_t>(summary.size()), static_cast<py::ssize_t>(scols.size())});
    for (std::size_t i = 0; i < summary.size(); ++i)
        std::copy(summary[i].begin(), summary[i].end(), sdata.mutable_data() + i * scols.size());
    py::dict d;
    d["columns"] = columns;
    d["data"] = data;
    d["summary_columns"] = scols;
    d["summary"] = sdata;
    d["status"] = status;
    d["finish"] = finish;
    d["message"] = message;
    return d;
}

} // namespace

PYBIND11_MODULE(_csmp, m) {
    m.doc() = "csmp's library API (use the csmp package, which wraps this module)";
    csmp::python::install_exit_hook(m);

    py::class_<CancelToken>(m, "CancelToken",
                            "Stops the runs and sweeps given it, from any thread: cancel()")
        .def(py::init<>())
        .def(
            "cancel", [](const CancelToken& t) { t.flag->store(true); },
            "stop them at the end of their current step (a sweep starts no other case); "
            "for good: a cancelled token stays cancelled")
        .def_property_readonly("cancelled", [](const CancelToken& t) { return t.flag->load(); })
        .def("__repr__", [](const CancelToken& t) {
            return std::string("<csmp.CancelToken ") +
                   (t.flag->load() ? "cancelled" : "not cancelled") + ">";
        });

    py::class_<csmp::Message>(m, "Message", "One diagnostic: where, what, the card.")
        .def_property_readonly(
            "severity",
            [](const csmp::Message& x) {
                return x.severity == csmp::Severity::Error     ? "error"
                       : x.severity == csmp::Severity::Warning ? "warning"
                                                               : "note";
            },
            "'error', 'warning' or 'note'")
        .def_readonly("file", &csmp::Message::file, "the file the card is written in")
        .def_readonly("line", &csmp::Message::line, "its line there (0: no line)")
        .def_readonly("column", &csmp::Message::column, "1-based column (0: none)")
        .def_readonly("message", &csmp::Message::message, "the message alone")
        .def_readonly("card", &csmp::Message::card, "the card as written")
        .def_readonly("formatted", &csmp::Message::formatted,
                      "file:line:col: error: message, the card and a caret, as the CLI prints")
        .def("__str__", [](const csmp::Message& x) { return x.formatted; })
        .def("__repr__", [](const csmp::Message& x) {
            return "<csmp.Message " + x.formatted.substr(0, x.formatted.find('\n')) + ">";
        });

    py::class_<csmp::DataValue>(m, "DataValue", "A PARAMETER, CONSTANT or INCON value.")
        .def_readonly("name", &csmp::DataValue::name)
        .def_readonly("kind", &csmp::DataValue::kind, "'PARAMETER', 'CONSTANT' or 'INCON'")
        .def_readonly("value", &csmp::DataValue::value, "the value (a list's first)")
        .def_readonly("values", &csmp::DataValue::values, "every value of a multi-valued list")
        .def_readonly("file", &csmp::DataValue::file)
        .def_readonly("line", &csmp::DataValue::line)
        .def_readonly("column", &csmp::DataValue::column)
        .def("__repr__", [](const csmp::DataValue& v) {
            return "<csmp.DataValue " + v.kind + " " + v.name + "=" + std::to_string(v.value) + ">";
        });

    py::class_<csmp::RangeValue>(m, "RangeValue", "A RANGE variable's extremes in a run.")
        .def_readonly("name", &csmp::RangeValue::name)
        .def_readonly("min", &csmp::RangeValue::min)
        .def_readonly("min_time", &csmp::RangeValue::min_time)
        .def_readonly("max", &csmp::RangeValue::max)
        .def_readonly("max_time", &csmp::RangeValue::max_time);

    py::class_<csmp::RunData>(m, "Run", "One run's recorded values: a value per output row.")
        .def_readonly("number", &csmp::RunData::number)
        .def_readonly("title", &csmp::RunData::title)
        .def_readonly("family", &csmp::RunData::family,
                      "what differs in this run ('K = .50000'), else ''")
        .def_readonly("method", &csmp::RunData::method)
        .def_readonly("names", &csmp::RunData::names,
                      "the PRINT variables, then those only plotted or prepared")
        .def_readonly("printed", &csmp::RunData::printed, "names[:printed] are printed")
        .def_readonly("stairs", &csmp::RunData::stairs, "names held between samples")
        .def_property_readonly(
            "time", [](const csmp::RunData& r) { return array(r.time); },
            "TIME at every output row (a NumPy array)")
        .def_property_readonly("values", &matrix, "a (rows, names) NumPy array")
        .def_property_readonly(
            "print_row", [](const csmp::RunData& r) { return mask(r.print_row); },
            "rows at a print time (the CSV's rows)")
        .def_property_readonly("output_row",
                               [](const csmp::RunData& r) { return mask(r.output_row); })
        .def(
            "column",
            [](const csmp::RunData& r, const std::string& name) {
                const auto* c = r.column(name);
                if (!c) throw py::key_error(name + " is not recorded in this run");
                return array(*c);
            },
            py::arg("name"), "a variable's values at every output row")
        .def_readonly("finish_variable", &csmp::RunData::finish_variable,
                      "the variable that ended the run ('TIME' at FINTIM)")
        .def_readonly("finish_value", &csmp::RunData::finish_value)
        .def_readonly("end_time", &csmp::RunData::end_time)
        .def_readonly("ranges", &csmp::RunData::ranges)
        .def_readonly("steps", &csmp::RunData::steps)
        .def_readonly("rejected", &csmp::RunData::rejected)
        .def_readonly("passes", &csmp::RunData::passes)
        .def_readonly("milliseconds", &csmp::RunData::milliseconds);

    py::class_<csmp::Result>(m, "Result", "What a call of Model.run gives.")
        .def_property_readonly(
            "status", [](const csmp::Result& r) { return status_name(r.status); },
            "'ok', 'model_error', 'failed', 'interrupted', 'output_error'")
        .def_readonly("exit_code", &csmp::Result::exit_code, "as the CLI's: 0, 65, 70, 74")
        .def_readonly("runs", &csmp::Result::runs)
        .def_readonly("messages", &csmp::Result::messages)
        .def_readonly("failure", &csmp::Result::failure, "the runtime failure, or None")
        .def_readonly("listing", &csmp::Result::listing,
                      "the print tables, printer plots, WRITE and DEBUG output")
        .def_readonly("csv", &csmp::Result::csv, "the text (a str) `csmp run --csv` writes")
        .def_readonly("interrupted_at", &csmp::Result::interrupted_at,
                      "'run 1 stopped at TIME=2.5' when cancelled, else ''");

    py::class_<csmp::Model>(m, "Model", "A translated deck (immutable; thread-safe).")
        .def_property_readonly("ok", &csmp::Model::ok)
        .def_property_readonly("file", &csmp::Model::file)
        .def_property_readonly("messages", &csmp::Model::messages)
        .def("messages_text", &csmp::Model::messages_text, py::arg("notes") = true)
        .def_property_readonly("run_count", &csmp::Model::run_count)
        .def_property_readonly("parameters", &csmp::Model::parameters)
        .def_property_readonly("sort_listing", &csmp::Model::sort_listing)
        .def_property_readonly("print_variables", &csmp::Model::print_variables)
        .def_property_readonly("range_variables", &csmp::Model::range_variables)
        .def_property_readonly("compiled",
                               [](const csmp::Model& x) {
                                   const auto c = x.compiled();
                                   py::dict d;
                                   d["compiled"] = c.compiled;
                                   d["cached"] = c.cached;
                                   d["milliseconds"] = c.milliseconds;
                                   d["library"] = c.library;
                                   d["programs"] = c.programs;
                                   d["instructions"] = c.instructions;
                                   return d;
                               })
        .def(
            "run",
            [](const csmp::Model& x, const std::map<std::string, double>& set, bool listing,
               bool locate_finish, std::optional<std::int64_t> loop_budget,
               const std::optional<CancelToken>& token) {
                csmp::RunOptions o;
                o.set = set;
                o.listing_text = listing;
                o.locate_finish = locate_finish;
                o.loop_budget = loop_budget;
                std::atomic<bool> cancel{false};
                o.cancel = &cancel;
                csmp::Result r;
                csmp::python::without_gil(cancel, flag_of(token), [&] { r = x.run(o); });
                return r;
            },
            py::arg("set") = std::map<std::string, double>{}, py::arg("listing") = true,
            py::arg("locate_finish") = false, py::arg("loop_budget") = py::none(),
            py::arg("cancel") = py::none())
        .def(
            "evaluate",
            [](const csmp::Model& x, const std::string& name, const std::vector<double>& args) {
                csmp::Evaluation e;
                // Bounded by its loop budget; a thread per call would cost more than it.
                csmp::python::briefly_without_gil([&] { e = x.evaluate(name, args); });
                if (!e.value) throw py::value_error(e.why);
                return *e.value;
            },
            py::arg("name"), py::arg("args"));

    m.def(
        "translate",
        [](const std::string& text, const std::string& file,
           const std::map<std::string, std::string>& files, bool read_disk, bool fortran,
           const std::map<std::string, double>& set, bool compile, const std::string& compile_cache,
           std::optional<double> max_steps, std::optional<std::int64_t> loop_budget) {
            auto o = options(files, read_disk, fortran, set, compile, compile_cache, max_steps,
                             loop_budget);
            std::atomic<bool> cancel{false};
            o.compile_cancel = &cancel; // Ctrl-C or the exit stops a compiler that runs
            std::optional<csmp::Model> model;
            csmp::python::without_gil(
                cancel, nullptr, [&] { model.emplace(csmp::Model::translate(text, file, o)); });
            return std::move(*model);
        },
        py::arg("text"), py::arg("file"), py::arg("files"), py::arg("read_disk"),
        py::arg("fortran"), py::arg("set"), py::arg("compile"), py::arg("compile_cache"),
        py::arg("max_steps"), py::arg("loop_budget"));
    m.def(
        "load",
        [](const std::string& path, bool fortran, const std::map<std::string, double>& set,
           bool compile, const std::string& compile_cache, std::optional<double> max_steps,
           std::optional<std::int64_t> loop_budget) {
            auto o =
                options({}, true, fortran, set, compile, compile_cache, max_steps, loop_budget);
            std::atomic<bool> cancel{false};
            o.compile_cancel = &cancel;
            std::optional<csmp::Model> model;
            csmp::python::without_gil(cancel, nullptr,
                                      [&] { model.emplace(csmp::Model::load(path, o)); });
            return std::move(*model);
        },
        py::arg("path"), py::arg("fortran"), py::arg("set"), py::arg("compile"),
        py::arg("compile_cache"), py::arg("max_steps"), py::arg("loop_budget"));
    m.def("plan", &plan, py::arg("axes"), py::arg("samples"), py::arg("seed"),
          py::arg("max_cases"));
    m.def("sweep_table", &sweep_table, py::arg("model"), py::arg("names"), py::arg("cases"),
          py::arg("first"), py::arg("last"), py::arg("jobs"), py::arg("cancel") = py::none());
    m.def(
        "read_deck",
        [](const std::string& path, std::size_t max_cards) -> py::object {
            std::optional<csmp::python::DeckFiles> d;
            csmp::python::briefly_without_gil(
                [&] { d = csmp::python::read_deck_files(path, max_cards); });
            if (!d) return py::none();
            return py::make_tuple(d->text, d->files);
        },
        py::arg("path"), py::arg("max_cards"),
        "(the deck's text, {INCLUDEd path: text}), or None when the deck cannot be read");
    m.attr("included_cards") = csmp::Limits{}.included_cards;
    m.def("load_native_module", &csmp::load_native_module, py::arg("path"));
    m.attr("__version__") = CSMP_VERSION;
}
