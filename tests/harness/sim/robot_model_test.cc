#include "harness/sim/robot_model.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>

#include <fstream>
#include "tests/source_paths.h"
#include "tests/temp_dir.h"

namespace solobench::sim {
namespace {

using solobench::testing::kRobots;

TEST(RobotModel, DofCountsAndJointOrder) {
  const RobotModel solo8 = LoadRobotModel(kRobots, "solo8");
  const RobotModel solo9 = LoadRobotModel(kRobots, "solo9");
  const RobotModel solo12 = LoadRobotModel(kRobots, "solo12");
  EXPECT_EQ(solo8.num_dofs(), 8);
  EXPECT_EQ(solo9.num_dofs(), 9);
  EXPECT_EQ(solo12.num_dofs(), 12);
  const std::vector<std::string> order8 = {"FL_HFE", "FL_KFE", "FR_HFE", "FR_KFE",
                                           "HL_HFE", "HL_KFE", "HR_HFE", "HR_KFE"};
  for (size_t j = 0; j < order8.size(); ++j) EXPECT_EQ(solo8.joints[j].name, order8[j]);
  const std::vector<std::string> order9 = {"FL_HFE", "FL_KFE", "FR_HFE", "FR_KFE", "waist",
                                           "HL_HFE", "HL_KFE", "HR_HFE", "HR_KFE"};
  for (size_t j = 0; j < order9.size(); ++j) EXPECT_EQ(solo9.joints[j].name, order9[j]);
  const std::vector<std::string> legs = {"FL", "FR", "HL", "HR"};
  for (int l = 0; l < 4; ++l) {
    EXPECT_EQ(solo12.joints[3 * l].name, legs[l] + "_HAA");
    EXPECT_EQ(solo12.joints[3 * l + 1].name, legs[l] + "_HFE");
    EXPECT_EQ(solo12.joints[3 * l + 2].name, legs[l] + "_KFE");
  }
  // the waist joins the front base (root) to the rear base, about x
  const LinkModel& rear = solo9.links[solo9.joints[4].link];
  EXPECT_EQ(rear.name, "base_rear");
  EXPECT_EQ(solo9.links[rear.parent].name, "base_front");
  EXPECT_NEAR(rear.axis_L.x(), 1.0, 1e-12);
  EXPECT_TRUE(rear.continuous);
  EXPECT_EQ(solo9.links[0].name, "base_front");
}

TEST(RobotModel, TotalMassMatchesReference) {
  // REFERENCE §1: ERD totals solo8 2.17785 kg, solo12 2.5 kg; solo9 adds ≈0.4 kg (§2)
  const double m8 = LoadRobotModel(kRobots, "solo8").TotalMass();
  EXPECT_NEAR(m8, 2.17785, 0.01 * 2.17785);
  EXPECT_NEAR(LoadRobotModel(kRobots, "solo12").TotalMass(), 2.5, 0.01 * 2.5);
  EXPECT_NEAR(LoadRobotModel(kRobots, "solo9").TotalMass() - m8, 0.4, 0.05);
}

TEST(RobotModel, InertiaKeepsProductsOfInertia) {
  // the upper leg's URDF tensor has Iyz ≠ 0: its principal frame must be rotated about x, and
  // the rotated tensor must give back the URDF's Iyz
  const RobotModel m = LoadRobotModel(kRobots, "solo8");
  const LinkModel& upper = m.links[m.LinkIndex("FL_UPPER_LEG")];
  const Eigen::Matrix3d R = upper.X_LB.linear();
  const Eigen::Matrix3d I_L = R * upper.inertia_B.asDiagonal() * R.transpose();
  EXPECT_NEAR(I_L(1, 2), 4.671e-5, 1e-9);
  EXPECT_NEAR(I_L(0, 0), 4.1107e-4, 1e-9);
  EXPECT_NEAR(I_L(2, 2), 3.024e-5, 1e-9);
  EXPECT_GT(std::abs(R(1, 2)), 1e-3);  // not axis-aligned
}

// Feet of the default pose by hand: each leg's HFE origin, the lateral offsets (KFE 0.03745,
// foot 0.008) and the two 0.16 m segments at angles q1 and q1 + q2 about y:
//   x = x_hip − 0.16 sin q1 − 0.16 sin(q1 + q2),  z = −0.16 cos q1 − 0.16 cos(q1 + q2).
struct FootCase {
  const char* robot;
  double x_front, x_hind, y;  // hip x, lateral y of the foot centre
  double q1_front, q2_front, q1_hind, q2_hind;
};

void PrintTo(const FootCase& c, std::ostream* os) { *os << c.robot; }

class DefaultPoseFk : public ::testing::TestWithParam<FootCase> {};

TEST_P(DefaultPoseFk, FeetWithinOneMillimetre) {
  const FootCase c = GetParam();
  const RobotModel m = LoadRobotModel(kRobots, c.robot);
  Eigen::VectorXd q(m.num_dofs());
  for (int j = 0; j < m.num_dofs(); ++j) q[j] = m.joints[j].default_rad;
  const auto X_WL = m.LinkPoses(Eigen::Isometry3d::Identity(), q);
  const char* legs[] = {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"};
  for (int l = 0; l < 4; ++l) {
    const bool front = l < 2;
    const double q1 = front ? c.q1_front : c.q1_hind, q2 = front ? c.q2_front : c.q2_hind;
    const double x =
        (front ? c.x_front : c.x_hind) - 0.16 * std::sin(q1) - 0.16 * std::sin(q1 + q2);
    const double y = (l % 2 == 0 ? 1 : -1) * c.y;
    const double z = -0.16 * std::cos(q1) - 0.16 * std::cos(q1 + q2);
    const Eigen::Vector3d p = X_WL[m.LinkIndex(legs[l])].translation();
    EXPECT_NEAR(p.x(), x, 1e-3) << c.robot << " " << legs[l];
    EXPECT_NEAR(p.y(), y, 1e-3) << c.robot << " " << legs[l];
    EXPECT_NEAR(p.z(), z, 1e-3) << c.robot << " " << legs[l];
  }
  // standing height = foot depth + foot radius
  const double z_foot = -0.16 * std::cos(c.q1_front) - 0.16 * std::cos(c.q1_front + c.q2_front);
  EXPECT_NEAR(m.spec.default_base_height_m, -z_foot + 0.017, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Robots, DefaultPoseFk,
                         ::testing::Values(FootCase{"solo8", 0.19, -0.19, 0.1046 + 0.03745 + 0.008,
                                                    0.8, -1.6, 0.8, -1.6},
                                           FootCase{"solo9", 0.2085, -0.2085,
                                                    0.1046 + 0.03745 + 0.008, 0.8, -1.6, 0.8, -1.6},
                                           FootCase{"solo12", 0.1946, -0.1946,
                                                    0.0875 + 0.014 + 0.03745 + 0.008, 0.8, -1.6,
                                                    -0.8, 1.6}),
                         [](const auto& info) { return std::string(info.param.robot); });

// --- bad URDFs: each gives a clear error naming the file and the element ---

class BadUrdf : public ::testing::Test {
 protected:
  std::string Error(const std::string& urdf_text) {
    const auto dir = solobench::testing::ProcessTempDir("solobench_bad_urdf_");
    path_ = dir / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   ".urdf");
    std::ofstream(path_) << urdf_text;
    robots::RobotSpec spec;
    spec.name = "bad";
    spec.dir = dir;
    spec.urdf = path_;
    try {
      BuildRobotModel(spec);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::filesystem::path path_;
};

const char* kInertial =
    "<inertial><mass value='1'/><inertia ixx='1e-3' ixy='0' ixz='0' iyy='1e-3' iyz='0' "
    "izz='1e-3'/></inertial>";

std::string Robot(const std::string& body) { return "<robot name='r'>" + body + "</robot>"; }

TEST_F(BadUrdf, Unreadable) {
  robots::RobotSpec spec;
  spec.urdf = "/nonexistent/robot.urdf";
  try {
    BuildRobotModel(spec);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: cannot read URDF file (no such file)");
  }
}

TEST_F(BadUrdf, NotXml) {
  const std::string e = Error("<robot name='r'><link name='a'>");
  EXPECT_EQ(e.rfind(path_.string() + ": invalid URDF", 0), 0u) << e;
}

TEST_F(BadUrdf, MissingInertial) {
  const std::string e = Error(Robot("<link name='base'/>"));
  EXPECT_EQ(e, path_.string() + ": link 'base' has no <inertial>");
}

TEST_F(BadUrdf, ZeroMass) {
  const std::string e =
      Error(Robot("<link name='base'><inertial><mass value='0'/><inertia "
                  "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>"
                  "</inertial></link>"));
  EXPECT_EQ(e,
            path_.string() + ": link 'base': <mass value> must be a finite number > 0 kg, got 0");
}

TEST_F(BadUrdf, NegativeMass) {
  const std::string e =
      Error(Robot("<link name='base'><inertial><mass value='-2'/><inertia "
                  "ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>"
                  "</inertial></link>"));
  EXPECT_EQ(e,
            path_.string() + ": link 'base': <mass value> must be a finite number > 0 kg, got -2");
}

std::string OneLink(const std::string& mass, const std::string& ixx, const std::string& iyy,
                    const std::string& izz) {
  return Robot("<link name='base'><inertial><mass value='" + mass + "'/><inertia ixx='" + ixx +
               "' ixy='0' ixz='0' iyy='" + iyy + "' iyz='0' izz='" + izz + "'/></inertial></link>");
}

TEST_F(BadUrdf, NumbersThatAreNotFiniteAreNamedWithTheirLine) {
  // urdfdom itself would read these as 0 or infinity
  for (const char* bad : {"nan", "inf", "1e999", "-INF", "1.0x"}) {
    const std::string e = Error(OneLink(bad, "1", "1", "1"));
    EXPECT_EQ(e, path_.string() + ":1: value=\"" + bad + "\": expected finite numbers, got " + bad);
  }
  const std::string e = Error(Robot(
      std::string("<link name='base'>") + kInertial + "</link>\n<link name='leg'>" + kInertial +
      "</link>\n<joint name='hip' type='revolute'><parent "
      "link='base'/><child link='leg'/><origin xyz='0 nan 0'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"));
  EXPECT_EQ(e, path_.string() + ":3: xyz=\"0 nan 0\": expected finite numbers, got nan");
}

TEST_F(BadUrdf, InertiaBreakingTheTriangleInequality) {
  // no mass distribution has Izz > Ixx + Iyy
  std::string e = Error(OneLink("1", "0.001", "0.001", "0.01"));
  EXPECT_EQ(e, path_.string() +
                   ": link 'base': inertia breaks the triangle inequality (each principal moment "
                   "at most the sum of the other two; principal moments 0.001, 0.001, 0.01 kg "
                   "m^2)");
  // a thin rod (one moment zero, the other two equal) is a real body
  e = Error(OneLink("1", "0", "0.01", "0.01"));
  EXPECT_EQ(e.find("triangle"), std::string::npos) << e;
}

TEST_F(BadUrdf, NegativeDefiniteInertia) {
  const std::string e = Error(OneLink("1", "-0.001", "0.001", "0.001"));
  EXPECT_EQ(e, path_.string() +
                   ": link 'base': inertia tensor is not positive semi-definite (principal "
                   "moments -0.001, 0.001, 0.001 kg m^2)");
}

TEST_F(BadUrdf, JointLimitsLowerAboveUpper) {
  const std::string e = Error(
      Robot(std::string("<link name='base'>") + kInertial + "</link><link name='leg'>" + kInertial +
            "</link><joint name='hip' type='revolute'><parent link='base'/>"
            "<child link='leg'/><axis xyz='0 1 0'/><limit lower='1' upper='-1' "
            "effort='1' velocity='1'/></joint>"));
  EXPECT_EQ(e, path_.string() +
                   ": joint 'hip': <limit> must have finite lower <= upper, got lower 1, upper -1 "
                   "rad");
}

TEST_F(BadUrdf, UnsupportedJointType) {
  const std::string e = Error(Robot(
      std::string("<link name='base'>") + kInertial + "</link><link name='slider'>" + kInertial +
      "</link><joint name='rail' type='prismatic'><parent link='base'/>"
      "<child link='slider'/><axis xyz='1 0 0'/><limit lower='0' upper='1' "
      "effort='1' velocity='1'/></joint>"));
  EXPECT_EQ(e, path_.string() +
                   ": joint 'rail': unsupported joint type (allowed: revolute, continuous, fixed)");
}

TEST_F(BadUrdf, DisconnectedTree) {
  const std::string e = Error(Robot(std::string("<link name='base'>") + kInertial +
                                    "</link><link name='island'>" + kInertial + "</link>"));
  EXPECT_EQ(e.rfind(path_.string() + ": invalid URDF", 0), 0u) << e;
  EXPECT_NE(e.find("root"), std::string::npos) << e;  // urdfdom: "Two root links found"
}

TEST_F(BadUrdf, JointOrderNamesMissingJoint) {
  const auto dir = solobench::testing::ProcessTempDir("solobench_bad_urdf_");
  path_ = dir / "solobench_missing_joint.urdf";
  std::ofstream(path_) << Robot(std::string("<link name='base'>") + kInertial + "</link>");
  robots::RobotSpec spec;
  spec.dir = dir;
  spec.urdf = path_;
  spec.joint_order = {"knee"};
  try {
    BuildRobotModel(spec);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path_.string() + ": joint 'knee' of " +
                                         (dir / "robot.json").string() +
                                         " joint_order is not in the URDF");
  }
}

}  // namespace
}  // namespace solobench::sim
