// Compile mode trusts nothing it did not make, and is bounded (interpreter/native,
// docs/security.md "Compile mode"): a cache folder others may write in is refused and keeps its
// mode; a library that does not match its side file (size and FNV-1a hash) or whose stamp is
// not the deck's is removed and compiled again; the compiler is stopped at its deadline, at
// SIGINT/SIGTERM (csmp exits 130/143) and bounded in memory; a deck too large is not compiled.
// Fake compilers are shell scripts named by CSMP_CXX.
#include "test_support.hpp"

#include "api/csmp.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <optional>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace fs = std::filesystem;

namespace {

const char* const kDeck = R"(TITLE DECAY
      Y = INTGRL(1.0, -K*Y)
      Z = LIMIT(-0.5, 0.5, Y - 0.7)
PARAMETER K=0.5
TIMER FINTIM=2.0, PRDEL=0.5, DELT=0.01
METHOD RKSFX
PRINT Y, Z
END
STOP
ENDJOB
)";

// Sets an environment variable (or unsets it: nullptr) for one scope.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value)
            ::setenv(name, value, 1);
        else
            ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_)
            ::setenv(name_, old_->c_str(), 1);
        else
            ::unsetenv(name_);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

  private:
    const char* name_;
    std::optional<std::string> old_;
};

// A fresh folder of this test's own under the temporary folder, removed at the end.
class TempDir {
  public:
    explicit TempDir(const std::string& name)
        : path_(fs::temp_directory_path() /
                ("csmp_cc_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::replace);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    [[nodiscard]] const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

csmp::TranslateOptions compiling(const fs::path& cache) {
    csmp::TranslateOptions o;
    o.compile = true;
    o.compile_cache = cache.string();
    return o;
}

void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

// A shell script, executable, as a fake compiler.
fs::path script(const fs::path& p, const std::string& body) {
    write(p, "#!/bin/sh\n" + body);
    fs::permissions(p, fs::perms::owner_all);
    return p;
}

unsigned mode_of(const fs::path& p) {
    struct stat st {};
    EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
    return st.st_mode & 07777;
}

// 64-bit FNV-1a written out again here (not csmp's), for side files the tests forge:
// h = 14695981039346656037; for each byte h = (h ^ byte) * 1099511628211 mod 2^64.
std::string side_file_for(const fs::path& lib) {
    const std::string bytes = csmp::test::read_file(lib.string());
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return "csmp-native-sum 1\nsize " + std::to_string(bytes.size()) + "\nfnv1a64 " + hex + "\n";
}

// The deck compiled into `cache`: its library's path (the key is its stem).
fs::path compiled_library(const std::string& deck, const fs::path& cache) {
    const auto m = csmp::Model::translate(deck, "d.csmp", compiling(cache));
    EXPECT_TRUE(m.compiled().compiled) << m.messages_text();
    return m.compiled().library;
}

bool process_gone(pid_t pid) {
    return ::kill(pid, 0) != 0 && errno == ESRCH;
}

pid_t read_pid(const fs::path& p) {
    return static_cast<pid_t>(std::stol(csmp::test::read_file(p)));
}

// Waits (at most a minute, so a broken build fails rather than hangs) for `p` to hold a line.
bool wait_for_file(const fs::path& p) {
    for (int k = 0; k < 6000; ++k) {
        if (fs::exists(p) && csmp::test::read_file(p.string()).find('\n') != std::string::npos)
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

// kDeck's CSV, interpreted: what every fallback and every rebuilt library must give.
const std::string& interpreted() {
    static const std::string csv = csmp::Model::translate(kDeck, "d.csmp").run().csv;
    return csv;
}

} // namespace

// A library planted under the deck's key, with a side file that matches it, in a folder its
// group may write: the folder is refused, so nothing in it is loaded (the plant's constructor
// would create a marker file) and the folder keeps its mode. The same plant in a folder of the
// user's own is loaded (its constructor runs: the plant works) but refused for its stamp.
TEST(CompileCache, APlantedLibraryInAGroupWritableFolderIsNeverLoaded) {
    TempDir tmp("planted");
    const fs::path key = compiled_library(kDeck, tmp.path() / "good").stem();
    const fs::path marker = tmp.path() / "constructor-ran";
    write(tmp.path() / "plant.cpp",
          "#include <cstdio>\n__attribute__((constructor)) static void plant() {\n"
          "  if (FILE* f = std::fopen(\"" +
              marker.string() + "\", \"w\")) std::fclose(f);\n}\n");
    const std::string cc = "c++ -shared -fPIC -o '" + (tmp.path() / "plant.so").string() + "' '" +
                           (tmp.path() / "plant.cpp").string() + "'";
    ASSERT_EQ(std::system(cc.c_str()), 0) << cc;

    for (const char* name : {"shared", "own"}) {
        const fs::path dir = tmp.path() / name;
        fs::create_directory(dir);
        fs::copy_file(tmp.path() / "plant.so", dir / (key.string() + ".so"));
        write(dir / (key.string() + ".sum"), side_file_for(dir / (key.string() + ".so")));
    }
    ASSERT_EQ(::chmod((tmp.path() / "shared").c_str(), 0770), 0);

    const auto refused = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path() / "shared"));
    EXPECT_FALSE(refused.compiled().compiled);
    EXPECT_NE(refused.messages_text().find("is writable by its group (mode 0770)"),
              std::string::npos)
        << refused.messages_text();
    EXPECT_NE(refused.messages_text().find("the deck runs interpreted"), std::string::npos);
    EXPECT_FALSE(fs::exists(marker));
    EXPECT_EQ(mode_of(tmp.path() / "shared"), 0770u);
    EXPECT_EQ(refused.run().csv, interpreted());

    const auto own = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path() / "own"));
    EXPECT_TRUE(fs::exists(marker)); // the control: the plant does run when loaded
    EXPECT_TRUE(own.compiled().compiled) << own.messages_text();
    EXPECT_FALSE(own.compiled().cached);
    EXPECT_NE(own.messages_text().find("has no csmp_library_stamp"), std::string::npos)
        << own.messages_text();
    EXPECT_EQ(own.run().csv, interpreted());
}

// A shared folder (mode 1777, as /tmp) named as the cache: refused, its mode kept, nothing
// written into it.
TEST(CompileCache, AStickyWorldWritableFolderKeepsItsModeAndIsNotUsed) {
    TempDir tmp("sticky");
    const fs::path dir = tmp.path() / "shared";
    fs::create_directory(dir);
    ASSERT_EQ(::chmod(dir.c_str(), 01777), 0);
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(dir));
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find("is writable by others (mode 1777)"), std::string::npos)
        << m.messages_text();
    EXPECT_EQ(mode_of(dir), 01777u);
    EXPECT_TRUE(fs::is_empty(dir));
    EXPECT_EQ(m.run().csv, interpreted());
}

// Missing folders are made 0700; an existing folder of the user's that only the user may write
// (0755) is used as it is.
TEST(CompileCache, MissingFoldersAreMadePrivateAndAnExistingOneKeepsItsMode) {
    TempDir tmp("modes");
    const fs::path nested = tmp.path() / "a" / "b";
    EXPECT_TRUE(compiled_library(kDeck, nested).parent_path() == nested);
    EXPECT_EQ(mode_of(tmp.path() / "a"), 0700u);
    EXPECT_EQ(mode_of(nested), 0700u);
    const fs::path open = tmp.path() / "open";
    fs::create_directory(open);
    ASSERT_EQ(::chmod(open.c_str(), 0755), 0);
    compiled_library(kDeck, open);
    EXPECT_EQ(mode_of(open), 0755u);
}

// With neither HOME nor XDG_CACHE_HOME the cache is TMPDIR/csmp-UID/native, made 0700; a
// csmp-UID that is a symbolic link (which any user could have made first) is refused.
TEST(CompileCache, WithoutHomeThePerUserTemporaryFolderIsPrivateAndChecked) {
    TempDir tmp("nohome");
    ScopedEnv no_home("HOME", nullptr), no_xdg("XDG_CACHE_HOME", nullptr),
        no_dir("CSMP_CACHE_DIR", nullptr), tmpdir("TMPDIR", tmp.path().c_str());
    const fs::path base = tmp.path() / ("csmp-" + std::to_string(::geteuid()));
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(""));
    EXPECT_TRUE(m.compiled().compiled) << m.messages_text();
    EXPECT_EQ(fs::path(m.compiled().library).parent_path(), base / "native");
    EXPECT_EQ(mode_of(base), 0700u);

    fs::remove_all(base);
    fs::create_directory(tmp.path() / "elsewhere");
    fs::create_directory_symlink(tmp.path() / "elsewhere", base);
    const auto refused = csmp::Model::translate(kDeck, "d.csmp", compiling(""));
    EXPECT_FALSE(refused.compiled().compiled);
    EXPECT_NE(refused.messages_text().find("is a symbolic link"), std::string::npos)
        << refused.messages_text();
    EXPECT_TRUE(fs::is_empty(tmp.path() / "elsewhere"));
}

// A library cut short (a full disk, a killed compile) no longer matches its side file: it is
// found before loading (loading it gave SIGBUS), removed and compiled again, with a warning.
TEST(CompileCache, ATruncatedLibraryIsDetectedAndRebuilt) {
    TempDir tmp("truncated");
    const fs::path lib = compiled_library(kDeck, tmp.path());
    const auto size = fs::file_size(lib);
    fs::resize_file(lib, size / 2);
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path()));
    EXPECT_TRUE(m.compiled().compiled) << m.messages_text();
    EXPECT_FALSE(m.compiled().cached);
    EXPECT_NE(m.messages_text().find("does not match its side file (size " +
                                     std::to_string(size / 2) + " against " + std::to_string(size)),
              std::string::npos)
        << m.messages_text();
    EXPECT_NE(m.messages_text().find("it was removed and compiled again"), std::string::npos);
    EXPECT_EQ(fs::file_size(lib), size);
    EXPECT_EQ(csmp::test::read_file((tmp.path() / (lib.stem().string() + ".sum")).string()),
              side_file_for(lib));
    EXPECT_EQ(m.run().csv, interpreted());
    // And the rebuilt library is used from the cache next time, without a warning.
    const auto again = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path()));
    EXPECT_TRUE(again.compiled().cached);
    EXPECT_EQ(again.messages_text(), "");
}

// Another deck's library (with its own, matching side file) under this deck's key: its size
// and hash pass, its stamp does not; it is refused, removed and this deck's compiled.
TEST(CompileCache, ALibraryWithAnotherKeyIsRefused) {
    TempDir tmp("wrongkey");
    std::string other = kDeck;
    other.replace(other.find("-K*Y"), 4, "-K*Y*Y");
    const fs::path mine = compiled_library(kDeck, tmp.path());
    const fs::path theirs = compiled_library(other, tmp.path());
    ASSERT_NE(mine, theirs);
    const auto sum = [](const fs::path& lib) {
        return lib.parent_path() / (lib.stem().string() + ".sum");
    };
    fs::copy_file(theirs, mine, fs::copy_options::overwrite_existing);
    fs::copy_file(sum(theirs), sum(mine), fs::copy_options::overwrite_existing);
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path()));
    EXPECT_TRUE(m.compiled().compiled) << m.messages_text();
    EXPECT_FALSE(m.compiled().cached);
    EXPECT_NE(m.messages_text().find("was compiled for another deck or another csmp (its stamp "
                                     "is not 'csmp-native abi 2 key " +
                                     mine.stem().string() + "')"),
              std::string::npos)
        << m.messages_text();
    EXPECT_EQ(m.run().csv, interpreted());
    EXPECT_NE(csmp::test::read_file(mine.string()), csmp::test::read_file(theirs.string()));
}

// A "compiler" that exits 0 but leaves garbage where the library should be: refused at
// loading, the deck interpreted, no library left in the cache.
TEST(CompileCache, ACompilerThatWritesABadLibraryIsRefused) {
    TempDir tmp("badlib");
    // The output is the argument after -o (the compiler runs in its work folder).
    const fs::path cxx = script(tmp.path() / "badcxx",
                                "while [ $# -gt 0 ]; do [ \"$1\" = -o ] && echo junk > \"$2\"; "
                                "shift; done\nexit 0\n");
    ScopedEnv env("CSMP_CXX", cxx.c_str());
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path() / "cache"));
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find("the library " + cxx.string() + " made cannot be loaded"),
              std::string::npos)
        << m.messages_text();
    for (const auto& e : fs::directory_iterator(tmp.path() / "cache"))
        EXPECT_EQ(e.path().extension(), ".cpp") << e.path();
    EXPECT_EQ(m.run().csv, interpreted());
}

// A compiler that hangs is stopped at CSMP_COMPILE_TIMEOUT (its process group killed: the
// sleeping process is gone) and the deck runs interpreted. No timing is asserted.
TEST(CompileCache, ASleepingCompilerIsStoppedAtTheTimeoutAndTheDeckRunsInterpreted) {
    TempDir tmp("timeout");
    const fs::path pid_file = tmp.path() / "pid";
    const fs::path cxx =
        script(tmp.path() / "sleepcxx", "echo $$ > '" + pid_file.string() + "'\nexec sleep 300\n");
    ScopedEnv env("CSMP_CXX", cxx.c_str()), timeout("CSMP_COMPILE_TIMEOUT", "2");
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path() / "cache"));
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find(cxx.string() + " took longer than 2 s (CSMP_COMPILE_TIMEOUT)"),
              std::string::npos)
        << m.messages_text();
    EXPECT_NE(m.messages_text().find("the deck runs interpreted"), std::string::npos);
    ASSERT_TRUE(fs::exists(pid_file));
    EXPECT_TRUE(process_gone(read_pid(pid_file)));
    EXPECT_EQ(m.run().csv, interpreted());
}

// The memory bound reaches the compiler as RLIMIT_AS: a script compiler reports `ulimit -v`
// (kilobytes) and fails; 60 MB is 61440 KB.
TEST(CompileCache, TheCompilersAddressSpaceIsBounded) {
    TempDir tmp("memory");
    const fs::path cxx = script(tmp.path() / "ulimitcxx", "echo \"limit $(ulimit -v)\"\nexit 1\n");
    ScopedEnv env("CSMP_CXX", cxx.c_str()), memory("CSMP_COMPILE_MEMORY", "60");
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path() / "cache"));
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find("failed (exit 1)"), std::string::npos) << m.messages_text();
    EXPECT_NE(m.messages_text().find("(its memory bounded to 60 MB: CSMP_COMPILE_MEMORY): limit "
                                     "61440"),
              std::string::npos)
        << m.messages_text();
}

// A bound that is not a positive number is said to be wrong, naming the variable, and the deck
// runs interpreted.
TEST(CompileCache, ABadBoundIsReported) {
    TempDir tmp("badbound");
    const std::vector<std::pair<const char*, const char*>> cases = {
        {"CSMP_COMPILE_TIMEOUT", "soon"},
        {"CSMP_COMPILE_TIMEOUT", "-1"},
        {"CSMP_COMPILE_MEMORY", "1.5"},
        {"CSMP_COMPILE_MAX_INSTRUCTIONS", "0"}};
    for (const auto& [name, value] : cases) {
        ScopedEnv env(name, value);
        const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path()));
        EXPECT_FALSE(m.compiled().compiled) << name;
        EXPECT_NE(m.messages_text().find(std::string(name) + "='" + value + "' is not a"),
                  std::string::npos)
            << m.messages_text();
    }
}

// Decks above the instruction limit are not compiled: the compiler (a script that leaves a
// marker) is never started. Under the default limit (50,000) a deck of 17,000 statements of 3
// instructions each; then kDeck under CSMP_COMPILE_MAX_INSTRUCTIONS=2.
TEST(CompileCache, ADeckTooLargeIsNotCompiled) {
    TempDir tmp("large");
    const fs::path marker = tmp.path() / "compiler-ran";
    const fs::path cxx =
        script(tmp.path() / "markcxx", "touch '" + marker.string() + "'\nexit 1\n");
    ScopedEnv env("CSMP_CXX", cxx.c_str()), no_limit("CSMP_COMPILE_MAX_INSTRUCTIONS", nullptr);
    std::string big = "TITLE BIG\n      X0 = INTGRL(1.0, -X0)\n";
    for (int k = 1; k <= 17000; ++k)
        big += "      X" + std::to_string(k) + " = X" + std::to_string(k - 1) +
               "*1.0001 + SIN(TIME)\n";
    big += "TIMER FINTIM=0.1, PRDEL=0.1, DELT=0.1\nMETHOD RKSFX\nPRINT X0\nEND\nSTOP\nENDJOB\n";
    const auto m = csmp::Model::translate(big, "big.csmp", compiling(tmp.path() / "cache"));
    ASSERT_TRUE(m.ok()) << m.messages_text().substr(0, 2000);
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find("instructions are more than compile mode takes (50000: "
                                     "CSMP_COMPILE_MAX_INSTRUCTIONS)"),
              std::string::npos)
        << m.messages_text();
    EXPECT_FALSE(fs::exists(marker));

    ScopedEnv limit("CSMP_COMPILE_MAX_INSTRUCTIONS", "2");
    const auto small = csmp::Model::translate(kDeck, "d.csmp", compiling(tmp.path() / "cache"));
    EXPECT_FALSE(small.compiled().compiled);
    EXPECT_NE(small.messages_text().find("more than compile mode takes (2: "), std::string::npos)
        << small.messages_text();
    EXPECT_FALSE(fs::exists(marker));
    EXPECT_EQ(small.run().csv, interpreted());
}

// `csmp run --compile` stopped by SIGINT or SIGTERM while its compiler hangs: the compiler is
// killed and csmp exits 128 + the signal. The test waits for the compiler to start (it writes
// its pid), then signals csmp.
class CompileSignal : public ::testing::TestWithParam<int> {};

TEST_P(CompileSignal, KillsTheCompilerAndExitsWithTheSignalsCode) {
    const int sig = GetParam();
    TempDir tmp("signal" + std::to_string(sig));
    const fs::path pid_file = tmp.path() / "pid";
    const fs::path cxx =
        script(tmp.path() / "sleepcxx", "echo $$ > '" + pid_file.string() + "'\nexec sleep 300\n");
    write(tmp.path() / "d.csmp", kDeck);
    ScopedEnv env("CSMP_CXX", cxx.c_str()), dir("CSMP_CACHE_DIR", (tmp.path() / "cache").c_str());
    const std::string err = (tmp.path() / "stderr").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const std::string deck = (tmp.path() / "d.csmp").string();
    std::vector<std::string> argv{CSMP_BINARY, "run", "--compile", deck};
    std::vector<char*> args;
    for (auto& a : argv)
        args.push_back(a.data());
    args.push_back(nullptr);
    pid_t csmp = 0;
    ASSERT_EQ(posix_spawn(&csmp, CSMP_BINARY, &actions, nullptr, args.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    const bool started = wait_for_file(pid_file);
    if (started)
        ::kill(csmp, sig);
    else
        ::kill(csmp, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(csmp, &status, 0), csmp);
    ASSERT_TRUE(started) << "the compiler never started";
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    EXPECT_TRUE(process_gone(read_pid(pid_file)));
    EXPECT_NE(csmp::test::read_file(err).find("csmp: interrupted while compiling the deck"),
              std::string::npos)
        << csmp::test::read_file(err);
}

INSTANTIATE_TEST_SUITE_P(Signals, CompileSignal, ::testing::Values(SIGINT, SIGTERM));
