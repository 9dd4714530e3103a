// `csmp trace` refuses what it cannot show: a --from that is no TIME (NaN, infinity) and more
// passes than a trace holds (explain::kMaxTracePasses); both before anything runs.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>

using csmp::test::run_cli;

namespace {

const char* kDeck = "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.1\nPRINT X\nEND\n";

TEST(TraceLimits, AFromThatIsNoTimeIsRefused) {
    for (const char* from : {"nan", "inf", "-inf"}) {
        auto r = run_cli(std::string("trace --from ") + from, kDeck);
        EXPECT_EQ(r.code, 64) << from << ": " << r.err;
        EXPECT_NE(r.err.find("--from must be a finite TIME"), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "") << from;
    }
}

TEST(TraceLimits, MorePassesThanATraceHoldsAreRefused) {
    auto r = run_cli("trace --passes 1000001", kDeck);
    EXPECT_EQ(r.code, 64) << r.err;
    EXPECT_NE(r.err.find("a trace shows at most 1000000 passes, not 1000001"), std::string::npos)
        << r.err;
    auto ok = run_cli("trace --passes 1000000", kDeck); // the limit itself is allowed
    EXPECT_EQ(ok.code, 0) << ok.err;
}

} // namespace
