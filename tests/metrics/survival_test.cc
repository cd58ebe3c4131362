#include "metrics/survival.h"

#include <gtest/gtest.h>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

TEST(Survival, OnlySurvivedCountsAsSurvival) {
  Trajectory traj = synthetic::MakeTrajectory(1.0);
  EXPECT_EQ(Survived(traj), 1.0);
  for (auto status : {core::EpisodeStatus::kFell, core::EpisodeStatus::kDiverged,
                      core::EpisodeStatus::kError, core::EpisodeStatus::kRunning}) {
    traj.status = status;
    EXPECT_EQ(Survived(traj), 0.0) << core::ToString(status);
  }
}

TEST(Survival, EndTimeIsTheEpisodesEnd) {
  Trajectory traj = synthetic::MakeTrajectory(3.2);
  traj.status = core::EpisodeStatus::kFell;
  EXPECT_NEAR(EndTime(traj), 3.2, 1e-12);
}

}  // namespace
}  // namespace solobench::metrics
