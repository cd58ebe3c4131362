// Training reward for locomotion, per control step (legged_gym style, summed over an episode):
//
//   r = w_vx  · exp(−(vx_cmd − v̄x)² / σ)          forward speed in the base frame
//     + w_yaw · exp(−(ωz_cmd − ω̄z)² / σ)           yaw rate about world z
//     − w_slip · Σ_feet in contact |v_foot,xy|²     foot slip, (m/s)²
//     − w_clearance · Σ_feet in mid-swing max(0, h* − h) / h*   (foot below the target height
//                                                     h* in the middle half of its TG swing)
//     − w_action_rate · Σ_joints (q*_t − q*_{t−1})²   smoothness of the joint targets, rad²
//     + w_gait · (feet whose contact agrees with the TG's stance/swing schedule) / 4
//     + w_pair_sync · (the gait's in-phase foot pairs whose two feet agree, both down or both
//                      up) / pairs
//     + w_support   · [at least support_min_feet feet in contact]
//     + alive
// v̄x and ω̄z are the base's speeds low-passed over tracking_filter_s (Rollout keeps the filter;
// 0: the instantaneous speeds). A trot's body sways in yaw at the stride frequency by more than
// the command itself; rewarding the low-passed rate pays for tracking the mean, which is what a
// heading controller can deliver, instead of for damping the sway.
// The gait term keeps the learned feedback from blurring the gait's contact pattern (the
// diagonal pairs of a trot, the front and hind pairs of a bound), which the contact-pattern
// metric must recognise. It judges contacts against the schedule, so it cannot tell a hind
// pair that lands a tenth of a cycle before its front partners (the body's pitching does that)
// from a foot that is late by the same amount. The pair term asks for what the metric checks,
// the pairs in phase with each other, whatever the schedule. The support term is for the crawl:
// a four-beat walk keeps three feet down (the metric asks for a mean duty factor above 0.5),
// where a crawl whose hind feet land early collapses towards a trot on two.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/episode/commands.h"
#include "harness/sim/observation.h"

namespace solobench::train {

struct RewardConfig {
  double tracking_sigma = 0.25;  // legged_gym's tracking_sigma
  double tracking_filter_s = 0;  // time constant of the tracked speeds' low-pass, s
  double w_vx = 1.0;
  double w_yaw = 0.5;
  double w_slip = 0.2;
  double w_clearance = 0.1;
  double clearance_target_m = 0.04;
  double w_action_rate = 0.5;
  double w_gait = 0;
  double w_pair_sync = 0;    // written to JSON only when set, so older configs keep their text
  double w_support = 0;      // with support_min_feet, written only when set
  int support_min_feet = 3;  // 1–4
  double alive = 0.2;
};
nlohmann::ordered_json RewardConfigToJson(const RewardConfig& c);
// Reads `j` by the visitor in train_fields.h: missing keys keep the defaults; unknown keys,
// wrong types and support_min_feet outside 1–4 throw std::invalid_argument, one line
// "FILE: /pointer: expected ..., got ..." each.
RewardConfig RewardConfigFromJson(const nlohmann::ordered_json& j,
                                  const std::string& file = "reward config");

struct RewardTerms {
  double vx = 0, yaw = 0, slip = 0, clearance = 0, action_rate = 0, gait = 0, pair_sync = 0,
         support = 0, alive = 0;
  double total() const {
    return vx + yaw - slip - clearance - action_rate + gait + pair_sync + support + alive;
  }
};

// The base's tracked speeds: forward (base frame x, m/s) and yaw rate (world z, rad/s).
struct TrackedSpeeds {
  double vx_m_s = 0, yaw_rate_rad_s = 0;
};
TrackedSpeeds InstantSpeeds(const sim::RobotState& s);
// One low-pass step of `filtered` towards `now` over dt (time constant c.tracking_filter_s).
TrackedSpeeds FilterSpeeds(const RewardConfig& c, const TrackedSpeeds& filtered,
                           const TrackedSpeeds& now, double dt_s);

// One step's terms (already weighted). `tracked` are the speeds the tracking terms compare with
// the command; `foot_radius_m` turns foot centres into sole heights above z = 0 (flat ground);
// swing flags and progress come from the TG; sync_pairs are the feet (indices into
// s.foot_contact) that the gait puts down together (none: the pair term is 0).
using FootPair = std::array<int, 2>;
RewardTerms StepReward(const RewardConfig& c, const sim::RobotState& s,
                       const episode::CommandSample& cmd, const TrackedSpeeds& tracked,
                       const Eigen::VectorXd& target, const Eigen::VectorXd& prev_target,
                       const std::array<bool, 4>& swing,
                       const std::array<double, 4>& swing_progress, double foot_radius_m,
                       std::span<const FootPair> sync_pairs = {});

}  // namespace solobench::train
