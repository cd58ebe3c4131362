#include "harness/train/evaluation.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>

#include "harness/core/rng.h"
#include "harness/episode/episode.h"
#include "harness/train/parallel.h"
#include "harness/train/trainer.h"
#include "metrics/gait.h"

namespace solobench::train {

EvaluationSummary Evaluate(const sim::RobotModel& model, const policy::TgPolicyParams& params,
                           double vx_cmd, double yaw_cmd, int episodes, uint64_t seed,
                           double duration_s, int threads) {
  const policy::TgPolicy policy(params, model);
  episode::EpisodeSpec spec;
  spec.sim.terrain.kind = sim::TerrainKind::kFlat;
  spec.sim.randomization = sim::RandomizationSpec::PaperTableI();
  spec.commands.kind = episode::CommandKind::kConstant;
  spec.commands.vx_m_s = vx_cmd;
  spec.commands.yaw_rate_rad_s = yaw_cmd;
  spec.duration_s = duration_s;
  spec.metrics.expected_gait = policy::ToString(params.gait);
  std::vector<std::map<std::string, double>> m(episodes);
  std::vector<bool> survived(episodes);
  ParallelFor(episodes, threads, [&](int e) {
    const auto out =
        episode::RunEpisode(model, policy, spec,
                            core::DeriveSeed({seed, kEvalStream, 1000 + static_cast<uint64_t>(e)}));
    m[e] = out.metrics;
    survived[e] = out.status == core::EpisodeStatus::kSurvived;
  });
  EvaluationSummary s;
  s.vx_cmd = vx_cmd;
  s.yaw_cmd = yaw_cmd;
  s.episodes = episodes;
  double fs = 0, fm = 0, ys = 0, ym = 0, fe = 0, ye = 0, wr = 0, gm = 0;
  std::map<std::string, int> votes;
  for (int e = 0; e < episodes; ++e) {
    const auto get = [&](const char* k) {
      const auto it = m[e].find(k);
      return it == m[e].end() ? NAN : it->second;
    };
    const std::string g = metrics::ToString(metrics::GaitTypeFromCode(get("gait_code")));
    s.gaits.push_back(g);
    s.patterns.push_back({get("duty_factor_fl"), get("duty_factor_fr"), get("duty_factor_hl"),
                          get("duty_factor_hr"), get("phase_offset_fr_cycle"),
                          get("phase_offset_hl_cycle"), get("phase_offset_hr_cycle")});
    if (!survived[e]) continue;
    ++s.survived;
    ++votes[g];
    fs += get("forward_speed_mean_m_s");
    fm += get("forward_speed_mae_m_s");
    ys += get("yaw_rate_mean_rad_s");
    ym += get("yaw_rate_mae_rad_s");
    fe += get("forward_speed_error_m_s");
    ye += get("yaw_rate_error_rad_s");
    wr += get("waist_angle_rms_rad");
    gm += get("gait_match");
  }
  if (s.survived > 0) {
    s.forward_speed_error = fe / s.survived;
    s.yaw_rate_error = ye / s.survived;
    s.waist_rms = wr / s.survived;
    s.gait_match = gm / s.survived;
    s.forward_speed_mean = fs / s.survived;
    s.forward_speed_mae = fm / s.survived;
    s.yaw_rate_mean = ys / s.survived;
    s.yaw_rate_mae = ym / s.survived;
  }
  int best = 0;
  for (const auto& [g, n] : votes)
    if (n > best) {
      best = n;
      s.majority_gait = g;
    }
  return s;
}

void PrintEvaluation(const EvaluationSummary& s, std::ostream& out) {
  char buf[512], waist[48];
  // A robot without a waist has no waist RMS (NaN): say so rather than print "nan".
  if (std::isnan(s.waist_rms))
    std::snprintf(waist, sizeof waist, "no waist");
  else
    std::snprintf(waist, sizeof waist, "waist RMS %.3f rad", s.waist_rms);
  std::snprintf(buf, sizeof buf,
                "command vx %.2f m/s, yaw %.2f rad/s: survival %d/%d (%.1f %%); forward speed "
                "mean %.3f m/s (error %.3f, MAE %.3f); yaw rate mean %.3f rad/s "
                "(error %.3f, MAE %.3f); %s; gait %s, recognised %.0f %%\n",
                s.vx_cmd, s.yaw_cmd, s.survived, s.episodes,
                s.episodes ? 100.0 * s.survived / s.episodes : 0.0, s.forward_speed_mean,
                s.forward_speed_error, s.forward_speed_mae, s.yaw_rate_mean, s.yaw_rate_error,
                s.yaw_rate_mae, waist, s.majority_gait.empty() ? "-" : s.majority_gait.c_str(),
                100.0 * s.gait_match);
  out << buf;
  out << "  gait per episode:";
  for (const auto& g : s.gaits) out << " " << g;
  out << "\n";
  for (size_t e = 0; e < s.patterns.size() && e < 3; ++e) {
    const auto& p = s.patterns[e];
    std::snprintf(buf, sizeof buf,
                  "  episode %zu: duty FL %.2f FR %.2f HL %.2f HR %.2f; touchdown phase after FL: "
                  "FR %.2f HL %.2f HR %.2f\n",
                  e, p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
    out << buf;
  }
}

}  // namespace solobench::train
