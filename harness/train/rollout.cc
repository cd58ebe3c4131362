#include "harness/train/rollout.h"

#include "harness/core/rng.h"
#include "harness/episode/episode.h"

namespace solobench::train {

sim::SimulationSpec TrainingSimSpec(const TrainConfig& c) {
  sim::SimulationSpec s;
  s.physics_dt_s = c.physics_dt_s;
  s.decimation = c.decimation;
  s.variant = c.variant;
  s.terrain.kind = sim::TerrainKind::kFlat;
  if (c.table_i) s.randomization = sim::RandomizationSpec::PaperTableI();
  return s;
}

episode::CommandSample DrawCommand(const TrainConfig& c, uint64_t rollout_seed) {
  core::Rng rng(core::DeriveSeed({rollout_seed, kCommandStream}));
  episode::CommandSample cmd;
  cmd.vx_m_s = rng.Uniform(c.vx_min, c.vx_max);
  cmd.yaw_rate_rad_s = rng.Uniform(c.yaw_min, c.yaw_max);
  return cmd;
}

namespace {

// Sums a rollout's reward as the episode loop runs it: the reward of every control step the
// robot survives, and the policy inputs it saw (for the observation normalizer).
class RewardObserver final : public episode::EpisodeObserver {
 public:
  RewardObserver(const sim::RobotModel& model, const policy::TgPolicy& tg,
                 const RewardConfig& reward, bool collect_stats, RolloutResult* out)
      : reward_(reward),
        collect_stats_(collect_stats),
        foot_r_(model.spec.feet.empty() ? 0.0 : model.spec.feet[0].radius_m),
        pairs_(policy::InPhasePairs(tg.params().gait)),
        target_(model.num_dofs()),
        out_(out) {}

  void OnReset(const sim::Simulation&, const episode::PolicyState& state) override {
    prev_target_ = static_cast<const policy::TgState&>(state).prev_target;
  }

  void OnStep(const episode::StepView& step) override {
    const auto& ts = static_cast<const policy::TgState&>(step.policy_state);
    if (collect_stats_) out_->stat.Push(ts.last_input);
    const Eigen::VectorXd prev = prev_target_;
    prev_target_ = ts.prev_target;  // this step's targets, the next step's previous ones
    if (step.termination.done() && step.termination.status != core::EpisodeStatus::kSurvived) {
      out_->fell = true;
      return;
    }
    for (int i = 0; i < target_.size(); ++i) target_[i] = step.action[i].q_target_rad;
    const sim::RobotState& state = step.sim.state();
    tracked_ = FilterSpeeds(reward_, tracked_, InstantSpeeds(state), step.sim.control_dt_s());
    const RewardTerms r = StepReward(reward_, state, step.command, tracked_, target_, prev,
                                     ts.swing, ts.swing_progress, foot_r_, pairs_);
    out_->ret += r.total();
    ++out_->steps;
  }

 private:
  const RewardConfig& reward_;
  const bool collect_stats_;
  const double foot_r_;
  const std::vector<FootPair> pairs_;
  Eigen::VectorXd target_, prev_target_;
  TrackedSpeeds tracked_;  // the filter starts from rest, as the robot does
  RolloutResult* out_;
};

}  // namespace

RolloutResult Rollout(const sim::RobotModel& model, const policy::TgPolicy& tg,
                      const sim::SimulationSpec& sim_spec, uint64_t seed,
                      const episode::CommandSample& command, double duration_s,
                      const RewardConfig& reward, bool collect_stats) {
  RolloutResult out;
  out.stat = RunningStat(tg.params().num_inputs());
  episode::EpisodeSpec spec;
  spec.sim = sim_spec;
  spec.commands.kind = episode::CommandKind::kConstant;
  spec.commands.vx_m_s = command.vx_m_s;
  spec.commands.yaw_rate_rad_s = command.yaw_rate_rad_s;
  spec.duration_s = duration_s;
  RewardObserver observer(model, tg, reward, collect_stats, &out);
  const episode::EpisodeOutcome ended =
      episode::RunEpisode(model, tg, spec, seed, {.observer = &observer, .record = false});
  // a non-finite action is refused before the physics runs it: a fall all the same
  if (ended.status != core::EpisodeStatus::kSurvived) out.fell = true;
  return out;
}

}  // namespace solobench::train
