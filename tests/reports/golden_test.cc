// Tests of the golden matcher itself: a matcher that accepts everything would pass every
// reporter test.
#include "tests/reports/golden.h"

#include <gtest/gtest.h>

namespace solobench::reports::golden {
namespace {

TEST(Golden, NumberPlaceholder) {
  EXPECT_TRUE(MatchLine("[{{number}}, {{number}}]", "[80.5, 100]"));
  EXPECT_TRUE(MatchLine("ci {{number}}", "ci -1.5e-07"));
  EXPECT_TRUE(MatchLine("{{number}},{{number}}", "nan,null"));
  EXPECT_FALSE(MatchLine("ci {{number}}", "ci abc"));
  EXPECT_FALSE(MatchLine("ci {{number}}", "ci 1.5x"));
}

TEST(Golden, TextPlaceholderStaysOnItsLine) {
  EXPECT_TRUE(MatchLine("commit {{commit}}, host {{host}}", "commit abc123 (dirty), host h, x"));
  EXPECT_TRUE(MatchLine("a{{empty}}b", "ab"));
  EXPECT_FALSE(MatchLine("a{{x}}b", "a c"));
  EXPECT_EQ(GoldenMismatch("a\nb\n", "a\n{{x}}\n"), "");
  EXPECT_NE(GoldenMismatch("a\nb\nc\n", "a\n{{x}}\n"), "");  // cannot swallow a line
}

TEST(Golden, MismatchNamesTheLine) {
  EXPECT_EQ(GoldenMismatch("x\ny\n", "x\nz\n"), "line 2\n  golden: z\n  actual: y");
  EXPECT_NE(GoldenMismatch("x\n", "x"), "");  // the final newline counts
  EXPECT_EQ(GoldenMismatch("x\r\n", "x\r\n"), "");
  EXPECT_NE(GoldenMismatch("x\n", "x\r\n"), "");
}

}  // namespace
}  // namespace solobench::reports::golden
