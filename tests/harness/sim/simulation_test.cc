#include "harness/sim/simulation.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <cstring>

namespace solobench::sim {
namespace {

using solobench::testing::kRobots;

// Every bit of the state that a policy or metric could see, per control step.
std::vector<double> Trajectory(const RobotModel& model, uint64_t seed, int steps) {
  SimulationSpec spec;
  spec.terrain.kind = TerrainKind::kUneven;
  spec.randomization = RandomizationSpec::PaperTableI();
  PushSpec push;
  push.kind = PushKind::kSetVelocity;
  push.start_s = 0.2;
  push.interval_s = Distribution::Constant(0.2);
  push.x = push.y = Distribution::Uniform(-0.3, 0.3);
  spec.pushes = {push};
  Simulation sim(model, spec, seed);
  std::vector<double> out;
  auto record = [&](const RobotState& s) {
    out.insert(out.end(), s.p_WR.data(), s.p_WR.data() + 3);
    out.insert(out.end(), s.q_WR.coeffs().data(), s.q_WR.coeffs().data() + 4);
    out.insert(out.end(), s.v_WB_W.data(), s.v_WB_W.data() + 3);
    out.insert(out.end(), s.w_WB_W.data(), s.w_WB_W.data() + 3);
    out.insert(out.end(), s.q.data(), s.q.data() + s.q.size());
    out.insert(out.end(), s.dq.data(), s.dq.data() + s.dq.size());
    out.insert(out.end(), s.tau.data(), s.tau.data() + s.tau.size());
    for (const auto& f : s.foot_force_W) out.insert(out.end(), f.data(), f.data() + 3);
  };
  record(sim.state());
  for (int k = 0; k < steps; ++k) {
    if (sim.ControlStep(sim.HoldDefaultPose()).done()) break;
    record(sim.state());
  }
  return out;
}

bool BitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Simulation, SameSeedGivesBitIdenticalTrajectories) {
  for (const char* name : {"solo8", "solo9"}) {
    const RobotModel model = LoadRobotModel(kRobots, name);
    const auto a = Trajectory(model, 42, 100);
    const auto b = Trajectory(model, 42, 100);
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(BitIdentical(a, b)) << name;
    EXPECT_FALSE(BitIdentical(a, Trajectory(model, 43, 100))) << name;
  }
}

TEST(Simulation, RandomizationIsDrawnPerSeedWithinTableI) {
  const RobotModel model = LoadRobotModel(kRobots, "solo9");
  SimulationSpec spec;
  spec.randomization = RandomizationSpec::PaperTableI();
  Simulation a(model, spec, 1), b(model, spec, 2);
  EXPECT_NE(a.params().friction, b.params().friction);
  for (const Simulation* s : {&a, &b}) {
    const EpisodeParams& p = s->params();
    EXPECT_GE(p.friction, 0.2);
    EXPECT_LE(p.friction, 2.5);
    EXPECT_GE(p.added_base_mass_kg, -0.7);
    EXPECT_LE(p.added_base_mass_kg, 1.5);
    EXPECT_LE(p.com_shift_m.cwiseAbs().maxCoeff(), 0.015);
    EXPECT_GE(p.joint_angle_scale.minCoeff(), 0.9);
    EXPECT_LE(p.joint_angle_scale.maxCoeff(), 1.1);
    EXPECT_NEAR(s->world().SimulatedMass(), model.TotalMass() + p.added_base_mass_kg, 1e-12);
    // spawned at tile centre + U(±1 m), with legged_gym's initial base velocity
    EXPECT_LE(std::abs(s->state().p_WR.x() - s->terrain_info().spawn_x_m), 1.0);
    EXPECT_LT((s->state().v_WB_W - p.base_lin_vel_m_s).norm(), 1e-12);
  }
}

TEST(Simulation, SpawnsWithFeetJustAboveUnevenGround) {
  const RobotModel model = LoadRobotModel(kRobots, "solo12");
  SimulationSpec spec;
  spec.terrain.kind = TerrainKind::kUneven;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Simulation sim(model, spec, seed);
    double min_gap = 1e9;
    for (size_t f = 0; f < sim.state().p_WF.size(); ++f) {
      const Eigen::Vector3d p = sim.state().p_WF[f];
      min_gap = std::min(min_gap, p.z() - 0.017 - sim.world().terrain().HeightAt(p.x(), p.y()));
    }
    EXPECT_GE(min_gap, 0.0) << "seed " << seed;
    EXPECT_LT(min_gap, 0.08) << "seed " << seed;  // ±3.5 cm ground, lifted over the highest
  }
}

TEST(Simulation, RejectsBadDecimation) {
  const RobotModel model = LoadRobotModel(kRobots, "solo8");
  SimulationSpec spec;
  spec.decimation = 0;
  EXPECT_THROW(Simulation(model, spec, 1), std::invalid_argument);
}

}  // namespace
}  // namespace solobench::sim
