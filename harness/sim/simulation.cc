#include "harness/sim/simulation.h"

#include <algorithm>
#include <stdexcept>

namespace solobench::sim {

Simulation::Simulation(const RobotModel& model, const SimulationSpec& spec, uint64_t seed)
    : model_(model), spec_(spec) {
  if (spec.decimation < 1)
    throw std::invalid_argument("decimation must be ≥ 1, got " + std::to_string(spec.decimation));
  const core::Rng root(seed);
  core::Rng terrain_rng = root.Stream(kTerrainStream);
  const HeightField field = GenerateTerrain(spec.terrain, terrain_rng, &terrain_info_);
  core::Rng dr_rng = root.Stream(kRandomizationStream);
  params_ = SampleEpisodeParams(spec.randomization, model.num_dofs(), dr_rng);

  WorldOptions opt;
  opt.physics_dt_s = spec.physics_dt_s;
  opt.variant = spec.variant;
  opt.friction = params_.friction;
  opt.restitution = params_.restitution;
  opt.added_base_mass_kg = params_.added_base_mass_kg;
  opt.base_com_shift_m = params_.com_shift_m;
  opt.solver_iterations = spec.solver_iterations;
  world_ = std::make_unique<World>(model, opt, spec.terrain, field);

  // spawn: legged_gym places the root at env origin + offset with the default pose (joint
  // angles scaled); we lift it so the lowest foot clears the highest ground under any foot
  if (spec.default_pose_rad.size() != 0 && spec.default_pose_rad.size() != model.num_dofs())
    throw std::invalid_argument("default_pose_rad: expected " + std::to_string(model.num_dofs()) +
                                " joint angles, got " +
                                std::to_string(spec.default_pose_rad.size()));
  Eigen::VectorXd q(model.num_dofs());
  for (int j = 0; j < model.num_dofs(); ++j) q[j] = DefaultAngle(j) * params_.joint_angle_scale[j];
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.rotate(Eigen::AngleAxisd(params_.spawn_yaw_rad, Eigen::Vector3d::UnitZ()));
  X_WR.translation() = Eigen::Vector3d(terrain_info_.spawn_x_m + params_.spawn_offset_m.x(),
                                       terrain_info_.spawn_y_m + params_.spawn_offset_m.y(), 0.0);
  const auto X_WL = model.LinkPoses(X_WR, q);
  double lowest_foot = 0, ground = -1e9;
  for (size_t f = 0; f < model.foot_links.size(); ++f) {
    const Eigen::Vector3d p = X_WL[model.foot_links[f]].translation();
    lowest_foot = std::min(lowest_foot, p.z() - model.spec.feet[f].radius_m);
    ground = std::max(ground, field.HeightAt(p.x(), p.y()));
  }
  if (model.foot_links.empty())
    ground = field.HeightAt(X_WR.translation().x(), X_WR.translation().y());
  X_WR.translation().z() = ground - lowest_foot + spec.spawn_clearance_m;
  world_->Reset(X_WR, params_.base_lin_vel_m_s, params_.base_ang_vel_rad_s, q,
                Eigen::VectorXd::Zero(model.num_dofs()));

  for (size_t i = 0; i < spec.pushes.size(); ++i)
    pushers_.emplace_back(spec.pushes[i], root.Stream(kPushStream + i));
  world_->SetCommand(HoldDefaultPose());
  state_ = Observe(*world_);
}

double Simulation::DefaultAngle(int j) const {
  return spec_.default_pose_rad.size() != 0 ? spec_.default_pose_rad[j]
                                            : model_.joints[j].default_rad;
}

std::vector<JointCommand> Simulation::HoldDefaultPose() const {
  std::vector<JointCommand> cmd(model_.num_dofs());
  for (int j = 0; j < model_.num_dofs(); ++j) {
    cmd[j].q_target_rad = DefaultAngle(j);
    cmd[j].kp_Nm_per_rad = model_.spec.standing_kp_Nm_per_rad;
    cmd[j].kd_Nm_s_per_rad = model_.spec.standing_kd_Nm_s_per_rad;
  }
  return cmd;
}

Termination Simulation::ControlStep(const std::vector<JointCommand>& commands) {
  world_->SetCommand(commands);
  for (auto& p : pushers_) p.BeforeControlStep(*world_, control_dt_s());
  for (int k = 0; k < spec_.decimation; ++k) {
    for (auto& p : pushers_) p.BeforePhysicsStep(*world_);
    world_->Step();
  }
  state_ = Observe(*world_);
  return CheckTermination(spec_.termination, *world_, state_);
}

}  // namespace solobench::sim
