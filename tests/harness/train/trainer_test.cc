#include "harness/train/trainer.h"

#include <gtest/gtest.h>

namespace solobench::train {
namespace {

const std::filesystem::path kRobots = std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "robots";

TrainConfig Tiny() {
  TrainConfig c;
  c.robot = "solo8";
  c.seed = 11;
  c.iterations = 3;
  c.ars = {3, 2, 0.02, 0.03};
  c.rollout_s = 0.3;
  c.eval_every = 2;
  c.eval_episodes = 1;
  c.checkpoint_every = 1;
  return c;
}

std::filesystem::path Dir(const std::string& name) {
  const auto d = std::filesystem::path(::testing::TempDir()) / ("train_test_" + name);
  std::filesystem::remove_all(d);
  return d;
}

TEST(Trainer, SameSeedSameParametersWithOneAndTwoThreads) {
  TrainConfig c = Tiny();
  c.threads = 1;
  const TrainResult a = Train(c, kRobots, Dir("t1"), false, nullptr);
  c.threads = 2;
  const TrainResult b = Train(c, kRobots, Dir("t2"), false, nullptr);
  ASSERT_EQ(a.iteration, 3);
  EXPECT_NE(a.theta, Eigen::VectorXd::Zero(a.theta.size()));
  EXPECT_EQ(a.theta, b.theta);  // bit-identical
  EXPECT_EQ(a.stat.sum, b.stat.sum);
  EXPECT_EQ(a.best_eval, b.best_eval);
  c.seed = 12;
  EXPECT_NE(Train(c, kRobots, Dir("t3"), false, nullptr).theta, a.theta);
}

TEST(Trainer, PolicyCarriesTheCallersProvenanceAndTheLastCurveRow) {
  const TrainConfig c = Tiny();
  const auto dir = Dir("provenance");
  const TrainResult r = Train(c, kRobots, dir, false, nullptr, nullptr,
                              {{"git_commit", "abc123"}, {"command", "solobench train -x"}});
  const nlohmann::ordered_json prov = LoadTgPolicy(dir / "policy.json").provenance;
  EXPECT_EQ(prov.at("git_commit"), "abc123");
  EXPECT_EQ(prov.at("command"), "solobench train -x");
  EXPECT_EQ(prov.at("seed"), c.seed);  // the trainer's own entries stay
  ASSERT_FALSE(r.curve.empty());
  EXPECT_EQ(prov.at("final_curve").at("iteration"), r.curve.back().iteration);
  EXPECT_EQ(prov.at("final_curve").at("mean_reward"), r.curve.back().mean_reward);
}

TEST(Trainer, ResumeFromACheckpointEqualsAnUninterruptedRun) {
  TrainConfig c = Tiny();
  const TrainResult full = Train(c, kRobots, Dir("full"), false, nullptr);
  const auto dir = Dir("resumed");
  c.iterations = 2;
  Train(c, kRobots, dir, false, nullptr);
  c.iterations = 3;
  const TrainResult resumed = Train(c, kRobots, dir, true, nullptr);
  EXPECT_EQ(resumed.iteration, 3);
  EXPECT_EQ(resumed.theta, full.theta);
  EXPECT_EQ(resumed.stat.sum, full.stat.sum);
  EXPECT_EQ(resumed.curve.size(), 3u);
  EXPECT_TRUE(std::filesystem::exists(dir / "learning_curve.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "config.json"));
  // The written policy loads and runs.
  const TgPolicyParams p = LoadTgPolicy(dir / "policy.json");
  EXPECT_EQ(p.robot, "solo8");
  // A checkpoint made with other settings is refused.
  c.ars.step_size = 0.5;
  EXPECT_THROW(Train(c, kRobots, dir, true, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::train
