// The training configuration of `solobench train`: every hyperparameter of one run, as written
// to the run's config.json and read back from --config. Only robot, gait, seed, iterations and
// threads have command-line flags; everything else is set here, so a shipped policy's config.json
// alone reproduces it (threads do not change the result).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/policy/tg_policy.h"
#include "harness/train/ars.h"
#include "harness/train/reward.h"

namespace solobench::train {

inline constexpr int kNumTgParams = 11;

struct TrainConfig {
  std::string robot = "solo8";
  std::string gait = "trot";
  std::string variant = "default";
  std::string foot_space = "joint";  // the tg policy's foot space: "joint" or "cartesian"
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
  // Length of the evaluation episodes that pick the best iteration, s; 0: rollout_s. Longer
  // ones see the falls that come after a rollout would have ended. Written only when set.
  double eval_s = 0;
  int checkpoint_every = 10;
  double obs_min_std = 0.01;
  double kp_Nm_per_rad = 20, kd_Nm_s_per_rad = 0.5;
  double feedback_scale_rad = 0.3;
  // Trains a constant term of the feedback (TgPolicyParams::feedback_bias, one per output) as
  // well as its matrix: mean joint offsets and TG modulations the zero-mean normalized inputs
  // cannot give. θ then ends with the bias; a parent run without one starts it at zero.
  // Written only when set.
  bool feedback_bias = false;
  // Per-unit scales of the TG entries of θ. Joint foot space: frequency (Hz), stride (rad),
  // stride per m/s, lift (rad), turn (rad per rad/s), waist (rad), heading gain (rad/s per rad),
  // speed kp (rad per m/s), speed ki (rad per m), waist twist (rad per rad/s), odometry scale.
  // Cartesian: the same but step_m (m), step_gain, lift_m (m), turn_gain, and the speed gains in
  // m/s per m/s and m/s per m.
  std::array<double, kNumTgParams> tg_scale{1.0, 0.2, 0.3, 0.3, 0.3, 0.2, 1.0, 0.1, 0.3, 0.5, 0.2};
  // TG parameters (by their policy-file names, tg.<name>) that replace DefaultTgParams' values
  // before θ is added: where the defaults do not suit one robot and gait. Written to config.json
  // only when set, so configurations without it keep their text.
  std::map<std::string, double> tg_init;
  // Replaces the gait's fixed TG schedule (GaitShapeFor): per-foot phase lag behind FL in
  // cycles (FL, FR, HL, HR; each in [0, 1), FL's 0) and the duty factor (0.05–0.95). For a
  // gait whose feet do not land when the schedule puts them down: the body's own pitching
  // lands solo8's hind pair early in a bound. The gait metric judges the contacts, not the
  // schedule. Written to config.json only when set.
  std::optional<policy::GaitShape> gait_shape;
  // A trained run's checkpoint.json (path as given, from the working directory) to start from:
  // its best snapshot's θ and normalizer instead of θ = 0. This run's TG base (DefaultTgParams,
  // tg_init) is added as usual, so a tg_init that differs from the parent's moves the policy
  // by that much: how a TG parameter θ does not hold is changed under a trained feedback term
  // and the feedback retrained around it. The start is evaluated first and competes for the
  // best snapshot, so the result is never below it on the evaluation episodes. Written only
  // when set.
  std::string init_from;
};
nlohmann::ordered_json TrainConfigToJson(const TrainConfig& c);
// Reads `j` by the visitor in train_fields.h: keys missing from it keep the defaults. Throws
// std::invalid_argument with one line "FILE: /pointer: expected ..., got ..." per problem
// (unknown keys, wrong types, values out of range, unknown gait, foot space or tg parameter).
TrainConfig TrainConfigFromJson(const nlohmann::ordered_json& j,
                                const std::string& file = "train config");

}  // namespace solobench::train
