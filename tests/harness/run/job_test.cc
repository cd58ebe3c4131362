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
  EXPECT_EQ(a.job_hash, b.job_hash);
  for (auto edit : std::vector<void (*)(EpisodeJob&)>{
           [](EpisodeJob& j) { j.seed += 1; }, [](EpisodeJob& j) { j.robot = "solo12"; },
           [](EpisodeJob& j) { j.variant = "free"; },
           [](EpisodeJob& j) { j.condition = "{\"/a\":1}"; },
           [](EpisodeJob& j) { j.scenario_hash = "t"; }, [](EpisodeJob& j) { j.model_hash = "m"; },
           [](EpisodeJob& j) { j.policy_json = "{}"; }, [](EpisodeJob& j) { j.repeat = 3; }}) {
    EpisodeJob c = a;
    edit(c);
    FinalizeJob(c);
    EXPECT_NE(c.job_hash, a.job_hash);
  }
  EXPECT_EQ(a.job_hash.size(), 32u);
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

TEST(Job, PinnedHashAndSeedKeepStoredResultsFindable) {
  // from a separate transcription of FinalizeJob's key and EpisodeSeed; a change here means
  // every results store must be rerun, so it must be deliberate (bump kResultsVersion)
  EXPECT_EQ(EpisodeSeed(7, 0, 0), 3712514915323834603ULL);
  EXPECT_EQ(EpisodeSeed(1234, 2, 5), 6537815176721050705ULL);
  EpisodeJob j;
  j.scenario_hash = "scenhash";
  j.model_hash = "modelhash";
  j.robot = "solo9";
  j.variant = "default";
  j.gait = "trot";
  j.policy_json = "{\"backend\":\"pd_hold\"}";
  j.condition = "{}";
  j.repeat = 2;
  j.episode = 5;
  j.seed = EpisodeSeed(1234, 2, 5);
  FinalizeJob(j);
  EXPECT_EQ(j.job_hash, "7d70bde1ff00b07cd25c2d8411607b4a");
}

}  // namespace
}  // namespace solobench::run
