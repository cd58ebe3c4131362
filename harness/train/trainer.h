// `solobench train`: ARS (ars.h) over the parameters of a tg policy (tg_policy.h) for one robot
// and gait, on flat ground with Table I randomization.
//
// Parameters θ = [10 TG values, feedback matrix row-major]; the TG values are
// base + scale·θ_i (frequency, stride, stride per m/s, lift, turn per rad/s, waist amplitude,
// heading gain, speed kp, speed ki, waist twist per rad/s of turn signal, odometry scale),
// with the base from DefaultTgParams, so θ = 0 is the hand-set TG without feedback.
//
// Rollouts: iteration k, direction i: both θ ± νδ_i run with simulation seed
// DeriveSeed({seed, k, i}) and the command drawn from that seed's stream kCommandStream
// (vx ~ U(vx_min, vx_max), yaw rate ~ U(yaw_min, yaw_max), held for the rollout). They run on
// `threads` std::threads, one Simulation per rollout, results stored by index, so θ depends on
// the seed only. Every eval_every iterations the unperturbed θ runs eval_episodes held-out
// rollouts (seeds DeriveSeed({seed, kEvalStream, e})), the learning curve's eval column; the
// best of these is written as policy.json.
//
// Output folder: config.json (every hyperparameter), checkpoint.json (θ, normalizer sums, best
// snapshot, iteration, curve rows; every checkpoint_every iterations and at the end),
// learning_curve.csv, policy.json. `resume` continues from checkpoint.json up to
// config.iterations (which may exceed the checkpointed run's).
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/sim/simulation.h"
#include "harness/train/ars.h"
#include "harness/train/reward.h"
#include "harness/train/tg_policy.h"

namespace solobench::train {

inline constexpr uint64_t kCommandStream = 0x636d64;  // "cmd"
inline constexpr uint64_t kEvalStream = 0x6576616c;   // "eval"
inline constexpr int kNumTgParams = 11;

struct TrainConfig {
  std::string robot = "solo8";
  std::string gait = "trot";
  std::string variant = "default";
  uint64_t seed = 1;
  int iterations = 300;
  int threads = 0;  // 0: hardware concurrency (not part of the result)
  ArsConfig ars{8, 4, 0.02, 0.03};
  RewardConfig reward;
  double rollout_s = 5.0;
  double vx_min = 0.0, vx_max = 1.0;     // Table I
  double yaw_min = -0.5, yaw_max = 0.5;  // Table I
  bool table_i = true;                   // sim::RandomizationSpec::PaperTableI()
  double physics_dt_s = 0.001;
  int decimation = 20;
  int eval_every = 10;
  int eval_episodes = 4;
  int checkpoint_every = 10;
  double obs_min_std = 0.01;
  double kp_Nm_per_rad = 20, kd_Nm_s_per_rad = 0.5;
  double feedback_scale_rad = 0.3;
  // Per-unit scales of the TG entries of θ (Hz, rad, rad per m/s, rad, rad per rad/s, rad,
  // rad/s per rad, rad per m/s, rad per m, rad per rad/s, 1).
  std::array<double, kNumTgParams> tg_scale{1.0, 0.2, 0.3, 0.3, 0.3, 0.2, 1.0, 0.1, 0.3, 0.5, 0.2};
};
nlohmann::ordered_json TrainConfigToJson(const TrainConfig& c);
// Keys missing from `j` keep the defaults; unknown keys throw std::invalid_argument.
TrainConfig TrainConfigFromJson(const nlohmann::ordered_json& j);

// θ ↔ policy parameters (normalizer from `stat`).
TgPolicyParams ParamsFromTheta(const TrainConfig& c, const sim::RobotModel& model,
                               const Eigen::VectorXd& theta, const Eigen::VectorXd& mean,
                               const Eigen::VectorXd& std);
int ThetaSize(const sim::RobotModel& model);

struct RolloutResult {
  double ret = 0;     // summed reward
  int steps = 0;      // control steps survived
  bool fell = false;  // ended before its time
  RunningStat stat;   // policy inputs seen
};

// One rollout of `policy` on flat ground with `sim_spec`, constant `command`.
RolloutResult Rollout(const sim::RobotModel& model, const TgPolicy& policy,
                      const sim::SimulationSpec& sim_spec, uint64_t seed,
                      const episode::CommandSample& command, double duration_s,
                      const RewardConfig& reward, bool collect_stats);

struct CurveRow {
  int iteration = 0;  // 1-based: after this many updates
  double mean_reward = 0, max_reward = 0, reward_std = 0;
  double eval_reward = NAN, eval_survival = NAN;
  double rollouts = 0, wall_s = 0, rollouts_per_s = 0;
};

struct TrainResult {
  Eigen::VectorXd theta;
  RunningStat stat;
  int iteration = 0;
  std::vector<CurveRow> curve;
  double best_eval = -INFINITY;
};

// Runs (or resumes) training into `out_dir`; progress lines go to `progress` (may be null).
// `cancel` (may be null) stops after the current iteration, with a checkpoint.
TrainResult Train(const TrainConfig& config, const std::filesystem::path& robots_dir,
                  const std::filesystem::path& out_dir, bool resume, std::ostream* progress,
                  const std::atomic<bool>* cancel = nullptr);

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
EvaluationSummary Evaluate(const sim::RobotModel& model, const TgPolicyParams& params,
                           double vx_cmd, double yaw_cmd, int episodes, uint64_t seed,
                           double duration_s, int threads);
void PrintEvaluation(const EvaluationSummary& s, std::ostream& out);

}  // namespace solobench::train
