// The library API (interpreter/api/csmp.hpp): what every host relies on. The listing and CSV
// equal the CLI's bytes; overrides at run time equal --set; INCLUDE through a virtual file
// system; several threads run one model and several models at once with the same answers as
// one thread; a run stops when its cancel flag is set.
#include "api/csmp.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

namespace {

using csmp::test::run_cli;

const char* kDeck = R"(TITLE FIRST-ORDER LAG
PARAMETER TAU=2.0, K=1.5
      Y = REALPL(0.0, TAU, K*STEP(0.0))
      H = ZHOLD(IMPULS(0.0, 0.25), Y)
TIMER FINTIM=4.0, PRDEL=0.5, DELT=0.05
METHOD RKSFX
PRINT Y, H
END
STOP
ENDJOB
)";

TEST(Api, ListingAndCsvAreTheClisBytes) {
    const auto model = csmp::Model::translate(kDeck, "d.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    const auto r = model.run();
    ASSERT_EQ(r.status, csmp::RunStatus::Ok);
    const auto cli = run_cli("run --csv out.csv", kDeck, {"out.csv"});
    ASSERT_EQ(cli.code, 0) << cli.err;
    EXPECT_EQ(r.listing, cli.out);
    EXPECT_EQ(r.csv, cli.files.at("out.csv"));
}

TEST(Api, ColumnsHoldEveryOutputRowAndNameTheHeldSignals) {
    const auto r = csmp::Model::translate(kDeck, "d.csmp").run();
    ASSERT_EQ(r.runs.size(), 1U);
    const auto& run = r.runs[0];
    EXPECT_EQ(run.names, (std::vector<std::string>{"Y", "H"}));
    EXPECT_EQ(run.printed, 2U);
    EXPECT_EQ(run.stairs, (std::vector<std::string>{"H"})); // the ZHOLD output
    ASSERT_EQ(run.time.size(), 9U);                         // 0, 0.5, ..., 4
    EXPECT_EQ(run.time.back(), 4.0);
    const auto* y = run.column("Y");
    ASSERT_NE(y, nullptr);
    // Y = K(1 - exp(-t/TAU)); RK4 at DELT 0.05 (h/TAU = 0.025) is within 1e-7 of it.
    EXPECT_NEAR(y->back(), 1.5 * (1 - std::exp(-4.0 / 2.0)), 1e-7);
    EXPECT_EQ(run.column("NOPE"), nullptr);
}

TEST(Api, OverridesAtRunTimeEqualSetAtTranslationAndTheCli) {
    const auto model = csmp::Model::translate(kDeck, "d.csmp");
    csmp::RunOptions ro;
    ro.set["tau"] = 0.5; // names in any case
    const auto at_run = model.run(ro);
    csmp::TranslateOptions to;
    to.set["TAU"] = 0.5;
    const auto at_translation = csmp::Model::translate(kDeck, "d.csmp", to).run();
    const auto cli = run_cli("run --set TAU=0.5 --csv out.csv", kDeck, {"out.csv"});
    EXPECT_EQ(at_run.csv, at_translation.csv);
    EXPECT_EQ(at_run.csv, cli.files.at("out.csv"));
    EXPECT_NE(at_run.csv, model.run().csv); // and the model itself is unchanged

    csmp::RunOptions bad;
    bad.set["NOSUCH"] = 1.0;
    const auto refused = model.run(bad);
    EXPECT_EQ(refused.status, csmp::RunStatus::ModelError);
    EXPECT_EQ(refused.exit_code, 65);
    ASSERT_FALSE(refused.messages.empty());
    EXPECT_NE(refused.messages[0].message.find("NOSUCH"), std::string::npos);
}

TEST(Api, IncludeReadsTheVirtualFileSystemAndMessagesNameTheIncludedFile) {
    csmp::TranslateOptions to;
    to.files["models/plant.csmp"] = "      Y = INTGRL(0.0, 1.0)\n      Z = FOO(Y)\nEND\n";
    const auto model = csmp::Model::translate(
        "INCLUDE ../models/plant.csmp\nTIMER FINTIM=1.0, DELT=0.1\nPRINT Y\nEND\nSTOP\n",
        "decks/main.csmp", to);
    EXPECT_FALSE(model.ok());
    bool found = false;
    for (const auto& m : model.messages()) {
        if (m.severity != csmp::Severity::Error) continue;
        EXPECT_EQ(m.file, "models/plant.csmp"); // the INCLUDE path, normalised
        EXPECT_EQ(m.line, 2);
        EXPECT_EQ(m.card, "      Z = FOO(Y)");
        EXPECT_NE(m.formatted.find("plant.csmp:2:"), std::string::npos) << m.formatted;
        found = true;
    }
    EXPECT_TRUE(found) << model.messages_text();

    const auto missing = csmp::Model::translate("INCLUDE nowhere.csmp\nEND\n", "main.csmp");
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(missing.messages_text().find("No such file in the deck's file set"),
              std::string::npos)
        << missing.messages_text();
}

TEST(Api, ParametersAreListedOnceWithTheValueThatTakesEffect) {
    const auto model = csmp::Model::translate(
        "PARAMETER A=1.0, B=2.0\nPARAMETER A=3.0\nINCON Y0=0.5\n      Y = INTGRL(Y0, A*B)\n"
        "TIMER FINTIM=1.0, DELT=0.1\nPRINT Y\nEND\nSTOP\n",
        "p.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    const auto params = model.parameters();
    ASSERT_EQ(params.size(), 3U);
    EXPECT_EQ(params[0].name, "A");
    EXPECT_EQ(params[0].value, 3.0);
    EXPECT_EQ(params[0].line, 2);
    EXPECT_EQ(params[1].name, "B");
    EXPECT_EQ(params[2].kind, "INCON");
}

TEST(Api, SeveralThreadsRunOneModelAndSeveralModelsWithTheSameAnswers) {
    const auto model = csmp::Model::translate(kDeck, "d.csmp");
    const std::string expected = model.run().csv;
    constexpr int kThreads = 4;
    std::vector<std::string> got(kThreads);
    std::vector<std::string> other(kThreads);
    std::vector<std::thread> threads;
    for (int i = 0; i < kThreads; ++i) {
        threads.emplace_back([&, i] {
            for (int k = 0; k < 5; ++k)
                got[i] = model.run().csv;
            // A model of its own, translated on this thread, with its own override.
            csmp::TranslateOptions to;
            to.set["K"] = 1.0 + i;
            other[i] = csmp::Model::translate(kDeck, "d.csmp", to).run().csv;
        });
    }
    for (auto& t : threads)
        t.join();
    for (int i = 0; i < kThreads; ++i) {
        EXPECT_EQ(got[i], expected);
        csmp::RunOptions ro;
        ro.set["K"] = 1.0 + i;
        EXPECT_EQ(other[i], model.run(ro).csv);
    }
}

TEST(Api, ARunStopsWhenItsCancelFlagIsSetAndKeepsItsRows) {
    const auto model = csmp::Model::translate(
        "      Y = INTGRL(0.0, 1.0)\nTIMER FINTIM=1.0E6, DELT=0.001, PRDEL=1.0\nMETHOD RKSFX\n"
        "PRINT Y\nEND\nSTOP\n",
        "long.csmp");
    ASSERT_TRUE(model.ok()) << model.messages_text();
    std::atomic<bool> stop{false};
    csmp::RunOptions ro;
    ro.cancel = &stop;
    std::atomic<int> calls{0};
    ro.progress = [&](int, double time, double) {
        if (time > 0) stop = true; // stopped from the host's side while the run goes on
        ++calls;
    };
    const auto r = model.run(ro);
    EXPECT_EQ(r.status, csmp::RunStatus::Interrupted);
    EXPECT_FALSE(r.interrupted_at.empty());
    ASSERT_EQ(r.runs.size(), 1U);
    EXPECT_GT(r.runs[0].time.size(), 1U);
    EXPECT_LT(r.runs[0].time.back(), 1.0E6);
    EXPECT_GT(calls.load(), 0);
}

TEST(Api, EvaluateAndSortListing) {
    const auto model = csmp::Model::translate(kDeck, "d.csmp");
    EXPECT_EQ(model.evaluate("amax1", {1.0, 4.0, 2.0}).value, 4.0);
    const auto none = model.evaluate("NOSUCH", {1.0});
    EXPECT_FALSE(none.value);
    EXPECT_FALSE(none.runtime_failure);
    EXPECT_NE(none.why.find("NOSUCH"), std::string::npos);
    EXPECT_EQ(model.sort_listing().rfind("OUTPUT VARIABLE SEQUENCE\n", 0), 0U);
    const auto broken = csmp::Model::translate("      Y = (1.0\nEND\n", "b.csmp");
    EXPECT_EQ(broken.run().status, csmp::RunStatus::ModelError);
    EXPECT_EQ(broken.sort_listing(), "");
}

} // namespace
