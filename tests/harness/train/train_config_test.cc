#include "harness/train/train_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <tuple>

namespace solobench::train {
namespace {

using Json = nlohmann::ordered_json;

// The reader's message for `j`, or "read" when it reads.
std::string ErrorOf(const Json& j, const std::string& file = "train config") {
  try {
    TrainConfigFromJson(j, file);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "read";
}

TEST(TrainConfig, RoundTripAndUnknownKeys) {
  TrainConfig c;
  c.robot = "solo9";
  c.seed = 11;
  c.reward.w_slip = 0.7;
  c.tg_scale[10] = 0.25;
  const auto j = TrainConfigToJson(c);
  EXPECT_EQ(TrainConfigToJson(TrainConfigFromJson(j)), j);
  auto bad = j;
  bad["nope"] = 1;
  EXPECT_EQ(ErrorOf(bad),
            "train config: /nope: expected one of the keys robot, gait, variant, foot_space, seed, "
            "iterations, threads, ars, reward, rollout_s, vx_min, vx_max, yaw_min, yaw_max, "
            "table_i, physics_dt_s, decimation, eval_every, eval_episodes, checkpoint_every, "
            "obs_min_std, kp_Nm_per_rad, kd_Nm_s_per_rad, feedback_scale_rad, tg_scale, eval_s, "
            "tg_init, gait_shape, init_from, feedback_bias, got unknown key \"nope\"");
}

// Every problem at once, each with the file and the JSON pointer, in file order.
TEST(TrainConfig, ErrorsNameTheFileAndPointerAllAtOnce) {
  const Json j = {{"iterations", 1.5},
                  {"ars", {{"num_directions", 4}, {"top_directions", 6}, {"step", 0.1}}},
                  {"reward", {{"w_vx", "1"}}},
                  {"threads", true}};
  EXPECT_EQ(ErrorOf(j, "cfg.json"),
            "cfg.json: /iterations: expected integer >= 0, got 1.5\n"
            "cfg.json: /ars/step: expected one of the keys method, num_directions, "
            "top_directions, step_size, noise_std, got unknown key \"step\"\n"
            "cfg.json: /ars/top_directions: expected integer in [1, num_directions] (4), got 6\n"
            "cfg.json: /reward/w_vx: expected number, got string \"1\"\n"
            "cfg.json: /threads: expected integer, got boolean true");
  EXPECT_EQ(ErrorOf(Json::array()), "train config: expected an object, got an array");
}

TEST(TrainConfig, MissingKeysKeepTheDefaults) {
  const TrainConfig c = TrainConfigFromJson({{"robot", "solo12"}});
  EXPECT_EQ(c.robot, "solo12");
  EXPECT_EQ(TrainConfigToJson(c).at("ars"), TrainConfigToJson(TrainConfig{}).at("ars"));
}

// A config written before the TG grew its loops has 6 scales: a clear error, not a silent pad.
TEST(TrainConfig, TgScaleMustHoldOneValuePerTgParameter) {
  auto j = TrainConfigToJson(TrainConfig{});
  j["tg_scale"] = {3.0, 0.6, 0.9, 0.9, 0.9, 0.6};
  EXPECT_EQ(ErrorOf(j),
            "train config: /tg_scale: expected an array of 11 numbers, got an array of 6 items");
}

TEST(TrainConfig, FootSpaceDefaultsToJointAndRoundTrips) {
  EXPECT_EQ(TrainConfigFromJson({{"robot", "solo12"}}).foot_space, "joint");
  EXPECT_EQ(TrainConfigFromJson({{"foot_space", "cartesian"}}).foot_space, "cartesian");
}

TEST(TrainConfig, BadValuesAreRejected) {
  const std::string f = "train config: ";
  for (const auto& [key, value, line] :
       {std::tuple<const char*, Json, std::string>{
            "gait", "gallop",
            f + "/gait: expected one of \"trot\", \"leap\", \"crawl\", got string \"gallop\""},
        {"rollout_s", 0.0, f + "/rollout_s: expected number > 0, got 0.0"},
        {"iterations", -1, f + "/iterations: expected integer >= 0, got -1"},
        {"eval_every", 0, f + "/eval_every: expected integer >= 1, got 0"},
        {"robot", 5, f + "/robot: expected string, got 5"},
        {"foot_space", "polar",
         f + "/foot_space: expected one of \"joint\", \"cartesian\", got string \"polar\""}}) {
    auto j = TrainConfigToJson(TrainConfig{});
    j[key] = value;
    EXPECT_EQ(ErrorOf(j), line) << key;
  }
}

// tg_init replaces TG defaults by name; it is written only when set, and a wrong name is an
// error that lists the right ones.
TEST(TrainConfig, TgInitRoundTripsAndNamesTheParameters) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("tg_init"));
  TrainConfig c;
  c.tg_init = {{"turn_per_radps", 0.2}, {"lift_m", 0.04}};
  const auto j = TrainConfigToJson(c);
  EXPECT_EQ(TrainConfigFromJson(j).tg_init, c.tg_init);
  auto bad = j;
  bad["tg_init"] = {{"turn_per_rad", 0.2}};
  EXPECT_EQ(ErrorOf(bad),
            "train config: /tg_init/turn_per_rad: expected one of the tg parameters frequency_hz, "
            "stride_rad, stride_per_mps, lift_rad, turn_per_radps, waist_rad, crouch_rad, "
            "heading_gain, speed_kp, speed_ki, waist_twist_per_radps, odometry_scale, "
            "stride_per_turn_radps, stance_hold, step_m, step_gain, lift_m, turn_gain, crouch_m, "
            "level_gain, got unknown key \"turn_per_rad\"");
  bad["tg_init"] = {{"lift_m", "high"}};
  EXPECT_EQ(ErrorOf(bad), "train config: /tg_init/lift_m: expected number, got string \"high\"");
}

TEST(TrainConfig, EvalLengthIsWrittenOnlyWhenSet) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("eval_s"));
  TrainConfig c;
  c.eval_s = 15;
  EXPECT_EQ(TrainConfigFromJson(TrainConfigToJson(c)).eval_s, 15.0);
  auto bad = TrainConfigToJson(c);
  bad["eval_s"] = -1.0;
  EXPECT_EQ(ErrorOf(bad), "train config: /eval_s: expected number >= 0, got -1.0");
}

TEST(TrainConfig, InitFromIsWrittenOnlyWhenSet) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("init_from"));
  TrainConfig c;
  c.init_from = "robots/solo8/policies/leap/base/checkpoint.json";
  EXPECT_EQ(TrainConfigFromJson(TrainConfigToJson(c)).init_from, c.init_from);
  auto bad = TrainConfigToJson(c);
  bad["init_from"] = "";
  EXPECT_EQ(ErrorOf(bad),
            "train config: /init_from: expected a checkpoint.json path, got string \"\"");
  bad["init_from"] = 3;
  EXPECT_EQ(ErrorOf(bad), "train config: /init_from: expected a checkpoint.json path, got 3");
}

TEST(TrainConfig, FeedbackBiasIsWrittenOnlyWhenSet) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("feedback_bias"));
  TrainConfig c;
  c.feedback_bias = true;
  const auto j = TrainConfigToJson(c);
  EXPECT_EQ(j.at("feedback_bias"), true);
  EXPECT_TRUE(TrainConfigFromJson(j).feedback_bias);
  auto bad = j;
  bad["feedback_bias"] = 1;
  EXPECT_EQ(ErrorOf(bad), "train config: /feedback_bias: expected boolean, got 1");
}

TEST(TrainConfig, GaitShapeRoundTripsAndIsChecked) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("gait_shape"));
  TrainConfig c;
  c.gait_shape = policy::GaitShape{{0.0, 0.0, 0.6, 0.6}, 0.55};
  const auto j = TrainConfigToJson(c);
  const TrainConfig back = TrainConfigFromJson(j);
  ASSERT_TRUE(back.gait_shape.has_value());
  EXPECT_EQ(back.gait_shape->phase_offset, c.gait_shape->phase_offset);
  EXPECT_EQ(back.gait_shape->duty_factor, 0.55);
  const auto rejects = [&](const Json& shape, const std::string& line) {
    auto bad = j;
    bad["gait_shape"] = shape;
    EXPECT_EQ(ErrorOf(bad), "train config: /gait_shape/" + line) << shape.dump();
  };
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.6}}, {"duty_factor", 0.6}},
          "phase_offset_cycle: expected an array of 4 numbers in [0, 1), got an array of 3 items");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 1.0, 0.5}}, {"duty_factor", 0.6}},
          "phase_offset_cycle/2: expected number in [0, 1), got 1.0");
  rejects({{"phase_offset_cycle", {0.1, 0.0, 0.5, 0.5}}, {"duty_factor", 0.6}},
          "phase_offset_cycle/0: expected 0 (FL is the reference), got 0.1");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.5, 0.5}}, {"duty_factor", 1.0}},
          "duty_factor: expected number in [0.05, 0.95], got 1.0");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.5, 0.5}}},
          "duty_factor: expected number in [0.05, 0.95], got missing key");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.5, 0.5}}, {"duty_factor", 0.6}, {"duty", 0.6}},
          "duty: expected one of the keys phase_offset_cycle, duty_factor, "
          "turn_phase_shift_cycle_per_radps, got unknown key \"duty\"");
}

// Each shipped policy's config.json is the configuration that made it (its provenance holds the
// same), and one that starts from a parent run keeps that run's config and checkpoint in its
// own base/ folder, where scripts/train-policies retrains it first.
TEST(TrainConfig, ShippedConfigsMadeTheirPoliciesAndKeepTheirParents) {
  namespace fs = std::filesystem;
  const fs::path root = SOLOBENCH_SOURCE_DIR;
  const auto read = [](const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::ordered_json::parse(in);
  };
  int with_parent = 0, with_grandparent = 0;
  for (const std::string robot : {"solo8", "solo9", "solo12"}) {
    for (const std::string gait : {"trot", "leap", "crawl"}) {
      // Down the chain of parents: each folder's config made its policy, and one that starts
      // from a parent run keeps that run, with its own config, in its base/ folder.
      fs::path dir = fs::path("robots") / robot / "policies" / gait;
      for (int depth = 0;; ++depth, dir /= "base") {
        SCOPED_TRACE(dir.string());
        const nlohmann::ordered_json config = read(root / dir / "config.json");
        const nlohmann::ordered_json provenance = read(root / dir / "policy.json").at("provenance");
        EXPECT_EQ(provenance.at("config"), config);
        const TrainConfig c = TrainConfigFromJson(config, (dir / "config.json").string());
        EXPECT_EQ(TrainConfigToJson(c), config);  // every value read as written
        if (c.init_from.empty()) {
          EXPECT_FALSE(fs::exists(root / dir / "base")) << "a base/ that nothing starts from";
          break;
        }
        if (depth == 0) ++with_parent;
        if (depth == 1) ++with_grandparent;
        EXPECT_EQ(c.init_from, (dir / "base" / "checkpoint.json").string());
        EXPECT_TRUE(fs::exists(root / c.init_from));
        ASSERT_TRUE(fs::exists(root / dir / "base" / "config.json"));
        EXPECT_EQ(provenance.at("parent").at("checkpoint"), c.init_from);
      }
    }
  }
  EXPECT_EQ(with_parent, 5);       // solo9 trot and leap, solo8 leap, solo8 and solo9 crawl
  EXPECT_EQ(with_grandparent, 2);  // the solo8 and solo9 crawls' parents are fine-tunes too
}

}  // namespace
}  // namespace solobench::train
