#include "harness/train/reward.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "harness/core/json_reader.h"
#include "harness/train/train_fields.h"

namespace solobench::train {

nlohmann::ordered_json RewardConfigToJson(const RewardConfig& c) {
  nlohmann::ordered_json j = {{"tracking_sigma", c.tracking_sigma},
                              {"tracking_filter_s", c.tracking_filter_s},
                              {"w_vx", c.w_vx},
                              {"w_yaw", c.w_yaw},
                              {"w_slip", c.w_slip},
                              {"w_clearance", c.w_clearance},
                              {"clearance_target_m", c.clearance_target_m},
                              {"w_action_rate", c.w_action_rate},
                              {"w_gait", c.w_gait},
                              {"alive", c.alive}};
  if (c.w_pair_sync != 0) j["w_pair_sync"] = c.w_pair_sync;
  if (c.w_support != 0) {
    j["w_support"] = c.w_support;
    j["support_min_feet"] = c.support_min_feet;
  }
  return j;
}

RewardConfig RewardConfigFromJson(const nlohmann::ordered_json& j, const std::string& file) {
  core::JsonReader r(file);
  RewardConfig c;
  core::ReadObject(r, j, "", c);
  r.ThrowIfErrors<std::invalid_argument>();
  return c;
}

TrackedSpeeds InstantSpeeds(const sim::RobotState& s) { return {s.v_WB_R.x(), s.w_WB_W.z()}; }

TrackedSpeeds FilterSpeeds(const RewardConfig& c, const TrackedSpeeds& filtered,
                           const TrackedSpeeds& now, double dt_s) {
  if (!(c.tracking_filter_s > 0)) return now;
  const double a = dt_s / (c.tracking_filter_s + dt_s);
  return {filtered.vx_m_s + a * (now.vx_m_s - filtered.vx_m_s),
          filtered.yaw_rate_rad_s + a * (now.yaw_rate_rad_s - filtered.yaw_rate_rad_s)};
}

RewardTerms StepReward(const RewardConfig& c, const sim::RobotState& s,
                       const episode::CommandSample& cmd, const TrackedSpeeds& tracked,
                       const Eigen::VectorXd& target, const Eigen::VectorXd& prev_target,
                       const std::array<bool, 4>& swing, const std::array<double, 4>& progress,
                       double foot_radius_m, std::span<const FootPair> sync_pairs) {
  RewardTerms r;
  const double ev = cmd.vx_m_s - tracked.vx_m_s;
  const double ew = cmd.yaw_rate_rad_s - tracked.yaw_rate_rad_s;
  r.vx = c.w_vx * std::exp(-ev * ev / c.tracking_sigma);
  r.yaw = c.w_yaw * std::exp(-ew * ew / c.tracking_sigma);
  // each foot's contact flag, read once for every term (false for a foot the state lacks)
  std::array<bool, 4> contact{};
  for (size_t k = 0; k < contact.size() && k < s.foot_contact.size(); ++k)
    contact[k] = s.foot_contact[k];
  const size_t feet = std::min<size_t>(4, s.p_WF.size());
  double slip = 0, clear = 0;
  int agree = 0, feet_down = 0;
  for (size_t k = 0; k < feet; ++k) {
    if (contact[k] == !swing[k]) ++agree;
    feet_down += contact[k];
    if (contact[k] && k < s.v_WF_W.size()) slip += s.v_WF_W[k].head<2>().squaredNorm();
    if (swing[k] && progress[k] > 0.25 && progress[k] < 0.75 && c.clearance_target_m > 0) {
      const double h = s.p_WF[k].z() - foot_radius_m;
      clear += std::max(0.0, c.clearance_target_m - h) / c.clearance_target_m;
    }
  }
  r.slip = c.w_slip * slip;
  r.clearance = c.w_clearance * clear;
  r.action_rate = c.w_action_rate * (target - prev_target).squaredNorm();
  r.gait = c.w_gait * agree / 4.0;
  if (!sync_pairs.empty() && c.w_pair_sync != 0) {
    const auto down = [&contact](int k) { return k >= 0 && k < 4 && contact[k]; };
    int together = 0;
    for (const FootPair& pair : sync_pairs) together += down(pair[0]) == down(pair[1]);
    r.pair_sync = c.w_pair_sync * together / static_cast<double>(sync_pairs.size());
  }
  if (feet_down >= c.support_min_feet) r.support = c.w_support;
  r.alive = c.alive;
  return r;
}

}  // namespace solobench::train
