// Compile mode (`csmp run --compile`, interpreter/native): every deck of the suite, the
// examples and the F/A-18 listing run interpreted and compiled give the same exit code, the
// same listing and diagnostics byte for byte, and the same CSV and PREPAR files. A deck that
// could not be compiled would differ by the warning saying so, so this also holds that every
// deck compiles. The compiled libraries are cached in the build tree (native-cache), as a
// user's are in ~/.cache/csmp/native.
#include "test_support.hpp"

#include "api/csmp.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const fs::path kCache = fs::path(CSMP_BINARY).parent_path() / "native-cache";

std::vector<std::string> every_deck() {
    std::vector<std::string> out;
    const fs::path decks = CSMP_DECKS_DIR;
    const fs::path root = decks.parent_path().parent_path();
    for (const fs::path& dir : {decks, root / "examples"}) {
        for (const auto& e : fs::recursive_directory_iterator(dir)) {
            if (e.is_regular_file() && e.path().extension() == ".csmp")
                out.push_back(e.path().string());
        }
    }
    out.push_back((root / "models" / "fa18" / "fa18.csmp").string());
    std::sort(out.begin(), out.end());
    return out;
}

struct Outputs {
    int code = -1;
    std::string out, err, csv, prepar;
};

// The deck run from its own folder (INCLUDEs are relative to it), the files into `tmp`.
Outputs run(const fs::path& deck, const fs::path& tmp, const std::string& extra) {
    fs::create_directories(tmp);
    const std::string cmd = "cd '" + deck.parent_path().string() + "' && CSMP_CACHE_DIR='" +
                            kCache.string() + "' '" CSMP_BINARY "' run " + extra + " '" +
                            deck.filename().string() + "' --csv '" + (tmp / "out.csv").string() +
                            "' --prepar '" + (tmp / "prepar.csv").string() + "' > '" +
                            (tmp / "stdout").string() + "' 2> '" + (tmp / "stderr").string() + "'";
    const int status = std::system(cmd.c_str());
    Outputs o;
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    auto read = [&](const char* name) {
        return fs::exists(tmp / name) ? csmp::test::read_file((tmp / name).string()) : "";
    };
    o.out = read("stdout");
    o.err = read("stderr");
    o.csv = read("out.csv");
    o.prepar = read("prepar.csv");
    return o;
}

class CompiledDeck : public ::testing::TestWithParam<std::string> {};

TEST_P(CompiledDeck, GivesTheInterpretersOutputExactly) {
    const fs::path deck = GetParam();
    const fs::path tmp = fs::temp_directory_path() / ("csmp_compiled_" + deck.stem().string() +
                                                      "_" + std::to_string(::getpid()));
    const Outputs interpreted = run(deck, tmp / "interpreted", "");
    const Outputs compiled = run(deck, tmp / "compiled", "--compile");
    EXPECT_EQ(compiled.code, interpreted.code);
    EXPECT_EQ(compiled.err, interpreted.err);
    EXPECT_TRUE(compiled.out == interpreted.out) << "the listings differ";
    EXPECT_TRUE(compiled.csv == interpreted.csv) << "the CSV files differ";
    EXPECT_TRUE(compiled.prepar == interpreted.prepar) << "the PREPAR files differ";
    fs::remove_all(tmp);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
    fs::path p(info.param);
    std::string name = p.parent_path().filename().string() + "_" + p.stem().string();
    for (auto& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(Decks, CompiledDeck, ::testing::ValuesIn(every_deck()), test_name);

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

csmp::TranslateOptions compiling(const fs::path& cache) {
    csmp::TranslateOptions o;
    o.compile = true;
    o.compile_cache = cache.string();
    return o;
}

fs::path fresh_cache(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("csmp_cache_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    return dir;
}

TEST(CompileMode, CompilesOnceThenLoadsFromTheCache) {
    const fs::path cache = fresh_cache("once");
    const auto first = csmp::Model::translate(kDeck, "d.csmp", compiling(cache));
    ASSERT_TRUE(first.ok()) << first.messages_text();
    const auto r1 = first.compiled();
    EXPECT_TRUE(r1.compiled);
    EXPECT_FALSE(r1.cached);
    EXPECT_TRUE(fs::exists(r1.library));
    const auto second = csmp::Model::translate(kDeck, "d.csmp", compiling(cache));
    const auto r2 = second.compiled();
    EXPECT_TRUE(r2.compiled);
    EXPECT_TRUE(r2.cached);
    EXPECT_EQ(r2.library, r1.library);
    // Another deck is another library.
    std::string other = kDeck;
    other.replace(other.find("K=0.5"), 5, "K=0.6");
    other.replace(other.find("-K*Y"), 4, "-K*Y*Y");
    const auto third = csmp::Model::translate(other, "d.csmp", compiling(cache));
    EXPECT_NE(third.compiled().library, r1.library);
    // Both runs agree with the interpreter's, digit for digit.
    const auto interpreted = csmp::Model::translate(kDeck, "d.csmp");
    EXPECT_FALSE(interpreted.compiled().compiled);
    EXPECT_EQ(first.run().listing, interpreted.run().listing);
    EXPECT_EQ(second.run().csv, interpreted.run().csv);
    fs::remove_all(cache);
}

TEST(CompileMode, WithoutACompilerTheDeckRunsInterpretedWithAWarning) {
    const fs::path cache = fresh_cache("nocompiler");
    ::setenv("CSMP_CXX", "/nonexistent/c++", 1);
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(cache));
    ::unsetenv("CSMP_CXX");
    ASSERT_TRUE(m.ok());
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find("warning: compile mode: no C++ compiler found"),
              std::string::npos)
        << m.messages_text();
    EXPECT_EQ(m.run().listing, csmp::Model::translate(kDeck, "d.csmp").run().listing);
    fs::remove_all(cache);
}

TEST(CompileMode, ACompilerThatFailsIsReportedAndTheDeckRunsInterpreted) {
    const fs::path cache = fresh_cache("fails");
    ::setenv("CSMP_CXX", "/bin/false", 1);
    const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(cache));
    ::unsetenv("CSMP_CXX");
    EXPECT_FALSE(m.compiled().compiled);
    EXPECT_NE(m.messages_text().find("/bin/false failed (exit 1)"), std::string::npos)
        << m.messages_text();
    EXPECT_EQ(m.run().csv, csmp::Model::translate(kDeck, "d.csmp").run().csv);
    fs::remove_all(cache);
}

// Several threads compiling the same new deck into one cache at once: each compiles under a
// name of its own and renames it into place, so every one loads a whole library.
TEST(CompileMode, ConcurrentCompilesOfOneDeckShareTheCacheSafely) {
    const fs::path cache = fresh_cache("concurrent");
    const std::string want = csmp::Model::translate(kDeck, "d.csmp").run().csv;
    std::vector<std::string> got(4);
    std::vector<bool> compiled(4);
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k) {
        threads.emplace_back([&, k] {
            const auto m = csmp::Model::translate(kDeck, "d.csmp", compiling(cache));
            compiled[k] = m.compiled().compiled;
            got[k] = m.run().csv;
        });
    }
    for (auto& t : threads)
        t.join();
    for (int k = 0; k < 4; ++k) {
        EXPECT_TRUE(compiled[k]) << k;
        EXPECT_EQ(got[k], want) << k;
    }
    std::size_t libraries = 0;
    for (const auto& e : fs::directory_iterator(cache)) {
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
        libraries += e.path().extension() == ".so";
    }
    EXPECT_EQ(libraries, 1u);
    fs::remove_all(cache);
}

// A runaway loop in compiled code stops with the interpreter's diagnostic (the loop budget is
// charged by the same rule).
TEST(CompileMode, AnEndlessLoopIsStoppedAsInterpreted) {
    const char* deck = R"(TITLE LOOP
NOSORT
      N = 0.0
   10 N = N + 1.0
      IF (N .GT. 0.0) GO TO 10
      Y = N
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
ENDJOB
)";
    const fs::path cache = fresh_cache("loop");
    const auto compiled = csmp::Model::translate(deck, "d.csmp", compiling(cache));
    ASSERT_TRUE(compiled.compiled().compiled) << compiled.messages_text();
    const auto a = compiled.run();
    const auto b = csmp::Model::translate(deck, "d.csmp").run();
    ASSERT_TRUE(a.failure.has_value());
    ASSERT_TRUE(b.failure.has_value());
    EXPECT_TRUE(a.loop_budget_spent);
    EXPECT_EQ(a.failure->formatted, b.failure->formatted);
    EXPECT_EQ(a.listing, b.listing);
    fs::remove_all(cache);
}

} // namespace
