// A result file written over an old one ends as `>` would leave it (issue 24, part G): its
// permission bits, owner and group stay, a hard link keeps seeing the same file, and a file
// the user may not write is refused (exit 74) and left as it was. Before, the rename of a
// fresh temporary turned a 0600 result into 0644, replaced a read-only file, split hard links
// and made the result the runner's. io/files.hpp, docs/semantics.md "Result files".
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <unistd.h>

namespace {

using csmp::test::run_shell;

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

const std::string kDeck = "      X = INTGRL(1.0, -X)\nTIMER FINTIM=1.0, PRDEL=0.5, DELT=0.25\n"
                          "METHOD RECT\nPRINT X\nEND\nSTOP\n";
// RECT, DELT 0.25: X = 0.75^(4 TIME), exact in binary.
const std::string kCsv = "RUN,TIME,X\n1,0,1\n1,0.5,0.5625\n1,1,0.31640625\n";

// Runs `script` as the unprivileged user nobody (65534) when the tests run as root (a
// root-owned file is writable by root whatever its mode), as the user otherwise. The folder
// is opened to everyone so nobody may make files in it. "" when that cannot be done.
std::string as_a_user(const std::string& script) {
    if (::geteuid() != 0) return script;
    if (std::system("command -v setpriv > /dev/null 2>&1") != 0) return "";
    return "chmod 777 . && setpriv --reuid=65534 --regid=65534 --clear-groups sh -c '" + script +
           "'";
}

TEST(ResultFileIdentity, ThePermissionBitsStay) {
    // 0600 and 0640 survive the rewrite; a new file gets 0666 less the umask (0600 under 077).
    auto r = run_shell("echo old > o.csv && chmod 600 o.csv && echo old > o.tsv && "
                       "chmod 640 o.tsv && echo old > o.mat && chmod 604 o.mat && "
                       "\"$CSMP\" run --csv o.csv --tsv o.tsv --mat o.mat d.csmp > /dev/null && "
                       "(umask 077 && \"$CSMP\" run --csv new.csv d.csmp > /dev/null) && "
                       "stat -c '%n %a' o.csv o.tsv o.mat new.csv && ls -a | grep -c tmp",
                       kDeck, {"o.csv", "new.csv"});
    EXPECT_EQ(r.out, "o.csv 600\no.tsv 640\no.mat 604\nnew.csv 600\n0\n") << r.err;
    EXPECT_EQ(r.files["o.csv"], kCsv);
    EXPECT_EQ(r.files["new.csv"], kCsv);
}

TEST(ResultFileIdentity, AHardLinkSeesTheNewResult) {
    // Written in place: one inode, two names, both the new table.
    auto r = run_shell("echo old > o.csv && ln o.csv other.csv && i=$(stat -c %i o.csv) && "
                       "\"$CSMP\" run --csv o.csv d.csmp > /dev/null && "
                       "[ \"$(stat -c %i o.csv)\" = \"$i\" ] && stat -c %h o.csv",
                       kDeck, {"o.csv", "other.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "2\n");
    EXPECT_EQ(r.files["o.csv"], kCsv);
    EXPECT_EQ(r.files["other.csv"], kCsv);
}

TEST(ResultFileIdentity, TheOwnerAndGroupStay) {
    if (::geteuid() != 0) GTEST_SKIP() << "making a file of another user needs root";
    // As root the temporary is given the old file's owner (fchown) and renamed.
    auto r = run_shell("echo old > o.csv && chown 65534:65534 o.csv && chmod 660 o.csv && "
                       "\"$CSMP\" run --csv o.csv d.csmp > /dev/null && stat -c '%u:%g %a' o.csv",
                       kDeck, {"o.csv"});
    EXPECT_EQ(r.out, "65534:65534 660\n") << r.err;
    EXPECT_EQ(r.files["o.csv"], kCsv);
}

TEST(ResultFileIdentity, AnotherUsersWritableFileIsWrittenInPlace) {
    // A user cannot give a file away: the file of another user that they may write is written
    // in place (same inode, same owner), also in a folder they may not write.
    if (::geteuid() != 0) GTEST_SKIP() << "making a file of another user needs root";
    const std::string script = as_a_user("\"$CSMP\" run --csv o.csv d.csmp > /dev/null && "
                                         "\"$CSMP\" run --csv ro/o.csv d.csmp > /dev/null");
    if (script.empty()) GTEST_SKIP() << "setpriv missing: cannot run as another user";
    auto r = run_shell("echo old > o.csv && chmod 666 o.csv && mkdir ro && echo old > ro/o.csv && "
                       "chmod 666 ro/o.csv && i=$(stat -c %i o.csv) && " +
                           script +
                           " && [ \"$(stat -c %i o.csv)\" = \"$i\" ] && "
                           "stat -c '%u %a' o.csv ro/o.csv",
                       kDeck, {"o.csv", "ro/o.csv"});
    EXPECT_EQ(r.out, "0 666\n0 666\n") << r.err;
    EXPECT_EQ(r.files["o.csv"], kCsv);
    EXPECT_EQ(r.files["ro/o.csv"], kCsv);
}

TEST(ResultFileIdentity, AReadOnlyResultIsRefusedAndKept) {
    const std::string script =
        as_a_user("\"$CSMP\" run --csv o.csv d.csmp > /dev/null; echo run $?; "
                  "\"$CSMP\" run --mat o.mat d.csmp > /dev/null; echo mat $?; "
                  "\"$CSMP\" sweep --set K=1,2 -q --summary o.sum k.csmp; echo sweep $?");
    if (script.empty()) GTEST_SKIP() << "setpriv missing: cannot run as another user";
    auto r = run_shell("printf 'PARAMETER K=1.0\\n      X = INTGRL(1.0, -K*X)\\nTIMER FINTIM=1.0, "
                       "PRDEL=0.5\\nPRINT X\\nEND\\nSTOP\\n' > k.csmp && "
                       "for f in o.csv o.mat o.sum; do echo old > $f; chmod 444 $f; done && " +
                           script,
                       kDeck, {"o.csv", "o.mat", "o.sum"});
    EXPECT_EQ(r.out, "run 74\nmat 74\nsweep 74\n") << r.err;
    for (const char* f : {"o.csv", "o.mat", "o.sum"}) {
        EXPECT_EQ(r.files[f], "old\n") << f;
        EXPECT_TRUE(has(r.err, std::string("cannot write '") + f +
                                   "': Permission denied (csmp does not replace a file it may "
                                   "not write)"))
            << r.err;
    }
}

} // namespace
