// Training rollouts: a tg policy run through the episode loop (episode::RunEpisode) on flat
// ground, its reward summed per control step by an observer, without recording a trajectory.
#pragma once

#include <cstdint>

#include "harness/episode/commands.h"
#include "harness/policy/tg_policy.h"
#include "harness/sim/simulation.h"
#include "harness/train/ars.h"
#include "harness/train/reward.h"
#include "harness/train/train_config.h"

namespace solobench::train {

inline constexpr uint64_t kCommandStream = 0x636d64;  // "cmd"
inline constexpr uint64_t kEvalStream = 0x6576616c;   // "eval"

struct RolloutResult {
  double ret = 0;     // summed reward
  int steps = 0;      // control steps survived
  bool fell = false;  // ended before its time
  RunningStat stat;   // policy inputs seen
};

// One rollout of `tg` with `sim_spec` and a constant `command`: the reward of every control
// step the robot survives; a fall (or a non-finite action) ends it.
RolloutResult Rollout(const sim::RobotModel& model, const policy::TgPolicy& tg,
                      const sim::SimulationSpec& sim_spec, uint64_t seed,
                      const episode::CommandSample& command, double duration_s,
                      const RewardConfig& reward, bool collect_stats);

// The simulation of every rollout: flat ground, the config's rates and variant, Table I
// randomization when table_i.
sim::SimulationSpec TrainingSimSpec(const TrainConfig& c);

// The command of the rollout with simulation seed `rollout_seed`: vx ~ U(vx_min, vx_max), yaw
// rate ~ U(yaw_min, yaw_max), from that seed's stream kCommandStream.
episode::CommandSample DrawCommand(const TrainConfig& c, uint64_t rollout_seed);

}  // namespace solobench::train
