#include "api/bundled_modules.hpp"

#include "fa18_schedules.hpp"
#include "stdlib/native_loader.hpp"

#include <map>
#include <mutex>

namespace csmp::api {

namespace {
struct Bundled {
    const char* name;
    csmp_module_init_fn init;
};
constexpr Bundled kBundled[] = {
    {"FA18", fa18_register_schedules},
};
} // namespace

std::optional<std::vector<std::string>> bundled_module(const std::string& name) {
    // The registry is one table for the process: a module is registered once, under a lock,
    // so models translated on several threads may ask for it at the same time.
    static std::mutex lock;
    static std::map<std::string, std::vector<std::string>> loaded;
    const std::scoped_lock hold(lock);
    if (auto it = loaded.find(name); it != loaded.end()) return it->second;
    for (const auto& b : kBundled) {
        if (name == b.name) return loaded[name] = stdlib::register_module(b.init);
    }
    return std::nullopt;
}

} // namespace csmp::api
