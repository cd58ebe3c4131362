#include <gtest/gtest.h>

#include <string>

#include "harness/policy/tg_policy.h"
#include "tests/source_paths.h"

namespace solobench::policy {
namespace {

using solobench::testing::kRobots;

TEST(TgPolicyFile, OlderFilesWithoutTheLoopsLoadWithThemOff) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  auto j = TgParamsToJson(DefaultTgParams(m, Gait::kTrot));
  for (const char* k :
       {"heading_gain", "speed_kp", "speed_ki", "waist_twist_per_radps", "odometry_scale"})
    j["tg"].erase(k);
  const TgPolicyParams p = TgParamsFromJson(j);
  EXPECT_EQ(p.tg.heading_gain, 0.0);
  EXPECT_EQ(p.tg.speed_kp, 0.0);
  EXPECT_EQ(p.tg.speed_ki, 0.0);
  EXPECT_EQ(p.tg.odometry_scale, 1.0);
}

// A field that files hold only when it is set: absent at 0 (and read back as 0), written and
// read back exactly once set, and settable by name (tg_init).
void ExpectWrittenOnlyWhenSet(Gait gait, const char* name, double TgParams::*field, double value,
                              double by_name) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  TgPolicyParams p = DefaultTgParams(m, gait);
  EXPECT_FALSE(TgParamsToJson(p)["tg"].contains(name)) << name;
  EXPECT_EQ(TgParamsFromJson(TgParamsToJson(p)).tg.*field, 0.0) << name;
  p.tg.*field = value;
  const auto j = TgParamsToJson(p);
  ASSERT_TRUE(j["tg"].contains(name)) << name;
  EXPECT_EQ(TgParamsFromJson(j).tg.*field, value) << name;
  TgParams tg;
  SetTgParam(&tg, name, by_name);
  EXPECT_EQ(tg.*field, by_name) << name;
}

TEST(TgPolicyFile, TurnStrideIsWrittenOnlyWhenSet) {
  ExpectWrittenOnlyWhenSet(Gait::kLeap, "stride_per_turn_radps", &TgParams::stride_per_turn_radps,
                           0.123456789, 0.25);
}

TEST(TgPolicyFile, StanceHoldIsWrittenOnlyWhenSet) {
  ExpectWrittenOnlyWhenSet(Gait::kCrawl, "stance_hold", &TgParams::stance_hold, 0.75, 1.0);
}

TEST(TgPolicyFile, TurnPhaseShiftIsWrittenOnlyWhenSetAndChecked) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  TgPolicyParams p = DefaultTgParams(m, Gait::kCrawl);
  const char* key = "turn_phase_shift_cycle_per_radps";
  EXPECT_FALSE(TgParamsToJson(p)["gait_shape"].contains(key));
  EXPECT_EQ(TgParamsFromJson(TgParamsToJson(p)).shape.turn_phase_shift,
            (std::array<double, 2>{0, 0}));
  p.shape.turn_phase_shift = {-0.25, 0.123456789};
  const auto j = TgParamsToJson(p);
  ASSERT_TRUE(j["gait_shape"].contains(key));
  EXPECT_EQ(TgParamsFromJson(j).shape.turn_phase_shift, p.shape.turn_phase_shift);
  const std::string at = std::string("tg policy: /gait_shape/") + key;
  const std::string expected = ": expected an array of 2 numbers in [-0.5, 0.5], got ";
  for (const auto& [bad, line] :
       {std::pair{nlohmann::ordered_json{0.1}, at + expected + "an array of 1 item"},
        std::pair{nlohmann::ordered_json{0.1, 0.6},
                  at + "/1: expected number in [-0.5, 0.5], got 0.6"},
        std::pair{nlohmann::ordered_json{0.1, "x"},
                  at + "/1: expected number in [-0.5, 0.5], got string \"x\""},
        std::pair{nlohmann::ordered_json(0.1), at + expected + "0.1"}}) {
    auto b = j;
    b["gait_shape"][key] = bad;
    try {
      TgParamsFromJson(b);
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), line);
    }
  }
}

TEST(TgPolicyFile, FeedbackBiasIsWrittenOnlyWhereThereIsOne) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  TgPolicyParams p = DefaultTgParams(m, Gait::kLeap);
  EXPECT_FALSE(TgParamsToJson(p)["feedback"].contains("bias"));
  EXPECT_EQ(TgParamsFromJson(TgParamsToJson(p)).feedback_bias.size(), 0);
  p.feedback_bias = Eigen::VectorXd::LinSpaced(p.num_outputs(), -0.3, 0.123456789);
  auto j = TgParamsToJson(p);
  ASSERT_TRUE(j["feedback"].contains("bias"));
  EXPECT_EQ(TgParamsFromJson(j).feedback_bias, p.feedback_bias);
  j["feedback"]["bias"] = {0.1, 0.2};
  try {
    TgParamsFromJson(j);
    ADD_FAILURE() << "a bias of the wrong size was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("feedback.bias must hold rows values"), std::string::npos)
        << e.what();
  }
}

TEST(TgPolicyFile, CartesianRoundTripAndOlderFilesAreJointSpace) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo12");
  TgPolicyParams p = DefaultTgParams(m, Gait::kCrawl, FootSpace::kCartesian);
  p.tg.step_gain = 1.2345678901234;
  p.tg.turn_gain = 0.75;
  p.modulation.turn_m = 0.031;
  p.tg.level_gain = 0.3;
  const TgPolicyParams q = TgParamsFromJson(TgParamsToJson(p));
  EXPECT_EQ(q.tg.foot_space, FootSpace::kCartesian);
  EXPECT_EQ(q.tg.step_gain, p.tg.step_gain);
  EXPECT_EQ(q.tg.crouch_m, p.tg.crouch_m);
  EXPECT_EQ(q.modulation.turn_m, 0.031);
  EXPECT_EQ(q.tg.level_gain, 0.3);
  EXPECT_EQ(TgParamsToJson(q).dump(), TgParamsToJson(p).dump());

  auto j = TgParamsToJson(DefaultTgParams(m, Gait::kTrot));
  EXPECT_EQ(j["tg"].count("step_m"), 0u);  // joint-space files carry no cartesian fields
  j["tg"].erase("foot_space");
  EXPECT_EQ(TgParamsFromJson(j).tg.foot_space, FootSpace::kJoint);
  j["tg"]["foot_space"] = "polar";
  EXPECT_THROW(TgParamsFromJson(j), std::runtime_error);
  auto c = TgParamsToJson(p);
  c["tg"].erase("lift_m");
  EXPECT_THROW(TgParamsFromJson(c), std::runtime_error);
}

// A malformed file names what is wrong with it.
TEST(TgPolicyFile, ErrorsNameTheField) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  const auto good = TgParamsToJson(DefaultTgParams(m, Gait::kTrot));
  const auto message = [](const nlohmann::ordered_json& j) {
    try {
      TgParamsFromJson(j);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  auto j = good;
  j["tg"].erase("lift_rad");
  EXPECT_NE(message(j).find("missing field tg.lift_rad"), std::string::npos) << message(j);
  j = good;
  j["pd"]["kp_Nm_per_rad"] = "stiff";
  EXPECT_NE(message(j).find("bad field pd.kp_Nm_per_rad"), std::string::npos) << message(j);
  j = good;
  j["format"] = "onnx";
  EXPECT_NE(message(j).find("not a solobench-tg-policy file"), std::string::npos);
  j = good;
  j["feedback"]["rows"] = 3;
  EXPECT_NE(message(j).find("rows × cols"), std::string::npos) << message(j);
  // The schedule is read as training configs read it (GaitShapeFromJson).
  j = good;
  j["gait_shape"]["phase_offset_cycle"] = {0.0, 0.5, 0.5};
  EXPECT_EQ(message(j),
            "tg policy: /gait_shape/phase_offset_cycle: expected an array of 4 numbers in [0, 1), "
            "got an array of 3 items");
  j = good;
  j["gait_shape"]["duty_factor"] = 1.5;
  EXPECT_EQ(message(j),
            "tg policy: /gait_shape/duty_factor: expected number in [0.05, 0.95], got 1.5");
  j = good;
  j.erase("gait_shape");
  EXPECT_NE(message(j).find("missing field gait_shape"), std::string::npos) << message(j);
  const auto missing = std::filesystem::path(::testing::TempDir()) / "no_such_policy.json";
  EXPECT_THROW(LoadTgPolicy(missing), std::runtime_error);
}

}  // namespace
}  // namespace solobench::policy
