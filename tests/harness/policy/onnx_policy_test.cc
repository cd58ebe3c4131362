#include "harness/policy/onnx_policy.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "harness/sim/observation.h"
#include "harness/sim/world.h"

#include "tests/harness/policy/onnx_builder.h"
#include "tests/source_paths.h"

namespace solobench::policy {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using testing::OnnxBuilder;

using solobench::testing::kRobots;
const fs::path kFixtures = fs::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/policy/fixtures";

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// A folder holding `model` as net.onnx and the fixture's solo9 manifest pointing at it,
// edited by `edit`.
fs::path WritePolicy(const std::string& name, OnnxBuilder& model,
                     const std::function<void(Json&)>& edit = nullptr) {
  const fs::path dir = fs::path(::testing::TempDir()) / "solobench_policy_tests" / name;
  fs::create_directories(dir);
  fs::copy_file(model.Write(name + ".onnx"), dir / "net.onnx",
                fs::copy_options::overwrite_existing);
  std::ifstream in(kFixtures / "policy.json");
  Json j = Json::parse(in);
  j["file"] = "net.onnx";
  if (edit) edit(j);
  std::ofstream(dir / "policy.json") << j.dump(2);
  return dir / "policy.json";
}

// obs -> actions = W obs, W all zeros but W[j][k] = gain on chosen pairs.
OnnxBuilder Linear(int in, int out, const std::vector<std::tuple<int, int, double>>& entries) {
  std::vector<double> w(in * out, 0.0);
  for (const auto& [j, k, v] : entries) w[j * in + k] = v;
  OnnxBuilder m;
  m.Input("obs", {1, in}).Output("actions").Init("W", {out, in}, w);
  OnnxBuilder::AttrI(m.Node("Gemm", {"obs", "W"}, "actions", "fc"), "transB", 1);
  return m;
}

TEST(OnnxPolicy, FixtureLoadsFromTheManifestOrTheNetwork) {
  const PolicyFiles a = LoadPolicyFiles(kFixtures / "policy.json");
  const PolicyFiles b = LoadPolicyFiles(kFixtures / "solo9_actor.onnx");
  EXPECT_EQ(a.manifest.robot, "solo9");
  EXPECT_EQ(a.model->input_width(), 33);
  EXPECT_EQ(b.manifest.model_path, a.manifest.model_path);
}

TEST(OnnxPolicy, RegisteredBackendMakesPositionTargetsWithManifestGains) {
  RegisterOnnxBackend();
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  episode::PolicySpec spec;
  spec.backend = "onnx";
  spec.file = (kFixtures / "policy.json").string();
  const auto policy = episode::MakePolicy(spec, robot);
  EXPECT_EQ(policy->name(), "onnx");
  const auto& onnx = dynamic_cast<const OnnxPolicy&>(*policy);
  EXPECT_EQ(onnx.control_hz(), 50);

  // the same network by hand: observation -> model -> q_default + 0.5 a
  auto state = policy->NewEpisode();
  auto ws = onnx.model().NewWorkspace();
  sim::RobotState observed;
  observed.q = Eigen::VectorXd::Zero(9);
  observed.dq = Eigen::VectorXd::Constant(9, 0.3);
  const episode::CommandSample command{0.6, -0.4};
  Eigen::VectorXd q_default(9), previous_action = Eigen::VectorXd::Zero(9);
  for (int j = 0; j < 9; ++j) q_default[j] = robot.joints[j].default_rad;
  Eigen::VectorXd previous_targets = q_default;
  std::vector<sim::JointCommand> out;
  for (int step = 0; step < 3; ++step) {
    Eigen::VectorXd obs(33), a(9);
    onnx.observation().Build(observed, {command, &previous_action, &previous_targets}, obs.data());
    EXPECT_EQ(obs.segment(24, 9), previous_targets);
    onnx.model().Evaluate(ws, obs.data(), a.data());
    policy->Act(*state, observed, command, &out);
    ASSERT_EQ(out.size(), 9u);
    for (int j = 0; j < 9; ++j) {
      EXPECT_DOUBLE_EQ(out[j].q_target_rad, q_default[j] + 0.5 * a[j]);
      EXPECT_EQ(out[j].kp_Nm_per_rad, 5);
      EXPECT_EQ(out[j].kd_Nm_s_per_rad, 0.1);
      EXPECT_EQ(out[j].tau_ff_Nm, 0);
    }
    previous_action = a;
    previous_targets = q_default + 0.5 * a;
  }
}

// previous_positions: the joint angles of the previous control step, this step's at the start.
TEST(OnnxPolicy, PreviousPositionsLagOneStep) {
  std::vector<std::tuple<int, int, double>> identity;
  for (int j = 0; j < 9; ++j) identity.emplace_back(j, j, 1.0);
  OnnxBuilder net = Linear(9, 9, identity);
  const fs::path file = WritePolicy("previous_positions", net, [](Json& j) {
    j["observation"] = Json::array({{{"term", "previous_positions"}, {"scale", 1.0}}});
  });
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  episode::PolicySpec spec;
  spec.backend = "onnx";
  spec.file = file.string();
  const OnnxPolicy policy(spec, robot);
  auto state = policy.NewEpisode();
  sim::RobotState observed;
  observed.dq = Eigen::VectorXd::Zero(9);
  const Eigen::VectorXd q_default = ManifestDefaultPose(policy.manifest(), robot);
  std::vector<Eigen::VectorXd> q = {Eigen::VectorXd::Constant(9, 0.1),
                                    Eigen::VectorXd::Constant(9, -0.2),
                                    Eigen::VectorXd::LinSpaced(9, 0.0, 0.8)};
  std::vector<sim::JointCommand> out;
  for (size_t step = 0; step < q.size(); ++step) {
    observed.q = q[step];
    policy.Act(*state, observed, {0.5, 0.0}, &out);
    const Eigen::VectorXd& seen = q[step == 0 ? 0 : step - 1];
    for (int j = 0; j < 9; ++j)
      EXPECT_DOUBLE_EQ(out[j].q_target_rad, q_default[j] + 0.5 * seen[j]) << step << " " << j;
  }
}

// A network whose joints are ordered otherwise (Isaac Lab: breadth-first) sees and drives each
// joint where the robot has it: with the same weights moved to the new order, every command
// is the same as the network in the robot's order gives.
TEST(OnnxPolicy, AJointOrderOtherThanTheRobotsIsMapped) {
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  // the paper layout: quat 0-3, commands 4-5, dof_pos 6-14, dof_vel 15-23, targets 24-32;
  // action i = 2 dof_pos[i] - dof_vel[i] + 0.3 targets[i] + 0.1 i vx
  const std::vector<int> perm = {0, 2, 5, 7, 1, 3, 6, 8, 4};  // HFEs, KFEs, waist
  auto net = [](const std::vector<int>& order) {
    std::vector<std::tuple<int, int, double>> w;
    for (int i = 0; i < 9; ++i) {
      const int robot_joint = order[i];
      w.emplace_back(i, 6 + i, 2.0);
      w.emplace_back(i, 15 + i, -1.0);
      w.emplace_back(i, 24 + i, 0.3);
      w.emplace_back(i, 4, 0.1 * robot_joint);
    }
    return Linear(33, 9, w);
  };
  std::vector<int> same(9);
  for (int i = 0; i < 9; ++i) same[i] = i;
  OnnxBuilder plain_net = net(same), mapped_net = net(perm);
  const fs::path plain = WritePolicy("order_plain", plain_net);
  const fs::path mapped = WritePolicy("order_mapped", mapped_net, [&](Json& j) {
    Json order = Json::array();
    for (int i : perm) order.push_back(robot.joints[i].name);
    j["joint_order"] = order;
    j["pd"]["kp_Nm_per_rad"] = {{"HFE", 4.0}, {"KFE", 6.0}, {"waist", 9.0}};
  });
  episode::PolicySpec spec;
  spec.file = plain.string();
  const OnnxPolicy a(spec, robot);
  spec.file = mapped.string();
  const OnnxPolicy b(spec, robot);
  EXPECT_EQ(b.joint_map(), perm);
  auto sa = a.NewEpisode(), sb = b.NewEpisode();
  sim::RobotState observed;
  observed.q = Eigen::VectorXd::LinSpaced(9, -0.4, 0.4);
  observed.dq = Eigen::VectorXd::LinSpaced(9, 1.0, -2.0);
  std::vector<sim::JointCommand> out_a, out_b;
  for (int step = 0; step < 3; ++step) {
    a.Act(*sa, observed, {0.6, -0.4}, &out_a);
    b.Act(*sb, observed, {0.6, -0.4}, &out_b);
    for (int j = 0; j < 9; ++j) {
      EXPECT_DOUBLE_EQ(out_b[j].q_target_rad, out_a[j].q_target_rad) << step << " " << j;
      const std::string& name = robot.joints[j].name;
      const double kp = name.find("HFE") != std::string::npos   ? 4.0
                        : name.find("KFE") != std::string::npos ? 6.0
                                                                : 9.0;
      EXPECT_EQ(out_b[j].kp_Nm_per_rad, kp) << name;
    }
    observed.q *= 0.5;
  }
}

// The manifest's torque clip (never above the motors') and the cutoff reach every command.
TEST(OnnxPolicy, TorqueLimitAndVelocityCutoffGoWithTheCommands) {
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  OnnxBuilder net = Linear(33, 9, {});
  const fs::path file = WritePolicy("torque_limit", net, [](Json& j) {
    j["torque_limit_Nm"] = {{"_", 2.5}, {"waist", 100.0}};
    j["velocity_cutoff"] = false;
  });
  episode::PolicySpec spec;
  spec.file = file.string();
  const OnnxPolicy policy(spec, robot);
  auto state = policy.NewEpisode();
  sim::RobotState observed;
  observed.q = observed.dq = Eigen::VectorXd::Zero(9);
  std::vector<sim::JointCommand> out;
  policy.Act(*state, observed, {}, &out);
  for (int j = 0; j < 9; ++j) {
    const double motors = robot.joints[j].actuator.TorqueLimit();
    const double want = robot.joints[j].name == "waist" ? motors : 2.5;
    EXPECT_EQ(out[j].torque_limit_Nm, want) << robot.joints[j].name;
    EXPECT_EQ(policy.torque_limit_Nm()[j], want);
    EXPECT_FALSE(out[j].velocity_cutoff);
  }
}

// rsl_rl 2.x's normalizer outside the graph: the network reads (obs - mean) / (std + eps).
TEST(OnnxPolicy, ASeparateNormalizerIsAppliedBeforeTheNetwork) {
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  std::vector<std::tuple<int, int, double>> w;
  for (int i = 0; i < 9; ++i) w.emplace_back(i, 15 + i, 1.0);  // action i = normalized dq_i
  OnnxBuilder net = Linear(33, 9, w);
  std::vector<double> mean(33), stdev(33);
  for (int k = 0; k < 33; ++k) {
    mean[k] = 0.01 * k;
    stdev[k] = 0.5 + 0.1 * k;
  }
  const fs::path file = WritePolicy("normalizer", net, [&](Json& j) {
    j["normalizer"] = {{"mean", mean}, {"std", stdev}, {"epsilon", 0.01}};
  });
  episode::PolicySpec spec;
  spec.file = file.string();
  const OnnxPolicy policy(spec, robot);
  auto state = policy.NewEpisode();
  sim::RobotState observed;
  observed.q = Eigen::VectorXd::Zero(9);
  observed.dq = Eigen::VectorXd::LinSpaced(9, -4.0, 4.0);
  std::vector<sim::JointCommand> out;
  policy.Act(*state, observed, {}, &out);
  const Eigen::VectorXd q0 = ManifestDefaultPose(policy.manifest(), robot);
  for (int i = 0; i < 9; ++i) {
    const double obs = 0.05 * observed.dq[i];
    const double normalized = (obs - mean[15 + i]) / (stdev[15 + i] + 0.01);
    EXPECT_NEAR(out[i].q_target_rad, q0[i] + 0.5 * normalized, 1e-15) << i;
  }
  // a normalizer of the wrong width is a load error naming both sides
  const fs::path wrong = WritePolicy("normalizer_width", net, [&](Json& j) {
    j["normalizer"] = {{"mean", std::vector<double>(30, 0.0)}, {"std", stdev}, {"epsilon", 0.01}};
  });
  spec.file = wrong.string();
  EXPECT_EQ(ErrorOf([&] { OnnxPolicy p(spec, robot); }),
            wrong.string() + ": /mean: expected 33 values (the manifest's observation, " +
                wrong.string() + "), got 30");
}

TEST(OnnxPolicy, AManifestDefaultPoseIsTheSpawnPose) {
  OnnxBuilder net = Linear(33, 9, {});
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  const fs::path plain = WritePolicy("pose_plain", net);
  const fs::path own = WritePolicy("pose_own", net, [&](Json& j) {
    Json pose = Json::object();
    for (int k = 0; k < 9; ++k) pose[robot.joints[k].name] = 0.05 * k;
    j["default_pose_rad"] = pose;
  });
  episode::PolicySpec spec;
  spec.backend = "onnx";
  spec.file = plain.string();
  EXPECT_FALSE(OnnxPolicy(spec, robot).default_pose_rad().has_value());
  spec.file = own.string();
  const auto pose = OnnxPolicy(spec, robot).default_pose_rad();
  ASSERT_TRUE(pose.has_value());
  for (int k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ((*pose)[k], 0.05 * k);
}

TEST(OnnxPolicy, TorqueActionsClipAndScale) {
  // layout: commands 0-1, dof_pos 2-10, dof_vel 11-19, actions 20-28
  auto model = Linear(29, 9, {{0, 2, 1000.0}, {3, 2, -2.0}, {1, 20, 1.0}});
  const auto path = WritePolicy("torque", model, [](Json& j) {
    j["action"] = "torque";
    j["action_scale"] = 0.3;
    j["clip_actions"] = 10;
    j.erase("pd");
    j["observation"] = Json::parse(R"([{"term": "commands", "scale": [2.0, 0.25]},
        {"term": "dof_pos", "scale": 1}, {"term": "dof_vel", "scale": 0.05},
        {"term": "actions", "scale": 1}])");
  });
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  episode::PolicySpec spec;
  spec.file = path.string();
  spec.kp_Nm_per_rad = 7;  // ignored for torques
  const OnnxPolicy policy(spec, robot);
  auto state = policy.NewEpisode();
  sim::RobotState observed;
  observed.q = Eigen::VectorXd::Zero(9);
  for (int j = 0; j < 9; ++j) observed.q[j] = robot.joints[j].default_rad;
  observed.q[0] += 0.1;
  observed.dq = Eigen::VectorXd::Zero(9);
  std::vector<sim::JointCommand> out;
  policy.Act(*state, observed, {}, &out);
  ASSERT_EQ(out.size(), 9u);
  EXPECT_NEAR(out[0].tau_ff_Nm, 0.3 * 10, 1e-12);  // 1000 · 0.1 clipped to 10
  EXPECT_NEAR(out[3].tau_ff_Nm, 0.3 * -0.2, 1e-12);
  EXPECT_EQ(out[1].tau_ff_Nm, 0);
  for (const auto& c : out) {
    EXPECT_EQ(c.kp_Nm_per_rad, 0);
    EXPECT_EQ(c.kd_Nm_s_per_rad, 0);
  }
  policy.Act(*state, observed, {}, &out);  // the previous (clipped) action is observed
  EXPECT_NEAR(out[1].tau_ff_Nm, 0.3 * 10, 1e-12);
}

TEST(OnnxPolicy, SpecGainsOverrideTheManifest) {
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  episode::PolicySpec spec;
  spec.file = (kFixtures / "solo9_actor.onnx").string();
  spec.kp_Nm_per_rad = 7;
  const OnnxPolicy policy(spec, robot);
  EXPECT_EQ(policy.kp_Nm_per_rad(), Eigen::VectorXd::Constant(9, 7));
  EXPECT_EQ(policy.kd_Nm_s_per_rad(), Eigen::VectorXd::Constant(9, 0.1));
}

TEST(OnnxPolicy, WidthMismatchesAreLoadErrors) {
  const sim::RobotModel robot = sim::LoadRobotModel(kRobots, "solo9");
  episode::PolicySpec spec;
  auto narrow = Linear(30, 9, {});
  spec.file = WritePolicy("narrow", narrow).string();
  const fs::path narrow_net = fs::path(spec.file).parent_path() / "net.onnx";
  EXPECT_EQ(ErrorOf([&] { OnnxPolicy(spec, robot); }),
            narrow_net.string() + ": input 'obs' has width 30, the observation has 33");

  auto eight = Linear(33, 8, {});
  spec.file = WritePolicy("eight", eight).string();
  const fs::path eight_net = fs::path(spec.file).parent_path() / "net.onnx";
  EXPECT_EQ(ErrorOf([&] { OnnxPolicy(spec, robot); }),
            eight_net.string() + ": output 'actions' has 8 values, solo9 has 9 joints");

  spec.file = (kFixtures / "policy.json").string();
  const sim::RobotModel solo8 = sim::LoadRobotModel(kRobots, "solo8");
  const std::string e = ErrorOf([&] { OnnxPolicy(spec, solo8); });
  EXPECT_NE(e.find("/robot: expected \"solo8\" (the simulated robot), got \"solo9\""),
            std::string::npos)
      << e;

  spec.params["temperature"] = 1;
  EXPECT_EQ(ErrorOf([&] { OnnxPolicy(spec, robot); }),
            "onnx: params: expected no keys, got {\"temperature\":1}");
}

// ---- the worked examples of docs/examples/policies, against each stack's own observation ----

// States a robot passes through: spinning in free fall (past ±120° and 180° of yaw, where
// quaternion conventions part), joints moving under a PD toward other angles.
std::vector<sim::RobotState> RecordedStates(const sim::RobotModel& model) {
  sim::WorldOptions options;
  options.gravity_W.setZero();
  sim::World world(model, options, sim::TerrainSpec{}, sim::HeightField{});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.2, -0.1, 1.5);
  const int n = model.num_dofs();
  Eigen::VectorXd q(n), dq = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  for (int j = 0; j < n; ++j) q[j] = model.joints[j].default_rad + 0.05 * (j - n / 2);
  world.Reset(X, Eigen::Vector3d(0.4, -0.2, 0.1), Eigen::Vector3d(0.3, -0.2, 3.0), q, dq);
  std::vector<sim::JointCommand> cmd(n);
  for (int j = 0; j < n; ++j) cmd[j] = {model.joints[j].default_rad - 0.2, 0.0, 3.0, 0.1, 0.0};
  world.SetCommand(cmd);
  std::vector<sim::RobotState> out;
  for (int step = 0; step <= 1500; ++step) {
    if (step % 250 == 0) out.push_back(sim::Observe(world));
    world.Step();
  }
  return out;
}

// legged_gym's quat_rotate_inverse, from the quaternion's components (x, y, z, w).
Eigen::Vector3d QuatRotateInverse(const Eigen::Vector4d& xyzw, const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = xyzw.head<3>();
  const double w = xyzw[3];
  return v * (2.0 * w * w - 1.0) - u.cross(v) * w * 2.0 + u * u.dot(v) * 2.0;
}

struct StackInputs {
  double vx = 0.6, yaw_rate = -0.4;
  Eigen::VectorXd previous_action;  // network order
};

// What legged_gym's compute_observations (and its solo8 fork, and Isaac Lab's velocity task)
// give at `s`, written from the stacks' formulas: world velocities rotated by the inverse of the
// base quaternion, commands scaled, joints looked up by name in the network's order.
std::vector<double> StackObservation(const std::string& stack, const sim::RobotState& s,
                                     const sim::RobotModel& robot,
                                     const std::vector<std::string>& network_joints,
                                     const std::map<std::string, double>& default_pose,
                                     const StackInputs& in) {
  Eigen::Vector4d q(s.q_WR.x(), s.q_WR.y(), s.q_WR.z(), s.q_WR.w());
  q *= s.q_WR_sign;  // the simulator's own quaternion, as Isaac Gym's root state holds it
  const bool isaac = stack == "isaaclab";
  const double lin = isaac ? 1.0 : 2.0, ang = isaac ? 1.0 : 0.25, vel = isaac ? 1.0 : 0.05;
  std::vector<double> obs;
  auto push = [&](const Eigen::VectorXd& v) {
    obs.insert(obs.end(), v.data(), v.data() + v.size());
  };
  if (isaac) {
    Eigen::Vector4d wxyz(q[3], q[0], q[1], q[2]);
    if (wxyz[0] < 0) wxyz = -wxyz;  // math_utils.quat_unique
    push(wxyz);
  }
  push(lin * QuatRotateInverse(q, s.v_WB_W));
  push(ang * QuatRotateInverse(q, s.w_WB_W));
  push(QuatRotateInverse(q, Eigen::Vector3d(0, 0, -1)));
  if (stack == "cassi_fork") {
    push(Eigen::Vector4d(2.0 * in.vx, 0, 0, 1).head(1));
    Eigen::VectorXd skill = Eigen::VectorXd::Zero(6);
    skill[2] = 1;
    push(skill);
  } else {
    push(Eigen::Vector3d(lin * in.vx, 0.0, ang * in.yaw_rate));
  }
  auto joint = [&](const std::string& name) {
    for (int j = 0; j < robot.num_dofs(); ++j)
      if (robot.joints[j].name == name) return j;
    return -1;
  };
  for (const auto& name : network_joints) {
    const int j = joint(name);
    const double d = default_pose.count(name) ? default_pose.at(name) : robot.joints[j].default_rad;
    obs.push_back(s.q[j] - d);
  }
  for (const auto& name : network_joints) obs.push_back(vel * s.dq[joint(name)]);
  push(in.previous_action);
  return obs;
}

TEST(OnnxPolicy, WorkedExamplesObserveAsTheirStacksDo) {
  const fs::path root = fs::path(SOLOBENCH_SOURCE_DIR) / "docs/examples/policies";
  struct Case {
    std::string folder, stack;
    std::vector<std::string> joints;  // the stack's own joint order, written here
  };
  const std::vector<std::string> solo8 = {"FL_HFE", "FL_KFE", "FR_HFE", "FR_KFE",
                                          "HL_HFE", "HL_KFE", "HR_HFE", "HR_KFE"};
  const std::vector<std::string> solo9 = {"FL_HFE", "FL_KFE", "FR_HFE", "FR_KFE", "waist",
                                          "HL_HFE", "HL_KFE", "HR_HFE", "HR_KFE"};
  std::vector<std::string> breadth_first, solo12;
  for (const char* leg : {"FL", "FR", "HL", "HR"})
    for (const char* j : {"HAA", "HFE", "KFE"}) solo12.push_back(std::string(leg) + "_" + j);
  for (const char* j : {"HAA", "HFE", "KFE"})
    for (const char* leg : {"FL", "FR", "HL", "HR"})
      breadth_first.push_back(std::string(leg) + "_" + j);
  const std::vector<Case> cases = {
      {"legged_gym_solo8", "legged_gym", solo8},      {"cassi_fork_solo8", "cassi_fork", solo8},
      {"isaaclab_solo12", "isaaclab", breadth_first}, {"rsl_rl2_solo9", "legged_gym", solo9},
      {"rsl_rl3_solo12", "legged_gym", solo12},       {"lstm_solo9", "legged_gym", solo9}};
  const std::map<std::string, double> fork_pose = {
      {"FL_HFE", 1.0},  {"FL_KFE", -2.0}, {"FR_HFE", 1.0},  {"FR_KFE", -2.0},
      {"HL_HFE", -1.0}, {"HL_KFE", 2.0},  {"HR_HFE", -1.0}, {"HR_KFE", 2.0}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.folder);
    episode::PolicySpec spec;
    spec.file = (root / c.folder / "policy.json").string();
    const PolicyManifest m = LoadPolicyFiles(spec.file).manifest;
    const sim::RobotModel robot = sim::LoadRobotModel(kRobots, m.robot);
    const OnnxPolicy policy(spec, robot);
    const int n = robot.num_dofs();
    StackInputs in;
    in.previous_action = Eigen::VectorXd::LinSpaced(n, -0.3, 0.5);
    Eigen::VectorXd targets = Eigen::VectorXd::Zero(n), positions = Eigen::VectorXd::Zero(n);
    const auto pose = m.robot == "solo8" ? fork_pose : std::map<std::string, double>{};
    int flips = 0;
    for (const sim::RobotState& s : RecordedStates(robot)) {
      std::vector<double> got(policy.observation().size());
      policy.observation().Build(
          s, {{in.vx, in.yaw_rate}, &in.previous_action, &targets, &positions}, got.data());
      const std::vector<double> want = StackObservation(c.stack, s, robot, c.joints, pose, in);
      ASSERT_EQ(got.size(), want.size());
      ASSERT_EQ(static_cast<int>(got.size()), policy.model().input_width());
      for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-6) << "value " << k;
      if (s.q_WR_sign < 0) ++flips;
    }
    EXPECT_GT(flips, 0) << "the states should include a turn where the quaternion's sign matters";
  }
}
}  // namespace
}  // namespace solobench::policy
