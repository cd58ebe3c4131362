#include "harness/episode/episode.h"

#include <cmath>
#include <stdexcept>

namespace solobench::episode {

namespace {

metrics::TrajectorySample Sample(const sim::RobotState& s, const CommandSample& c) {
  metrics::TrajectorySample out;
  out.t_s = s.t_s;
  out.p_WR = s.p_WR;
  out.q_WR = s.q_WR;
  out.v_WB_W = s.v_WB_W;
  out.w_WB_W = s.w_WB_W;
  out.q = s.q;
  out.dq = s.dq;
  out.tau = s.tau;
  out.drive_work_j = s.drive_work_j;
  out.foot_contact = s.foot_contact;
  out.p_WF = s.p_WF;
  out.v_WF_W = s.v_WF_W;
  out.cmd_vx_m_s = c.vx_m_s;
  out.cmd_yaw_rate_rad_s = c.yaw_rate_rad_s;
  return out;
}

// A policy's NaN is the policy's divergence, not the physics': say where it appeared.
bool FiniteActions(const std::vector<sim::JointCommand>& cmd, const sim::RobotModel& model,
                   long step, std::string* why) {
  for (size_t j = 0; j < cmd.size(); ++j) {
    const auto& c = cmd[j];
    if (std::isfinite(c.q_target_rad) && std::isfinite(c.dq_target_rad_s) &&
        std::isfinite(c.kp_Nm_per_rad) && std::isfinite(c.kd_Nm_s_per_rad) &&
        std::isfinite(c.tau_ff_Nm))
      continue;
    *why = "non-finite action at control step " + std::to_string(step) + ", joint " +
           model.joints[j].name;
    return false;
  }
  return true;
}

}  // namespace

EpisodeOutcome RunEpisode(const sim::RobotModel& model, const Policy& policy,
                          const EpisodeSpec& spec, uint64_t seed, const EpisodeOptions& options) {
  if (!(spec.duration_s > 0))
    throw std::invalid_argument("duration_s must be > 0, got " + std::to_string(spec.duration_s));
  sim::SimulationSpec sim_spec = spec.sim;
  if (const auto pose = policy.default_pose_rad()) sim_spec.default_pose_rad = *pose;
  sim::Simulation sim(model, sim_spec, seed);
  CommandSource commands(spec.commands, sim.state());
  const auto state = policy.NewEpisode();

  EpisodeOutcome out;
  metrics::Trajectory& traj = out.trajectory;
  traj.control_dt_s = sim.control_dt_s();
  traj.duration_s = spec.duration_s;
  traj.mass_kg = sim.world().SimulatedMass();
  for (const auto& j : model.joints) traj.joint_names.push_back(j.name);
  traj.waist_joint = model.JointIndex("waist");
  for (const auto& f : model.spec.feet) traj.foot_names.push_back(f.link.substr(0, 2));
  const long steps = std::lround(spec.duration_s / sim.control_dt_s());
  if (options.record) traj.samples.reserve(steps + 1);

  CommandSample command = commands.At(0.0, sim.state());
  if (options.record) traj.samples.push_back(Sample(sim.state(), command));
  if (options.observer) options.observer->OnReset(sim, *state);
  std::vector<sim::JointCommand> action(model.num_dofs());
  for (long k = 0; k < steps; ++k) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      out.cancelled = true;
      break;
    }
    policy.Act(*state, sim.state(), command, &action);
    if (action.size() != static_cast<size_t>(model.num_dofs()))
      throw std::runtime_error("policy " + policy.name() + " gave " +
                               std::to_string(action.size()) + " joint commands, expected " +
                               std::to_string(model.num_dofs()));
    std::string why;
    if (!FiniteActions(action, model, k, &why)) {
      out.status = core::EpisodeStatus::kDiverged;
      out.reason = why;
      break;
    }
    const sim::Termination t = sim.ControlStep(action);
    if (options.observer) options.observer->OnStep({sim, *state, action, command, t});
    command = commands.At(sim.state().t_s, sim.state());
    if (options.record) traj.samples.push_back(Sample(sim.state(), command));
    if (t.done()) {
      out.status = t.status;
      out.reason = t.reason;
      break;
    }
  }
  if (out.status == core::EpisodeStatus::kRunning) out.status = core::EpisodeStatus::kSurvived;
  traj.status = out.status;
  traj.reason = out.reason;
  traj.end_time_s = sim.state().t_s;
  if (!out.cancelled && options.record) out.metrics = metrics::ComputeMetrics(traj, spec.metrics);
  return out;
}

}  // namespace solobench::episode
