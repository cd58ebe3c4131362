#include "harness/sim/joint_armature.h"

#include "harness/sim/bullet_convert.h"

#include <stdexcept>
#include <string>

namespace solobench::sim {

void JointArmature::Add(btMultiBody* body, const std::vector<double>& armature_per_dof) {
  const int n = body->getNumDofs();
  if (static_cast<int>(armature_per_dof.size()) != n)
    throw std::invalid_argument("JointArmature: expected " + std::to_string(n) +
                                " armature values, got " + std::to_string(armature_per_dof.size()));
  Eigen::VectorXd armature = Eigen::VectorXd::Zero(6 + n);
  for (int k = 0; k < n; ++k) {
    if (!(armature_per_dof[k] >= 0))
      throw std::invalid_argument("JointArmature: armature must be >= 0 kg·m²");
    armature[6 + k] = armature_per_dof[k];
  }
  if (!(armature.array() > 0).any()) return;
  Body& b = bodies_.emplace_back();  // in place: the LLT member is not copied
  b.mb = body;
  b.armature = std::move(armature);
  b.T = Eigen::MatrixXd::Identity(6 + n, 6 + n);
  b.v_before = Eigen::VectorXd::Zero(6 + n);
}

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d RotationOf(const btTransform& X) { return ToEigen(X).linear(); }

Eigen::Matrix3d CrossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// A body's spatial inertia for motion vectors (ω, v_O), O the world origin, all in world
// axes: mass m, rotational inertia I_c about the COM c.
Matrix6d SpatialInertia(double m, const Eigen::Matrix3d& I_c, const Eigen::Vector3d& c) {
  const Eigen::Matrix3d C = CrossMatrix(c);
  Matrix6d X;
  X << I_c + m * C * C.transpose(), m * C, m * C.transpose(), m * Eigen::Matrix3d::Identity();
  return X;
}

}  // namespace

Eigen::MatrixXd RigidMassMatrix(const btMultiBody& mb) {
  const int nl = mb.getNumLinks(), nv = 6 + mb.getNumDofs();
  // each body's composite (its subtree's) inertia; body 0 is the base, l + 1 link l
  std::vector<Matrix6d> Ic(nl + 1);
  const btTransform& X_base = mb.getBaseWorldTransform();
  const Eigen::Matrix3d R0 = RotationOf(X_base);
  Ic[0] = SpatialInertia(mb.getBaseMass(),
                         R0 * ToEigen(mb.getBaseInertia()).asDiagonal() * R0.transpose(),
                         ToEigen(X_base.getOrigin()));
  std::vector<Vector6d> S(nl);  // each link's joint axis as a world motion vector
  for (int l = 0; l < nl; ++l) {
    const btMultibodyLink& link = mb.getLink(l);
    const Eigen::Matrix3d R = RotationOf(link.m_cachedWorldTransform);
    const Eigen::Vector3d c = ToEigen(link.m_cachedWorldTransform.getOrigin());
    Ic[l + 1] = SpatialInertia(link.m_mass,
                               R * ToEigen(link.m_inertiaLocal).asDiagonal() * R.transpose(), c);
    // Bullet's axis: angular part, and the COM's velocity per unit rate (axis × pivot→COM)
    const Eigen::Vector3d a = R * ToEigen(link.getAxisTop(0));
    S[l] << a, R * ToEigen(link.getAxisBottom(0)) + c.cross(a);
  }
  for (int l = nl - 1; l >= 0; --l) Ic[mb.getParent(l) + 1] += Ic[l + 1];  // parents first
  // the base's six: rotation about its COM, then translation
  Eigen::Matrix<double, 6, 6> S_base;
  S_base << Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero(),
      CrossMatrix(ToEigen(X_base.getOrigin())), Eigen::Matrix3d::Identity();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nv, nv);
  M.topLeftCorner<6, 6>() = S_base.transpose() * Ic[0] * S_base;
  for (int l = 0; l < nl; ++l) {
    const int i = 6 + mb.getLink(l).m_dofOffset;
    const Vector6d F = Ic[l + 1] * S[l];  // the subtree's momentum per unit rate of dof i
    M(i, i) = S[l].dot(F);
    for (int p = mb.getParent(l); p >= 0; p = mb.getParent(p)) {
      const int k = 6 + mb.getLink(p).m_dofOffset;
      M(i, k) = M(k, i) = S[p].dot(F);
    }
    M.block<6, 1>(0, i) = S_base.transpose() * F;
    M.block<1, 6>(i, 0) = M.block<6, 1>(0, i).transpose();
  }
  if (mb.hasFixedBase()) {  // the base does not move: its coordinates decouple
    M.topRows<6>().setZero();
    M.leftCols<6>().setZero();
    M.topLeftCorner<6, 6>().setIdentity();
  }
  return M;
}

void JointArmature::Factor() {
  for (Body& b : bodies_) {
    // T = (M + A)⁻¹·M, the same as (I + M⁻¹A)⁻¹; M from the link frames of this step
    const Eigen::MatrixXd M = RigidMassMatrix(*b.mb);
    b.llt.compute(M + Eigen::MatrixXd(b.armature.asDiagonal()));
    b.T = b.llt.solve(M);
  }
}

void JointArmature::SaveVelocities() {
  for (Body& b : bodies_) {
    const int nv = static_cast<int>(b.armature.size());
    b.v_before = Eigen::Map<const Eigen::VectorXd>(b.mb->getVelocityVector(), nv);
  }
}

void JointArmature::CorrectUnconstrainedUpdate() {
  for (Body& b : bodies_) {
    const int nv = static_cast<int>(b.armature.size());
    const Eigen::VectorXd dv0 =
        Eigen::Map<const Eigen::VectorXd>(b.mb->getVelocityVector(), nv) - b.v_before;
    const Eigen::VectorXd correction = b.T * dv0 - dv0;
    b.mb->applyDeltaVeeMultiDof(correction.data(), 1);
  }
}

const Eigen::MatrixXd* JointArmature::Find(const btMultiBody* body) const {
  if (body == nullptr) return nullptr;
  for (const Body& b : bodies_)
    if (b.mb == body) return &b.T;
  return nullptr;
}

btScalar ArmatureConstraintSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int numBodies, btPersistentManifold** manifoldPtr, int numManifolds,
    btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& infoGlobal,
    btIDebugDraw* debugDrawer) {
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints, infoGlobal,
      debugDrawer);
  if (armature_.empty()) return r;
  // The rows' effective masses below assume relaxation 1 (Bullet's default m_sor, and what
  // joint limits always use), and no articulated warm start, which would already have applied
  // impulses through the uncorrected response.
  if (infoGlobal.m_sor != 1 || (infoGlobal.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING))
    throw std::logic_error("joint armature needs m_sor = 1 and no articulated warm start");
  for (auto* rows :
       {&m_multiBodyNormalContactConstraints, &m_multiBodyFrictionContactConstraints,
        &m_multiBodyTorsionalFrictionContactConstraints,
        &m_multiBodySpinningFrictionContactConstraints, &m_multiBodyNonContactConstraints})
    for (int i = 0; i < rows->size(); ++i) Correct((*rows)[i]);
  return r;
}

void ArmatureConstraintSolver::Correct(btMultiBodySolverConstraint& row) {
  const auto* TA = armature_.Find(row.m_multiBodyA);
  const auto* TB = armature_.Find(row.m_multiBodyB);
  if ((TA == nullptr && TB == nullptr) || row.m_jacDiagABInv == 0) return;
  // Bullet's denominator J·M⁻¹·Jᵀ (+ the other side, + cfm), and its change when each armed
  // side's response d becomes T·d
  double denom = 1.0 / row.m_jacDiagABInv;
  const auto side = [&](const Eigen::MatrixXd* T, int jac_index) {
    if (T == nullptr) return;
    const Eigen::Index nv = T->rows();
    Eigen::Map<const Eigen::VectorXd> J(&m_data.m_jacobians[jac_index], nv);
    Eigen::Map<Eigen::VectorXd> d(&m_data.m_deltaVelocitiesUnitImpulse[jac_index], nv);
    const double before = J.dot(d);
    Td_.resize(nv);  // allocates once
    Td_.noalias() = *T * d;
    d = Td_;
    denom += J.dot(d) - before;
  };
  side(TA, row.m_jacAindex);
  side(TB, row.m_jacBindex);
  // rhs, rhsPenetration and cfm are all (a velocity term) × m_jacDiagABInv
  const double inv = denom > SIMD_EPSILON ? 1.0 / denom : 0.0;
  const double ratio = inv / row.m_jacDiagABInv;
  row.m_rhs *= ratio;
  row.m_rhsPenetration *= ratio;
  row.m_cfm *= ratio;
  row.m_jacDiagABInv = inv;
}

ArmatureDynamicsWorld::ArmatureDynamicsWorld(btDispatcher* dispatcher,
                                             btBroadphaseInterface* broadphase,
                                             ArmatureConstraintSolver* solver,
                                             btCollisionConfiguration* config,
                                             JointArmature& armature)
    : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, config), armature_(armature) {}

void ArmatureDynamicsWorld::solveExternalForces(btContactSolverInfo& solverInfo) {
  if (armature_.empty()) {
    btMultiBodyDynamicsWorld::solveExternalForces(solverInfo);
    return;
  }
  armature_.SaveVelocities();
  // Bullet's articulated-body pass: Δv₀ = h·M⁻¹(τ − c), whose factorisation the constraint
  // solver then reuses; T comes from the same factorisation
  btMultiBodyDynamicsWorld::solveExternalForces(solverInfo);
  armature_.Factor();
  armature_.CorrectUnconstrainedUpdate();
}

}  // namespace solobench::sim
