// Message text on the terminal (diag::printable_message, diag::format): messages are UTF-8 and
// printed as such ("docs/language.md §12", issue 23, where the PIPE refusal printed
// "\xC2\xA712"); malformed UTF-8, control characters and bidirectional controls are still
// written as \xHH, and a card's echo keeps its byte escapes (its caret counts bytes).
#include "api/csmp.hpp"
#include "diag/diagnostics.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using csmp::diag::printable_message;

TEST(MessageText, WellFormedUtf8IsKept) {
    EXPECT_EQ(printable_message("docs/language.md \xC2\xA7"
                                "12"),
              "docs/language.md \xC2\xA7"
              "12");                                                      // U+00A7, 2 bytes
    EXPECT_EQ(printable_message("\xE2\x89\xA4 1"), "\xE2\x89\xA4 1");     // U+2264, 3 bytes
    EXPECT_EQ(printable_message("\xF0\x9F\x98\x80"), "\xF0\x9F\x98\x80"); // U+1F600, 4 bytes
    EXPECT_EQ(printable_message("\xC2\xA0"), "\xC2\xA0"); // U+00A0, the first after C1
    EXPECT_EQ(printable_message("plain ASCII ~"), "plain ASCII ~");
}

TEST(MessageText, MalformedUtf8IsEscapedByteByByte) {
    EXPECT_EQ(printable_message("a\xC3"), "a\\xC3");                 // truncated at the end
    EXPECT_EQ(printable_message("\xC3("), "\\xC3(");                 // no continuation byte
    EXPECT_EQ(printable_message("\xA7"), "\\xA7");                   // a lone continuation
    EXPECT_EQ(printable_message("\xC0\xAF"), "\\xC0\\xAF");          // overlong '/'
    EXPECT_EQ(printable_message("\xE0\x80\xAF"), "\\xE0\\x80\\xAF"); // overlong, 3 bytes
    EXPECT_EQ(printable_message("\xED\xA0\x80"), "\\xED\\xA0\\x80"); // surrogate U+D800
    EXPECT_EQ(printable_message("\xF4\x90\x80\x80"),
              "\\xF4\\x90\\x80\\x80");                      // U+110000, beyond Unicode
    EXPECT_EQ(printable_message("\xE2\x82"), "\\xE2\\x82"); // 3-byte form cut short
}

TEST(MessageText, ControlsAreEscaped) {
    EXPECT_EQ(printable_message("a\x01z"), "a\\x01z");
    EXPECT_EQ(printable_message("a\nz"), "a\\x0Az");
    EXPECT_EQ(printable_message("\x7F"), "\\x7F");
    EXPECT_EQ(printable_message("\xC2\x85"), "\\xC2\\x85");          // U+0085, a C1 control
    EXPECT_EQ(printable_message("\xE2\x80\xAE"), "\\xE2\\x80\\xAE"); // U+202E, right-to-left
    EXPECT_EQ(printable_message("\xE2\x81\xA6"), "\\xE2\\x81\\xA6"); // U+2066, an isolate
}

TEST(MessageText, FormatKeepsTheMessagesUtf8AndTheCardsEscapes) {
    csmp::diag::Diagnostic d;
    d.severity = csmp::diag::Severity::Error;
    d.loc = {1, 13}; // the '=' after the two bytes of U+00E9
    d.message = "see \xC2\xA7"
                "12";
    d.card = "PARAMETER \xC3\xA9=1.0";
    // The card's two bytes are 8 characters when escaped: the caret (column 13, after them)
    // moves by 6 to column 19.
    EXPECT_EQ(csmp::diag::format(d, "d.csmp"), "d.csmp:1:13: error: see \xC2\xA7"
                                               "12\n"
                                               "PARAMETER \\xC3\\xA9=1.0\n"
                                               "                  ^\n");
}

const char* kPipeDeck = R"(      X = INTGRL(0.0, 1.0)
      Y = PIPE(X)
TIMER FINTIM=1.0, PRDEL=0.5
PRINT X, Y
END
STOP
)";

TEST(MessageText, ThePipeRefusalNamesItsSectionInUtf8) {
    const std::string want = "docs/language.md \xC2\xA7"
                             "12";
    // The library's message (Python, the browser) and its formatted text...
    const auto m = csmp::Model::translate(kPipeDeck, "d.csmp");
    ASSERT_FALSE(m.ok());
    bool found = false;
    for (const auto& msg : m.messages()) {
        if (msg.message.find("PIPE") == std::string::npos) continue;
        found = true;
        EXPECT_NE(msg.message.find(want), std::string::npos) << msg.message;
        EXPECT_NE(msg.formatted.find(want), std::string::npos) << msg.formatted;
        EXPECT_EQ(msg.formatted.find("\\x"), std::string::npos) << msg.formatted;
    }
    EXPECT_TRUE(found) << m.messages_text();
    // ...and the CLI's stderr.
    const auto r = csmp::test::run_cli("check", kPipeDeck);
    EXPECT_EQ(r.code, 65);
    EXPECT_NE(r.err.find("d.csmp:2:11: error: PIPE is a CSMP III function"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(want), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("\\xC2"), std::string::npos) << r.err;
}

} // namespace
