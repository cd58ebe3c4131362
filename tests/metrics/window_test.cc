#include "metrics/window.h"

#include <gtest/gtest.h>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;

TEST(SteadyWindow, StartsAtTheSteadyStartAndEndsWithTheEpisode) {
  const Trajectory traj = MakeTrajectory(15.0);
  const auto window = SteadyWindow(traj, 5.0);
  ASSERT_EQ(window.size(), 501u);  // 5.00, 5.02, …, 15.00
  EXPECT_NEAR(window.front().t_s, 5.0, 1e-9);
  EXPECT_EQ(&window.back(), &traj.samples.back());
  EXPECT_TRUE(IsUsable(window));
}

TEST(SteadyWindow, IncludesAStartThatRoundingPutsJustAfterTheStep) {
  Trajectory traj = MakeTrajectory(1.0);
  traj.samples[10].t_s = 0.2 - 1e-12;  // stored a hair early
  EXPECT_EQ(SteadyWindow(traj, 0.2).size(), 41u);
}

TEST(SteadyWindow, EmptyOrTooShortWhenTheEpisodeEndsFirst) {
  EXPECT_TRUE(SteadyWindow(MakeTrajectory(3.0), 5.0).empty());
  EXPECT_FALSE(IsUsable(SteadyWindow(MakeTrajectory(3.0), 5.0)));
  const auto one = SteadyWindow(MakeTrajectory(5.0), 5.0);
  EXPECT_EQ(one.size(), 1u);
  EXPECT_FALSE(IsUsable(one));
  EXPECT_TRUE(SteadyWindow(Trajectory{}, 0.0).empty());
}

}  // namespace
}  // namespace solobench::metrics
