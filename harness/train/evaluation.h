// Held-out evaluation of a tg policy (`solobench train --evaluate`): the competence figures of
// one constant command over seeds that training never uses.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "harness/policy/tg_policy.h"
#include "harness/sim/robot_model.h"

namespace solobench::train {

// Held-out evaluation through episode::RunEpisode: Table I randomization, flat ground, the
// given constant command, `episodes` seeds DeriveSeed({seed, kEvalStream, 1000 + e}).
struct EvaluationSummary {
  double vx_cmd = 0, yaw_cmd = 0;
  int episodes = 0, survived = 0;
  double forward_speed_mean = NAN, forward_speed_mae = NAN;  // over surviving episodes
  double yaw_rate_mean = NAN, yaw_rate_mae = NAN;
  // Means over surviving episodes of each episode's |window mean − command| (the competence
  // errors), of the waist angle RMS (NaN without a waist), and of gait_match.
  double forward_speed_error = NAN, yaw_rate_error = NAN, waist_rms = NAN, gait_match = NAN;
  std::vector<std::string> gaits;  // AnalyzeGait label per episode
  // Per episode: duty factors FL FR HL HR, then touchdown phase offsets FR HL HR (cycles).
  std::vector<std::array<double, 7>> patterns;
  std::string majority_gait;
};
EvaluationSummary Evaluate(const sim::RobotModel& model, const policy::TgPolicyParams& params,
                           double vx_cmd, double yaw_cmd, int episodes, uint64_t seed,
                           double duration_s, int threads);
void PrintEvaluation(const EvaluationSummary& s, std::ostream& out);

}  // namespace solobench::train
