// The testbench base's scoreboard and options: a run passes only with checks, no mismatch and
// every coverage point hit; the first mismatch is reported with its fields; --inject-mismatch
// corrupts exactly one check; the seed comes from the command line over NF_SEED.

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"

namespace nf::tb {
namespace {

std::string verdict_text(const Scoreboard& sb, int* code) {
  std::ostringstream os;
  *code = sb.verdict(os);
  return os.str();
}

TEST(Scoreboard, PassesOnlyWithChecksAndNoMismatch) {
  int code = -1;
  Scoreboard empty("dut");
  EXPECT_NE(verdict_text(empty, &code).find("no checks were made"), std::string::npos);
  EXPECT_EQ(code, 1);

  Scoreboard sb("dut");
  EXPECT_TRUE(sb.check(5, 0, [] { return "in"; }, {{"a", 1, 1}, {"b", -7, -7}}));
  EXPECT_NE(verdict_text(sb, &code).find("PASS"), std::string::npos);
  EXPECT_EQ(code, 0);
}

TEST(Scoreboard, ReportsTheFirstMismatchWithEveryField) {
  Scoreboard sb("dut");
  sb.check(10, 3, [] { return "x"; }, {{"a", 1, 1}});
  EXPECT_FALSE(sb.check(11, 4, [] { return "sin 5 cos 6"; }, {{"a", 1, 1}, {"b", 2, 3}}));
  EXPECT_FALSE(sb.check(12, 5, [] { return "later"; }, {{"a", 9, 1}}));
  int code = 0;
  const std::string v = verdict_text(sb, &code);
  EXPECT_EQ(code, 1);
  EXPECT_NE(v.find("FAIL: 2 mismatches in 3 checks, first at check 2 (cycle 11, sample index 4)"), std::string::npos)
      << v;
  EXPECT_NE(v.find("inputs: sin 5 cos 6"), std::string::npos) << v;
  EXPECT_NE(v.find("* b"), std::string::npos) << v;
  EXPECT_EQ(v.find("later"), std::string::npos) << v;  // only the first is described
}

TEST(Scoreboard, CoverageHolesFailTheRun) {
  Scoreboard sb("dut");
  sb.declare("fault");
  sb.declare("index");
  sb.check(0, 0, [] { return ""; }, {{"a", 0, 0}});
  sb.cover("fault", false);
  sb.cover("index");
  int code = 0;
  const std::string v = verdict_text(sb, &code);
  EXPECT_EQ(code, 1);
  EXPECT_NE(v.find("coverage points never hit: fault"), std::string::npos) << v;
}

TEST(Scoreboard, InjectedMismatchCorruptsExactlyThatCheck) {
  Scoreboard sb("dut", 3);
  for (int i = 1; i <= 5; ++i) {
    EXPECT_EQ(sb.check(static_cast<std::uint64_t>(i), 0, [] { return ""; }, {{"a", 4, 4}}), i != 3) << i;
  }
  EXPECT_EQ(sb.mismatches(), 1U);
}

TEST(Options, CommandLineOverEnvironment) {
  ::setenv("NF_SEED", "77", 1);
  char prog[] = "tb", seed[] = "--seed", value[] = "0x10", trace[] = "--trace", file[] = "w.fst";
  char* argv1[] = {prog};
  EXPECT_EQ(parse_options(1, argv1, "tb").seed, 77U);
  char* argv2[] = {prog, seed, value, trace, file};
  const Options o = parse_options(5, argv2, "tb");
  EXPECT_EQ(o.seed, 16U);
  EXPECT_EQ(o.trace_path, "w.fst");
  ::unsetenv("NF_SEED");
  EXPECT_EQ(parse_options(1, argv1, "tb").seed, 1U);
}

TEST(Rng, FixedSequenceAndRanges) {
  Rng a(42), b(42), c(43);
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  Rng r(1);
  bool lo = false, hi = false;
  for (int i = 0; i < 10000; ++i) {
    const auto v = r.range(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    lo = lo || v == -3;
    hi = hi || v == 3;
  }
  EXPECT_TRUE(lo && hi);
}

}  // namespace
}  // namespace nf::tb
