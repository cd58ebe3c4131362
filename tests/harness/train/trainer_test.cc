#include "harness/train/trainer.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

namespace solobench::train {
namespace {

using solobench::testing::kRobots;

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

// θ's TG slots 1–4 are the joint stride terms or, in cartesian foot space, the foot-path terms.
TEST(Trainer, ThetaMapsOntoTheFootSpacesParameters) {
  TrainConfig c = Tiny();
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, c.robot);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(ThetaSize(c, m));
  theta.head<5>() << 0.1, 0.2, 0.3, 0.4, 0.5;
  const int in = policy::ActorObsDim(m.num_dofs()) + policy::kPhaseFeatures;
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(in), std = Eigen::VectorXd::Ones(in);
  const policy::TgPolicyParams joint = ParamsFromTheta(c, m, theta, mean, std);
  const policy::TgPolicyParams joint0 = policy::DefaultTgParams(m, policy::Gait::kTrot);
  EXPECT_NEAR(joint.tg.stride_rad - joint0.tg.stride_rad, c.tg_scale[1] * 0.2, 1e-12);
  EXPECT_NEAR(joint.tg.turn_per_radps - joint0.tg.turn_per_radps, c.tg_scale[4] * 0.5, 1e-12);
  EXPECT_EQ(joint.tg.step_gain, joint0.tg.step_gain);
  c.foot_space = "cartesian";
  const policy::TgPolicyParams cart = ParamsFromTheta(c, m, theta, mean, std);
  const policy::TgPolicyParams cart0 =
      policy::DefaultTgParams(m, policy::Gait::kTrot, policy::FootSpace::kCartesian);
  EXPECT_EQ(cart.tg.foot_space, policy::FootSpace::kCartesian);
  EXPECT_NEAR(cart.tg.step_m - cart0.tg.step_m, c.tg_scale[1] * 0.2, 1e-12);
  EXPECT_NEAR(cart.tg.step_gain - cart0.tg.step_gain, c.tg_scale[2] * 0.3, 1e-12);
  EXPECT_NEAR(cart.tg.lift_m - cart0.tg.lift_m, c.tg_scale[3] * 0.4, 1e-12);
  EXPECT_NEAR(cart.tg.turn_gain - cart0.tg.turn_gain, c.tg_scale[4] * 0.5, 1e-12);
  EXPECT_EQ(cart.tg.stride_rad, cart0.tg.stride_rad);
  EXPECT_NEAR(cart.tg.frequency_hz - cart0.tg.frequency_hz, c.tg_scale[0] * 0.1, 1e-12);
}

// tg_init replaces a default before θ is added.
TEST(Trainer, TgInitReplacesTheDefaultUnderTheta) {
  TrainConfig c = Tiny();
  c.foot_space = "cartesian";
  c.tg_init = {{"turn_per_radps", 0.2}, {"frequency_hz", 3.0}};
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, c.robot);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(ThetaSize(c, m));
  theta[0] = 0.1;
  const int in = policy::ActorObsDim(m.num_dofs()) + policy::kPhaseFeatures;
  const policy::TgPolicyParams p =
      ParamsFromTheta(c, m, theta, Eigen::VectorXd::Zero(in), Eigen::VectorXd::Ones(in));
  EXPECT_EQ(p.tg.turn_per_radps, 0.2);
  EXPECT_NEAR(p.tg.frequency_hz, 3.0 + c.tg_scale[0] * 0.1, 1e-12);
  EXPECT_EQ(
      p.tg.lift_m,
      policy::DefaultTgParams(m, policy::Gait::kTrot, policy::FootSpace::kCartesian).tg.lift_m);
}

// With feedback_bias, θ ends with one constant per feedback output; without, there is none.
TEST(Trainer, ThetaEndsWithTheFeedbackBiasWhereOneIsTrained) {
  TrainConfig c = Tiny();
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, c.robot);
  const int in = policy::ActorObsDim(m.num_dofs()) + policy::kPhaseFeatures;
  const int outputs = m.num_dofs() + policy::kNumModulations;
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(in), std = Eigen::VectorXd::Ones(in);
  const int plain = ThetaSize(c, m);
  EXPECT_EQ(ParamsFromTheta(c, m, Eigen::VectorXd::Zero(plain), mean, std).feedback_bias.size(), 0);
  c.feedback_bias = true;
  ASSERT_EQ(ThetaSize(c, m), plain + outputs);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(plain + outputs);
  theta[plain - 1] = 0.5;  // the matrix's last entry
  for (int i = 0; i < outputs; ++i) theta[plain + i] = 0.01 * (i + 1);
  const policy::TgPolicyParams p = ParamsFromTheta(c, m, theta, mean, std);
  ASSERT_EQ(p.feedback_bias.size(), outputs);
  for (int i = 0; i < outputs; ++i) EXPECT_EQ(p.feedback_bias[i], 0.01 * (i + 1));
  EXPECT_EQ(p.feedback(outputs - 1, in - 1), 0.5);
  EXPECT_THROW(ParamsFromTheta(c, m, Eigen::VectorXd::Zero(plain), mean, std),
               std::invalid_argument);
}

TEST(Trainer, GaitShapeReplacesTheGaitsSchedule) {
  TrainConfig c = Tiny();
  c.gait = "leap";
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, c.robot);
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(ThetaSize(c, m));
  const int in = policy::ActorObsDim(m.num_dofs()) + policy::kPhaseFeatures;
  const Eigen::VectorXd mean = Eigen::VectorXd::Zero(in), std = Eigen::VectorXd::Ones(in);
  const policy::GaitShape leap = policy::GaitShapeFor(policy::Gait::kLeap);
  EXPECT_EQ(ParamsFromTheta(c, m, theta, mean, std).shape.phase_offset, leap.phase_offset);
  c.gait_shape = policy::GaitShape{{0.0, 0.0, 0.6, 0.6}, 0.5};
  const policy::TgPolicyParams p = ParamsFromTheta(c, m, theta, mean, std);
  EXPECT_EQ(p.shape.phase_offset, c.gait_shape->phase_offset);
  EXPECT_EQ(p.shape.duty_factor, 0.5);
  // The policy file carries the schedule, so the shipped policy runs it.
  const auto file = Dir("shape") / "policy.json";
  std::filesystem::create_directories(file.parent_path());
  policy::SaveTgPolicy(p, file);
  EXPECT_EQ(policy::LoadTgPolicy(file).shape.phase_offset, c.gait_shape->phase_offset);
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

// A run that trains the bias is as deterministic, and its policy file carries the bias.
TEST(Trainer, BiasRunIsDeterministicAcrossThreads) {
  TrainConfig c = Tiny();
  c.gait = "leap";
  c.feedback_bias = true;
  c.threads = 1;
  const TrainResult a = Train(c, kRobots, Dir("bias_t1"), false, nullptr);
  c.threads = 2;
  const auto dir = Dir("bias_t2");
  const TrainResult b = Train(c, kRobots, dir, false, nullptr);
  EXPECT_EQ(a.theta, b.theta);  // bit-identical
  EXPECT_EQ(a.best_eval, b.best_eval);
  const policy::TgPolicyParams p = policy::LoadTgPolicy(dir / "policy.json");
  ASSERT_EQ(p.feedback_bias.size(), p.num_outputs());
}

// The cartesian foot space trains as deterministically, and its policy file says so.
TEST(Trainer, CartesianRunIsDeterministicAcrossThreads) {
  TrainConfig c = Tiny();
  c.robot = "solo12";
  c.foot_space = "cartesian";
  c.threads = 1;
  const auto dir = Dir("cart1");
  const TrainResult a = Train(c, kRobots, dir, false, nullptr);
  c.threads = 2;
  const TrainResult b = Train(c, kRobots, Dir("cart2"), false, nullptr);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.best_eval, b.best_eval);
  EXPECT_EQ(policy::LoadTgPolicy(dir / "policy.json").tg.foot_space, policy::FootSpace::kCartesian);
}

// Evaluation episodes run eval_s, not rollout_s; the training itself is unchanged.
TEST(Trainer, EvaluationEpisodesRunEvalS) {
  TrainConfig c = Tiny();
  c.threads = 1;
  const TrainResult a = Train(c, kRobots, Dir("eval_a"), false, nullptr);
  c.eval_s = 2 * c.rollout_s;
  const TrainResult b = Train(c, kRobots, Dir("eval_b"), false, nullptr);
  EXPECT_EQ(a.theta, b.theta);
  ASSERT_FALSE(a.curve.empty());
  const CurveRow& ra = a.curve.back();
  const CurveRow& rb = b.curve.back();
  ASSERT_TRUE(std::isfinite(ra.eval_reward));
  // A standing start survives both lengths, and the reward per step is positive: twice the
  // steps earn more.
  EXPECT_EQ(ra.eval_survival, 1.0);
  EXPECT_GT(rb.eval_reward, 1.5 * ra.eval_reward);
}

TEST(Trainer, PolicyCarriesTheCallersProvenanceAndTheLastCurveRow) {
  const TrainConfig c = Tiny();
  const auto dir = Dir("provenance");
  const TrainResult r = Train(c, kRobots, dir, false, nullptr, nullptr,
                              {{"git_commit", "abc123"}, {"command", "solobench train -x"}});
  const nlohmann::ordered_json prov = policy::LoadTgPolicy(dir / "policy.json").provenance;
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
  const policy::TgPolicyParams p = policy::LoadTgPolicy(dir / "policy.json");
  EXPECT_EQ(p.robot, "solo8");
  // A checkpoint made with other settings is refused.
  c.ars.step_size = 0.5;
  EXPECT_THROW(Train(c, kRobots, dir, true, nullptr), std::invalid_argument);
}

// A run started from a parent's checkpoint begins at the parent's best snapshot: with no
// iterations its policy is the parent's, the changed tg_init on top.
TEST(Trainer, InitFromStartsAtTheParentsBestSnapshot) {
  TrainConfig c = Tiny();
  c.gait = "leap";
  c.eval_every = 1;
  const auto parent_dir = Dir("parent");
  Train(c, kRobots, parent_dir, false, nullptr);
  const policy::TgPolicyParams parent = policy::LoadTgPolicy(parent_dir / "policy.json");

  TrainConfig child = c;
  child.init_from = (parent_dir / "checkpoint.json").string();
  child.tg_init = {{"stride_per_turn_radps", 0.2}};
  child.iterations = 0;
  const auto dir = Dir("child");
  Train(child, kRobots, dir, false, nullptr);
  const policy::TgPolicyParams start = policy::LoadTgPolicy(dir / "policy.json");
  EXPECT_EQ(start.feedback, parent.feedback);
  EXPECT_EQ(start.tg.frequency_hz, parent.tg.frequency_hz);
  EXPECT_EQ(start.tg.stride_per_turn_radps, 0.2);
  EXPECT_EQ(parent.tg.stride_per_turn_radps, 0.0);
  for (int i = 0; i < start.obs_mean.size(); ++i) {
    EXPECT_NEAR(start.obs_mean[i], parent.obs_mean[i], 1e-9 * (1 + std::abs(parent.obs_mean[i])));
    EXPECT_NEAR(start.obs_std[i], parent.obs_std[i], 1e-9 * (1 + parent.obs_std[i]));
  }
  EXPECT_EQ(start.provenance.at("iteration"), 0);
  EXPECT_EQ(start.provenance.at("parent").at("checkpoint"), child.init_from);
  EXPECT_EQ(start.provenance.at("parent").at("iteration"), parent.provenance.at("iteration"));

  // Iterations go on from there, deterministically, and never below the start's evaluation.
  child.iterations = 2;
  const TrainResult a = Train(child, kRobots, Dir("child_a"), false, nullptr);
  const TrainResult b = Train(child, kRobots, Dir("child_b"), false, nullptr);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.curve.size(), 2u);
  std::ifstream in(parent_dir / "checkpoint.json");
  const auto best = nlohmann::ordered_json::parse(in).at("best").at("theta");
  const std::vector<double> parent_theta = best.get<std::vector<double>>();
  EXPECT_NE(std::vector<double>(a.theta.data(), a.theta.data() + a.theta.size()), parent_theta);
  EXPECT_GE(a.best_eval, start.provenance.at("eval_reward").get<double>());
}

// A run that trains the bias can start from a parent that had none: the bias starts at zero and
// the rest at the parent's snapshot. The other way round does not fit.
TEST(Trainer, InitFromAParentWithoutBiasStartsTheBiasAtZero) {
  TrainConfig c = Tiny();
  const auto parent_dir = Dir("parent_nobias");
  Train(c, kRobots, parent_dir, false, nullptr);
  const policy::TgPolicyParams parent = policy::LoadTgPolicy(parent_dir / "policy.json");
  EXPECT_EQ(parent.feedback_bias.size(), 0);

  TrainConfig child = c;
  child.init_from = (parent_dir / "checkpoint.json").string();
  child.feedback_bias = true;
  child.iterations = 0;
  const policy::TgPolicyParams start = [&] {
    const auto dir = Dir("child_bias0");
    Train(child, kRobots, dir, false, nullptr);
    return policy::LoadTgPolicy(dir / "policy.json");
  }();
  EXPECT_EQ(start.feedback, parent.feedback);
  EXPECT_EQ(start.feedback_bias, Eigen::VectorXd::Zero(parent.num_outputs()));

  child.iterations = 2;
  const auto dir = Dir("child_bias");
  const TrainResult r = Train(child, kRobots, dir, false, nullptr);
  EXPECT_NE(r.theta.tail(parent.num_outputs()), Eigen::VectorXd::Zero(parent.num_outputs()))
      << "the bias is trained";

  TrainConfig back = c;
  back.init_from = (dir / "checkpoint.json").string();
  try {
    Train(back, kRobots, Dir("child_nobias"), false, nullptr);
    ADD_FAILURE() << "a parent with a bias was taken by a run without one";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameters"), std::string::npos) << e.what();
  }
}

// A parent for another robot, gait or a file that is not a checkpoint is refused, saying why.
TEST(Trainer, InitFromRefusesAParentThatDoesNotFit) {
  TrainConfig c = Tiny();
  const auto parent_dir = Dir("parent_trot");
  Train(c, kRobots, parent_dir, false, nullptr);
  const auto refused = [&](const TrainConfig& child, const std::string& name,
                           const std::string& needle) {
    try {
      Train(child, kRobots, Dir(name), false, nullptr);
      ADD_FAILURE() << name << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << name << ": " << e.what();
    }
  };
  TrainConfig child = c;
  child.init_from = (parent_dir / "checkpoint.json").string();
  child.gait = "leap";
  refused(child, "misfit_gait", "trained for gait \"trot\", not \"leap\"");
  child.gait = c.gait;
  child.robot = "solo9";
  refused(child, "misfit_robot", "trained for robot \"solo8\", not \"solo9\"");
  child.robot = c.robot;
  child.foot_space = "cartesian";
  refused(child, "misfit_space", "trained for foot_space \"joint\", not \"cartesian\"");
  child.foot_space = c.foot_space;
  child.init_from = (parent_dir / "policy.json").string();
  refused(child, "misfit_file", "is not a solobench training checkpoint");
  child.init_from = (parent_dir / "missing.json").string();
  refused(child, "misfit_missing", "expected a readable file, got no such file");
}

}  // namespace
}  // namespace solobench::train
