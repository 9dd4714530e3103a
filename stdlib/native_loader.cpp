#include "stdlib/native_loader.hpp"

#include "stdlib/native_api.h"
#include "stdlib/registry.hpp"

#include <cctype>
#ifndef __EMSCRIPTEN__
#include <dlfcn.h>
#endif

namespace csmp::stdlib {

namespace {
std::vector<std::string>* recording = nullptr; // names registered by the module being loaded

void register_from_module(const char* name, int nargs, csmp_native_fn fn, const char* doc) {
    if (!name || !fn || nargs < 0) return;
    register_native(name, nargs, fn, doc ? doc : "native function");
    if (recording) {
        std::string n(name);
        for (auto& c : n)
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        recording->push_back(std::move(n));
    }
}
} // namespace

std::vector<std::string> register_module(csmp_module_init_fn init) {
    std::vector<std::string> names;
    recording = &names;
    init(register_from_module);
    recording = nullptr;
    return names;
}

std::string load_module(const std::string& path) {
#ifdef __EMSCRIPTEN__
    // The WebAssembly build: emscripten's dlopen, without its dynamic-linking support, aborts
    // the whole module. The bundled modules (register_module) are linked in.
    return "native modules cannot be loaded in the browser (" + path + ")";
#else
    // The module stays loaded for the life of the process: its functions are in the registry.
    // A name without a slash would be searched for in the system's library path, not here:
    // `--load notlib.so` means the file in this folder, as every other file argument does.
    const std::string where = path.find('/') == std::string::npos ? "./" + path : path;
    void* handle = dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        return why ? why : "dlopen failed";
    }
    auto init = reinterpret_cast<csmp_module_init_fn>(dlsym(handle, CSMP_MODULE_INIT_SYMBOL));
    if (!init) return "no " CSMP_MODULE_INIT_SYMBOL " in " + path;
    init(register_from_module);
    return "";
#endif
}

} // namespace csmp::stdlib
