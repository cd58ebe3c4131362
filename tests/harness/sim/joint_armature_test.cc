// The cross-engine test: MuJoCo (an independent engine, reading each robot's URDF itself) is
// the reference for the project's simulated dynamics, armature off and on, fixed and floating
// base. Every number on the project's side is measured by stepping the Bullet world, so the
// test sees what an episode sees: the mass matrix from the velocity change of unit impulses,
// gravity torques and accelerations from single steps. Then the armature's constraint side:
// the velocity change of a joint-limit impact and of ground contacts must be an impulse
// through M + diag(A).
#include "harness/sim/joint_armature.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <regex>
#include <sstream>

#include <unistd.h>

#include "harness/sim/robot_model.h"
#include "harness/sim/world.h"
#include "tests/source_paths.h"

namespace solobench::sim {
namespace armature_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using solobench::testing::kRobots;

constexpr double kStep = 1e-3;  // s
constexpr double kRelTol = 1e-9;

struct Case {
  const char* robot;
  const char* variant;
  bool floating;
  bool armature;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.robot << " " << c.variant << (c.floating ? " floating" : " fixed-base")
      << (c.armature ? " armature" : " no armature");
}

// The robot as simulated, its drives' damping and friction off (MuJoCo gets the same), the
// armature as robot.json gives it or zero.
RobotModel TestModel(const Case& c) {
  RobotModel model = LoadRobotModel(kRobots, c.robot);
  for (JointModel& j : model.joints) {
    j.actuator.damping_Nm_s_per_rad = 0;
    j.actuator.friction_Nm = 0;
    if (!c.armature) j.actuator.armature_kg_m2 = 0;
  }
  return model;
}

struct Mujoco {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Mujoco() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  int Dof(const std::string& joint) const {
    const int id = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    return id < 0 ? -1 : m->jnt_dofadr[id];
  }
  int Qpos(const std::string& joint) const {
    return m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint.c_str())];
  }
};

// MuJoCo's model read from the robot's URDF text; the variant's welded joints become fixed
// joints, a floating base a floating joint from a massless world link. The armature, damping
// and friction are set as in `model`; contacts and limits are off.
std::unique_ptr<Mujoco> LoadMujoco(const RobotModel& model, const Case& c) {
  std::ifstream in(model.spec.urdf);
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  for (const auto& [name, ov] : model.spec.Variant(c.variant).joints) {
    if (ov.mode != robots::JointMode::kLocked) continue;
    EXPECT_EQ(ov.locked_angle_rad, 0) << "the test welds joints at zero only";
    urdf = std::regex_replace(urdf, std::regex("<joint name=\"" + name + "\" type=\"[a-z]+\""),
                              "<joint name=\"" + name + "\" type=\"fixed\"");
  }
  if (c.floating) {
    const size_t at = urdf.find('>', urdf.find("<robot")) + 1;
    urdf.insert(at,
                "<link name=\"mj_world\"/><joint name=\"mj_root\" type=\"floating\">"
                "<parent link=\"mj_world\"/><child link=\"" +
                    model.links[0].name + "\"/></joint>");
  }
  // one file per process: ctest runs the cases in parallel
  const std::string path = ::testing::TempDir() + "/" + c.robot + "_" + c.variant + "_" +
                           std::to_string(getpid()) + ".urdf";
  std::ofstream(path) << urdf;
  auto mj = std::make_unique<Mujoco>();
  char error[1000] = "";
  mj->m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  std::filesystem::remove(path);
  if (mj->m == nullptr) {
    ADD_FAILURE() << "MuJoCo cannot load " << path << ": " << error;
    return nullptr;
  }
  mj->d = mj_makeData(mj->m);
  mj->m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;
  for (int k = 0; k < mj->m->nv; ++k) {
    mj->m->dof_damping[k] = 0;
    mj->m->dof_frictionloss[k] = 0;
    mj->m->dof_armature[k] = 0;
  }
  for (const JointModel& j : model.joints) {
    const int dof = mj->Dof(j.name);
    if (dof >= 0) mj->m->dof_armature[dof] = j.actuator.armature_kg_m2;
  }
  return mj;
}

// A state in MuJoCo's coordinates: root link pose, root origin velocity (world), angular
// velocity (root frame), joint angles and rates in joint_order.
struct State {
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WRo_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_R = Eigen::Vector3d::Zero();
  VectorXd q, dq;
};

State RandomState(const RobotModel& model, const Case& c, std::mt19937_64& rng, bool moving) {
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  s.X_WR.translation() = Eigen::Vector3d(0, 0, 5);  // far above the ground
  if (c.floating) {
    s.X_WR.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().matrix();
    s.X_WR.translation() += Eigen::Vector3d(u(rng), u(rng), u(rng));
    if (moving) {
      s.v_WRo_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
      s.w_R = 2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
  }
  s.q.resize(model.num_dofs());
  s.dq = VectorXd::Zero(model.num_dofs());
  for (int j = 0; j < model.num_dofs(); ++j) {
    const LinkModel& l = model.links[model.joints[j].link];
    const double lo = std::isfinite(l.lower_rad) ? l.lower_rad + 0.3 : -1.0;
    const double hi = std::isfinite(l.upper_rad) ? l.upper_rad - 0.3 : 1.0;
    s.q[j] = lo + (hi - lo) * (u(rng) + 1) / 2;
    if (moving) s.dq[j] = 3 * u(rng);
  }
  return s;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// The project's side: a World and the map between its Bullet coordinates u (base ω_W, base
// COM velocity v_W, then link dofs) and MuJoCo's.
class Project {
 public:
  Project(const RobotModel& model, const Case& c, const Mujoco& mj) : model_(model), c_(c) {
    WorldOptions opt;
    opt.physics_dt_s = kStep;
    opt.variant = c.variant;
    opt.fixed_base = !c.floating;
    world_ = std::make_unique<World>(model_, opt, TerrainSpec{}, HeightField{});
    nu_ = world_->bullet_multibody().getNumDofs() + 6;
    for (int j = 0; j < model.num_dofs(); ++j)
      if (world_->IsDof(j))
        joint_pairs_.push_back({6 + world_->BulletDof(j), mj.Dof(model.joints[j].name)});
  }
  World& world() { return *world_; }
  int nu() const { return nu_; }

  // Sets the state; returns P with u = P·qvel_mj (at this state).
  MatrixXd Reset(const State& s, const Mujoco& mj) {
    World& w = *world_;
    w.Reset(s.X_WR, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), s.q, s.dq);
    MatrixXd P = MatrixXd::Zero(nu_, mj.m->nv);
    if (c_.floating) {
      const Eigen::Matrix3d R = s.X_WR.linear();
      const Eigen::Vector3d r = w.p_WBcm_W() - s.X_WR.translation();
      P.block<3, 3>(0, 3) = R;
      P.block<3, 3>(3, 0).setIdentity();
      P.block<3, 3>(3, 3) = -Skew(r) * R;
      const Eigen::Vector3d w_W = R * s.w_R;
      w.Reset(s.X_WR, s.v_WRo_W + w_W.cross(r), w_W, s.q, s.dq);
    }
    for (auto [bt, m] : joint_pairs_) P(bt, m) = 1;
    return P;
  }

  // (u⁺ − u)/h of one physics step of h under generalised force f in u's coordinates.
  VectorXd Accelerate(const State& s, const Mujoco& mj, const VectorXd& f, double h = kStep) {
    Reset(s, mj);
    btMultiBody& mb = world_->bullet_multibody();
    const VectorXd u0 = Velocity();
    mb.clearForcesAndTorques();
    mb.addBaseTorque(btVector3(f[0], f[1], f[2]));
    mb.addBaseForce(btVector3(f[3], f[4], f[5]));
    for (int k = 6; k < nu_; ++k) mb.addJointTorque(k - 6, f[k]);
    world_->bullet_world().stepSimulation(h, 0, h);
    return (Velocity() - u0) / h;
  }

  VectorXd Velocity() {
    return Eigen::Map<const VectorXd>(world_->bullet_multibody().getVelocityVector(), nu_);
  }

  // The coordinates that move: all of u for a floating base, the link dofs for a fixed one.
  std::vector<int> Active() const {
    std::vector<int> a;
    for (int k = c_.floating ? 0 : 6; k < nu_; ++k) a.push_back(k);
    return a;
  }

  // The simulated mass matrix in u, from the velocity change of unit generalised impulses at
  // rest (inactive rows and columns identity).
  MatrixXd MassMatrix(const State& at_rest, const Mujoco& mj) {
    const VectorXd a0 = Accelerate(at_rest, mj, VectorXd::Zero(nu_));
    MatrixXd B = MatrixXd::Identity(nu_, nu_);
    for (int k : Active()) {
      VectorXd f = VectorXd::Zero(nu_);
      f[k] = 1;
      B.col(k) = Accelerate(at_rest, mj, f) - a0;
    }
    return B.inverse();
  }

 private:
  const RobotModel& model_;
  Case c_;
  std::unique_ptr<World> world_;
  int nu_ = 0;
  std::vector<std::pair<int, int>> joint_pairs_;  // (u index, MuJoCo dof) per moving joint
};

double RelativeError(const MatrixXd& got, const MatrixXd& want) {
  return (got - want).norm() / want.norm();
}

void SetMujocoState(const Mujoco& mj, const RobotModel& model, const State& s, bool floating) {
  mj_resetData(mj.m, mj.d);
  if (floating) {
    const Eigen::Quaterniond q(s.X_WR.linear());
    const Eigen::Vector3d p = s.X_WR.translation();
    const double qpos[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
    std::copy(qpos, qpos + 7, mj.d->qpos);
    for (int i = 0; i < 3; ++i) {
      mj.d->qvel[i] = s.v_WRo_W[i];
      mj.d->qvel[3 + i] = s.w_R[i];
    }
  }
  for (int j = 0; j < model.num_dofs(); ++j) {
    const int dof = mj.Dof(model.joints[j].name);
    if (dof < 0) continue;  // welded
    mj.d->qpos[mj.Qpos(model.joints[j].name)] = s.q[j];
    mj.d->qvel[dof] = s.dq[j];
  }
}

class CrossEngine : public ::testing::TestWithParam<Case> {};

// Mass matrix, gravity torques, q̈ under random torques at random velocities and the feet's
// positions agree with MuJoCo's to 1e-9 relative over random states.
TEST_P(CrossEngine, DynamicsMatchMujoco) {
  const Case c = GetParam();
  const RobotModel model = TestModel(c);
  const auto mj = LoadMujoco(model, c);
  ASSERT_NE(mj, nullptr);
  Project project(model, c, *mj);
  ASSERT_EQ(project.Active().size(), static_cast<size_t>(mj->m->nv));
  std::mt19937_64 rng(7);
  double worst_M = 0, worst_g = 0, worst_a = 0, worst_foot = 0;
  for (int trial = 0; trial < 5; ++trial) {
    // at rest: the mass matrix and gravity
    const State rest = RandomState(model, c, rng, false);
    const MatrixXd P = project.Reset(rest, *mj);
    MatrixXd Pa(mj->m->nv, mj->m->nv);  // P's active rows: u_active = Pa·qvel
    const std::vector<int> active = project.Active();
    for (size_t i = 0; i < active.size(); ++i) Pa.row(i) = P.row(active[i]);
    const MatrixXd M_u = project.MassMatrix(rest, *mj);
    MatrixXd M_a(active.size(), active.size());
    for (size_t i = 0; i < active.size(); ++i)
      for (size_t k = 0; k < active.size(); ++k) M_a(i, k) = M_u(active[i], active[k]);
    const VectorXd a0 = project.Accelerate(rest, *mj, VectorXd::Zero(project.nu()));
    VectorXd a0_a(active.size());
    for (size_t i = 0; i < active.size(); ++i) a0_a[i] = a0[active[i]];

    SetMujocoState(*mj, model, rest, c.floating);
    mj_forward(mj->m, mj->d);
    MatrixXd M_mj(mj->m->nv, mj->m->nv);
    mj_fullM(mj->m, M_mj.data(), mj->d->qM);  // symmetric: row or column order alike
    const VectorXd g_mj = Eigen::Map<VectorXd>(mj->d->qfrc_bias, mj->m->nv);
    // the project's in MuJoCo's coordinates: M = Pᵀ M_u P, generalised forces f = Pᵀ f_u
    const MatrixXd M_ours = Pa.transpose() * M_a * Pa;
    const VectorXd g_ours = -(Pa.transpose() * (M_a * a0_a));
    worst_M = std::max(worst_M, RelativeError(M_ours, M_mj));
    worst_g = std::max(worst_g, RelativeError(g_ours, g_mj));

    // the feet, at this pose
    project.Reset(rest, *mj);
    const auto X_WL = project.world().LinkPoses();
    for (int f : model.foot_links) {
      const Primitive& sphere = model.links[f].collisions.at(0);
      const Eigen::Vector3d ours = X_WL[f] * sphere.X_LS.translation();
      double nearest = 1e9;
      for (int g = 0; g < mj->m->ngeom; ++g) {
        if (mj->m->geom_type[g] != mjGEOM_SPHERE) continue;
        Eigen::Vector3d p(mj->d->geom_xpos + 3 * g);
        if (!c.floating) p += rest.X_WR.translation();  // MuJoCo's fixed base sits at the origin
        nearest = std::min(nearest, (p - ours).norm());
      }
      worst_foot = std::max(worst_foot, nearest);
    }

    // moving, under random joint torques: q̈
    const State s = RandomState(model, c, rng, true);
    std::uniform_real_distribution<double> u(-1, 1);
    VectorXd tau_u = VectorXd::Zero(project.nu());
    for (int k = 6; k < project.nu(); ++k) tau_u[k] = 2 * u(rng);
    const MatrixXd Ps = project.Reset(s, *mj);
    const Eigen::Vector3d r_com = project.world().p_WBcm_W() - s.X_WR.translation();
    const VectorXd a_ours = project.Accelerate(s, *mj, tau_u);

    SetMujocoState(*mj, model, s, c.floating);
    const VectorXd tau_mj = Ps.transpose() * tau_u;
    std::copy(tau_mj.data(), tau_mj.data() + mj->m->nv, mj->d->qfrc_applied);
    mj_forward(mj->m, mj->d);
    const VectorXd qacc = Eigen::Map<VectorXd>(mj->d->qacc, mj->m->nv);
    VectorXd a_want = Ps * qacc;
    if (c.floating) {  // the COM's acceleration has the centripetal term P's derivative gives
      const Eigen::Vector3d w_W = s.X_WR.linear() * s.w_R;
      a_want.segment<3>(3) += w_W.cross(w_W.cross(r_com));
    }
    // each block against its own size: base angular, base linear, joints
    const int nu = project.nu();
    for (auto [from, n] : {std::pair{0, 3}, std::pair{3, 3}, std::pair{6, nu - 6}}) {
      if (from < 6 && !c.floating) continue;
      worst_a = std::max(worst_a, RelativeError(a_ours.segment(from, n), a_want.segment(from, n)));
    }
  }
  EXPECT_LT(worst_M, kRelTol) << "mass matrix";
  EXPECT_LT(worst_g, kRelTol) << "gravity torques";
  EXPECT_LT(worst_a, kRelTol) << "accelerations";
  EXPECT_LT(worst_foot, 1e-12) << "foot positions, m";
  std::cout << "  relative error: M " << worst_M << ", gravity " << worst_g << ", q̈ " << worst_a
            << "; feet " << worst_foot << " m\n";
}

std::vector<Case> AllCases() {
  std::vector<Case> out;
  const std::pair<const char*, const char*> robots[] = {{"solo8", "default"},
                                                        {"solo9", "default"},
                                                        {"solo9", "fixed"},
                                                        {"solo9", "free"},
                                                        {"solo12", "default"}};
  for (auto [robot, variant] : robots)
    for (bool floating : {false, true})
      for (bool armature : {false, true}) out.push_back({robot, variant, floating, armature});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Robots, CrossEngine, ::testing::ValuesIn(AllCases()),
                         [](const auto& info) {
                           const Case& c = info.param;
                           return std::string(c.robot) + "_" + c.variant +
                                  (c.floating ? "_floating" : "_fixed_base") +
                                  (c.armature ? "_armature" : "_rigid");
                         });

// The constraint side. One step from `s` in a world with the constraint and in one without
// (same model otherwise) differ by the constraint impulse's velocity change Δu. Through
// M + diag(A), (M + A)·Δu must be a combination of the constraint rows' Jacobians; Bullet's own
// response (M⁻¹) would leave A·Δu outside it. Returns that residual's size relative to
// (M + A)·Δu's, for the rows J (one per row, in u's coordinates).
double OutsideRows(Project& with, Project& without, const Mujoco& mj, const State& s,
                   const MatrixXd& J) {
  const VectorXd zero = VectorXd::Zero(with.nu());
  const VectorXd du = kStep * (with.Accelerate(s, mj, zero) - without.Accelerate(s, mj, zero));
  const MatrixXd M = without.MassMatrix(s, mj);  // M + diag(A), as simulated
  const VectorXd f = M * du;
  EXPECT_GT(f.norm(), 1e-6) << "the constraint did not act";
  const MatrixXd Jt = J.transpose();
  const VectorXd lambda = Jt.colPivHouseholderQr().solve(f);
  return (f - Jt * lambda).norm() / f.norm();
}

class ArmatureConstraints : public ::testing::TestWithParam<const char*> {};

// A leg driven past its lower limit: the limit's impulse acts on that dof alone.
TEST_P(ArmatureConstraints, JointLimitImpulseIsJointSpace) {
  const Case c{GetParam(), "default", true, true};
  const RobotModel limited = TestModel(c);
  RobotModel unlimited = limited;
  LinkModel& leg = unlimited.links[unlimited.joints[0].link];
  leg.lower_rad = -INFINITY;
  leg.upper_rad = INFINITY;
  const auto mj = LoadMujoco(limited, c);
  ASSERT_NE(mj, nullptr);
  Project with(limited, c, *mj), without(unlimited, c, *mj);
  std::mt19937_64 rng(11);
  State s = RandomState(limited, c, rng, false);
  s.q[0] = limited.links[limited.joints[0].link].lower_rad - 0.002;
  s.dq[0] = -1;
  MatrixXd J = MatrixXd::Zero(1, with.nu());
  J(0, 6 + with.world().BulletDof(0)) = 1;
  EXPECT_LT(OutsideRows(with, without, *mj, s, J), kRelTol);
}

// The robot lands on flat ground: every contact and friction impulse is a force at a contact
// point, so (M + A)·Δu lies in the span of the contact points' Jacobians.
TEST_P(ArmatureConstraints, ContactImpulseIsThroughArmedMass) {
  const Case c{GetParam(), "default", true, true};
  const RobotModel model = TestModel(c);
  const auto mj = LoadMujoco(model, c);
  ASSERT_NE(mj, nullptr);
  Project with(model, c, *mj), without(model, c, *mj);
  btMultiBodyDynamicsWorld& bare = without.world().bullet_world();
  for (int i = bare.getNumCollisionObjects() - 1; i >= 0; --i) {
    btCollisionObject* o = bare.getCollisionObjectArray()[i];
    if (btMultiBodyLinkCollider::upcast(o) == nullptr) bare.removeCollisionObject(o);
  }
  State s;
  s.q.resize(model.num_dofs());
  for (int j = 0; j < model.num_dofs(); ++j) s.q[j] = model.joints[j].default_rad;
  s.dq = VectorXd::Zero(model.num_dofs());
  s.X_WR.translation() = Eigen::Vector3d(0, 0, model.spec.default_base_height_m - 0.001);
  s.X_WR.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.v_WRo_W = Eigen::Vector3d(0.3, 0.1, -0.5);
  s.w_R = Eigen::Vector3d(0.2, -0.3, 0.1);
  // the contact points of a first step, from Bullet's manifolds, and their Jacobians
  with.Accelerate(s, *mj, VectorXd::Zero(with.nu()));
  std::vector<std::pair<int, Eigen::Vector3d>> points;
  btDispatcher* dispatcher = with.world().bullet_world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* man = dispatcher->getManifoldByIndexInternal(m);
    const auto* a = btMultiBodyLinkCollider::upcast(man->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(man->getBody1());
    const btMultiBodyLinkCollider* robot = a ? a : b;
    for (int k = 0; k < man->getNumContacts(); ++k) {
      const btManifoldPoint& cp = man->getContactPoint(k);
      const btVector3 p = a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
      points.push_back({robot->m_link, Eigen::Vector3d(p.x(), p.y(), p.z())});
    }
  }
  ASSERT_GE(points.size(), 2u) << "the feet should touch the ground";
  // J by columns: the points' velocities for each unit u (world states far from the ground)
  MatrixXd J(3 * points.size(), with.nu());
  btMultiBody& mb = without.world().bullet_multibody();
  for (int k = 0; k < with.nu(); ++k) {
    without.Reset(s, *mj);
    VectorXd u = VectorXd::Zero(with.nu());
    u[k] = 1;
    mb.setBaseOmega(btVector3(u[0], u[1], u[2]));
    mb.setBaseVel(btVector3(u[3], u[4], u[5]));
    for (int d = 0; d < mb.getNumDofs(); ++d) mb.setJointVel(d, u[6 + d]);
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_m, omega, vel;
    mb.forwardKinematics(scratch_q, scratch_m);
    omega.resize(mb.getNumLinks() + 1);
    vel.resize(mb.getNumLinks() + 1);
    mb.compTreeLinkVelocities(&omega[0], &vel[0]);  // each body's, in its COM frame
    for (size_t i = 0; i < points.size(); ++i) {
      const int l = points[i].first;
      const btTransform X =
          l < 0 ? mb.getBaseWorldTransform() : mb.getLink(l).m_cachedWorldTransform;
      const btVector3 w_W = X.getBasis() * omega[l + 1], v_W = X.getBasis() * vel[l + 1];
      const btVector3 r(points[i].second.x() - X.getOrigin().x(),
                        points[i].second.y() - X.getOrigin().y(),
                        points[i].second.z() - X.getOrigin().z());
      const btVector3 v = v_W + w_W.cross(r);
      J.block<3, 1>(3 * i, k) = Eigen::Vector3d(v.x(), v.y(), v.z());
    }
  }
  EXPECT_LT(OutsideRows(with, without, *mj, s, J), kRelTol);
}

INSTANTIATE_TEST_SUITE_P(Robots, ArmatureConstraints,
                         ::testing::Values("solo8", "solo9", "solo12"));

}  // namespace armature_test
}  // namespace solobench::sim
