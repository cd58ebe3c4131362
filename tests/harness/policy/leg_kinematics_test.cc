#include "harness/policy/leg_kinematics.h"
#include "tests/robot_pose.h"
#include "tests/source_paths.h"

#include <gtest/gtest.h>

#include <string>

namespace solobench::policy {
namespace {

using solobench::testing::kRobots;

LegChain ChainFor(const sim::RobotModel& m, const std::string& leg) {
  std::vector<int> joints;
  for (const char* j : {"_HAA", "_HFE", "_KFE"})
    if (m.JointIndex(leg + j) >= 0) joints.push_back(m.JointIndex(leg + j));
  return LegChain(m, m.LinkIndex(leg + "_FOOT"), joints);
}

using solobench::testing::DefaultPose;

// Forward kinematics against the whole robot's, at an arbitrary pose (waist included).
TEST(LegChain, FootInRootEqualsLinkPosesExactly) {
  for (const char* robot : {"solo8", "solo9", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    Eigen::VectorXd q = DefaultPose(m);
    for (int i = 0; i < m.num_dofs(); ++i) q[i] += 0.2 * std::sin(2.0 + i);
    const auto X = m.LinkPoses(Eigen::Isometry3d::Identity(), q);
    for (const char* leg : {"FL", "FR", "HL", "HR"}) {
      const LegChain c = ChainFor(m, leg);
      const Eigen::Vector3d want = X[m.LinkIndex(std::string(leg) + "_FOOT")].translation();
      EXPECT_EQ(c.FootInRoot(q), want) << robot << " " << leg;
    }
  }
}

// The hip frame moves with the waist (solo9's rear legs).
TEST(LegChain, HipFrameCarriesTheLegsFirstJoint) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo9");
  const LegChain hl = ChainFor(m, "HL");
  Eigen::VectorXd q = DefaultPose(m);
  const Eigen::Vector3d before = hl.FootInHip(q);
  q[m.JointIndex("waist")] = 0.3;
  EXPECT_EQ(hl.FootInHip(q), before);  // the waist is above the hip frame
  EXPECT_GT((hl.FootInRoot(q) - hl.FootInRoot(DefaultPose(m))).norm(), 0.01);
  // H's origin is the rear half's (the waist's), which a foot's root position adds up from.
  EXPECT_NEAR((hl.HipInRoot() + before - hl.FootInRoot(DefaultPose(m))).norm(), 0, 1e-12);
  EXPECT_NEAR(hl.HipInRoot().norm(), 0, 1e-12);
}

// IK reaches targets around the default foot position, in the leg's plane for 2-joint legs and
// anywhere nearby for solo12's 3-joint legs, and keeps the knee on its default side.
TEST(LegChain, SolveReachesTargetsNearTheDefaultPose) {
  for (const char* robot : {"solo8", "solo9", "solo12"}) {
    const sim::RobotModel m = sim::LoadRobotModel(kRobots, robot);
    const bool has_haa = m.JointIndex("FL_HAA") >= 0;
    for (const char* leg : {"FL", "FR", "HL", "HR"}) {
      const LegChain c = ChainFor(m, leg);
      const Eigen::VectorXd q0 = DefaultPose(m);
      const Eigen::Vector3d p0 = c.FootInHip(q0);
      const int kfe = m.JointIndex(std::string(leg) + "_KFE");
      for (const Eigen::Vector3d& d : {Eigen::Vector3d(0.08, 0, 0), Eigen::Vector3d(-0.08, 0, 0.05),
                                       Eigen::Vector3d(0.03, 0.04, -0.03)}) {
        Eigen::Vector3d want = d;
        if (!has_haa) want.y() = 0;
        Eigen::VectorXd q = q0;
        const double left = c.Solve(p0 + want, &q);
        EXPECT_LT(left, 1e-9) << robot << " " << leg << " " << d.transpose();
        EXPECT_LT((c.FootInHip(q) - p0 - want).norm(), 1e-9) << robot << " " << leg;
        EXPECT_GT(q[kfe] * q0[kfe], 0) << robot << " " << leg << ": the knee flipped";
      }
      if (!has_haa) {  // sideways is out of a 2-joint leg's reach: the rest is still met
        Eigen::VectorXd q = q0;
        EXPECT_NEAR(c.Solve(p0 + Eigen::Vector3d(0.05, 0.02, 0), &q), 0.02, 1e-9) << robot;
        EXPECT_NEAR((c.FootInHip(q) - p0).x(), 0.05, 1e-9) << robot;
      }
    }
  }
}

TEST(LegChain, RejectsAJointOffTheChain) {
  const sim::RobotModel m = sim::LoadRobotModel(kRobots, "solo8");
  EXPECT_THROW(LegChain(m, m.LinkIndex("FL_FOOT"), {m.JointIndex("HR_KFE")}),
               std::invalid_argument);
}

}  // namespace
}  // namespace solobench::policy
