// What sweeps and merges refuse (issue 24 part J): merge checks each shard against its record
// (FILE.shard: a row short of fields, a shard missing, a shard cut at a row boundary, shards
// of two sweeps), draws that could overflow are refused, a case count past 2^64 is counted
// exactly, the MPI wire decoder takes empty vectors and any bytes, and numbers in messages
// are in their shortest exact form.
#include "sweep/merge.hpp"
#include "sweep/plan.hpp"
#include "sweep/runner.hpp"
#include "sweep/shard_record.hpp"
#include "sweep/wire.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace sw = csmp::sweep;
namespace fs = std::filesystem;
using csmp::test::read_file;
using csmp::test::run_shell;

sw::Axis axis(const std::string& text) {
    sw::Axis a;
    EXPECT_EQ(sw::parse_axis(text, a), "") << text;
    return a;
}

// A scratch folder, removed at the end of the test.
struct Dir {
    fs::path path = fs::temp_directory_path() / ("csmp_sweep_checks_" + std::to_string(::getpid()) +
                                                 "_" + std::to_string(++serial()));
    Dir() { fs::create_directories(path); }
    ~Dir() { fs::remove_all(path); }
    static int& serial() {
        static int n = 0;
        return n;
    }
    [[nodiscard]] std::string operator/(const std::string& name) const {
        return (path / name).string();
    }
};

// Writes `text` as shard k of n of a plan of `cases` cases (plan hash `plan`), with the record
// csmp sweep would write for exactly these bytes.
void write_shard(const std::string& path, const std::string& text, std::size_t k, std::size_t n,
                 std::size_t cases, std::uint64_t plan = 0x1234) {
    std::ofstream(path, std::ios::binary) << text;
    sw::ShardRecord r;
    r.k = k;
    r.n = n;
    r.plan_cases = cases;
    r.plan_hash = plan;
    std::tie(r.first, r.last) = sw::shard_range(cases, k, n);
    r.bytes = text.size();
    sw::Fnv1a h;
    h.add(text);
    r.hash = h.h;
    std::ofstream(sw::record_path(path), std::ios::binary) << sw::format_record(r);
}

const std::string kLong = "CASE,K,RUN,TIME,X\n";
const std::string kSummary = "CASE,K,RUN,STATUS,FINISH,END_TIME,X,MESSAGE\n";

TEST(SweepChecks, FnvIsTheStandardFnv1a64) {
    // The published FNV-1a 64-bit test vectors (Fowler, Noll, Vo).
    auto of = [](const std::string& s) {
        sw::Fnv1a f;
        f.add(s);
        return f.h;
    };
    EXPECT_EQ(of(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(of("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(of("foobar"), 0x85944171f73967e8ULL);
}

TEST(SweepChecks, ARecordReadsBackAndABadOneIsRefused) {
    sw::ShardRecord r{2, 3, 10, 0xfeedULL, 4, 7, 99, 0xabcdef0123456789ULL};
    const std::string text = sw::format_record(r);
    EXPECT_NE(text.find("shard 2/3\n"), std::string::npos) << text;
    EXPECT_NE(text.find("fnv1a64 0xabcdef0123456789\n"), std::string::npos) << text;
    sw::ShardRecord back;
    ASSERT_EQ(sw::parse_record(text, back), "");
    EXPECT_EQ(back.k, 2u);
    EXPECT_EQ(back.n, 3u);
    EXPECT_EQ(back.plan_cases, 10u);
    EXPECT_EQ(back.plan_hash, 0xfeedULL);
    EXPECT_EQ(back.first, 4u);
    EXPECT_EQ(back.last, 7u);
    EXPECT_EQ(back.bytes, 99u);
    EXPECT_EQ(back.hash, 0xabcdef0123456789ULL);
    // shard 2 of 3 of 10 cases is [4, 7): any other slice is not that shard's.
    std::string other = text;
    other.replace(other.find("cases 4 7"), 9, "cases 4 8");
    EXPECT_NE(sw::parse_record(other, back).find("is not shard 2 of 3 of 10 cases"),
              std::string::npos);
    EXPECT_NE(sw::parse_record(text.substr(0, text.size() - 1), back), ""); // cut in a line
    EXPECT_NE(sw::parse_record("csmp-shard 2\n", back).find("version '2'"), std::string::npos);
    std::string no_bytes = text;
    no_bytes.erase(no_bytes.find("bytes 99\n"), 9);
    EXPECT_EQ(sw::parse_record(no_bytes, back), "no 'bytes COUNT' line");
}

TEST(SweepChecks, MergeRefusesARowShortOfFields) {
    Dir d;
    write_shard(d / "a.csv", kLong + "1,0.1,1,0,1\n2,0.2,1,0\n", 1, 2, 4);
    write_shard(d / "b.csv", kLong + "3,0.3,1,0,1\n4,0.4,1,0,1\n", 2, 2, 4);
    bool io = true;
    const auto why = sw::merge_files({d / "a.csv", d / "b.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("a.csv' line 3: 4 fields, the header has 5"), std::string::npos) << why;
    EXPECT_FALSE(io);
    EXPECT_FALSE(fs::exists(d / "m.csv")); // nothing written
}

TEST(SweepChecks, MergeCountsAQuotedCommaAsPartOfItsField) {
    Dir d;
    // Summary rows (a row per case): MESSAGE quoted, holding commas and a doubled quote.
    const std::string a = kSummary + "1,0.1,1,ok,TIME,1,0.5,\n";
    const std::string b = kSummary + "2,0.2,,failed,,,,\"a, b \"\"c\"\", d\"\n";
    write_shard(d / "a.csv", a, 1, 2, 2);
    write_shard(d / "b.csv", b, 2, 2, 2);
    bool io = true;
    EXPECT_EQ(sw::merge_files({d / "b.csv", d / "a.csv"}, d / "m.csv", io), "");
    EXPECT_EQ(read_file(d / "m.csv"), a + b.substr(kSummary.size()));
}

TEST(SweepChecks, MergeRefusesAMissingShardAndAShardTwice) {
    Dir d;
    for (std::size_t k = 1; k <= 3; ++k) {
        // 7 cases in 3 shards: [0,3), [3,5), [5,7).
        const auto [first, last] = sw::shard_range(7, k, 3);
        std::string text = kLong;
        for (std::size_t c = first; c < last; ++c)
            text += std::to_string(c + 1) + ",1,1,0,1\n";
        write_shard(d / ("s" + std::to_string(k) + ".csv"), text, k, 3, 7);
    }
    bool io = true;
    auto why = sw::merge_files({d / "s1.csv", d / "s3.csv"}, d / "m.csv", io);
    EXPECT_EQ(why, "shard 2/3 (cases 4-5) is in none of the files (2 of 3 shards given)");
    EXPECT_FALSE(io);
    // The last shard missing: the long table's cases alone could not tell (a case may have no
    // rows); the record does.
    why = sw::merge_files({d / "s1.csv", d / "s2.csv"}, d / "m.csv", io);
    EXPECT_EQ(why, "shard 3/3 (cases 6-7) is in none of the files (2 of 3 shards given)");
    why = sw::merge_files({d / "s1.csv", d / "s2.csv", d / "s2.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("are both shard 2/3"), std::string::npos) << why;
    EXPECT_FALSE(fs::exists(d / "m.csv"));
    EXPECT_EQ(sw::merge_files({d / "s2.csv", d / "s3.csv", d / "s1.csv"}, d / "m.csv", io), "");
}

TEST(SweepChecks, MergeRefusesAShardCutAtARowBoundary) {
    Dir d;
    const std::string whole = kLong + "1,1,1,0,1\n1,1,1,0.5,0.6\n2,2,1,0,1\n";
    write_shard(d / "a.csv", whole, 1, 1, 2);
    // The file loses its last row after the record was written (a copy cut short).
    const std::string cut = whole.substr(0, whole.size() - std::string("2,2,1,0,1\n").size());
    std::ofstream(d / "a.csv", std::ios::binary | std::ios::trunc) << cut;
    bool io = true;
    auto why = sw::merge_files({d / "a.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find(std::to_string(cut.size()) + " bytes, its shard record says " +
                       std::to_string(whole.size()) + ": it was cut short"),
              std::string::npos)
        << why;
    EXPECT_FALSE(io);
    // The same size, other bytes.
    std::string changed = whole;
    changed[kLong.size()] = '3';
    std::ofstream(d / "a.csv", std::ios::binary | std::ios::trunc) << changed;
    why = sw::merge_files({d / "a.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("differs from what its shard wrote"), std::string::npos) << why;
}

TEST(SweepChecks, MergeRefusesASummaryMissingACaseOfItsShard) {
    Dir d;
    // Shard 1 of 1 of 3 cases, case 2 missing (the record matches the bytes: written so).
    write_shard(d / "a.csv", kSummary + "1,1,1,ok,TIME,1,1,\n3,1,1,ok,TIME,1,1,\n", 1, 1, 3);
    bool io = true;
    auto why = sw::merge_files({d / "a.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("has no row of case 2 (line 3 is CASE 3)"), std::string::npos) << why;
    write_shard(d / "b.csv", kSummary + "1,1,1,ok,TIME,1,1,\n", 1, 1, 3);
    why = sw::merge_files({d / "b.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("has no row of cases 2-3 (its last rows are missing)"), std::string::npos)
        << why;
    // A CASE outside the shard's slice.
    write_shard(d / "c.csv", kLong + "2,1,1,0,1\n", 2, 2, 4);
    why = sw::merge_files({d / "c.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("CASE 2 is not in shard 2/2 (cases 3-4)"), std::string::npos) << why;
    write_shard(d / "e.csv", kLong + "3,1,1,0,1\n", 1, 2, 4);
    why = sw::merge_files({d / "e.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("CASE 3 is not in shard 1/2 (cases 1-2)"), std::string::npos) << why;
}

TEST(SweepChecks, MergeRefusesShardsOfDifferentPlans) {
    Dir d;
    write_shard(d / "a.csv", kLong + "1,1,1,0,1\n", 1, 2, 2, 0x1111);
    write_shard(d / "b.csv", kLong + "2,1,1,0,1\n", 2, 2, 2, 0x2222);
    bool io = true;
    auto why = sw::merge_files({d / "a.csv", d / "b.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("are shards of different sweeps"), std::string::npos) << why;
    write_shard(d / "c.csv", kLong + "2,1,1,0,1\n", 2, 2, 3, 0x1111); // 3 cases, not 2
    why = sw::merge_files({d / "a.csv", d / "c.csv"}, d / "m.csv", io);
    EXPECT_NE(why.find("are shards of different sweeps"), std::string::npos) << why;
    EXPECT_FALSE(io);
}

TEST(SweepChecks, MergeWithoutARecordIsAnIoErrorNamingIt) {
    Dir d;
    std::ofstream(d / "a.csv") << kLong << "1,1,1,0,1\n";
    bool io = false;
    const auto why = sw::merge_files({d / "a.csv"}, d / "m.csv", io);
    EXPECT_TRUE(io);
    EXPECT_NE(why.find("has no shard record: cannot read '" + (d / "a.csv.shard") + "'"),
              std::string::npos)
        << why;
}

TEST(SweepChecks, ThePlanHashTellsPlansApart) {
    sw::Plan a, b, c;
    ASSERT_EQ(sw::make_plan({{axis("K=1,2,3")}, 0, 1}, a, 10), "");
    ASSERT_EQ(sw::make_plan({{axis("K=1,2,4")}, 0, 1}, b, 10), "");
    ASSERT_EQ(sw::make_plan({{axis("M=1,2,3")}, 0, 1}, c, 10), "");
    EXPECT_NE(sw::plan_hash(a), sw::plan_hash(b));
    EXPECT_NE(sw::plan_hash(a), sw::plan_hash(c));
    sw::Plan again;
    ASSERT_EQ(sw::make_plan({{axis("K=1,2,3")}, 0, 1}, again, 10), "");
    EXPECT_EQ(sw::plan_hash(a), sw::plan_hash(again));
}

// The CLI end to end: shards written by csmp sweep carry their records; merge joins them into
// the whole sweep's bytes and exits 65 for what the files hold, 74 for a file it cannot read.
TEST(SweepChecks, TheCliWritesRecordsAndMergeExitsWithItsCodes) {
    const std::string deck = "PARAMETER K=1.0\nINCON X0=1.0\n      X = INTGRL(X0, -K*X)\n"
                             "TIMER FINTIM=1.0, DELT=0.125, PRDEL=0.5\nPRINT X\nEND\nSTOP\n";
    auto r = run_shell(
        R"(set -e
$CSMP sweep d.csmp --set K=0.1:1:10 --csv whole.csv -q
for k in 1 2 3; do $CSMP sweep d.csmp --set K=0.1:1:10 --shard $k/3 --csv s$k.csv -q; done
$CSMP sweep d.csmp --set K=0.1:1:11 --shard 3/3 --csv other3.csv -q
$CSMP merge -o m.csv s2.csv s3.csv s1.csv
cmp m.csv whole.csv
head -n 3 s2.csv > cut2.csv; cp s2.csv.shard cut2.csv.shard
$CSMP merge -o x.csv s1.csv cut2.csv s3.csv 2> cut.err || echo $? >> codes
$CSMP merge -o x.csv s1.csv s2.csv 2> missing.err || echo $? >> codes
$CSMP merge -o x.csv s1.csv s2.csv other3.csv 2> plans.err || echo $? >> codes
$CSMP sweep d.csmp --set K=0.1:1:10 --shard 1/3 --csv /dev/null -q
if [ -e /dev/null.shard ]; then echo made >> devnull; rm -f /dev/null.shard; fi
rm s3.csv.shard
$CSMP merge -o x.csv s1.csv s2.csv s3.csv 2> norecord.err || echo $? >> codes
test ! -e x.csv
)",
        deck,
        {"s1.csv.shard", "cut.err", "missing.err", "plans.err", "norecord.err", "codes",
         "devnull"});
    ASSERT_EQ(r.code, 0) << r.err;
    // 10 cases in 3 shards: [0,4), [4,7), [7,10).
    EXPECT_NE(r.files["s1.csv.shard"].find("shard 1/3\nplan-cases 10\n"), std::string::npos)
        << r.files["s1.csv.shard"];
    EXPECT_NE(r.files["s1.csv.shard"].find("cases 0 4\n"), std::string::npos);
    EXPECT_NE(r.files["cut.err"].find("'cut2.csv' has "), std::string::npos) << r.files["cut.err"];
    EXPECT_NE(r.files["missing.err"].find("shard 3/3 (cases 8-10) is in none of the files"),
              std::string::npos)
        << r.files["missing.err"];
    EXPECT_NE(r.files["plans.err"].find("are shards of different sweeps"), std::string::npos)
        << r.files["plans.err"];
    EXPECT_NE(r.files["norecord.err"].find("cannot read 's3.csv.shard'"), std::string::npos)
        << r.files["norecord.err"];
    EXPECT_EQ(r.files["codes"], "65\n65\n65\n74\n");
    EXPECT_EQ(r.files["devnull"], ""); // no record beside a file that is not a regular one
}

TEST(SweepChecks, DrawsThatCouldOverflowAreRefused) {
    sw::Axis a;
    auto why = sw::parse_axis("K~N(0,1e308)", a);
    EXPECT_NE(why.find("can draw beyond the largest number (1.7976931348623157e+308)"),
              std::string::npos)
        << why;
    why = sw::parse_axis("K~U(-1e308,1e308)", a); // high - low = 2e308 overflows
    EXPECT_NE(why.find("is wider than the largest number"), std::string::npos) << why;
    EXPECT_NE(sw::parse_axis("K~N(1.7e308,1e307)", a), ""); // the mean near DBL_MAX
    // Just inside: |z| <= sqrt(106 ln 2) = 8.5718 < 8.6, so sd = DBL_MAX / 8.7 draws finite
    // numbers, and so does U over almost the whole double range.
    const sw::Axis n = axis("K~N(0," + std::to_string(DBL_MAX / 8.7) + ")");
    const sw::Axis u = axis("M~U(-8e307,8e307)");
    sw::Plan plan;
    ASSERT_EQ(sw::make_plan({{n, u}, 20000, 7}, plan, 20000), "");
    for (const auto& c : plan.cases) {
        ASSERT_TRUE(std::isfinite(c[0]) && std::isfinite(c[1])) << c[0] << " " << c[1];
    }
}

TEST(SweepChecks, AHandMadeAxisThatDrawsInfinityIsRefusedByThePlan) {
    // Past parse_axis: mean 0, sd 1e308 draws |z| > 1.8 (so beyond DBL_MAX) in about 7% of
    // the cases; among 1000 some do.
    sw::Axis a;
    a.name = "K";
    a.kind = sw::Axis::Kind::Normal;
    a.b = 1e308;
    sw::Plan plan;
    const auto why = sw::make_plan({{a}, 1000, 1}, plan, 1000);
    EXPECT_NE(why.find("K drew "), std::string::npos) << why;
    EXPECT_NE(why.find("inf, not a finite number"), std::string::npos) << why;
    EXPECT_TRUE(plan.cases.empty());
}

TEST(SweepChecks, ACountPast2To64IsCountedExactly) {
    sw::Plan plan;
    // 3 * 2^63 = 27670116110564327424 (Python: 3 * 2**63); a 64-bit product would wrap to
    // 9223372036854775808, a double would print 27670116110564327424 too but lose digits
    // beyond 2^53 in general: (2^64 - 1) * 2 = 36893488147419103230 exactly.
    auto why = sw::make_plan({{axis("K~U(0,1)"), axis("A=1,2,3")}, std::size_t{1} << 63, 1}, plan,
                             1000000);
    EXPECT_EQ(why, "the sweep has 27670116110564327424 cases, more than the limit of 1000000");
    why = sw::make_plan({{axis("K~U(0,1)"), axis("A=1,2")}, ~std::size_t{0}, 1}, plan, 1000000);
    EXPECT_EQ(why, "the sweep has 36893488147419103230 cases, more than the limit of 1000000");
    // Below 2^64 and above the limit; and the plan's own ceiling whatever --max-cases says.
    why = sw::make_plan({{axis("K~U(0,1)")}, 1000001, 1}, plan, 1000000);
    EXPECT_EQ(why, "the sweep has 1000001 cases, more than the limit of 1000000");
    why = sw::make_plan({{axis("K~U(0,1)")}, sw::kMaxPlanCases + 1, 1}, plan, ~std::size_t{0});
    EXPECT_EQ(why, "the sweep has 100000001 cases, more than the limit of 100000000 (the most "
                   "a plan holds, whatever --max-cases)");
    EXPECT_TRUE(plan.cases.empty());
    ASSERT_EQ(sw::make_plan({{axis("K~U(0,1)"), axis("A=1,2")}, 3, 1}, plan, 6), "");
    EXPECT_EQ(plan.cases.size(), 6u); // exactly at the limit
}

TEST(SweepChecks, WireTakesEmptyVectorsAndRefusesDamage) {
    // Every vector and text empty: the encoder and decoder touch no element (the null
    // data() of an empty vector reached memcpy before: UBSan's finding, seen in a
    // CSMP_SANITIZE build).
    sw::CaseOutcome c;
    c.index = 3;
    c.runs.emplace_back();
    std::string bytes;
    sw::append(bytes, c);
    std::vector<sw::CaseOutcome> back;
    ASSERT_TRUE(sw::read_all(bytes, back));
    ASSERT_EQ(back.size(), 1u);
    EXPECT_TRUE(back[0].values.empty());
    ASSERT_EQ(back[0].runs.size(), 1u);
    EXPECT_TRUE(back[0].runs[0].time.empty());
    std::string again;
    sw::append(again, back[0]);
    EXPECT_EQ(again, bytes); // read back and written again: the same bytes
    // The status is the 4 bytes after the index (8) and the empty values (8): 3 is none.
    std::string bad = bytes;
    bad[16] = 3;
    back.clear();
    EXPECT_FALSE(sw::read_all(bad, back));
    // Any prefix is refused (or, empty, is no outcome), never read past its end.
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        back.clear();
        EXPECT_EQ(sw::read_all(bytes.substr(0, n), back), n == 0) << n;
        EXPECT_TRUE(back.empty());
    }
    // A length past the end.
    std::string huge(8, '\xff');
    EXPECT_FALSE(sw::read_all(huge + huge, back));
}

TEST(SweepChecks, MessagesShowNumbersInTheirShortestExactForm) {
    sw::Plan plan;
    ASSERT_EQ(sw::make_plan({{axis("K=1.7976931348623157e308,-5e-324")}, 0, 1}, plan, 10), "");
    EXPECT_EQ(sw::describe(plan, plan.cases[0]), "K=1.7976931348623157e+308");
    EXPECT_EQ(sw::describe(plan, plan.cases[1]), "K=-5e-324");
    sw::Axis a;
    const auto why = sw::parse_axis("K~N(1.7976931348623157e308,1e300)", a);
    EXPECT_NE(why.find("N(1.7976931348623157e+308,1e+300)"), std::string::npos) << why;
    EXPECT_LT(why.size(), 200u) << why; // no 309-digit number
}

} // namespace
