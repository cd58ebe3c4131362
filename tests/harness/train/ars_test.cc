#include "harness/train/ars.h"

#include <gtest/gtest.h>

namespace solobench::train {
namespace {

TEST(Ars, ConvergesOnAToyQuadratic) {
  Eigen::VectorXd target(6);
  target << 1.0, -2.0, 0.5, 3.0, -1.5, 0.0;
  const auto f = [&](const Eigen::VectorXd& x) { return -(x - target).squaredNorm(); };
  ArsConfig c{8, 4, 0.05, 0.1};
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd x = ArsMaximize(f, x0, c, 400, 7);
  EXPECT_LT((x - target).norm(), 0.05 * target.norm()) << x.transpose();
  // Deterministic given the seed.
  EXPECT_EQ(x, ArsMaximize(f, x0, c, 400, 7));
}

TEST(Ars, StepFollowsTheBestDirectionsOnly) {
  std::vector<Eigen::VectorXd> dirs = {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  ArsConfig c{2, 1, 0.1, 0.1};
  double sd = 0;
  const Eigen::VectorXd t = ArsStep(Eigen::Vector2d::Zero(), dirs, {3.0, 0.5}, {1.0, 0.4}, c, &sd);
  EXPECT_DOUBLE_EQ(sd, 1.0);  // kept returns 3 and 1
  EXPECT_DOUBLE_EQ(t[0], 0.1 * 2.0);
  EXPECT_DOUBLE_EQ(t[1], 0.0);
}

TEST(Ars, DirectionsAreStandardNormalAndSeeded) {
  const auto d = SampleDirections(3, 5, 50, 40);
  double sum = 0, sq = 0;
  for (const auto& v : d) {
    sum += v.sum();
    sq += v.squaredNorm();
  }
  EXPECT_NEAR(sum / 2000, 0.0, 0.08);
  EXPECT_NEAR(sq / 2000, 1.0, 0.1);
  EXPECT_EQ(d[7], SampleDirections(3, 5, 50, 40)[7]);
  EXPECT_NE(d[7], SampleDirections(3, 6, 50, 40)[7]);
}

TEST(RunningStat, MergeEqualsPushingEverything) {
  RunningStat a(2), b(2), all(2);
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector2d x(i, 2.0 * i * i);
    (i < 4 ? a : b).Push(x);
    all.Push(x);
  }
  a.Merge(b);
  EXPECT_EQ(a.Mean(), all.Mean());
  EXPECT_NEAR(a.Mean()[0], 4.5, 1e-12);
  EXPECT_NEAR(a.Std(0.01)[0], std::sqrt(8.25), 1e-12);
  const RunningStat r = RunningStat::FromJson(a.ToJson());
  EXPECT_EQ(r.sum, a.sum);
  EXPECT_EQ(r.sum_sq, a.sum_sq);
  EXPECT_EQ(RunningStat(3).Std(0.01), Eigen::VectorXd::Ones(3));
}

}  // namespace
}  // namespace solobench::train
