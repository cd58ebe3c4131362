// ExpandJobs: the nesting order and indexes of a scenario's jobs, and what their hashes see.
#include "harness/run/expand.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/harness/run/test_jobs.h"
#include "tests/temp_dir.h"

namespace solobench::run {
namespace {

namespace fs = std::filesystem;

// The jobs of `text`, saved as a scenario file in a fresh folder.
std::vector<EpisodeJob> Expand(const std::string& text, const ExpandOptions& options = {},
                               size_t first_index = 0) {
  const fs::path file = solobench::testing::ProcessTempDir("solobench_expand_") / "s.json";
  std::ofstream(file) << text;
  scenario::LoadOptions load;
  load.robots_dir = testing::RobotsDir();
  const scenario::LoadedScenario loaded = scenario::LoadScenario(file, load);
  RunResources resources;
  return ExpandJobs(loaded, scenario::ExpandSweep(loaded), first_index, options, resources);
}

const char* kGrid = R"({"name": "g", "robots": [{"robot": "solo8"},
    {"robot": "solo9", "variants": ["default", "fixed"]}], "gaits": ["none"],
    "episodes": 2, "repeats": 2,
    "sweep": {"grid": [{"path": "/terrain/kind", "values": ["flat", "uneven"]}]}})";

TEST(Expand, ConditionRobotVariantGaitRepeatEpisodeInThatNesting) {
  const auto jobs = Expand(kGrid, {}, 10);
  ASSERT_EQ(jobs.size(), 2u * 3 * 2 * 2);  // conditions × robot variants × repeats × episodes
  for (size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].index, 10 + i);
  EXPECT_EQ(jobs[0].condition_label, "kind=flat");
  EXPECT_EQ(jobs[12].condition_label, "kind=uneven");
  EXPECT_EQ(jobs[0].robot, "solo8");
  EXPECT_EQ(jobs[4].robot + "/" + jobs[4].variant, "solo9/default");
  EXPECT_EQ(jobs[8].robot + "/" + jobs[8].variant, "solo9/fixed");
  EXPECT_EQ(jobs[1].episode, 1);
  EXPECT_EQ(jobs[2].repeat, 1);
  // common random numbers: the same (repeat, episode) has the same seed for every robot
  EXPECT_EQ(jobs[1].seed, jobs[5].seed);
  EXPECT_EQ(jobs[1].seed, jobs[13].seed);
  EXPECT_NE(jobs[0].seed, jobs[1].seed);
}

TEST(Expand, HashesIgnoreWhatDecidesNoEpisode) {
  const auto base = Expand(kGrid);
  std::string more = kGrid;
  // more episodes, a description and other outputs: the first jobs keep their hashes
  more.replace(more.find("\"episodes\": 2"), 13, "\"episodes\": 3, \"description\": \"x\"");
  more.replace(more.find("\"name\": \"g\","), 12,
               "\"name\": \"g\", \"outputs\": {\"formats\": [\"junit\"]},");
  const auto grown = Expand(more);
  ASSERT_EQ(grown.size(), 2u * 3 * 2 * 3);
  EXPECT_EQ(grown[0].job_hash, base[0].job_hash);
  EXPECT_EQ(grown[0].scenario_hash, base[0].scenario_hash);
  // what decides an episode changes it
  std::string longer = kGrid;
  longer.replace(longer.find("\"episodes\": 2"), 13, "\"episodes\": 2, \"duration_s\": 9");
  EXPECT_NE(Expand(longer)[0].job_hash, base[0].job_hash);
}

// A heading command's settings decide episodes only under a heading command.
TEST(Expand, HeadingSettingsCountOnlyForAHeadingCommand) {
  const auto with = [](const std::string& commands) {
    std::string text = kGrid;
    text.replace(text.find("\"episodes\": 2"), 13, "\"episodes\": 2, \"commands\": " + commands);
    return Expand(text)[0].job_hash;
  };
  const std::string base = Expand(kGrid)[0].job_hash;
  EXPECT_EQ(with(R"({"kind": "constant", "heading": {"heading_rad": 1.0}})"), base);
  const std::string heading = with(R"({"kind": "heading"})");
  EXPECT_NE(heading, base);
  EXPECT_NE(with(R"({"kind": "heading", "heading": {"heading_rad": 1.0}})"), heading);
}

TEST(Expand, AShardKeepsEveryNthJobWithItsIndex) {
  ExpandOptions shard;
  shard.shard_index = 2;
  shard.shard_count = 5;
  const auto all = Expand(kGrid);
  const auto part = Expand(kGrid, shard);
  ASSERT_EQ(part.size(), 5u);  // indexes 2, 7, 12, 17, 22 of 24
  for (const auto& j : part) {
    EXPECT_EQ(j.index % 5, 2u);
    EXPECT_EQ(j.job_hash, all[j.index].job_hash);
  }
}

TEST(Expand, ParseShardAcceptsOnlyIOfN) {
  ExpandOptions o;
  ParseShard("3/4", &o);
  EXPECT_EQ(o.shard_index, 3);
  EXPECT_EQ(o.shard_count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "1/2/3", "a/b", "1 /2"})
    EXPECT_THROW(ParseShard(bad, &o), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace solobench::run
