#include "native/compiler.hpp"

#include "native/codegen.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace csmp::native {

#if defined(__EMSCRIPTEN__)

std::optional<Compiled> compile(lower::LoweredModel&, const CompileOptions&, std::string& why) {
    why = "compile mode needs a C++ compiler and shared libraries: not in this build";
    return std::nullopt;
}

#else

namespace fs = std::filesystem;

namespace {

// No contraction into fused multiply-adds and no fast-math: each operation rounds as the VM's
// does, so compiled and interpreted runs agree to the last bit. --as-needed: the code calls
// only libm, so loading it does not load libstdc++ (csmp links its own statically).
const std::vector<std::string> kFlags = {
    "-std=c++17",      "-O2", "-fPIC", "-shared", "-ffp-contract=off", "-fno-fast-math",
    "-Wl,--as-needed", "-w"};

std::uint64_t fnv1a(std::uint64_t h, const std::string& s) {
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

// The program `name` on the PATH (or `name` itself when it has a slash), "" when absent.
std::string find_program(const std::string& name) {
    if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
    std::stringstream path(env("PATH"));
    std::string dir;
    while (std::getline(path, dir, ':')) {
        const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return "";
}

std::string find_compiler(const CompileOptions& o) {
    for (const std::string& name : {env("CSMP_CXX"), o.compiler}) {
        if (!name.empty()) return find_program(name);
    }
    for (const char* name : {"c++", "g++", "clang++"}) {
        if (auto p = find_program(name); !p.empty()) return p;
    }
    return "";
}

fs::path cache_dir(const CompileOptions& o) {
    if (!o.cache_dir.empty()) return o.cache_dir;
    if (auto d = env("CSMP_CACHE_DIR"); !d.empty()) return d;
    if (auto d = env("XDG_CACHE_HOME"); !d.empty()) return fs::path(d) / "csmp" / "native";
    if (auto d = env("HOME"); !d.empty()) return fs::path(d) / ".cache" / "csmp" / "native";
    return fs::temp_directory_path() / fmt::format("csmp-{}", ::getuid()) / "native";
}

// A name no other process or thread is using: for files renamed into place.
std::string unique_suffix() {
    static std::atomic<unsigned> counter{0};
    return fmt::format(".{}.{}.tmp", ::getpid(), counter.fetch_add(1));
}

bool write_file(const fs::path& to, const std::string& text) {
    const fs::path tmp = to.string() + unique_suffix();
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out.flush()) return false;
    }
    std::error_code ec;
    fs::rename(tmp, to, ec);
    return !ec;
}

// Runs `argv` without a shell, its output (both streams) into `log`; its exit status.
int run_process(const std::vector<std::string>& argv, const fs::path& log) {
    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
        }
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) return -1;
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The first lines of the compiler's messages, for a diagnostic.
std::string head_of(const fs::path& log, int lines) {
    std::ifstream in(log);
    std::string out, line;
    while (lines-- > 0 && std::getline(in, line))
        out += "\n  " + line;
    return out;
}

struct LibraryCloser {
    void operator()(void* h) const {
        if (h) ::dlclose(h);
    }
};

} // namespace

std::optional<Compiled> compile(lower::LoweredModel& m, const CompileOptions& options,
                                std::string& why) {
    const auto t0 = std::chrono::steady_clock::now();
    GeneratedSource src = generate_source(m);
    Compiled out;
    out.programs = src.programs.size();
    out.instructions = src.instructions;
    if (src.instructions > kMaxCompiledInstructions) {
        why = fmt::format("the deck's {} instructions are more than compile mode takes ({})",
                          src.instructions, kMaxCompiledInstructions);
        return std::nullopt;
    }
    const std::string compiler = find_compiler(options);
    if (compiler.empty()) {
        why = "no C++ compiler found (install g++, or name one in CSMP_CXX)";
        return std::nullopt;
    }

    // The cache key: the source, the flags and the compiler (its path, size and date).
    std::uint64_t h = fnv1a(14695981039346656037ull, src.text);
    for (const auto& f : kFlags)
        h = fnv1a(h, f);
    struct stat st {};
    ::stat(compiler.c_str(), &st);
    h = fnv1a(h, fmt::format("{}:{}:{}", compiler, st.st_size, st.st_mtime));
    const std::string key = fmt::format("{:016x}", h);

    const fs::path dir = cache_dir(options);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        why = fmt::format("cannot make the cache folder {}: {}", dir.string(), ec.message());
        return std::nullopt;
    }
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace, ec);
    const fs::path lib = dir / (key + ".so");
    out.library_path = lib.string();

    void* handle = nullptr;
    if (fs::exists(lib)) {
        handle = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle)
            out.cached = true;
        else
            fs::remove(lib, ec); // damaged: compiled again below
    }
    if (!handle) {
        const fs::path source = dir / (key + ".cpp");
        if (!write_file(source, src.text)) {
            why = fmt::format("cannot write {}", source.string());
            return std::nullopt;
        }
        const fs::path tmp = lib.string() + unique_suffix();
        const fs::path log = dir / (key + unique_suffix() + ".log");
        std::vector<std::string> argv{compiler};
        argv.insert(argv.end(), kFlags.begin(), kFlags.end());
        argv.insert(argv.end(), {"-o", tmp.string(), source.string()});
        const int status = run_process(argv, log);
        if (status != 0) {
            why = fmt::format("{} failed (exit {}) on {}:{}", compiler, status, source.string(),
                              head_of(log, 5));
            fs::remove(tmp, ec);
            fs::remove(log, ec);
            return std::nullopt;
        }
        fs::remove(log, ec);
        fs::rename(tmp, lib, ec);
        if (ec) {
            why = fmt::format("cannot move the library into the cache: {}", ec.message());
            fs::remove(tmp, ec);
            return std::nullopt;
        }
        handle = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            why = fmt::format("cannot load {}: {}", lib.string(), ::dlerror());
            return std::nullopt;
        }
    }
    out.library.reset(handle, LibraryCloser{});

    std::vector<Entry> entries;
    for (std::size_t k = 0; k < src.programs.size(); ++k) {
        void* sym = ::dlsym(handle, entry_name(k).c_str());
        if (!sym) {
            why = fmt::format("{} has no {}", lib.string(), entry_name(k));
            return std::nullopt;
        }
        entries.push_back(reinterpret_cast<Entry>(sym));
    }
    for (std::size_t k = 0; k < src.programs.size(); ++k)
        src.programs[k]->native = entries[k];
    out.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

#endif

} // namespace csmp::native
