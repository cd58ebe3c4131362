#include "harness/train/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace solobench::train {
namespace {

TEST(ParallelFor, EveryIndexExactlyOnceOnAnyNumberOfThreads) {
  for (int threads : {0, 1, 2, 7, 100}) {
    std::vector<std::atomic<int>> hits(57);
    ParallelFor(57, threads, [&](int i) { ++hits[i]; });
    for (int i = 0; i < 57; ++i) EXPECT_EQ(hits[i].load(), 1) << "index " << i << ", " << threads;
  }
  ParallelFor(0, 2, [](int) { FAIL() << "no jobs, no calls"; });
}

TEST(ParallelFor, RethrowsTheLowestFailingIndexAfterAllRan) {
  std::atomic<int> ran{0};
  try {
    ParallelFor(20, 2, [&](int i) {
      ++ran;
      if (i == 13 || i == 5) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 5");
  }
  EXPECT_EQ(ran.load(), 20);
}

}  // namespace
}  // namespace solobench::train
