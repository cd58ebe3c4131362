#include "harness/policy/observation_builder.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "harness/sim/robot_model.h"
#include "tests/source_paths.h"

namespace solobench::policy {
namespace {

using solobench::testing::kRobots;
const double kH = std::sqrt(0.5);  // sin 45° = cos 45°

// The paper's actor: quaternion, commands, joint positions, velocities, previous targets.
std::vector<ObsTermSpec> PaperActor() {
  return {{ObsTerm::kBaseQuat, {1.0}},
          {ObsTerm::kCommands, {2.0, 0.25}},
          {ObsTerm::kDofPos, {1.0}},
          {ObsTerm::kDofVel, {0.05}},
          {ObsTerm::kPreviousTargets, {1.0}}};
}

// Base yawed 90° left; joint j at default + 0.1 (j + 1), moving at (j + 1) rad/s; previous
// targets 0.5 + 0.01 j; command 0.6 m/s forward, −0.4 rad/s yaw.
struct Scene {
  sim::RobotState state;
  ObsInputs inputs;
  Eigen::VectorXd q_default, action, targets;
};

Scene MakeScene(const sim::RobotModel& m) {
  Scene s;
  const int n = m.num_dofs();
  s.q_default.resize(n);
  s.state.q.resize(n);
  s.state.dq.resize(n);
  s.targets.resize(n);
  s.action = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    s.q_default[j] = m.joints[j].default_rad;
    s.state.q[j] = s.q_default[j] + 0.1 * (j + 1);
    s.state.dq[j] = j + 1;
    s.targets[j] = 0.5 + 0.01 * j;
  }
  s.state.q_WR = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  s.inputs.command = {0.6, -0.4};
  return s;
}

std::vector<double> BuildPaperActor(const std::string& robot, std::vector<ObsSlice>* layout) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
  Scene s = MakeScene(m);
  s.inputs.previous_action = &s.action;
  s.inputs.previous_targets = &s.targets;
  const ObservationBuilder b(PaperActor(), s.q_default, 100);
  *layout = b.Layout();
  std::vector<double> obs(b.size());
  b.Build(s.state, s.inputs, obs.data());
  return obs;
}

void ExpectValues(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << "index " << i;
}

void ExpectLayout(const std::vector<ObsSlice>& layout, int n) {
  ASSERT_EQ(layout.size(), 5u);
  const std::vector<std::string> names = {"base_quat", "commands", "dof_pos", "dof_vel",
                                          "previous_targets"};
  const std::vector<int> ends = {4, 6, 6 + n, 6 + 2 * n, 6 + 3 * n};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(layout[i].name, names[i]);
    EXPECT_EQ(layout[i].begin, i == 0 ? 0 : ends[i - 1]);
    EXPECT_EQ(layout[i].end, ends[i]);
  }
}

TEST(ObservationBuilder, Solo8PaperActorHas30Values) {
  std::vector<ObsSlice> layout;
  const auto obs = BuildPaperActor("solo8", &layout);
  ExpectLayout(layout, 8);
  ExpectValues(obs, {0,    0,    kH,   kH,                              // quaternion xyzw
                     1.2,  -0.1,                                        // 2·0.6, 0.25·−0.4
                     0.1,  0.2,  0.3,  0.4,  0.5,  0.6,  0.7,  0.8,     // q − q_default
                     0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40,    // 0.05·dq
                     0.50, 0.51, 0.52, 0.53, 0.54, 0.55, 0.56, 0.57});  // previous targets
}

TEST(ObservationBuilder, Solo9PaperActorHas33Values) {
  std::vector<ObsSlice> layout;
  const auto obs = BuildPaperActor("solo9", &layout);
  ExpectLayout(layout, 9);
  ExpectValues(obs, {0,    0,    kH,   kH,   1.2,  -0.1, 0.1,  0.2,  0.3,  0.4,  0.5,
                     0.6,  0.7,  0.8,  0.9,  0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35,
                     0.40, 0.45, 0.50, 0.51, 0.52, 0.53, 0.54, 0.55, 0.56, 0.57, 0.58});
}

TEST(ObservationBuilder, Solo12PaperActorHas42Values) {
  std::vector<ObsSlice> layout;
  const auto obs = BuildPaperActor("solo12", &layout);
  ExpectLayout(layout, 12);
  ExpectValues(
      obs, {0,    0,    kH,   kH,   1.2,  -0.1, 0.1,  0.2,  0.3,  0.4,  0.5,  0.6,  0.7,  0.8,
            0.9,  1.0,  1.1,  1.2,  0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
            0.55, 0.60, 0.50, 0.51, 0.52, 0.53, 0.54, 0.55, 0.56, 0.57, 0.58, 0.59, 0.60, 0.61});
}

// legged_gym's proprioceptive terms with its scales, and the ±clip_observations clip.
TEST(ObservationBuilder, LeggedGymTermsScalesAndClip) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  Scene s = MakeScene(m);
  s.state.v_WB_R = {0.5, -0.25, 0.1};
  s.state.w_WB_R = {4, 0, -8};
  s.state.gravity_R = {0, 0.6, -0.8};
  s.action << 500, -1, 0, 0, 0, 0, 0, 2;
  s.inputs.previous_action = &s.action;
  const ObservationBuilder b({{ObsTerm::kBaseLinVel, {2.0}},
                              {ObsTerm::kBaseAngVel, {0.25}},
                              {ObsTerm::kProjectedGravity, {1.0}},
                              {ObsTerm::kCommands, {2.0, 0.25}},
                              {ObsTerm::kActions, {1.0}}},
                             s.q_default, 100);
  ASSERT_EQ(b.size(), 3 + 3 + 3 + 2 + 8);
  std::vector<double> obs(b.size());
  b.Build(s.state, s.inputs, obs.data());
  ExpectValues(
      obs, {1.0, -0.5, 0.2, 1.0, 0.0, -2.0, 0, 0.6, -0.8, 1.2, -0.1, 100, -1, 0, 0, 0, 0, 0, 2});
  const auto layout = b.Layout();
  EXPECT_EQ(layout[4].name, "actions");
  EXPECT_EQ(layout[4].begin, 11);
  EXPECT_EQ(layout[4].end, 19);
}

// Base yawed 240° (cos 120° < 0, so one sign has w < 0): the default term follows the simulator's
// sign, "w_nonnegative" flips to w >= 0, "wxyz" reorders.
TEST(ObservationBuilder, QuaternionOrderAndSign) {
  sim::RobotState state;
  const double half = 4 * M_PI / 3 / 2;                                   // yaw 240°
  state.q_WR = Eigen::Quaterniond(std::cos(half), 0, 0, std::sin(half));  // w < 0, z > 0
  state.q_WR_sign = -1;  // the simulator carries (0, 0, −sin, −cos)
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2);
  auto build = [&](QuatOrder order, QuatSign sign) {
    ObsTermSpec spec(ObsTerm::kBaseQuat, {1.0});
    spec.quat_order = order;
    spec.quat_sign = sign;
    const ObservationBuilder b({spec}, q0, 100);
    std::vector<double> obs(4);
    b.Build(state, {}, obs.data());
    return obs;
  };
  const double s = std::sin(half), c = std::cos(half);  // s > 0, c < 0
  ExpectValues(build(QuatOrder::kXyzw, QuatSign::kContinuous), {0, 0, -s, -c});
  ExpectValues(build(QuatOrder::kWxyz, QuatSign::kContinuous), {-c, 0, 0, -s});
  ExpectValues(build(QuatOrder::kXyzw, QuatSign::kWNonnegative), {0, 0, -s, -c});
  state.q_WR_sign = 1;  // the simulator's sign is the matrix's: w < 0 is flipped
  ExpectValues(build(QuatOrder::kXyzw, QuatSign::kContinuous), {0, 0, s, c});
  ExpectValues(build(QuatOrder::kXyzw, QuatSign::kWNonnegative), {0, 0, -s, -c});
  ExpectValues(build(QuatOrder::kWxyz, QuatSign::kWNonnegative), {-c, 0, 0, -s});
}

TEST(ObservationBuilder, PerComponentScalesAndSizeErrors) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2);
  const ObservationBuilder b({{ObsTerm::kDofVel, {1.0, -3.0}}}, q0, 100);
  sim::RobotState st;
  st.q = Eigen::VectorXd::Zero(2);
  st.dq = Eigen::Vector2d(0.5, 0.5);
  double obs[2];
  b.Build(st, {}, obs);
  EXPECT_EQ(obs[0], 0.5);
  EXPECT_EQ(obs[1], -1.5);
  try {
    ObservationBuilder({{ObsTerm::kBaseLinVel, {1.0, 2.0}}}, q0, 100);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "observation term base_lin_vel: expected 1 or 3 scales, got 2");
  }
  st.dq = Eigen::VectorXd::Zero(3);
  try {
    b.Build(st, {}, obs);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "observation: expected 2 joint velocity values, got 3");
  }
}

// Stock legged_gym's commands (vx, vy, yaw rate) scaled (2, 2, 0.25) and the solo8 fork's one
// command with a skill one-hot: the components in the manifest's order, vy always 0.
TEST(ObservationBuilder, CommandComponentsAndConstants) {
  ObsTermSpec commands(ObsTerm::kCommands, {2.0, 2.0, 0.25});
  commands.components = {CommandComponent::kVx, CommandComponent::kVy, CommandComponent::kYawRate};
  ObsTermSpec yaw_first(ObsTerm::kCommands, {1.0});
  yaw_first.components = {CommandComponent::kYawRate, CommandComponent::kVx};
  ObsTermSpec skill(ObsTerm::kConstant, {3.0});
  skill.values = {0, 0, 1, 0, 0, 0};
  const ObservationBuilder b({commands, yaw_first, skill}, Eigen::VectorXd::Zero(8), 2.5);
  EXPECT_EQ(b.size(), 3 + 2 + 6);
  sim::RobotState state;
  ObsInputs inputs;
  inputs.command = {0.6, -0.4};
  std::vector<double> obs(b.size());
  b.Build(state, inputs, obs.data());
  ExpectValues(obs, {1.2, 0.0, -0.1, -0.4, 0.6, 0, 0, 2.5, 0, 0, 0});  // 3 clipped to 2.5
  const auto layout = b.Layout();
  ASSERT_EQ(layout.size(), 3u);
  EXPECT_EQ(layout[2].name, "constant");
  EXPECT_EQ(layout[2].begin, 5);
  EXPECT_EQ(layout[2].end, 11);
}

TEST(ObservationBuilder, PreviousPositionsAreAbsoluteAngles) {
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(2, 0.7);
  const ObservationBuilder b({{ObsTerm::kPreviousPositions, {2.0}}}, q0, 100);
  sim::RobotState state;
  state.q = Eigen::VectorXd::Constant(2, 1.0);
  const Eigen::VectorXd previous = (Eigen::VectorXd(2) << 0.25, -0.5).finished();
  ObsInputs inputs;
  inputs.previous_positions = &previous;
  std::vector<double> obs(2);
  b.Build(state, inputs, obs.data());
  ExpectValues(obs, {0.5, -1.0});  // not relative to q0, and not this step's angles
  inputs.previous_positions = nullptr;
  EXPECT_THROW(b.Build(state, inputs, obs.data()), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::policy
