// Domain randomization as declared distributions (the paper's Table I) and legged_gym's reset
// draws, sampled once per episode from the episode's RNG.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "harness/core/rng.h"

namespace solobench::sim {

// A scalar distribution. Every Sample() consumes exactly one draw, constant or not, so that
// switching one quantity between constant and random leaves every other draw unchanged.
struct Distribution {
  enum class Kind { kConstant, kUniform };
  Kind kind = Kind::kConstant;
  double lo = 0;  // constant: the value
  double hi = 0;

  static Distribution Constant(double v) { return {Kind::kConstant, v, v}; }
  static Distribution Uniform(double lo, double hi) { return {Kind::kUniform, lo, hi}; }
  double Sample(core::Rng& rng) const;
  double Min() const { return lo; }
  double Max() const { return kind == Kind::kConstant ? lo : hi; }
};

struct RandomizationSpec {
  Distribution friction = Distribution::Constant(1.0);  // Table I: U(0.2, 2.5)
  Distribution restitution = Distribution::Constant(0.0);
  Distribution added_base_mass_kg = Distribution::Constant(0.0);  // Table I: U(-0.7, 1.5)
  Distribution com_shift_m = Distribution::Constant(0.0);  // per axis x, y, z; Table I ±0.015
  Distribution joint_angle_scale = Distribution::Constant(1.0);  // per joint; Table I 0.9–1.1
  Distribution spawn_offset_m = Distribution::Constant(0.0);     // per axis x, y; legged_gym ±1
  Distribution spawn_yaw_rad = Distribution::Constant(0.0);
  Distribution base_lin_vel_m_s = Distribution::Constant(0.0);    // per axis; legged_gym ±0.5
  Distribution base_ang_vel_rad_s = Distribution::Constant(0.0);  // per axis; legged_gym ±0.5

  // The paper's Table I with legged_gym's reset (spawn ±1 m, base velocities ±0.5).
  static RandomizationSpec PaperTableI();
};

// One episode's draws.
struct EpisodeParams {
  double friction = 1, restitution = 0, added_base_mass_kg = 0;
  Eigen::Vector3d com_shift_m = Eigen::Vector3d::Zero();
  Eigen::VectorXd joint_angle_scale;  // per joint
  Eigen::Vector2d spawn_offset_m = Eigen::Vector2d::Zero();
  double spawn_yaw_rad = 0;
  Eigen::Vector3d base_lin_vel_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_ang_vel_rad_s = Eigen::Vector3d::Zero();
};

// Draws in the documented field order above (friction, restitution, mass, com x y z, joint
// scales in joint order, spawn x y, yaw, linear velocity x y z, angular velocity x y z).
EpisodeParams SampleEpisodeParams(const RandomizationSpec& spec, int num_joints, core::Rng& rng);

}  // namespace solobench::sim
