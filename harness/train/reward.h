// Training reward for locomotion, per control step (legged_gym style, summed over an episode):
//
//   r = w_vx  · exp(−(vx_cmd − vx)² / σ)          forward speed in the base frame
//     + w_yaw · exp(−(ωz_cmd − ωz)² / σ)           yaw rate about world z
//     − w_slip · Σ_feet in contact |v_foot,xy|²     foot slip, (m/s)²
//     − w_clearance · Σ_feet in mid-swing max(0, h* − h) / h*   (foot below the target height
//                                                     h* in the middle half of its TG swing)
//     − w_action_rate · Σ_joints (q*_t − q*_{t−1})²   smoothness of the joint targets, rad²
//     + alive
#pragma once

#include <Eigen/Core>
#include <array>

#include <nlohmann/json.hpp>

#include "harness/episode/commands.h"
#include "harness/sim/observation.h"

namespace solobench::train {

struct RewardConfig {
  double tracking_sigma = 0.25;  // legged_gym's tracking_sigma
  double w_vx = 1.0;
  double w_yaw = 0.5;
  double w_slip = 0.2;
  double w_clearance = 0.1;
  double clearance_target_m = 0.04;
  double w_action_rate = 0.5;
  double alive = 0.2;
};
nlohmann::ordered_json RewardConfigToJson(const RewardConfig& c);
RewardConfig RewardConfigFromJson(const nlohmann::ordered_json& j);  // missing keys: defaults

struct RewardTerms {
  double vx = 0, yaw = 0, slip = 0, clearance = 0, action_rate = 0, alive = 0;
  double total() const { return vx + yaw - slip - clearance - action_rate + alive; }
};

// One step's terms (already weighted). `foot_radius_m` turns foot centres into sole heights
// above z = 0 (flat ground); swing flags and progress come from the TG.
RewardTerms StepReward(const RewardConfig& c, const sim::RobotState& s,
                       const episode::CommandSample& cmd, const Eigen::VectorXd& target,
                       const Eigen::VectorXd& prev_target, const std::array<bool, 4>& swing,
                       const std::array<double, 4>& swing_progress, double foot_radius_m);

}  // namespace solobench::train
