#include "harness/train/evaluation.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace solobench::train {
namespace {

using solobench::testing::kRobots;

// The hand-set TG alone (no feedback) on solo8 for 6 s: every figure is there, the same on one
// and two threads (the steady window starts at 5 s), and the printout carries the competence
// figures.
TEST(Evaluate, FiguresPerCommandAndThreadIndependent) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  const policy::TgPolicyParams p = policy::DefaultTgParams(m, policy::Gait::kTrot);
  const EvaluationSummary one = Evaluate(m, p, 0.5, -0.2, 3, 9, 6.0, 1);
  const EvaluationSummary two = Evaluate(m, p, 0.5, -0.2, 3, 9, 6.0, 2);
  EXPECT_EQ(one.episodes, 3);
  EXPECT_EQ(one.gaits.size(), 3u);
  EXPECT_EQ(one.patterns.size(), 3u);
  EXPECT_EQ(one.survived, two.survived);
  EXPECT_EQ(one.gaits, two.gaits);
  ASSERT_GT(one.survived, 0);
  EXPECT_EQ(one.forward_speed_mean, two.forward_speed_mean);  // bit-identical
  EXPECT_EQ(one.yaw_rate_error, two.yaw_rate_error);
  EXPECT_TRUE(std::isfinite(one.forward_speed_error));
  // The mean of per-episode |errors| is at least the |error| of the mean (triangle inequality).
  EXPECT_GE(one.forward_speed_error, std::abs(one.forward_speed_mean - 0.5) - 1e-12);
  EXPECT_GE(one.yaw_rate_error, std::abs(one.yaw_rate_mean + 0.2) - 1e-12);
  EXPECT_TRUE(std::isnan(one.waist_rms));  // solo8 has no waist
  EXPECT_GE(one.gait_match, 0.0);
  EXPECT_LE(one.gait_match, 1.0);
  std::ostringstream out;
  PrintEvaluation(one, out);
  EXPECT_NE(out.str().find("command vx 0.50 m/s, yaw -0.20 rad/s: survival"), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("recognised"), std::string::npos);
  EXPECT_NE(out.str().find("; no waist; gait"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("nan"), std::string::npos) << out.str();
}

TEST(Evaluate, Solo9ReportsItsWaist) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  const EvaluationSummary s =
      Evaluate(m, policy::DefaultTgParams(m, policy::Gait::kTrot), 0.6, -0.4, 1, 3, 6.0, 1);
  ASSERT_EQ(s.survived, 1);
  EXPECT_TRUE(std::isfinite(s.waist_rms));
  std::ostringstream out;
  PrintEvaluation(s, out);
  EXPECT_NE(out.str().find("; waist RMS "), std::string::npos) << out.str();
}

}  // namespace
}  // namespace solobench::train
