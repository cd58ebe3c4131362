#include "harness/train/train_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace solobench::train {
namespace {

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
  EXPECT_THROW(TrainConfigFromJson(bad), std::invalid_argument);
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
  try {
    TrainConfigFromJson(j);
    FAIL() << "accepted 6 scales";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tg_scale must hold 11 values, got 6"), std::string::npos)
        << e.what();
  }
}

TEST(TrainConfig, FootSpaceDefaultsToJointAndRoundTrips) {
  EXPECT_EQ(TrainConfigFromJson({{"robot", "solo12"}}).foot_space, "joint");
  EXPECT_EQ(TrainConfigFromJson({{"foot_space", "cartesian"}}).foot_space, "cartesian");
}

TEST(TrainConfig, BadValuesAreRejected) {
  for (const auto& [key, value] : {std::pair<const char*, nlohmann::ordered_json>{"gait", "gallop"},
                                   {"rollout_s", 0.0},
                                   {"iterations", -1},
                                   {"eval_every", 0},
                                   {"robot", 5},
                                   {"foot_space", "polar"}}) {
    auto j = TrainConfigToJson(TrainConfig{});
    j[key] = value;
    EXPECT_ANY_THROW(TrainConfigFromJson(j)) << key;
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
  try {
    TrainConfigFromJson(bad);
    FAIL() << "no error for an unknown tg_init name";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("turn_per_rad'"), std::string::npos) << what;
    EXPECT_NE(what.find("turn_per_radps"), std::string::npos) << what;
  }
  bad["tg_init"] = {{"lift_m", "high"}};
  EXPECT_THROW(TrainConfigFromJson(bad), std::invalid_argument);
}

TEST(TrainConfig, EvalLengthIsWrittenOnlyWhenSet) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("eval_s"));
  TrainConfig c;
  c.eval_s = 15;
  EXPECT_EQ(TrainConfigFromJson(TrainConfigToJson(c)).eval_s, 15.0);
  auto bad = TrainConfigToJson(c);
  bad["eval_s"] = -1.0;
  EXPECT_THROW(TrainConfigFromJson(bad), std::invalid_argument);
}

TEST(TrainConfig, InitFromIsWrittenOnlyWhenSet) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("init_from"));
  TrainConfig c;
  c.init_from = "robots/solo8/policies/leap/base/checkpoint.json";
  EXPECT_EQ(TrainConfigFromJson(TrainConfigToJson(c)).init_from, c.init_from);
  auto bad = TrainConfigToJson(c);
  bad["init_from"] = "";
  EXPECT_THROW(TrainConfigFromJson(bad), std::invalid_argument);
  bad["init_from"] = 3;
  EXPECT_THROW(TrainConfigFromJson(bad), std::invalid_argument);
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
  EXPECT_THROW(TrainConfigFromJson(bad), std::invalid_argument);
}

TEST(TrainConfig, GaitShapeRoundTripsAndIsChecked) {
  EXPECT_FALSE(TrainConfigToJson(TrainConfig{}).contains("gait_shape"));
  TrainConfig c;
  c.gait_shape = GaitShape{{0.0, 0.0, 0.6, 0.6}, 0.55};
  const auto j = TrainConfigToJson(c);
  const TrainConfig back = TrainConfigFromJson(j);
  ASSERT_TRUE(back.gait_shape.has_value());
  EXPECT_EQ(back.gait_shape->phase_offset, c.gait_shape->phase_offset);
  EXPECT_EQ(back.gait_shape->duty_factor, 0.55);
  const auto rejects = [&](const nlohmann::ordered_json& shape, const std::string& needle) {
    auto bad = j;
    bad["gait_shape"] = shape;
    try {
      TrainConfigFromJson(bad);
      ADD_FAILURE() << "no error for " << shape.dump();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.6}}, {"duty_factor", 0.6}}, "4 values");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 1.0, 0.5}}, {"duty_factor", 0.6}}, "[0, 1)");
  rejects({{"phase_offset_cycle", {0.1, 0.0, 0.5, 0.5}}, {"duty_factor", 0.6}}, "(FL) must be 0");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.5, 0.5}}, {"duty_factor", 1.0}}, "duty_factor");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.5, 0.5}}}, "phase_offset_cycle and duty_factor");
  rejects({{"phase_offset_cycle", {0.0, 0.0, 0.5, 0.5}}, {"duty_factor", 0.6}, {"duty", 0.6}},
          "phase_offset_cycle and duty_factor");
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
        const TrainConfig c = TrainConfigFromJson(config);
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
  EXPECT_EQ(with_grandparent, 1);  // solo8 crawl's parent is a fine-tune too
}

}  // namespace
}  // namespace solobench::train
