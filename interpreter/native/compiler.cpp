#include "native/compiler.hpp"

#include "native/abi.hpp"
#include "native/bounded_process.hpp"
#include "native/cache_files.hpp"
#include "native/cache_folder.hpp"
#include "native/codegen.hpp"
#include "native/compile_bounds.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <dlfcn.h>
#include <sys/stat.h>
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

// The names inside a compile's work folder (the compiler runs there, so the library's bytes
// do not depend on the folder's random name).
constexpr const char* kWorkSource = "deck.cpp";
constexpr const char* kWorkLibrary = "deck.so";
constexpr const char* kWorkLog = "compiler.log";
constexpr const char* kWorkSum = "deck.sum";

std::uint64_t fnv1a(std::uint64_t h, const std::string& s) {
    return native::fnv1a(h, s.data(), s.size());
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

// The first lines of the compiler's messages, for a diagnostic: on one line (a diagnostic
// escapes a newline), joined by " | ".
std::string head_of(const fs::path& log, int lines) {
    std::ifstream in(log);
    std::string out, line;
    while (lines-- > 0 && std::getline(in, line))
        out += (out.empty() ? " " : " | ") + line;
    return out;
}

struct LibraryCloser {
    void operator()(void* h) const {
        if (h) ::dlclose(h);
    }
};

// Loads `path` and checks the stamp it exports (native/abi.hpp) is `stamp`: the handle, or
// nothing with `why`. strncmp stops at the first difference or at either string's end, so a
// shorter stamp is never read past.
void* load_stamped(const fs::path& path, const std::string& stamp, std::string& why) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* e = ::dlerror();
        why = fmt::format("cannot be loaded ({})", e ? e : "dlopen failed");
        return nullptr;
    }
    const auto* found = static_cast<const char*>(::dlsym(handle, stamp_symbol()));
    if (!found) {
        why = fmt::format("has no {}: it is not a library of csmp's compile mode", stamp_symbol());
    } else if (std::strncmp(found, stamp.c_str(), stamp.size() + 1) != 0) {
        why = fmt::format("was compiled for another deck or another csmp (its stamp is not "
                          "'{}')",
                          stamp);
    } else {
        return handle;
    }
    ::dlclose(handle);
    return nullptr;
}

// A cached library checked before use: its size and hash against the side file (before
// loading it: loading runs its constructors), then its stamp. The handle, or nothing with
// `why` (the library is then to be removed).
void* open_cached(const fs::path& lib, const fs::path& sum, const std::string& stamp,
                  std::string& why) {
    const auto text = read_small_file(sum, 4096);
    const auto want = text ? parse_sum(*text) : std::nullopt;
    if (!want) {
        why = fmt::format("has no valid side file {}", sum.filename().string());
        return nullptr;
    }
    const auto got = digest_of(lib);
    if (!got) {
        why = "is not a regular file that can be read";
        return nullptr;
    }
    if (!(*got == *want)) {
        why = fmt::format("does not match its side file (size {} against {}, hash {:016x} "
                          "against {:016x}): damaged or replaced",
                          got->size, want->size, got->hash, want->hash);
        return nullptr;
    }
    return load_stamped(lib, stamp, why);
}

// Why the compiler's run failed, or "" when it exited 0.
std::string compiler_failure(const ProcessOutcome& r, const std::string& compiler,
                             const CompileBounds& b, const fs::path& shown_source,
                             const fs::path& log) {
    switch (r.kind) {
    case ProcessOutcome::Exited:
        if (r.code == 0) return "";
        return fmt::format("{} failed (exit {}) on {} (its memory bounded to {} MB: "
                           "CSMP_COMPILE_MEMORY):{}",
                           compiler, r.code, shown_source.string(), b.megabytes, head_of(log, 5));
    case ProcessOutcome::Signalled:
        return fmt::format("{} was killed by signal {} on {} (its bounds: {} MB of memory, "
                           "CSMP_COMPILE_MEMORY; {} s, CSMP_COMPILE_TIMEOUT):{}",
                           compiler, r.code, shown_source.string(), b.megabytes, b.seconds,
                           head_of(log, 5));
    case ProcessOutcome::TimedOut:
        return fmt::format("{} took longer than {} s (CSMP_COMPILE_TIMEOUT) on {} and was "
                           "stopped",
                           compiler, b.seconds, shown_source.string());
    case ProcessOutcome::Cancelled:
        return fmt::format("interrupted while {} was compiling the deck; it was stopped", compiler);
    case ProcessOutcome::NotStarted: break;
    }
    return fmt::format("cannot start {}", compiler);
}

struct Build {
    Build(const std::string& c, const CompileBounds& b, const CompileOptions& o)
        : compiler(c), bounds(b), options(o) {}
    const std::string& compiler;
    const CompileBounds& bounds;
    const CompileOptions& options;
    fs::path dir, lib, sum, source; // in the cache
    std::string key, stamp, text;
};

// Compiles `b.text` in a private work folder, loads and checks the result, then moves the
// library, its source and (last) its side file into the cache: the handle, or nothing with
// `why`.
void* build(const Build& b, std::string& why) {
    const auto work = make_work_folder(b.dir, "tmp-" + b.key);
    if (!work) {
        why = fmt::format("cannot make a work folder in {}: {}", b.dir.string(),
                          std::strerror(errno));
        return nullptr;
    }
    std::error_code ec;
    struct Cleanup {
        fs::path p;
        ~Cleanup() {
            std::error_code e;
            fs::remove_all(p, e);
        }
    } cleanup{*work};
    if (!write_new_file(*work / kWorkSource, b.text)) {
        why = fmt::format("cannot write {}", (*work / kWorkSource).string());
        return nullptr;
    }
    std::vector<std::string> argv{b.compiler};
    argv.insert(argv.end(), kFlags.begin(), kFlags.end());
    argv.insert(argv.end(), {"-o", kWorkLibrary, kWorkSource});
    const ProcessOutcome r = run_bounded(argv, *work, *work / kWorkLog,
                                         {b.bounds.seconds, b.bounds.megabytes, b.options.cancel});
    // The source is kept in the cache either way: a failure's message names it.
    fs::rename(*work / kWorkSource, b.source, ec);
    const fs::path shown = ec ? *work / kWorkSource : b.source;
    if (why = compiler_failure(r, b.compiler, b.bounds, shown, *work / kWorkLog); !why.empty())
        return nullptr;

    const fs::path built = *work / kWorkLibrary;
    const auto digest = digest_of(built);
    if (!digest) {
        why = fmt::format("{} made no library", b.compiler);
        return nullptr;
    }
    // Loaded from the work folder, which no one else can write: what is checked is what runs.
    void* handle = load_stamped(built, b.stamp, why);
    if (!handle) {
        why = fmt::format("the library {} made {}", b.compiler, why);
        return nullptr;
    }
    fs::rename(built, b.lib, ec);
    if (ec) {
        ::dlclose(handle);
        why = fmt::format("cannot move the library into the cache: {}", ec.message());
        return nullptr;
    }
    // After the rename: a side file always describes a library that was in place. A failure
    // here only costs the next run a compile.
    if (write_new_file(*work / kWorkSum, sum_text(*digest)))
        fs::rename(*work / kWorkSum, b.sum, ec);
    return handle;
}

} // namespace

std::optional<Compiled> compile(lower::LoweredModel& m, const CompileOptions& options,
                                std::string& why) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto bounds = compile_bounds(why);
    if (!bounds) return std::nullopt;
    GeneratedSource src = generate_source(m);
    Compiled out;
    out.programs = src.programs.size();
    out.instructions = src.instructions;
    if (src.instructions > bounds->instructions) {
        why = fmt::format("the deck's {} instructions are more than compile mode takes ({}: "
                          "CSMP_COMPILE_MAX_INSTRUCTIONS); compiling it would take longer than "
                          "it saves",
                          src.instructions, bounds->instructions);
        return std::nullopt;
    }
    const std::string compiler = find_compiler(options);
    if (compiler.empty()) {
        why = "no C++ compiler found (install g++, or name one in CSMP_CXX)";
        return std::nullopt;
    }

    // The cache key: the source, the flags, the ABI version and the compiler (its path, size
    // and date). The library's stamp names the key, so it is appended after hashing.
    std::uint64_t h = fnv1a(kFnvBasis, src.text);
    for (const auto& f : kFlags)
        h = fnv1a(h, f);
    struct stat st {};
    ::stat(compiler.c_str(), &st);
    h = fnv1a(h, fmt::format("{}:{}:{}:abi{}", compiler, st.st_size, st.st_mtime, kAbiVersion));
    Build b(compiler, *bounds, options);
    b.key = fmt::format("{:016x}", h);
    b.stamp = fmt::format("csmp-native abi {} key {}", kAbiVersion, b.key);
    b.text = src.text + stamp_definition(b.stamp);

    const auto dir = cache_folder(options.cache_dir, why);
    if (!dir) return std::nullopt;
    b.dir = *dir;
    b.lib = b.dir / (b.key + ".so");
    b.sum = b.dir / (b.key + ".sum");
    b.source = b.dir / (b.key + ".cpp");
    out.library_path = b.lib.string();

    void* handle = nullptr;
    struct stat lst {};
    if (::lstat(b.lib.c_str(), &lst) == 0) {
        std::string bad;
        handle = open_cached(b.lib, b.sum, b.stamp, bad);
        if (handle) {
            out.cached = true;
        } else {
            out.notes.push_back(fmt::format("the cached library {} {}; it was removed and "
                                            "compiled again",
                                            b.lib.string(), bad));
            std::error_code ec;
            fs::remove(b.lib, ec);
            fs::remove(b.sum, ec);
        }
    }
    if (!handle) handle = build(b, why);
    if (!handle) {
        for (auto it = out.notes.rbegin(); it != out.notes.rend(); ++it)
            why = *it + "; " + why;
        return std::nullopt;
    }
    out.library.reset(handle, LibraryCloser{});

    std::vector<Entry> entries;
    for (std::size_t k = 0; k < src.programs.size(); ++k) {
        void* sym = ::dlsym(handle, entry_name(k).c_str());
        if (!sym) {
            why = fmt::format("{} has no {}", b.lib.string(), entry_name(k));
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
