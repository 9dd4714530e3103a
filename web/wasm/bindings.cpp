// The WebAssembly module's four functions (web/wasm/README.md): JSON text in, JSON text out,
// over the library API (interpreter/api/csmp.hpp), so the page's worker and node's tests never
// hold a C++ object and nothing outlives a call.
#include "api/csmp.hpp"
#include "api/explain.hpp"

#include <emscripten.h>
#include <emscripten/bind.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

namespace {

using nlohmann::json;

// The worker's progress hook (a run cannot read messages while it goes on). The body is JavaScript
// formatted as C++: `==`, never `===` (clang-format splits it into `== =`).
EM_JS(void, report_progress, (int run, double time, double fintim), {
    if (typeof globalThis.csmpProgress == 'function') globalThis.csmpProgress(time, fintim, run);
});

const char* severity_name(csmp::Severity s) {
    switch (s) {
    case csmp::Severity::Error: return "error";
    case csmp::Severity::Warning: return "warning";
    case csmp::Severity::Note: return "note";
    }
    return "error";
}

json messages_json(const std::vector<csmp::Message>& list) {
    json out = json::array();
    for (const auto& m : list) {
        out.push_back({{"severity", severity_name(m.severity)},
                       {"file", m.file},
                       {"line", m.line},
                       {"column", m.column},
                       {"message", m.message},
                       {"card", m.card},
                       {"text", m.formatted}});
    }
    return out;
}

// {name: value, ...} from parallel lists of names and values (a run's columns, a pass's values).
template <typename T>
json by_name(const std::vector<std::string>& names, const std::vector<T>& values) {
    json out = json::object();
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
        out[names[i]] = values[i];
    return out;
}

// A request's deck, file set and overrides, translated.
csmp::Model translate_request(const json& req) {
    csmp::TranslateOptions options;
    if (req.contains("files")) {
        for (const auto& [path, text] : req["files"].items())
            options.files[path] = text.get<std::string>();
    }
    options.fortran = req.value("fortran", false);
    if (req.contains("set")) {
        for (const auto& [name, value] : req["set"].items())
            options.set[name] = value.get<double>();
    }
    return csmp::Model::translate(req.value("text", std::string()),
                                  req.value("file", std::string("deck.csmp")), options);
}

// Any failure to read the request is an answer, never an exception escaping into JavaScript.
template <typename F> std::string answer(const std::string& request, F&& f) {
    json out;
    try {
        out = f(json::parse(request));
    } catch (const std::exception& e) {
        out = {{"ok", false},
               {"diagnostics", json::array()},
               {"error", std::string("bad request: ") + e.what()}};
    }
    // NaN and infinities are not JSON: they come out as null.
    return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string translate(const std::string& request) {
    return answer(request, [](const json& req) {
        const auto model = translate_request(req);
        json params = json::array();
        for (const auto& p : model.parameters()) {
            params.push_back({{"name", p.name},
                              {"kind", p.kind},
                              {"value", p.value},
                              {"values", p.values},
                              {"file", p.file},
                              {"line", p.line},
                              {"column", p.column}});
        }
        return json{{"ok", model.ok()},
                    {"diagnostics", messages_json(model.messages())},
                    {"sort", model.sort_listing()},
                    {"parameters", params},
                    {"runs", model.run_count()}};
    });
}

const char* status_name(csmp::RunStatus s) {
    switch (s) {
    case csmp::RunStatus::Ok: return "ok";
    case csmp::RunStatus::ModelError: return "model error";
    case csmp::RunStatus::Failed: return "failed";
    case csmp::RunStatus::Interrupted: return "interrupted";
    case csmp::RunStatus::OutputError: return "output error";
    }
    return "failed";
}

std::string run(const std::string& request) {
    return answer(request, [](const json& req) {
        const auto started = std::chrono::steady_clock::now();
        const auto model = translate_request(req);
        json diagnostics = messages_json(model.messages());
        if (!model.ok()) {
            return json{{"ok", false},          {"status", "model error"},
                        {"exit_code", 65},      {"diagnostics", diagnostics},
                        {"listing", ""},        {"csv", ""},
                        {"runs", json::array()}};
        }
        csmp::RunOptions options;
        if (req.value("progress", false))
            options.progress = [](int run, double time, double fintim) {
                report_progress(run, time, fintim);
            };
        const auto result = model.run(options);
        for (const auto& m : messages_json(result.messages))
            diagnostics.push_back(m);
        json runs = json::array();
        for (const auto& r : result.runs) {
            runs.push_back({{"number", r.number},
                            {"title", r.title},
                            {"family", r.family},
                            {"method", r.method},
                            {"names", r.names},
                            {"printed", r.printed},
                            {"stairs", r.stairs},
                            {"time", r.time},
                            {"columns", by_name(r.names, r.columns)},
                            {"finish_variable", r.finish_variable},
                            {"finish_value", r.finish_value},
                            {"steps", r.steps},
                            {"passes", r.passes},
                            {"ms", r.milliseconds}});
        }
        const std::chrono::duration<double, std::milli> ms =
            std::chrono::steady_clock::now() - started;
        return json{{"ok", result.status == csmp::RunStatus::Ok},
                    {"status", status_name(result.status)},
                    {"exit_code", result.exit_code},
                    {"diagnostics", diagnostics},
                    {"listing", result.listing},
                    {"csv", result.csv},
                    {"runs", runs},
                    {"ms", ms.count()}};
    });
}

std::string explain(const std::string& request) {
    return answer(request, [](const json& req) {
        const auto model = translate_request(req);
        return json{{"ok", model.ok()},
                    {"diagnostics", messages_json(model.messages())},
                    {"text", csmp::explain_text(model)},
                    {"dot", csmp::explain_dot(model)}};
    });
}

std::string trace(const std::string& request) {
    return answer(request, [](const json& req) {
        const auto model = translate_request(req);
        csmp::TraceOptions options;
        if (req.contains("from")) options.from = req["from"].get<double>();
        if (req.contains("passes")) options.passes = req["passes"].get<std::size_t>();
        if (req.contains("vars")) options.variables = req["vars"].get<std::vector<std::string>>();
        const auto t = csmp::trace(model, options);
        const std::string text = csmp::trace_text(t);
        json passes = json::array();
        for (const auto& p : t.passes) {
            passes.push_back({{"pass", p.pass},
                              {"time", p.time},
                              {"keep", p.keep},
                              {"stage", p.what},
                              {"step", p.step},
                              {"committed", p.committed},
                              {"fired", p.fired},
                              {"values", by_name(t.variables, p.values)}});
        }
        return json{{"ok", t.ok},
                    {"diagnostics", messages_json(model.messages())},
                    {"error", t.error},
                    {"method", t.method},
                    {"variables", t.variables},
                    {"failure", t.failure},
                    {"text", text},
                    {"passes", passes}};
    });
}

std::string version() {
    return CSMP_VERSION;
}

} // namespace

EMSCRIPTEN_BINDINGS(csmp) {
    emscripten::function("version", &version);
    emscripten::function("translate", &translate);
    emscripten::function("run", &run);
    emscripten::function("explain", &explain);
    emscripten::function("trace", &trace);
}
