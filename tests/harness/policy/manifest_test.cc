#include "harness/policy/manifest.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

namespace solobench::policy {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using solobench::testing::kRobots;
const std::filesystem::path kFile = "/policies/solo8_trot/policy.json";

// legged_gym's solo8 setup.
Json Solo8() {
  return Json::parse(R"({
    "robot": "solo8",
    "gait": "trot",
    "backend": "onnx",
    "file": "policy.onnx",
    "joint_order": ["FL_HFE", "FL_KFE", "FR_HFE", "FR_KFE", "HL_HFE", "HL_KFE", "HR_HFE", "HR_KFE"],
    "observation": [
      {"term": "base_lin_vel", "scale": 2.0},
      {"term": "base_ang_vel", "scale": 0.25},
      {"term": "projected_gravity", "scale": 1},
      {"term": "commands", "scale": [2.0, 0.25]},
      {"term": "dof_pos", "scale": 1.0},
      {"term": "dof_vel", "scale": [0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.05, 0.1]},
      {"term": "actions", "scale": 1.0}
    ],
    "clip_observations": 100,
    "action": "position_offset",
    "action_scale": 0.5,
    "clip_actions": 100,
    "control_hz": 50,
    "pd": {"kp_Nm_per_rad": 5, "kd_Nm_s_per_rad": 0.1}
  })");
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

std::string ErrorOf(const Json& j) {
  return ErrorOf([&] { ParsePolicyManifest(j.dump(), kFile); });
}

TEST(PolicyManifest, ReadsLeggedGymSolo8AndRoundTrips) {
  const PolicyManifest m = ParsePolicyManifest(Solo8().dump(), kFile);
  EXPECT_EQ(m.robot, "solo8");
  EXPECT_EQ(m.model_path, "/policies/solo8_trot/policy.onnx");
  EXPECT_EQ(m.observation_width(), 3 + 3 + 3 + 2 + 8 + 8 + 8);
  EXPECT_EQ(m.observation[3].term, ObsTerm::kCommands);
  EXPECT_EQ(m.observation[3].scale, (std::vector<double>{2.0, 0.25}));
  EXPECT_EQ(m.observation[5].scale.size(), 8u);
  EXPECT_EQ(m.action, ActionMeaning::kPositionOffset);
  EXPECT_TRUE(m.kp_Nm_per_rad.uniform());
  EXPECT_EQ(m.kp_Nm_per_rad.value, 5);
  EXPECT_EQ(m.kd_Nm_s_per_rad.For("FL_KFE"), 0.1);
  EXPECT_FALSE(m.torque_limit_Nm);
  EXPECT_TRUE(m.velocity_cutoff);
  EXPECT_FALSE(m.normalizer);
  EXPECT_TRUE(m.default_pose_rad.empty());
  EXPECT_EQ(PolicyManifestToJson(m), Solo8());

  Json j = Solo8();
  j["default_pose_rad"] = {{"FL_HFE", 0.8}, {"FL_KFE", -1.4}, {"FR_HFE", 0.8}, {"FR_KFE", -1.4},
                           {"HL_HFE", 0.8}, {"HL_KFE", -1.4}, {"HR_HFE", 0.8}, {"HR_KFE", -1.4}};
  const PolicyManifest with_pose = ParsePolicyManifest(j.dump(), kFile);
  EXPECT_EQ(PolicyManifestToJson(with_pose), j);
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo8");
  EXPECT_EQ(ManifestDefaultPose(with_pose, robot)[1], -1.4);
  EXPECT_EQ(ManifestDefaultPose(m, robot)[1], -1.6);  // robot.json's
  CheckManifestAgainstRobot(m, robot);
}

TEST(PolicyManifest, UnknownKey) {
  Json j = Solo8();
  j["dropout"] = 0.1;
  EXPECT_EQ(ErrorOf(j),
            kFile.string() +
                ": /dropout: expected one of the keys robot, gait, backend, file, "
                "joint_order, observation, clip_observations, action, action_scale, "
                "clip_actions, control_hz, physics_dt_s, decimation, pd, torque_limit_Nm, "
                "velocity_cutoff, "
                "recurrent, normalizer, default_pose_rad, got unknown key \"dropout\"");
}

TEST(PolicyManifest, MissingKeys) {
  Json j = Solo8();
  j.erase("action_scale");
  j.erase("pd");
  EXPECT_EQ(ErrorOf(j), kFile.string() + ": /action_scale: expected number > 0, got missing key\n" +
                            kFile.string() + ": /pd: expected an object, got missing key");
}

TEST(PolicyManifest, BadEnumsListTheAllowedValues) {
  Json j = Solo8();
  j["backend"] = "torchscript";
  j["observation"][0]["term"] = "height_scan";
  j["action"] = "velocity";
  const std::string f = kFile.string();
  EXPECT_EQ(
      ErrorOf(j),
      f + ": /backend: expected one of \"onnx\", got string \"torchscript\"\n" + f +
          ": /observation/0/term: expected one of \"base_lin_vel\", \"base_ang_vel\", "
          "\"projected_gravity\", \"base_quat\", \"commands\", \"dof_pos\", \"dof_vel\", "
          "\"actions\", \"previous_targets\", \"previous_positions\", \"constant\", got string "
          "\"height_scan\"\n" +
          f +
          ": /action: expected one of \"position_offset\", \"torque\", got string "
          "\"velocity\"");
}

TEST(PolicyManifest, TypesRangesAndScalesAllAtOnce) {
  Json j = Solo8();
  j["gait"] = 3;
  j["clip_observations"] = 0;
  j["observation"][3]["scale"] = 2.0;        // commands need both
  j["observation"][4]["scale"] = {1, 1, 1};  // not 1 or 8
  j["observation"][6]["offset"] = 1;
  j["control_hz"] = "50";
  j["pd"]["kd_Nm_s_per_rad"] = -0.1;
  const std::string f = kFile.string();
  EXPECT_EQ(ErrorOf(j),
            f + ": /gait: expected a non-empty string, got 3\n" + f +
                ": /observation/3/scale: expected an array of 2 numbers (vx, yaw_rate), got "
                "2.0\n" +
                f +
                ": /observation/4/scale: expected a number or an array of 8 numbers, got an "
                "array\n" +
                f +
                ": /observation/6/offset: expected one of the keys term, scale, got unknown "
                "key \"offset\"\n" +
                f + ": /clip_observations: expected number > 0, got 0\n" + f +
                ": /control_hz: expected number > 0, got string \"50\"\n" + f +
                ": /pd/kd_Nm_s_per_rad: expected number >= 0, got -0.1");
}

TEST(PolicyManifest, TorqueActionsTakeNoGainsAndNoTargets) {
  Json j = Solo8();
  j["action"] = "torque";
  j["observation"].push_back({{"term", "previous_targets"}, {"scale", 1}});
  const std::string f = kFile.string();
  EXPECT_EQ(ErrorOf(j),
            f +
                ": /observation/7/term: expected a term other than \"previous_targets\" with "
                "action \"torque\", got \"previous_targets\"\n" +
                f +
                ": /pd: expected no \"pd\" with action \"torque\" (kp = kd = 0), got an "
                "object");
  j["observation"].erase(7);
  j.erase("pd");
  EXPECT_EQ(ParsePolicyManifest(j.dump(), kFile).action, ActionMeaning::kTorque);
}

TEST(PolicyManifest, DefaultPoseJointsAndDuplicates) {
  Json j = Solo8();
  j["default_pose_rad"] = {{"FL_HFE", 0.8}, {"waist", 0}};
  std::string text = j.dump();
  text.replace(text.find("\"gait\""), 6, "\"robot\":\"x\",\"gait\"");
  const std::string e = [&] {
    try {
      ParsePolicyManifest(text, kFile);
    } catch (const std::exception& ex) {
      return std::string(ex.what());
    }
    return std::string();
  }();
  const std::string f = kFile.string();
  EXPECT_NE(e.find(f + ": /robot: expected a key given once, got a duplicate"), std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /default_pose_rad/waist: expected a joint of joint_order (FL_HFE, "
                       "FL_KFE, FR_HFE, FR_KFE, HL_HFE, HL_KFE, HR_HFE, HR_KFE), got \"waist\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /default_pose_rad/FL_KFE: expected number, got missing key"),
            std::string::npos)
      << e;
}

TEST(PolicyManifest, RobotAndJointOrderMustMatchTheSimulatedRobot) {
  const PolicyManifest m = ParsePolicyManifest(Solo8().dump(), kFile);
  const sim::RobotModel solo9 = sim::LoadRobotModel(kRobots, "solo9");
  try {
    CheckManifestAgainstRobot(m, solo9);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string f = kFile.string();
    EXPECT_EQ(std::string(e.what()),
              f + ": /robot: expected \"solo9\" (the simulated robot), got \"solo8\"\n" + f +
                  ": /joint_order: expected solo9's joints in any order (its order: [FL_HFE, "
                  "FL_KFE, FR_HFE, FR_KFE, waist, HL_HFE, HL_KFE, HR_HFE, HR_KFE]), got "
                  "[FL_HFE, FL_KFE, FR_HFE, FR_KFE, HL_HFE, HL_KFE, HR_HFE, HR_KFE], missing "
                  "waist");
  }
}

// Isaac Lab orders joints breadth-first (every HFE, then every KFE): the robot's joints in
// another order are accepted and mapped; a joint the robot lacks, or one left out, is named.
TEST(PolicyManifest, JointOrderMayBeAnyPermutationOfTheRobots) {
  const sim::RobotModel solo8 = sim::LoadRobotModel(kRobots, "solo8");
  Json j = Solo8();
  j["joint_order"] = {"FL_HFE", "FR_HFE", "HL_HFE", "HR_HFE",
                      "FL_KFE", "FR_KFE", "HL_KFE", "HR_KFE"};
  const PolicyManifest m = ParsePolicyManifest(j.dump(), kFile);
  CheckManifestAgainstRobot(m, solo8);
  EXPECT_EQ(NetworkToRobotJoints(m, solo8), (std::vector<int>{0, 2, 4, 6, 1, 3, 5, 7}));

  j["joint_order"][7] = "HR_HAA";
  const PolicyManifest bad = ParsePolicyManifest(j.dump(), kFile);
  try {
    CheckManifestAgainstRobot(bad, solo8);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              kFile.string() +
                  ": /joint_order: expected solo8's joints in any order (its order: [FL_HFE, "
                  "FL_KFE, FR_HFE, FR_KFE, HL_HFE, HL_KFE, HR_HFE, HR_KFE]), got [FL_HFE, "
                  "FR_HFE, HL_HFE, HR_HFE, FL_KFE, FR_KFE, HL_KFE, HR_HAA], which solo8 lacks: "
                  "HR_HAA; missing HR_KFE");
  }
}

// legged_gym's gains are {joint name part: value}: each joint takes the last key its name
// contains, in file order. A key matching no joint and a joint no key matches are refused.
TEST(PolicyManifest, PerJointGainsTorqueLimitAndCutoff) {
  Json j = Solo8();
  j["pd"] = {{"kp_Nm_per_rad", {{"_", 3.0}, {"HFE", 5.0}, {"HL_KFE", 7.0}}},
             {"kd_Nm_s_per_rad", {{"HFE", 0.1}, {"KFE", 0.2}}}};
  j["torque_limit_Nm"] = 2.5;
  j["velocity_cutoff"] = false;
  const PolicyManifest m = ParsePolicyManifest(j.dump(), kFile);
  EXPECT_EQ(m.kp_Nm_per_rad.For("FL_HFE"), 5.0);
  EXPECT_EQ(m.kp_Nm_per_rad.For("FL_KFE"), 3.0);
  EXPECT_EQ(m.kp_Nm_per_rad.For("HL_KFE"), 7.0);
  EXPECT_EQ(m.kd_Nm_s_per_rad.For("HR_KFE"), 0.2);
  EXPECT_EQ(m.torque_limit_Nm->For("HR_KFE"), 2.5);
  EXPECT_FALSE(m.velocity_cutoff);
  EXPECT_EQ(PolicyManifestToJson(m), j);

  const std::string f = kFile.string();
  j["pd"]["kd_Nm_s_per_rad"] = {{"HFE", 0.1}, {"KNEE", 0.2}};
  j["torque_limit_Nm"] = {{"HFE", 2.5}};
  j["velocity_cutoff"] = "no";
  const std::string e = ErrorOf(j);
  EXPECT_NE(e.find(f + ": /pd/kd_Nm_s_per_rad/KNEE: expected a part of a joint name of "
                       "joint_order (FL_HFE, FL_KFE, FR_HFE, FR_KFE, HL_HFE, HL_KFE, HR_HFE, "
                       "HR_KFE), got \"KNEE\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /torque_limit_Nm: expected a key that is part of every joint's name, "
                       "got none for \"FL_KFE\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /velocity_cutoff: expected boolean, got string \"no\""),
            std::string::npos)
      << e;
  j = Solo8();
  j["torque_limit_Nm"] = 0;
  EXPECT_NE(ErrorOf(j).find(f + ": /torque_limit_Nm: expected number > 0, got 0"),
            std::string::npos)
      << ErrorOf(j);
}

// rsl_rl 2.x keeps its empirical normalizer outside the exported graph.
TEST(PolicyManifest, NormalizerInlineOrInAFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "solobench_manifest_normalizer";
  fs::create_directories(dir);
  Json j = Solo8();
  const int w = 3 + 3 + 3 + 2 + 8 + 8 + 8;
  j["normalizer"] = {{"mean", std::vector<double>(w, 0.5)},
                     {"std", std::vector<double>(w, 2.0)},
                     {"epsilon", 0.01}};
  PolicyManifest inline_m = ParsePolicyManifest(j.dump(), dir / "policy.json");
  LoadNormalizer(inline_m);
  EXPECT_EQ(inline_m.normalizer->mean.size(), static_cast<size_t>(w));
  EXPECT_EQ(PolicyManifestToJson(inline_m), j);

  j["normalizer"] = {{"file", "normalizer.json"}};
  std::ofstream(dir / "normalizer.json") << Json{
      {"mean", std::vector<double>(w, 0.5)},
      {"std", std::vector<double>(w - 1, 2.0)},
      {"epsilon", 0.01}}.dump();
  PolicyManifest m = ParsePolicyManifest(j.dump(), dir / "policy.json");
  EXPECT_EQ(PolicyManifestToJson(m), j);
  const std::string norm = (dir / "normalizer.json").string();
  EXPECT_EQ(ErrorOf([&] { LoadNormalizer(m); }),
            norm + ": /std: expected 35 values (the manifest's observation, " +
                (dir / "policy.json").string() + "), got 34");

  std::ofstream(dir / "normalizer.json") << R"({"mean": [1], "std": [0], "eps": 1})";
  PolicyManifest m2 = ParsePolicyManifest(j.dump(), dir / "policy.json");
  const std::string e = ErrorOf([&] { LoadNormalizer(m2); });
  EXPECT_NE(e.find(norm + ": /std/0: expected number > 0, got 0"), std::string::npos) << e;
  EXPECT_NE(e.find(norm + ": /eps: expected one of the keys mean, std, epsilon"), std::string::npos)
      << e;
  fs::remove(dir / "normalizer.json");
  PolicyManifest m3 = ParsePolicyManifest(j.dump(), dir / "policy.json");
  EXPECT_NE(ErrorOf([&] { LoadNormalizer(m3); })
                .find((dir / "policy.json").string() +
                      ": /normalizer/file: expected a readable file, got " + norm),
            std::string::npos);
}

TEST(PolicyManifest, UnreadableAndUnparsableFiles) {
  try {
    LoadPolicyManifest("/nonexistent/policy.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/policy.json: expected a readable file, got no such file");
  }
  try {
    ParsePolicyManifest("{\"robot\": ", kFile);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(kFile.string() + ": expected valid JSON, got parse error", 0),
        0u)
        << e.what();
  }
}

// Stock legged_gym observes commands[:, :3] scaled (2, 2, 0.25): a solo8 actor of 36 inputs.
// The solo8 fork observes one command and a 6-value skill one-hot: 40.
TEST(PolicyManifest, CommandComponentsAndConstantTerms) {
  Json stock = Solo8();
  stock["observation"][3] = {
      {"term", "commands"}, {"components", {"vx", "vy", "yaw_rate"}}, {"scale", {2.0, 2.0, 0.25}}};
  const PolicyManifest m = ParsePolicyManifest(stock.dump(), kFile);
  EXPECT_EQ(m.observation_width(), 36);
  EXPECT_EQ(m.observation[3].components,
            (std::vector<CommandComponent>{CommandComponent::kVx, CommandComponent::kVy,
                                           CommandComponent::kYawRate}));
  EXPECT_EQ(PolicyManifestToJson(m), stock);

  Json fork = Solo8();
  fork["observation"][3] = {{"term", "commands"}, {"components", {"vx"}}, {"scale", {2.0}}};
  fork["observation"].insert(fork["observation"].begin() + 4,
                             Json{{"term", "constant"}, {"one_hot", {{"size", 6}, {"index", 2}}}});
  const PolicyManifest f = ParsePolicyManifest(fork.dump(), kFile);
  EXPECT_EQ(f.observation_width(), 40);
  EXPECT_EQ(f.observation[4].values, (std::vector<double>{0, 0, 1, 0, 0, 0}));
  // the one-hot is written back as its values, which read back the same
  const Json back = PolicyManifestToJson(f);
  EXPECT_EQ(back["observation"][4]["values"], Json({0.0, 0.0, 1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(ParsePolicyManifest(back.dump(), kFile).observation_width(), 40);
}

TEST(PolicyManifest, BadComponentsAndConstantsSayWhatIsWrong) {
  const std::string f = kFile.string();
  Json j = Solo8();
  j["observation"][3] = {
      {"term", "commands"}, {"components", {"vx", "heading", "vx"}}, {"scale", {1.0, 1.0}}};
  j["observation"][6] = {{"term", "constant"}, {"one_hot", {{"size", 6}, {"index", 6}}}};
  j["observation"].push_back({{"term", "constant"}});
  j["observation"].push_back({{"term", "constant"}, {"values", Json::array()}});
  j["observation"].push_back({{"term", "dof_pos"}, {"scale", 1.0}, {"components", {"vx"}}});
  const std::string e = ErrorOf(j);
  EXPECT_NE(e.find(f + ": /observation/3/components/1: expected one of \"vx\", \"vy\", "
                       "\"yaw_rate\", got string \"heading\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/3/components/2: expected a component not listed before"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/6/one_hot: expected whole numbers with 0 <= index < size"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/7: expected a constant with either \"values\" or "
                       "\"one_hot\", got neither"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/8/values: expected a non-empty array of numbers"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/9/components: expected one of the keys term, scale"),
            std::string::npos)
      << e;
}

// Isaac Lab's base quaternion is (w, x, y, z), optionally with w >= 0; the default is
// legged_gym's (x, y, z, w) with the simulator's sign, and only non-defaults are written back.
TEST(PolicyManifest, QuaternionOrderAndSign) {
  Json j = Solo8();
  j["observation"].push_back({{"term", "base_quat"}, {"scale", 1.0}});
  j["observation"].push_back(
      {{"term", "base_quat"}, {"scale", 1.0}, {"order", "wxyz"}, {"sign", "w_nonnegative"}});
  const PolicyManifest m = ParsePolicyManifest(j.dump(), kFile);
  EXPECT_EQ(m.observation[7].quat_order, QuatOrder::kXyzw);
  EXPECT_EQ(m.observation[7].quat_sign, QuatSign::kContinuous);
  EXPECT_EQ(m.observation[8].quat_order, QuatOrder::kWxyz);
  EXPECT_EQ(m.observation[8].quat_sign, QuatSign::kWNonnegative);
  EXPECT_EQ(PolicyManifestToJson(m), j);

  const std::string f = kFile.string();
  j["observation"][8]["order"] = "zyxw";
  j["observation"][8]["sign"] = true;
  j["observation"][0]["order"] = "wxyz";  // not a quaternion term
  const std::string e = ErrorOf(j);
  EXPECT_NE(e.find(f + ": /observation/8/order: expected one of \"xyzw\", \"wxyz\", got string "
                       "\"zyxw\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/8/sign: expected one of \"continuous\", \"w_nonnegative\""),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(f + ": /observation/0/order: expected one of the keys term, scale"),
            std::string::npos)
      << e;
}

// `policy info` names the stack a manifest's layout comes from.
TEST(PolicyManifest, DescribeLayoutNamesTheStack) {
  Json stock = Solo8();
  stock["observation"][3] = {
      {"term", "commands"}, {"components", {"vx", "vy", "yaw_rate"}}, {"scale", {2.0, 2.0, 0.25}}};
  auto first = [](const Json& j) {
    return DescribeLayout(ParsePolicyManifest(j.dump(), kFile)).front();
  };
  EXPECT_EQ(first(stock).rfind("stock legged_gym", 0), 0u) << first(stock);
  Json fork = Solo8();
  fork["observation"][3] = {{"term", "commands"}, {"components", {"vx"}}, {"scale", {2.0}}};
  fork["observation"].insert(fork["observation"].begin() + 4,
                             Json{{"term", "constant"}, {"one_hot", {{"size", 6}, {"index", 2}}}});
  EXPECT_EQ(first(fork).rfind("the solo8 fork", 0), 0u) << first(fork);
  Json isaac = stock;
  isaac["observation"].insert(isaac["observation"].begin(),
                              Json{{"term", "base_quat"}, {"scale", 1.0}, {"order", "wxyz"}});
  isaac["normalizer"] = {{"file", "normalizer.json"}};
  const auto lines = DescribeLayout(ParsePolicyManifest(isaac.dump(), kFile));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("Isaac Lab", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1], "base quaternion (w, x, y, z), continuous sign");
  EXPECT_EQ(lines[2], "observation normalizer outside the graph (rsl_rl 2.x): normalizer.json");
  Json custom = Solo8();
  custom["observation"].erase(0);
  EXPECT_EQ(first(custom), "custom layout");
}

// legged_gym's rates: sim.dt and decimation, which must agree with control_hz when both are given.
TEST(PolicyManifest, TrainedPhysicsRate) {
  const Json base = Solo8();
  Json j = Json::object();
  for (auto it = base.begin(); it != base.end(); ++it) {
    j[it.key()] = it.value();
    if (it.key() == "control_hz") {
      j["physics_dt_s"] = 0.005;  // written back where the reader lists them
      j["decimation"] = 4;
    }
  }
  const PolicyManifest m = ParsePolicyManifest(j.dump(), kFile);
  EXPECT_DOUBLE_EQ(*m.physics_hz(), 200);
  EXPECT_EQ(PolicyManifestToJson(m), j);
  j.erase("physics_dt_s");
  EXPECT_DOUBLE_EQ(*ParsePolicyManifest(j.dump(), kFile).physics_hz(), 200);
  j.erase("decimation");
  EXPECT_FALSE(ParsePolicyManifest(j.dump(), kFile).physics_hz());
  j["physics_dt_s"] = 0.005;
  j["decimation"] = 10;
  EXPECT_EQ(ErrorOf(j), kFile.string() +
                            ": /control_hz: expected 1 / (physics_dt_s · decimation), got "
                            "control_hz 50 with physics_dt_s 0.005 and decimation 10, which "
                            "give 20 Hz");
  j["decimation"] = 2.5;
  EXPECT_NE(ErrorOf(j).find(": /decimation: expected integer"), std::string::npos) << ErrorOf(j);
}
}  // namespace
}  // namespace solobench::policy
