#include "harness/run/job.h"

#include <gtest/gtest.h>

#include <set>

#include "test_jobs.h"

namespace solobench::run {
namespace {

TEST(Job, HashNamesEverythingThatDecidesTheEpisode) {
  EpisodeJob a = testing::ShortJobs(1)[0];
  EpisodeJob b = a;
  b.index = 99;               // position in a list: not part of the identity
  b.condition_label = "x=1";  // a label: not part of the identity
  FinalizeJob(b);
  EXPECT_EQ(a.hash, b.hash);
  for (auto edit : std::vector<void (*)(EpisodeJob&)>{
           [](EpisodeJob& j) { j.seed += 1; }, [](EpisodeJob& j) { j.robot = "solo12"; },
           [](EpisodeJob& j) { j.variant = "free"; },
           [](EpisodeJob& j) { j.condition = "{\"/a\":1}"; },
           [](EpisodeJob& j) { j.scenario_hash = "t"; }, [](EpisodeJob& j) { j.model_hash = "m"; },
           [](EpisodeJob& j) { j.policy_json = "{}"; }, [](EpisodeJob& j) { j.repeat = 3; }}) {
    EpisodeJob c = a;
    edit(c);
    FinalizeJob(c);
    EXPECT_NE(c.hash, a.hash);
  }
  EXPECT_EQ(a.hash.size(), 32u);
}

TEST(Job, EpisodeSeedsAreDistinctAndFitSqliteIntegers) {
  std::set<uint64_t> seeds;
  for (int r = 0; r < 10; ++r)
    for (int e = 0; e < 100; ++e) {
      const uint64_t s = EpisodeSeed(1, r, e);
      EXPECT_LT(s, uint64_t{1} << 63);
      seeds.insert(s);
    }
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_EQ(EpisodeSeed(1, 2, 3), EpisodeSeed(1, 2, 3));
  EXPECT_NE(EpisodeSeed(1, 2, 3), EpisodeSeed(2, 2, 3));
}

TEST(Job, HashHexIsStableAndSensitive) {
  EXPECT_EQ(HashHex("abc"), HashHex("abc"));
  EXPECT_NE(HashHex("abc"), HashHex("abd"));
  EXPECT_NE(HashHex(""), HashHex(std::string(1, '\0')));
}

}  // namespace
}  // namespace solobench::run
