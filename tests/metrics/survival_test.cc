#include "metrics/survival.h"

#include <gtest/gtest.h>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

TEST(Survival, OnlySurvivedCountsAsSurvival) {
  Trajectory traj = synthetic::MakeTrajectory(1.0);
  EXPECT_EQ(Survived(traj), 1.0);
  for (const char* status : {"fell", "diverged", "error", ""}) {
    traj.status = status;
    EXPECT_EQ(Survived(traj), 0.0) << status;
  }
}

TEST(Survival, EndTimeIsTheEpisodesEnd) {
  Trajectory traj = synthetic::MakeTrajectory(3.2);
  traj.status = "fell";
  EXPECT_NEAR(EndTime(traj), 3.2, 1e-12);
}

}  // namespace
}  // namespace solobench::metrics
