#include "harness/core/rng.h"

#include <gtest/gtest.h>

#include <set>

namespace solobench::core {
namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDiffers) {
  Rng a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    differs |= x != c.NextU64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, PinnedOutputsKeepResultsComparableAcrossVersions) {
  // Changing these changes every stored result: it must be a deliberate act. The literals come
  // from a separate transcription of xoshiro256** (Blackman, Vigna) seeded through SplitMix64.
  Rng r(1);
  EXPECT_EQ(r.NextU64(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(r.NextU64(), 0x853b559647364ceaULL);
  EXPECT_EQ(r.NextU64(), 0x92f89756082a4514ULL);
  EXPECT_EQ(DeriveSeed({1, 2}), 0x36990d1ab6ee4db8ULL);
  EXPECT_EQ(DeriveSeed({2, 1}), 0xe932956f18ce8efaULL);
  EXPECT_EQ(Rng(42).Uniform01(), 0.08386297105988216);
  Rng below(42);
  below.NextU64();
  EXPECT_EQ(below.Below(10), 3u);
}

TEST(SplitMix64Stream, MatchesTheReferenceSequence) {
  // the first outputs for seed 0 of Vigna's splitmix64.c
  SplitMix64Stream rng(0);
  EXPECT_EQ(rng.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.Next(), 0x06c45d188009454fULL);
  SplitMix64Stream bounded(7);
  for (int i = 0; i < 1000; ++i) EXPECT_LT(bounded.Below(3), 3u);
}

TEST(Rng, DrawsStayInRange) {
  Rng r(3);
  std::set<int64_t> seen;
  for (int i = 0; i < 10000; ++i) {
    const double u = r.Uniform(-0.5, 0.5);
    ASSERT_GE(u, -0.5);
    ASSERT_LT(u, 0.5);
    const int64_t k = r.UniformInt(-2, 2);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 2);
    seen.insert(k);
  }
  EXPECT_EQ(seen.size(), 5u);
}

TEST(Rng, StreamsAreIndependentOfParentDraws) {
  Rng a(11);
  const Rng b(11);
  for (int i = 0; i < 10; ++i) a.NextU64();  // drawing from the parent...
  Rng sa = a.Stream(2), sb = b.Stream(2);    // ...does not move a child stream
  EXPECT_EQ(sa.NextU64(), sb.NextU64());
  EXPECT_NE(b.Stream(2).NextU64(), b.Stream(3).NextU64());
}

}  // namespace
}  // namespace solobench::core
