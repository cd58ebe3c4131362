#include "harness/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/sim/joint_armature.h"
#include "harness/sim/simulation.h"
#include "tests/source_paths.h"

namespace solobench::sim {
namespace {

using solobench::testing::kRobots;

struct StandCase {
  const char* robot;
  const char* variant;
};

void PrintTo(const StandCase& c, std::ostream* os) { *os << c.robot << " " << c.variant; }

class Standing : public ::testing::TestWithParam<StandCase> {};

// Each robot and variant stands 10 s on flat ground under its standing PD and default pose.
TEST_P(Standing, TenSecondsOnFlatGround) {
  const RobotModel model = LoadRobotModel(kRobots, GetParam().robot);
  SimulationSpec spec;
  spec.variant = GetParam().variant;
  Simulation sim(model, spec, 1);
  const Eigen::Vector3d p0 = sim.state().p_WR;
  const auto hold = sim.HoldDefaultPose();
  double worst_excess = -1e9;
  for (int k = 0; k < 500; ++k) {  // 500 × 20 ms = 10 s
    const Termination t = sim.ControlStep(hold);
    ASSERT_FALSE(t.done()) << "t = " << sim.state().t_s << " s: " << t.reason;
    for (int j = 0; j < model.num_dofs(); ++j) {
      const LinkModel& l = model.links[model.joints[j].link];
      worst_excess =
          std::max({worst_excess, sim.state().q[j] - l.upper_rad, l.lower_rad - sim.state().q[j]});
    }
  }
  const RobotState& s = sim.state();
  EXPECT_NEAR(s.t_s, 10.0, 1e-9);
  EXPECT_NEAR(s.p_WR.z(), model.spec.default_base_height_m, 0.01);
  EXPECT_LT((s.p_WR - p0).head<2>().norm(), 0.01);
  EXPECT_LT(worst_excess, 0.0) << "a joint went past its limits";
  for (bool c : s.foot_contact) EXPECT_TRUE(c);
  // at rest the feet carry the robot's weight
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const auto& ff : s.foot_force_W) f += ff;
  EXPECT_NEAR(f.z(), sim.world().SimulatedMass() * 9.81, 0.03 * sim.world().SimulatedMass() * 9.81);
}

INSTANTIATE_TEST_SUITE_P(Robots, Standing,
                         ::testing::Values(StandCase{"solo8", "default"},
                                           StandCase{"solo9", "default"},
                                           StandCase{"solo9", "fixed"}, StandCase{"solo9", "free"},
                                           StandCase{"solo12", "default"}),
                         [](const auto& info) {
                           return std::string(info.param.robot) + "_" + info.param.variant;
                         });

// A sideways shove: 0.6 s of 15 N on the base, from t = 0.5 s.
struct ShoveResult {
  double max_abs_waist_rad = 0;
  double max_abs_waist_tau = 0;
};

ShoveResult Shove(const RobotModel& model, const std::string& variant) {
  SimulationSpec spec;
  spec.variant = variant;
  PushSpec push;
  push.kind = PushKind::kForce;
  push.start_s = 0.5;
  push.interval_s = Distribution::Constant(100);
  push.y = Distribution::Constant(15);
  push.duration_s = 0.6;
  spec.pushes = {push};
  Simulation sim(model, spec, 3);
  const int waist = model.JointIndex("waist");
  ShoveResult r;
  for (int k = 0; k < 100; ++k) {
    sim.ControlStep(sim.HoldDefaultPose());
    r.max_abs_waist_rad = std::max(r.max_abs_waist_rad, std::abs(sim.state().q[waist]));
    r.max_abs_waist_tau = std::max(r.max_abs_waist_tau, std::abs(sim.state().tau[waist]));
  }
  EXPECT_EQ(sim.pushers()[0].events().size(), 1u);
  return r;
}

TEST(Solo9Variants, FixedHoldsTheWaistFreeLetsItTurn) {
  const RobotModel model = LoadRobotModel(kRobots, "solo9");
  const ShoveResult fixed = Shove(model, "fixed");
  const ShoveResult free = Shove(model, "free");
  EXPECT_LT(fixed.max_abs_waist_rad, 1e-3);
  EXPECT_GT(free.max_abs_waist_rad, 1e-2);
  EXPECT_EQ(free.max_abs_waist_tau, 0.0);  // no actuator torque on a free waist
}

TEST(World, LockedJointIsNotADegreeOfFreedom) {
  const RobotModel model = LoadRobotModel(kRobots, "solo9");
  SimulationSpec spec;
  spec.variant = "fixed";
  Simulation fixed(model, spec, 1);
  spec.variant = "default";
  Simulation actuated(model, spec, 1);
  const int waist = model.JointIndex("waist");
  EXPECT_FALSE(fixed.world().IsDof(waist));
  EXPECT_TRUE(actuated.world().IsDof(waist));
  EXPECT_EQ(fixed.state().q[waist], 0.0);
  // merging over the weld changes no mass
  EXPECT_NEAR(fixed.world().SimulatedMass(), model.TotalMass(), 1e-12);
}

TEST(World, BulletForwardKinematicsMatchesModel) {
  for (const char* name : {"solo8", "solo9", "solo12"}) {
    const RobotModel model = LoadRobotModel(kRobots, name);
    World world(model, WorldOptions{}, TerrainSpec{}, HeightField{});
    Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
    X_WR.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
    X_WR.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 1).normalized()));
    Eigen::VectorXd q(model.num_dofs());
    for (int j = 0; j < model.num_dofs(); ++j) q[j] = 0.1 * (j + 1) - 0.4;
    world.Reset(X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q,
                Eigen::VectorXd::Zero(model.num_dofs()));
    const auto bullet = world.LinkPoses();
    const auto expected = model.LinkPoses(X_WR, q);
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_LT((bullet[i].translation() - expected[i].translation()).norm(), 1e-9)
          << name << " " << model.links[i].name;
      EXPECT_LT((bullet[i].linear() - expected[i].linear()).norm(), 1e-9)
          << name << " " << model.links[i].name;
    }
    EXPECT_LT((world.q() - q).norm(), 1e-12);
  }
}

TEST(World, AddedMassAndComShiftReachBullet) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  WorldOptions opt;
  opt.added_base_mass_kg = 1.2;
  opt.base_com_shift_m = Eigen::Vector3d(0.01, -0.005, 0.002);
  World world(model, opt, TerrainSpec{}, HeightField{});
  EXPECT_NEAR(world.SimulatedMass(), model.TotalMass() + 1.2, 1e-12);
  world.Reset(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
              Eigen::VectorXd::Zero(8), Eigen::VectorXd::Zero(8));
  EXPECT_LT((world.p_WBcm_W() - opt.base_com_shift_m).norm(), 1e-12);  // solo8 base COM at 0
}

TEST(World, RejectsBadOptions) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  WorldOptions opt;
  opt.physics_dt_s = 0;
  EXPECT_THROW(World(model, opt, TerrainSpec{}, HeightField{}), std::invalid_argument);
  opt = WorldOptions{};
  opt.variant = "nope";
  EXPECT_THROW(World(model, opt, TerrainSpec{}, HeightField{}), std::runtime_error);
}

}  // namespace
}  // namespace solobench::sim

namespace solobench::sim {
namespace {

// Σ|τ·Δq| at the physics rate is the work the drives put in. Known answer: a welded base in
// zero gravity, no damping, one knee pushed from rest by a constant torque. All that work
// becomes kinetic energy ½ vᵀ(M + A)v (the rotors' included), and while the knee turns one way
// the absolute work equals the signed work. Semi-implicit Euler moves each step at the step's
// new velocity, so the work runs ahead of the energy by ½·τ·dt·q̇ (1 % after 100 steps).
TEST(World, DriveWorkIsTheKineticEnergyItGives) {
  RobotModel model = LoadRobotModel(kRobots, "solo8");
  for (auto& j : model.joints) j.actuator.damping_Nm_s_per_rad = 0;
  WorldOptions opt;
  opt.fixed_base = true;
  opt.gravity_W = Eigen::Vector3d::Zero();
  World world(model, opt, TerrainSpec{}, HeightField{});
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0, 0, 1.0);  // well clear of the ground
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(model.num_dofs(), 0.3);
  world.Reset(X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q0,
              Eigen::VectorXd::Zero(model.num_dofs()));
  EXPECT_EQ(world.drive_work_j(), 0.0);
  const int knee = model.JointIndex("FL_KFE");
  ASSERT_GE(knee, 0);
  std::vector<JointCommand> cmd(model.num_dofs());
  cmd[knee].tau_ff_Nm = 0.05;
  world.SetCommand(cmd);
  double previous = 0;
  for (int k = 0; k < 100; ++k) {  // 0.1 s at 1 kHz
    world.Step();
    ASSERT_GE(world.drive_work_j(), previous);
    previous = world.drive_work_j();
  }
  const Eigen::VectorXd dq = world.dq();
  EXPECT_GT(dq[knee], 0.0);
  // kinetic energy in Bullet's coordinates: 6 base velocities (welded: zero), then the dofs
  const btMultiBody& mb = world.bullet_multibody();
  const Eigen::MatrixXd M = RigidMassMatrix(mb);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(M.rows());
  Eigen::VectorXd armature = Eigen::VectorXd::Zero(M.rows());
  for (int j = 0; j < model.num_dofs(); ++j) {
    v[6 + world.BulletDof(j)] = dq[j];
    armature[6 + world.BulletDof(j)] = model.joints[j].actuator.armature_kg_m2;
  }
  const double kinetic_j = 0.5 * v.dot((M + Eigen::MatrixXd(armature.asDiagonal())) * v);
  EXPECT_GT(kinetic_j, 1e-4);
  const double integrator_lead_j = 0.5 * 0.05 * opt.physics_dt_s * dq[knee];
  EXPECT_NEAR(world.drive_work_j(), kinetic_j + integrator_lead_j, 1e-3 * kinetic_j);
  // a reset starts the count again
  world.Reset(X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q0,
              Eigen::VectorXd::Zero(model.num_dofs()));
  EXPECT_EQ(world.drive_work_j(), 0.0);
}

}  // namespace
}  // namespace solobench::sim
