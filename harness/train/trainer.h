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
// config.iterations (which may exceed the checkpointed run's). A config with init_from starts
// from that parent checkpoint's best snapshot instead of θ = 0, and evaluates it before the
// first iteration (policy provenance: "parent").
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

#include "harness/policy/tg_policy.h"
#include "harness/sim/simulation.h"
#include "harness/train/ars.h"
#include "harness/train/reward.h"
#include "harness/train/rollout.h"
#include "harness/train/train_config.h"

namespace solobench::train {

// θ ↔ policy parameters (normalizer from `stat`).
policy::TgPolicyParams ParamsFromTheta(const TrainConfig& c, const sim::RobotModel& model,
                                       const Eigen::VectorXd& theta, const Eigen::VectorXd& mean,
                                       const Eigen::VectorXd& std);
// θ's length: the TG entries, the feedback matrix row by row, then the bias where the config
// trains one.
int ThetaSize(const TrainConfig& c, const sim::RobotModel& model);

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
// `cancel` (may be null) stops after the current iteration, with a checkpoint. Every
// policy.json written carries `provenance`'s entries (what the caller knows: commit, command)
// after the trainer's own, then the learning curve's last row as final_curve.
TrainResult Train(const TrainConfig& config, const std::filesystem::path& robots_dir,
                  const std::filesystem::path& out_dir, bool resume, std::ostream* progress,
                  const std::atomic<bool>* cancel = nullptr,
                  const nlohmann::ordered_json& provenance = nlohmann::ordered_json::object());

}  // namespace solobench::train
