#include "harness/sim/disturbance.h"

#include <gtest/gtest.h>

#include "harness/sim/simulation.h"
#include "tests/source_paths.h"

namespace solobench::sim {
namespace {

using core::Rng;

using solobench::testing::kRobots;

class Pushes : public ::testing::Test {
 protected:
  Pushes() : model_(LoadRobotModel(kRobots, "solo9")), sim_(model_, SimulationSpec{}, 5) {
    for (int k = 0; k < 25; ++k) sim_.ControlStep(sim_.HoldDefaultPose());  // settle 0.5 s
  }
  RobotModel model_;
  Simulation sim_;
};

TEST_F(Pushes, SetVelocityOverwritesBaseXYWithTheDraw) {
  PushSpec spec;
  spec.kind = PushKind::kSetVelocity;
  spec.x = Distribution::Uniform(-1, 1);
  spec.y = Distribution::Uniform(-1, 1);
  Pusher pusher(spec, Rng(9));
  World& w = sim_.world();
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d v0 = w.v_WB_W(), w0 = w.w_WB_W();
    pusher.BeforeControlStep(w, sim_.control_dt_s());
    ASSERT_EQ(pusher.events().size(), static_cast<size_t>(i + 1));
    const PushEvent& e = pusher.events().back();
    EXPECT_EQ(w.v_WB_W().x(), e.x);
    EXPECT_EQ(w.v_WB_W().y(), e.y);
    EXPECT_EQ(w.v_WB_W().z(), v0.z());         // z kept
    EXPECT_EQ((w.w_WB_W() - w0).norm(), 0.0);  // angular velocity kept
    EXPECT_LE(std::abs(e.x), 1.0);
    for (int k = 0; k < 20; ++k) w.Step();
  }
}

TEST_F(Pushes, AddVelocityAddsTheDraw) {
  PushSpec spec;
  spec.kind = PushKind::kAddVelocity;
  spec.x = Distribution::Constant(0.4);
  spec.y = Distribution::Constant(-0.3);
  Pusher pusher(spec, Rng(1));
  World& w = sim_.world();
  const Eigen::Vector3d v0 = w.v_WB_W();
  pusher.BeforeControlStep(w, sim_.control_dt_s());
  EXPECT_NEAR(w.v_WB_W().x(), v0.x() + 0.4, 1e-15);
  EXPECT_NEAR(w.v_WB_W().y(), v0.y() - 0.3, 1e-15);
}

TEST_F(Pushes, ForceActsForItsDurationOnly) {
  PushSpec spec;
  spec.kind = PushKind::kForce;
  spec.y = Distribution::Constant(20);  // N
  spec.duration_s = 0.01;
  spec.interval_s = Distribution::Constant(10);
  Pusher pusher(spec, Rng(1));
  World& w = sim_.world();
  const double m = w.SimulatedMass();
  // momentum gained in y over the push ≈ F·T (the feet's friction takes a little back)
  const double p0 = m * w.v_WB_W().y();
  pusher.BeforeControlStep(w, sim_.control_dt_s());
  for (int k = 0; k < 10; ++k) {
    pusher.BeforePhysicsStep(w);
    w.Step();
  }
  const double base_only = w.v_WB_W().y() * m - p0;
  EXPECT_GT(base_only, 0.02);  // of the 0.2 N·s impulse, legs included: clearly moving
  // later steps of the same control step get no force, and the next push is 10 s away
  const double vy = w.v_WB_W().y();
  pusher.BeforeControlStep(w, sim_.control_dt_s());
  EXPECT_EQ(pusher.events().size(), 1u);
  for (int k = 0; k < 50; ++k) {
    pusher.BeforePhysicsStep(w);
    w.Step();
  }
  EXPECT_LT(w.v_WB_W().y(), vy);  // decelerating: nothing pushes any more
}

TEST(PushKinds, ParseListsAllowedNames) {
  EXPECT_EQ(ParsePushKind("force"), PushKind::kForce);
  try {
    ParsePushKind("shove");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "unknown push kind \"shove\" (allowed: set_velocity, add_velocity, force)");
  }
}

}  // namespace
}  // namespace solobench::sim
