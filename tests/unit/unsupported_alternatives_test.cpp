// What csmp refuses (docs/language.md section 12) it refuses with what to write instead, in
// `csmp check` as in every other command (issue 25, item 4).
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>

using csmp::test::run_cli;

namespace {

std::string check_err(const std::string& deck) {
    auto r = run_cli("check", deck);
    EXPECT_EQ(r.code, 65) << r.err;
    return r.err;
}

const char* kTail = "TIMER FINTIM=1.0\nPRINT Y\nEND\n";

TEST(UnsupportedAlternatives, PipePointsAtDelay) {
    const auto err = check_err(std::string("      X = TIME\n      Y = PIPE(X)\n") + kTail);
    EXPECT_NE(err.find("PIPE is a CSMP III function"), std::string::npos) << err;
    EXPECT_NE(err.find("write DELAY(N, P, X)"), std::string::npos) << err;
}

TEST(UnsupportedAlternatives, TwovarPointsAtAFortranFunction) {
    const auto err = check_err(std::string("      X = TIME\n      Y = TWOVAR(X, X)\n") + kTail);
    EXPECT_NE(err.find("write a FORTRAN FUNCTION F(X, Y) after STOP"), std::string::npos) << err;
}

TEST(UnsupportedAlternatives, TranslatorControlsSayToLeaveTheCardOut) {
    for (const char* card : {"DECK", "OVERLAY"}) {
        const auto err = check_err(std::string(card) + "\n      Y = INTGRL(1.0, -Y)\n" + kTail);
        EXPECT_NE(err.find(std::string("'") + card + "' statements are not supported"),
                  std::string::npos)
            << err;
        EXPECT_NE(err.find("leave the card out"), std::string::npos) << err;
    }
}

TEST(UnsupportedAlternatives, AnUnsupportedMethodNamesTheMethodsThereAre) {
    const auto err = check_err("      Y = INTGRL(1.0, -Y)\nMETHOD CENTRL\n" + std::string(kTail));
    EXPECT_NE(err.find("METHOD CENTRL is not supported"), std::string::npos) << err;
    EXPECT_NE(err.find("use RKS, RKSFX"), std::string::npos) << err;
}

} // namespace
