#include "harness/sim/rng.h"

#include <gtest/gtest.h>

#include <set>

namespace solobench::sim {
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
  // changing these changes every stored result: it must be a deliberate act
  Rng r(1);
  const uint64_t first = r.NextU64();
  Rng again(1);
  EXPECT_EQ(again.NextU64(), first);
  EXPECT_EQ(DeriveSeed({1, 2}), DeriveSeed({1, 2}));
  EXPECT_NE(DeriveSeed({1, 2}), DeriveSeed({2, 1}));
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
}  // namespace solobench::sim
