#pragma once
// Joint-space armature for Bullet's btMultiBody.
//
// A geared motor's rotor adds its reflected inertia A = N²·I_rotor (kg·m²) to the joint it
// drives. MuJoCo, PhysX and Drake model it in joint space: the simulated mass matrix is
// M(q) + diag(A), nothing else. btMultiBody has no such field, and a body inertia A·a·aᵀ on
// the child link (what the builder did before) also adds A to every coupling with an ancestor
// rotation along the joint axis: +69 % on solo's HFE–KFE coupling, +21 % on solo9's roll
// inertia through the waist.
//
// Bullet's step uses M⁻¹ in exactly two places, and this module replaces both by (M + A)⁻¹:
// - the unconstrained velocity update: Bullet's Δv₀ = h·M⁻¹(τ − c) becomes
//   Δv = (M + A)⁻¹·M·Δv₀ = T·Δv₀, with T = (I + M⁻¹A)⁻¹;
// - the constraint solver's velocity change per unit impulse along a row J (contacts, friction,
//   joint limits): d = M⁻¹Jᵀ becomes T·d, and the row's effective mass 1/(J·T·d).
// M comes from the composite-rigid-body algorithm over Bullet's own link frames, masses and
// axes (RigidMassMatrix), so T = (M + A)⁻¹·M is exact to rounding, contacts included: the
// sequential-impulse solver then solves the contact problem of M + diag(A). Cost per physics
// step and robot: one tree pass, a Cholesky factorisation of (6 + n)² and (6 + n)·(rows)
// products (docs/physics.md gives steps/s).
//
// Velocities are indexed as Bullet's: 6 base entries (angular, then linear, world frame), then
// one per link dof. The base never carries armature.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <Eigen/Dense>
#include <vector>

namespace solobench::sim {

// The rigid-body mass matrix of `mb` in Bullet's velocity coordinates at its current link
// frames (kg, kg·m, kg·m²). A fixed base's six rows and columns are the identity's.
Eigen::MatrixXd RigidMassMatrix(const btMultiBody& mb);

// The armature of the multibodies of one world, and each one's T of the current step.
class JointArmature {
 public:
  // armature_per_dof[k]: the armature of link dof k, kg·m², ≥ 0. A body whose entries are
  // all zero is not registered, and steps exactly as plain Bullet does.
  void Add(btMultiBody* body, const std::vector<double>& armature_per_dof);

  // Computes T for every registered body at its current link frames (Bullet's
  // forwardKinematics of this step).
  void Factor();
  // Remembers the velocities before Bullet's unconstrained update...
  void SaveVelocities();
  // ...and replaces Δv₀ by T·Δv₀ after it.
  void CorrectUnconstrainedUpdate();

  // T for `body`, or nullptr when it carries no armature.
  const Eigen::MatrixXd* Find(const btMultiBody* body) const;

  bool empty() const { return bodies_.empty(); }

 private:
  struct Body {
    btMultiBody* mb;
    Eigen::VectorXd armature;         // per velocity coordinate (6 base zeros first), kg·m²
    Eigen::LLT<Eigen::MatrixXd> llt;  // of M + diag(armature)
    Eigen::MatrixXd T;                // (M + A)⁻¹·M, applied to every constraint row
    Eigen::VectorXd v_before;
  };
  std::vector<Body> bodies_;
};

// The sequential-impulse solver with every row's unit-impulse response and effective mass
// taken from M + diag(A).
class ArmatureConstraintSolver : public btMultiBodyConstraintSolver {
 public:
  explicit ArmatureConstraintSolver(const JointArmature& armature) : armature_(armature) {}

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifoldPtr, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& infoGlobal,
                                        btIDebugDraw* debugDrawer) override;

 private:
  void Correct(btMultiBodySolverConstraint& row);
  const JointArmature& armature_;
  Eigen::VectorXd Td_;  // scratch: no allocation per row
};

// The multibody world whose unconstrained update carries the armature. Its solver must be an
// ArmatureConstraintSolver over the same JointArmature.
class ArmatureDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  ArmatureDynamicsWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                        ArmatureConstraintSolver* solver, btCollisionConfiguration* config,
                        JointArmature& armature);

  void solveExternalForces(btContactSolverInfo& solverInfo) override;

 private:
  JointArmature& armature_;
};

}  // namespace solobench::sim
