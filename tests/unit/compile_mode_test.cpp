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
    return csmp::test::deck_test_name(info.param);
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

namespace {

// Decks that reach every kind of instruction compile mode writes or hands back to the VM: IMPL
// loops (converging, and failing), FORTRAN FUNCTIONs with arithmetic IF, computed GO TO and DO
// loops, a SUBROUTINE, PROCEDURE and NOSORT code, arrays with computed subscripts (and one out of
// range), function tables (and an excursion past one), every memory block, OUTSW, DEBUG and
// WRITE.
const std::vector<std::string> kConstructs = {
    // IMPL, with an integrator and a time-varying fixed point, under RKS.
    "      Z = 2.0*Y\n      Y = IMPL(0.5, 1.0E-10, FY)\n      FY = COS(Y + 0.1*TIME)\n"
    "      X = INTGRL(0.0, Z)\nTIMER FINTIM=1.0, PRDEL=0.25\nMETHOD RKS\nPRINT X, Y, Z\nEND\n"
    "STOP\nENDJOB\n",
    // IMPL that diverges: the run fails after 100 iterations.
    "      Y = IMPL(1.0, 1.0E-6, FY)\n      FY = 3.0*Y + 1.0\nTIMER FINTIM=1.0\nPRINT Y\nEND\n"
    "STOP\nENDJOB\n",
    // FORTRAN FUNCTIONs: arithmetic IF, computed GO TO, DO loops; a SUBROUTINE by reference.
    "      Y = F(TIME - 0.5) + G(3.0*TIME + 1.0) + H(4.0*TIME)\n"
    "PROCEDURE A2, B2 = SW(A, B)\n      A2 = A\n      B2 = B\n      CALL SWAP(A2, B2)\nENDPRO\n"
    "      X = INTGRL(0.0, Y + A2 - B2)\nINCON A0 = 1.0\n      A = A0 + TIME\n      B = 2.0\n"
    "TIMER FINTIM=1.0, PRDEL=0.1, DELT=0.05\nMETHOD RKSFX\nPRINT X, Y, A2, B2\nEND\nSTOP\n"
    "      FUNCTION F(X)\n      IF (X) 1, 2, 3\n    1 F = -1.0\n      RETURN\n"
    "    2 F = 0.5\n      RETURN\n    3 F = 1.0\n      END\n"
    "      FUNCTION G(X)\n      K = X\n      G = 0.0\n      GO TO (1, 2), K\n      RETURN\n"
    "    1 G = 10.0\n      RETURN\n    2 G = 20.0\n      END\n"
    "      FUNCTION H(X)\n      N = X\n      H = 0.0\n      DO 10 I = 1, N\n"
    "      DO 10 J = 1, 3\n      H = H + 1.0\n   10 CONTINUE\n      END\n"
    "      SUBROUTINE SWAP(P, Q)\n      T = P\n      P = Q\n      Q = T\n      END\n"
    "ENDJOB\n",
    // PROCEDURE and NOSORT with IF/GO TO; WRITE in TERMINAL.
    "      Z = S + C\nPROCEDURE S, C = SUMS(A)\n      S = 0.0\n      DO 20 I = 1, 3\n"
    "      S = S + A\n20    CONTINUE\n      C = 2.0*S\nENDPRO\n      A = 1.0 + TIME\n"
    "      W = INTGRL(0.0, Z)\nNOSORT\n      IF (W .GT. 2.0) GO TO 30\n      V = W\n"
    "      GO TO 40\n   30 V = -W\n   40 CONTINUE\nTERMINAL\n      WRITE (6, 100) W, V\n"
    "  100 FORMAT (1H , 2F12.5)\nTIMER FINTIM=2.0, PRDEL=0.5\nMETHOD RECT\nPRINT Z, V\nEND\n"
    "STOP\nENDJOB\n",
    // Arrays: a computed subscript in range, then one past the end (the run fails).
    "STORAGE C(4)\nTABLE C(1-4)=(1.0, 2.0, 3.0, 4.0)\nNOSORT\n      K = 1.0 + 3.0*TIME\n"
    "      Y = C(K)\nTIMER FINTIM=1.5, PRDEL=0.25, DELT=0.25\nMETHOD RECT\nPRINT Y\nEND\n"
    "STOP\nENDJOB\n",
    // Function tables (one left at TIME 2: a warning), memory blocks, OUTSW, sources, switches.
    "FUNCTION TAB = 0.0,0.0, 1.0,2.0, 2.0,3.0\n"
    "      A1, A2 = OUTSW(SIN(6.0*TIME), 7.0)\n      D = DELAY(20, 0.3, A1)\n"
    "      T = AFGEN(TAB, TIME)\n      Q = NLFGEN(TAB, 0.5*TIME)\n      P = PULSE(0.1, A1)\n"
    "      M = MODINT(0.0, A1, A2, 1.0)\n      H = HSTRSS(0.0, -0.2, 0.2, SIN(3.0*TIME))\n"
    "      DX = DERIV(0.0, T)\n      R = RST(A1, A2, 0.0)\n"
    "      S1 = STEP(0.5) + RAMP(1.0)\n      S = S1 + IMPULS(0.0, 0.25) + SINE(0.2, 3.0, 0.1)\n"
    "      Z = ZHOLD(IMPULS(0.0, 0.1), SIN(TIME))\n"
    "      W1 = FCNSW(A1, 1.0, 2.0, 3.0) + INSW(A2, 1.0, 2.0)\n"
    "      W = W1 + DEADSP(-0.1, 0.1, A1)\n"
    "      U1 = QNTZR(0.1, T) + COMPAR(T, 1.0)\n      U = U1 + LIMIT(0.0, 1.0, T) + AMAX1(T, Q, "
    "0.5)\n"
    "      E1 = REALPL(0.0, 0.2, W) + LEDLAG(0.1, 0.3, U)\n"
    "      E = E1 + CMPXPL(0.0, 0.0, 0.5, 4.0, S)\n"
    "      I = INTGRL(0.0, W + D + M + E)\n"
    "TIMER FINTIM=2.5, PRDEL=0.1, DELT=0.01\nMETHOD RKS\n"
    "PRINT I, D, T, Q, P, M, H, DX, R, S, Z, U, E\nEND\nSTOP\nENDJOB\n",
    // CALL DEBUG's dump.
    "      X = INTGRL(1.0, -X)\nNOSORT\n      CALL DEBUG(2, 0.5)\n"
    "TIMER FINTIM=1.0, PRDEL=0.5, DELT=0.25\nMETHOD RKSFX\nPRINT X\nEND\nSTOP\nENDJOB\n",
};

// What the generated source of each deck above must hold (so the test reaches what it says),
// and whether its run fails.
struct Reaches {
    std::vector<std::string> source;
    bool fails = false;
};
const std::vector<Reaches> kReaches = {
    {{"r_ != "}},
    {{"r_ != "}, true},
    {{" else if (", "switch (static_cast<int>(k_))", "*cx->budget -="}},
    {{"*cx->budget -=", "cx->slow"}},
    {{"cx->slow"}, true},
    {{"cx->multifns", "cx->memfns", "blocks::zhold", "blocks::impuls", "blocks::qntzr"}},
    {{"cx->slow"}},
};

// The generated source in a cache folder (there is one).
std::string generated_source(const fs::path& cache) {
    for (const auto& e : fs::directory_iterator(cache)) {
        if (e.path().extension() == ".cpp") return csmp::test::read_file(e.path().string());
    }
    return "";
}

class CompiledConstruct : public ::testing::TestWithParam<std::size_t> {};

TEST_P(CompiledConstruct, GivesTheInterpretersResults) {
    const std::string& deck = kConstructs[GetParam()];
    const fs::path cache = fresh_cache("construct" + std::to_string(GetParam()));
    const auto interpreted = csmp::Model::translate(deck, "d.csmp");
    ASSERT_TRUE(interpreted.ok()) << interpreted.messages_text();
    const auto compiled = csmp::Model::translate(deck, "d.csmp", compiling(cache));
    ASSERT_TRUE(compiled.compiled().compiled) << compiled.messages_text();
    EXPECT_EQ(compiled.messages_text(), interpreted.messages_text());
    std::string out_a, out_b;
    csmp::Result a, b;
    out_a = csmp::test::captured_stdout([&] { a = compiled.run(); }); // WRITE, DEBUG
    out_b = csmp::test::captured_stdout([&] { b = interpreted.run(); });
    EXPECT_EQ(out_a, out_b);
    EXPECT_EQ(a.exit_code, b.exit_code);
    EXPECT_EQ(a.listing, b.listing);
    EXPECT_EQ(a.csv, b.csv);
    ASSERT_EQ(a.messages.size(), b.messages.size());
    for (std::size_t k = 0; k < a.messages.size(); ++k)
        EXPECT_EQ(a.messages[k].formatted, b.messages[k].formatted);
    const auto& reach = kReaches.at(GetParam());
    EXPECT_EQ(a.status == csmp::RunStatus::Failed, reach.fails);
    const std::string source = generated_source(cache);
    for (const auto& marker : reach.source)
        EXPECT_NE(source.find(marker), std::string::npos) << "the source has no " << marker;
    fs::remove_all(cache);
}

INSTANTIATE_TEST_SUITE_P(Constructs, CompiledConstruct,
                         ::testing::Range<std::size_t>(0, kConstructs.size()));

} // namespace
