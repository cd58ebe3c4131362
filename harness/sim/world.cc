#include "harness/sim/world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "harness/sim/bullet_convert.h"
#include "harness/sim/joint_armature.h"
#include "harness/sim/merged_bodies.h"
#include "harness/sim/terrain_collision.h"

namespace solobench::sim {

// Collision groups: the robot touches the ground only (no self collision, as legged_gym's
// default), the ground touches everything.
constexpr int kGroundGroup = 1;
constexpr int kRobotGroup = 2;

// One Bullet body (see merged_bodies.h) and its collision objects.
struct World::Body : MergedBody {
  explicit Body(const MergedBody& merged) : MergedBody(merged) {}
  btMultiBodyLinkCollider* collider = nullptr;
  btCompoundShape* shape = nullptr;
  std::vector<int> child_shape_link;  // compound child index -> model link
};

struct World::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  JointArmature armature;  // the drives' rotor inertia, in joint space
  ArmatureConstraintSolver solver{armature};
  ArmatureDynamicsWorld world{&dispatcher, &broadphase, &solver, &config, armature};
  std::unique_ptr<TerrainCollision> ground;
  std::unique_ptr<btMultiBody> mb;
  std::vector<Body> bodies;                // bodies[0] is the base
  std::vector<int> link_body;              // model link -> body
  std::vector<Eigen::Isometry3d> X_BodyL;  // model link frame in its body's frame L
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::map<const btCollisionObject*, int> collider_body;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  Eigen::Vector3d pending_force_W = Eigen::Vector3d::Zero();

  ~Impl() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (ground)
      for (auto* o : ground->objects()) world.removeCollisionObject(o);
    if (mb) world.removeMultiBody(mb.get());
  }

  // The construction steps, in the order World::World takes them. First the merged bodies,
  // their collision fields still empty.
  void TakeBodies(BodyPartition partition);
  // The multibody (base = body 0, links = the other bodies in order), added to the world.
  void BuildMultiBody(const std::vector<LinkModel>& links, const WorldOptions& options);
  // One compound collider per body that has collision shapes.
  void AddColliders(const std::vector<LinkModel>& links);
  // Joint limits and friction as constraints; returns each joint's dof (-1 when locked).
  std::vector<int> AddJointConstraints(const RobotModel& model, const std::vector<bool>& locked,
                                       double physics_dt_s);
  // `terrain` must outlive the world: Bullet keeps pointers into it.
  void AddGround(const HeightField& terrain, const TerrainSpec& spec, const WorldOptions& options);
};

namespace {

btCollisionShape* MakeShape(const Primitive& p) {
  switch (p.kind) {
    case Primitive::Kind::kBox:
      return new btBoxShape(btVector3(p.size.x() / 2, p.size.y() / 2, p.size.z() / 2));
    case Primitive::Kind::kSphere:
      return new btSphereShape(p.size.x());
    case Primitive::Kind::kCylinder:
      return new btCylinderShapeZ(btVector3(p.size.x(), p.size.x(), p.size.y() / 2));
  }
  return nullptr;
}

// Which joints the variant welds, at which angle, and which it leaves undriven.
struct JointModes {
  std::vector<bool> locked;          // per model link
  std::vector<double> locked_angle;  // per model link, rad
  std::vector<bool> passive;         // per joint of joint_order
};

JointModes ReadJointModes(const RobotModel& model, const robots::VariantSpec& variant) {
  const size_t nl = model.links.size();
  JointModes out{std::vector<bool>(nl, false), std::vector<double>(nl, 0.0),
                 std::vector<bool>(model.joints.size(), false)};
  for (const auto& [name, ov] : variant.joints) {
    const int j = model.JointIndex(name);
    if (j < 0)
      throw std::runtime_error("variant '" + variant.name + "' names unknown joint " + name);
    if (ov.mode == robots::JointMode::kLocked) {
      out.locked[model.joints[j].link] = true;
      out.locked_angle[model.joints[j].link] = ov.locked_angle_rad;
    }
    out.passive[j] = ov.mode == robots::JointMode::kPassive;
  }
  return out;
}

}  // namespace

void World::Impl::TakeBodies(BodyPartition partition) {
  for (const MergedBody& b : partition.bodies) bodies.emplace_back(b);
  link_body = std::move(partition.link_body);
  X_BodyL = std::move(partition.X_BodyL);
}

void World::Impl::BuildMultiBody(const std::vector<LinkModel>& links, const WorldOptions& options) {
  const int nb = static_cast<int>(bodies.size());
  mb = std::make_unique<btMultiBody>(nb - 1, bodies[0].mass_kg, ToBt(bodies[0].inertia_B),
                                     options.fixed_base, false);
  for (int b = 1; b < nb; ++b) {
    const Body& body = bodies[b];
    const Body& parent = bodies[body.parent_body];
    const LinkModel& l = links[body.first_link];
    const Eigen::Isometry3d X_BpJ = parent.X_LB.inverse() * X_BodyL[l.parent] * l.X_PL_zero;
    const Eigen::Isometry3d X_BcJ = body.X_LB.inverse();
    const Eigen::Quaterniond q_BcBp(X_BcJ.linear() * X_BpJ.linear().transpose());
    mb->setupRevolute(b - 1, body.mass_kg, ToBt(body.inertia_B), body.parent_body - 1, ToBt(q_BcBp),
                      ToBt(Eigen::Vector3d(X_BcJ.linear() * l.axis_L)), ToBt(X_BpJ.translation()),
                      ToBt(Eigen::Vector3d(-X_BcJ.translation())), true);
  }
  mb->setLinearDamping(0);  // Bullet's default 0.04 would be an unmodelled drag
  mb->setAngularDamping(0);
  mb->setHasSelfCollision(false);
  mb->setCanSleep(false);
  mb->setUseGyroTerm(true);
  mb->setMaxCoordinateVelocity(1000);  // divergence is detected by termination, not clamped
  mb->finalizeMultiDof();
  world.addMultiBody(mb.get());
  world.setGravity(ToBt(options.gravity_W));
  world.getSolverInfo().m_numIterations = options.solver_iterations;
}

void World::Impl::AddColliders(const std::vector<LinkModel>& links) {
  // children posed in the body's COM frame
  const int nl = static_cast<int>(links.size());
  const int nb = static_cast<int>(bodies.size());
  for (int b = 0; b < nb; ++b) {
    Body& body = bodies[b];
    auto compound = std::make_unique<btCompoundShape>(false);
    for (int i = 0; i < nl; ++i) {
      if (link_body[i] != b) continue;
      for (const Primitive& p : links[i].collisions) {
        shapes.emplace_back(MakeShape(p));
        compound->addChildShape(ToBt(body.X_LB.inverse() * X_BodyL[i] * p.X_LS),
                                shapes.back().get());
        body.child_shape_link.push_back(i);
      }
    }
    if (compound->getNumChildShapes() == 0) continue;
    body.shape = compound.get();
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), b - 1);
    col->setCollisionShape(compound.get());
    col->setFriction(1.0);  // Bullet multiplies coefficients: the ground carries the episode's
    col->setRestitution(1.0);
    shapes.push_back(std::move(compound));
    if (b == 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(b - 1).m_collider = col.get();
    world.addCollisionObject(col.get(), kRobotGroup, kGroundGroup);
    collider_body[col.get()] = b;
    body.collider = col.get();
    colliders.push_back(std::move(col));
  }
}

std::vector<int> World::Impl::AddJointConstraints(const RobotModel& model,
                                                  const std::vector<bool>& locked,
                                                  double physics_dt_s) {
  // limits as solver constraints, Coulomb friction as an implicit velocity motor
  std::vector<int> joint_dof(model.joints.size(), -1);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const JointModel& jm = model.joints[j];
    if (locked[jm.link]) continue;
    const int dof = link_body[jm.link] - 1;
    joint_dof[j] = dof;
    const LinkModel& l = model.links[jm.link];
    if (std::isfinite(l.lower_rad) && std::isfinite(l.upper_rad)) {
      constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
          mb.get(), dof, l.lower_rad, l.upper_rad));
    }
    if (jm.actuator.friction_Nm > 0) {
      constraints.push_back(std::make_unique<btMultiBodyJointMotor>(
          mb.get(), dof, 0.0, jm.actuator.friction_Nm * physics_dt_s));
    }
  }
  for (auto& c : constraints) world.addMultiBodyConstraint(c.get());
  return joint_dof;
}

void World::Impl::AddGround(const HeightField& terrain, const TerrainSpec& spec,
                            const WorldOptions& options) {
  ground = std::make_unique<TerrainCollision>(terrain, spec);
  ground->SetContact(options.friction, options.restitution);
  for (auto* o : ground->objects()) world.addCollisionObject(o, kGroundGroup, -1);
}

World::World(const RobotModel& model, const WorldOptions& options, const TerrainSpec& terrain_spec,
             const HeightField& terrain)
    : model_(model), options_(options), terrain_(terrain), impl_(std::make_unique<Impl>()) {
  if (!(options.physics_dt_s > 0 && options.physics_dt_s <= 0.01))
    throw std::invalid_argument("physics_dt_s must be in (0, 0.01], got " +
                                std::to_string(options.physics_dt_s));
  const JointModes modes = ReadJointModes(model, model.spec.Variant(options.variant));
  BodyPartition partition = PartitionLinks(model.links, modes.locked, modes.locked_angle);
  SetMassProperties(model, options.added_base_mass_kg, options.base_com_shift_m, partition);
  Impl& im = *impl_;
  im.TakeBodies(std::move(partition));
  im.BuildMultiBody(model.links, options);
  im.AddColliders(model.links);
  joint_dof_ = im.AddJointConstraints(model, modes.locked, options.physics_dt_s);
  std::vector<double> armature(im.mb->getNumDofs(), 0.0);  // a welded joint has none
  for (size_t j = 0; j < joint_dof_.size(); ++j)
    if (joint_dof_[j] >= 0) armature[joint_dof_[j]] = model.joints[j].actuator.armature_kg_m2;
  im.armature.Add(im.mb.get(), armature);
  passive_ = modes.passive;
  locked_rad_.assign(model.joints.size(), 0.0);
  for (size_t j = 0; j < model.joints.size(); ++j)
    locked_rad_[j] = modes.locked_angle[model.joints[j].link];
  im.AddGround(terrain_, terrain_spec, options);  // the member copy: it lives as long as im
  commands_.assign(model.joints.size(), JointCommand{});
  tau_ = Eigen::VectorXd::Zero(model.num_dofs());
  q_before_.assign(model.num_dofs(), 0.0);
}

World::~World() = default;

void World::Reset(const Eigen::Isometry3d& X_WR, const Eigen::Vector3d& v_WB_W,
                  const Eigen::Vector3d& w_WB_W, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& dq) {
  if (q.size() != model_.num_dofs() || dq.size() != model_.num_dofs())
    throw std::invalid_argument("World::Reset: expected " + std::to_string(model_.num_dofs()) +
                                " joint values, got q " + std::to_string(q.size()) + ", dq " +
                                std::to_string(dq.size()));
  Impl& im = *impl_;
  im.mb->setBaseWorldTransform(ToBt(X_WR * im.bodies[0].X_LB));
  im.mb->setBaseVel(ToBt(v_WB_W));
  im.mb->setBaseOmega(ToBt(w_WB_W));
  for (size_t j = 0; j < joint_dof_.size(); ++j) {
    if (joint_dof_[j] < 0) continue;
    im.mb->setJointPos(joint_dof_[j], q[j]);
    im.mb->setJointVel(joint_dof_[j], dq[j]);
  }
  im.mb->clearForcesAndTorques();
  im.mb->updateCollisionObjectWorldTransforms(im.scratch_q, im.scratch_m);
  im.pending_force_W.setZero();
  tau_.setZero();
  drive_work_j_ = 0;
}

void World::SetCommand(const std::vector<JointCommand>& commands) {
  if (commands.size() != commands_.size())
    throw std::invalid_argument("World::SetCommand: expected " + std::to_string(commands_.size()) +
                                " joint commands, got " + std::to_string(commands.size()));
  commands_ = commands;
}

void World::ApplyBaseForce(const Eigen::Vector3d& f_W) { impl_->pending_force_W += f_W; }

void World::SetBaseLinearVelocity(const Eigen::Vector3d& v_WB_W) {
  impl_->mb->setBaseVel(ToBt(v_WB_W));
}

void World::Step() {
  Impl& im = *impl_;
  btMultiBody& mb = *im.mb;
  mb.clearForcesAndTorques();
  for (size_t j = 0; j < joint_dof_.size(); ++j) {
    const int dof = joint_dof_[j];
    if (dof < 0) {
      tau_[j] = 0;
      continue;
    }
    const auto& act = model_.joints[j].actuator;
    const double q = mb.getJointPos(dof), dq = mb.getJointVel(dof);
    q_before_[j] = q;
    tau_[j] = passive_[j] ? 0.0 : DriveTorque(act, commands_[j], q, dq);
    mb.addJointTorque(dof, tau_[j] + DampingTorque(act, dq));
  }
  if (!im.pending_force_W.isZero()) {
    mb.addBaseForce(ToBt(im.pending_force_W));
    im.pending_force_W.setZero();
  }
  im.world.stepSimulation(options_.physics_dt_s, 0, options_.physics_dt_s);
  for (size_t j = 0; j < joint_dof_.size(); ++j) {
    if (joint_dof_[j] >= 0)
      drive_work_j_ += std::abs(tau_[j] * (mb.getJointPos(joint_dof_[j]) - q_before_[j]));
  }
  ++steps_;
  time_s_ = steps_ * options_.physics_dt_s;
}

Eigen::Isometry3d World::X_WR() const {
  return ToEigen(impl_->mb->getBaseWorldTransform()) * impl_->bodies[0].X_LB.inverse();
}

Eigen::Quaterniond World::q_WR_integrated() const {
  // m_baseQuat rotates world points into the base body frame: its inverse is q_WB, then the
  // fixed body-to-root rotation (principal axes to link frame) gives q_WR.
  const Eigen::Quaterniond q_WB = ToEigen(impl_->mb->getWorldToBaseRot().inverse());
  const Eigen::Quaterniond q_BR(impl_->bodies[0].X_LB.inverse().linear());
  return q_WB * q_BR;
}

Eigen::Vector3d World::p_WBcm_W() const { return ToEigen(impl_->mb->getBasePos()); }
Eigen::Vector3d World::v_WB_W() const { return ToEigen(impl_->mb->getBaseVel()); }
Eigen::Vector3d World::w_WB_W() const { return ToEigen(impl_->mb->getBaseOmega()); }

Eigen::VectorXd World::q() const {
  Eigen::VectorXd q(model_.num_dofs());
  for (size_t j = 0; j < joint_dof_.size(); ++j) {
    if (joint_dof_[j] >= 0) {
      q[j] = impl_->mb->getJointPos(joint_dof_[j]);
    } else {
      q[j] = locked_rad_[j];
    }
  }
  return q;
}

Eigen::VectorXd World::dq() const {
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(model_.num_dofs());
  for (size_t j = 0; j < joint_dof_.size(); ++j)
    if (joint_dof_[j] >= 0) dq[j] = impl_->mb->getJointVel(joint_dof_[j]);
  return dq;
}

std::vector<Eigen::Isometry3d> World::LinkPoses() const {
  Impl& im = *impl_;
  im.mb->forwardKinematics(im.scratch_q, im.scratch_m);
  std::vector<Eigen::Isometry3d> X_WL(model_.links.size());
  for (size_t i = 0; i < X_WL.size(); ++i) {
    const int b = im.link_body[i];
    const btTransform X_WB =
        b == 0 ? im.mb->getBaseWorldTransform() : im.mb->getLink(b - 1).m_cachedWorldTransform;
    X_WL[i] = ToEigen(X_WB) * im.bodies[b].X_LB.inverse() * im.X_BodyL[i];
  }
  return X_WL;
}

std::vector<Eigen::Vector3d> World::LinkPointVelocities(
    const std::vector<std::pair<int, Eigen::Vector3d>>& points_W) const {
  Impl& im = *impl_;
  const int n = im.mb->getNumLinks() + 1;
  btAlignedObjectArray<btVector3> omega, vel;
  omega.resize(n);
  vel.resize(n);
  im.mb->compTreeLinkVelocities(&omega[0], &vel[0]);  // in each body's COM frame
  im.mb->forwardKinematics(im.scratch_q, im.scratch_m);
  std::vector<Eigen::Vector3d> out;
  out.reserve(points_W.size());
  for (const auto& [link, p_W] : points_W) {
    const int b = im.link_body[link];
    const btTransform X_WB =
        b == 0 ? im.mb->getBaseWorldTransform() : im.mb->getLink(b - 1).m_cachedWorldTransform;
    const Eigen::Matrix3d R_WB = ToEigen(X_WB).linear();
    const Eigen::Vector3d w_W = R_WB * ToEigen(omega[b]);
    const Eigen::Vector3d v_W = R_WB * ToEigen(vel[b]);
    out.push_back(v_W + w_W.cross(p_W - ToEigen(X_WB.getOrigin())));
  }
  return out;
}

std::vector<LinkContact> World::Contacts() const {
  Impl& im = *impl_;
  std::vector<LinkContact> out(model_.links.size());
  const int nm = im.dispatcher.getNumManifolds();
  for (int m = 0; m < nm; ++m) {
    const btPersistentManifold* man = im.dispatcher.getManifoldByIndexInternal(m);
    const auto it0 = im.collider_body.find(man->getBody0());
    const auto it1 = im.collider_body.find(man->getBody1());
    if ((it0 == im.collider_body.end()) == (it1 == im.collider_body.end())) continue;
    const bool robot_is_0 = it0 != im.collider_body.end();
    const Body& body = im.bodies[robot_is_0 ? it0->second : it1->second];
    for (int c = 0; c < man->getNumContacts(); ++c) {
      const btManifoldPoint& cp = man->getContactPoint(c);
      if (cp.getDistance() > 1e-3) continue;  // a cached point that has separated
      const int child = robot_is_0 ? cp.m_index0 : cp.m_index1;
      const int link = child >= 0 && child < static_cast<int>(body.child_shape_link.size())
                           ? body.child_shape_link[child]
                           : body.first_link;
      // normalWorldOnB points from B to A; impulses act on A along it
      const double sign = robot_is_0 ? 1.0 : -1.0;
      const btVector3 impulse = cp.m_normalWorldOnB * cp.m_appliedImpulse +
                                cp.m_lateralFrictionDir1 * cp.m_appliedImpulseLateral1 +
                                cp.m_lateralFrictionDir2 * cp.m_appliedImpulseLateral2;
      out[link].in_contact = true;
      out[link].force_W += sign * ToEigen(impulse) / options_.physics_dt_s;
    }
  }
  return out;
}

btMultiBody& World::bullet_multibody() { return *impl_->mb; }
btMultiBodyDynamicsWorld& World::bullet_world() { return impl_->world; }

double World::SimulatedMass() const {
  double m = 0;
  for (const auto& b : impl_->bodies) m += b.mass_kg;
  return m;
}

}  // namespace solobench::sim
