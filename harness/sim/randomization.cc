#include "harness/sim/randomization.h"

namespace solobench::sim {

double Distribution::Sample(core::Rng& rng) const {
  const double u = rng.Uniform01();
  return kind == Kind::kConstant ? lo : lo + (hi - lo) * u;
}

RandomizationSpec RandomizationSpec::PaperTableI() {
  RandomizationSpec s;
  s.friction = Distribution::Uniform(0.2, 2.5);
  s.added_base_mass_kg = Distribution::Uniform(-0.7, 1.5);
  s.com_shift_m = Distribution::Uniform(-0.015, 0.015);
  s.joint_angle_scale = Distribution::Uniform(0.9, 1.1);
  s.spawn_offset_m = Distribution::Uniform(-1.0, 1.0);
  s.base_lin_vel_m_s = Distribution::Uniform(-0.5, 0.5);
  s.base_ang_vel_rad_s = Distribution::Uniform(-0.5, 0.5);
  return s;
}

EpisodeParams SampleEpisodeParams(const RandomizationSpec& spec, int num_joints, core::Rng& rng) {
  EpisodeParams p;
  p.friction = spec.friction.Sample(rng);
  p.restitution = spec.restitution.Sample(rng);
  p.added_base_mass_kg = spec.added_base_mass_kg.Sample(rng);
  for (int i = 0; i < 3; ++i) p.com_shift_m[i] = spec.com_shift_m.Sample(rng);
  p.joint_angle_scale.resize(num_joints);
  for (int j = 0; j < num_joints; ++j) p.joint_angle_scale[j] = spec.joint_angle_scale.Sample(rng);
  for (int i = 0; i < 2; ++i) p.spawn_offset_m[i] = spec.spawn_offset_m.Sample(rng);
  p.spawn_yaw_rad = spec.spawn_yaw_rad.Sample(rng);
  for (int i = 0; i < 3; ++i) p.base_lin_vel_m_s[i] = spec.base_lin_vel_m_s.Sample(rng);
  for (int i = 0; i < 3; ++i) p.base_ang_vel_rad_s[i] = spec.base_ang_vel_rad_s.Sample(rng);
  return p;
}

}  // namespace solobench::sim
