#include "harness/train/trainer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "harness/core/rng.h"
#include "harness/episode/episode.h"
#include "harness/sim/simulation.h"
#include "harness/train/parallel.h"
#include "metrics/gait.h"

namespace solobench::train {

namespace {

using Json = nlohmann::ordered_json;

sim::SimulationSpec SimSpec(const TrainConfig& c) {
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

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
double NumberOrNan(const Json& j) { return j.is_number() ? j.get<double>() : NAN; }

Json VecJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
Eigen::VectorXd JsonVec(const Json& j) {
  const auto v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Json CurveRowJson(const CurveRow& r) {
  return Json::array({r.iteration, r.mean_reward, r.max_reward, r.reward_std,
                      NumberOrNull(r.eval_reward), NumberOrNull(r.eval_survival), r.rollouts,
                      r.wall_s, r.rollouts_per_s});
}
CurveRow CurveRowFromJson(const Json& j) {
  CurveRow r;
  r.iteration = j.at(0).get<int>();
  r.mean_reward = j.at(1).get<double>();
  r.max_reward = j.at(2).get<double>();
  r.reward_std = j.at(3).get<double>();
  r.eval_reward = NumberOrNan(j.at(4));
  r.eval_survival = NumberOrNan(j.at(5));
  r.rollouts = j.at(6).get<double>();
  r.wall_s = j.at(7).get<double>();
  r.rollouts_per_s = j.at(8).get<double>();
  return r;
}

void WriteFileAtomic(const std::filesystem::path& file, const std::string& text) {
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    out << text;
  }
  std::filesystem::rename(tmp, file);
}

void WriteCurve(const std::vector<CurveRow>& curve, const std::filesystem::path& file) {
  std::ostringstream o;
  o << std::setprecision(10);
  o << "iteration,mean_reward,max_reward,reward_std,eval_reward,eval_survival,rollouts,wall_s,"
       "rollouts_per_s\n";
  auto opt = [&](double v) {
    if (std::isfinite(v)) o << v;
  };
  for (const auto& r : curve) {
    o << r.iteration << "," << r.mean_reward << "," << r.max_reward << "," << r.reward_std << ",";
    opt(r.eval_reward);
    o << ",";
    opt(r.eval_survival);
    o << "," << r.rollouts << "," << r.wall_s << "," << r.rollouts_per_s << "\n";
  }
  WriteFileAtomic(file, o.str());
}

// The fields that decide the result (everything but run length, threads and checkpointing).
Json ResultKey(const TrainConfig& c) {
  Json j = TrainConfigToJson(c);
  j.erase("iterations");
  j.erase("threads");
  j.erase("checkpoint_every");
  // Checkpoints from before the cartesian foot space have no foot_space: joint.
  if (c.foot_space == "joint") j.erase("foot_space");
  return j;
}

// The parent run of config.init_from: its best snapshot's θ, and a normalizer whose mean and
// standard deviation are that snapshot's, weighted as the parent's final sample count. A parent
// trained without the feedback bias that this run trains (bias_size values) starts it at zero.
struct Parent {
  Eigen::VectorXd theta;
  RunningStat stat;
  int iteration = 0;
  double eval_reward = NAN;
};

Parent LoadParent(const TrainConfig& c, int dim, int in_dim, int bias_size) {
  const std::string& file = c.init_from;
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("init_from: cannot read " + file);
  Json ck;
  try {
    ck = Json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("init_from: " + file + " is not JSON: " + e.what());
  }
  if (!ck.is_object() || ck.value("format", "") != "solobench-ars-checkpoint")
    throw std::invalid_argument("init_from: " + file + " is not a solobench training checkpoint");
  Parent p;
  try {
    // Both keys leave out a joint foot space (ResultKey), so a missing one reads as joint.
    const Json& theirs = ck.at("result_key");
    const Json mine = ResultKey(c);
    for (const char* field : {"robot", "gait", "variant", "foot_space"}) {
      const Json a = theirs.value(field, Json("joint")), b = mine.value(field, Json("joint"));
      if (a != b)
        throw std::invalid_argument("init_from: " + file + " was trained for " + field + " " +
                                    a.dump() + ", not " + b.dump());
    }
    const Json& best = ck.at("best");
    p.theta = JsonVec(best.at("theta"));
    p.iteration = best.at("iteration").get<int>();
    p.eval_reward = NumberOrNan(best.at("eval_reward"));
    const Eigen::VectorXd mean = JsonVec(best.at("mean")), sd = JsonVec(best.at("std"));
    if (bias_size > 0 && p.theta.size() == dim - bias_size) {
      p.theta.conservativeResize(dim);
      p.theta.tail(bias_size).setZero();
    }
    if (p.theta.size() != dim || mean.size() != in_dim || sd.size() != in_dim)
      throw std::invalid_argument("init_from: " + file + " holds " +
                                  std::to_string(p.theta.size()) + " parameters and " +
                                  std::to_string(mean.size()) + " inputs, expected " +
                                  std::to_string(dim) + " and " + std::to_string(in_dim));
    const double count = ck.at("normalizer").at("count").get<double>();
    p.stat = RunningStat(in_dim);
    p.stat.count = count;
    p.stat.sum = count * mean;
    p.stat.sum_sq = count * (sd.cwiseProduct(sd) + mean.cwiseProduct(mean));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("init_from: " + file + ": " + e.what());
  }
  return p;
}

std::string Duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(std::fmod(s, 3600) / 60));
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60),
                  static_cast<int>(std::fmod(s, 60)));
  return buf;
}

}  // namespace

int ThetaSize(const TrainConfig& c, const sim::RobotModel& model) {
  const int n = model.num_dofs();
  const int outputs = n + kNumModulations;
  return kNumTgParams + outputs * (ActorObsDim(n) + kPhaseFeatures) +
         (c.feedback_bias ? outputs : 0);
}

TgPolicyParams ParamsFromTheta(const TrainConfig& c, const sim::RobotModel& model,
                               const Eigen::VectorXd& theta, const Eigen::VectorXd& mean,
                               const Eigen::VectorXd& std) {
  if (theta.size() != ThetaSize(c, model))
    throw std::invalid_argument("theta has " + std::to_string(theta.size()) + " values, expected " +
                                std::to_string(ThetaSize(c, model)));
  const FootSpace space = ParseFootSpace(c.foot_space);
  TgPolicyParams p = DefaultTgParams(model, ParseGait(c.gait), space);
  for (const auto& [name, value] : c.tg_init) SetTgParam(&p.tg, name, value);
  if (c.gait_shape) p.shape = *c.gait_shape;
  const auto& s = c.tg_scale;
  p.tg.frequency_hz += s[0] * theta[0];
  if (space == FootSpace::kCartesian) {
    p.tg.step_m += s[1] * theta[1];
    p.tg.step_gain += s[2] * theta[2];
    p.tg.lift_m += s[3] * theta[3];
    p.tg.turn_gain += s[4] * theta[4];
  } else {
    p.tg.stride_rad += s[1] * theta[1];
    p.tg.stride_per_mps += s[2] * theta[2];
    p.tg.lift_rad += s[3] * theta[3];
    p.tg.turn_per_radps += s[4] * theta[4];
  }
  p.tg.heading_gain += s[6] * theta[6];
  p.tg.speed_kp += s[7] * theta[7];
  p.tg.speed_ki += s[8] * theta[8];
  p.tg.odometry_scale += s[10] * theta[10];
  if (model.JointIndex("waist") >= 0) {
    p.tg.waist_rad += s[5] * theta[5];
    p.tg.waist_twist_per_radps += s[9] * theta[9];
  }
  int k = kNumTgParams;
  for (int r = 0; r < p.feedback.rows(); ++r)
    for (int col = 0; col < p.feedback.cols(); ++col) p.feedback(r, col) = theta[k++];
  if (c.feedback_bias) p.feedback_bias = theta.segment(k, p.feedback.rows());
  p.obs_mean = mean;
  p.obs_std = std;
  p.kp_Nm_per_rad = c.kp_Nm_per_rad;
  p.kd_Nm_s_per_rad = c.kd_Nm_s_per_rad;
  p.feedback_scale_rad = c.feedback_scale_rad;
  return p;
}

namespace {

// Sums a rollout's reward as the episode loop runs it: the reward of every control step the
// robot survives, and the policy inputs it saw (for the observation normalizer).
class RewardObserver final : public episode::EpisodeObserver {
 public:
  RewardObserver(const sim::RobotModel& model, const TgPolicy& policy, const RewardConfig& reward,
                 bool collect_stats, RolloutResult* out)
      : reward_(reward),
        collect_stats_(collect_stats),
        foot_r_(model.spec.feet.empty() ? 0.0 : model.spec.feet[0].radius_m),
        pairs_(InPhasePairs(policy.params().gait)),
        target_(model.num_dofs()),
        out_(out) {}

  void OnReset(const sim::Simulation&, const episode::PolicyState& state) override {
    prev_target_ = static_cast<const TgState&>(state).prev_target;
  }

  void OnStep(const episode::StepView& step) override {
    const auto& ts = static_cast<const TgState&>(step.policy_state);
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

RolloutResult Rollout(const sim::RobotModel& model, const TgPolicy& policy,
                      const sim::SimulationSpec& sim_spec, uint64_t seed,
                      const episode::CommandSample& command, double duration_s,
                      const RewardConfig& reward, bool collect_stats) {
  RolloutResult out;
  out.stat = RunningStat(policy.params().num_inputs());
  episode::EpisodeSpec spec;
  spec.sim = sim_spec;
  spec.commands.kind = episode::CommandKind::kConstant;
  spec.commands.vx_m_s = command.vx_m_s;
  spec.commands.yaw_rate_rad_s = command.yaw_rate_rad_s;
  spec.duration_s = duration_s;
  RewardObserver observer(model, policy, reward, collect_stats, &out);
  const episode::EpisodeOutcome ended =
      episode::RunEpisode(model, policy, spec, seed, {.observer = &observer, .record = false});
  // a non-finite action is refused before the physics runs it: a fall all the same
  if (ended.status != core::EpisodeStatus::kSurvived) out.fell = true;
  return out;
}

TrainResult Train(const TrainConfig& c, const std::filesystem::path& robots_dir,
                  const std::filesystem::path& out_dir, bool resume, std::ostream* progress,
                  const std::atomic<bool>* cancel, const Json& provenance) {
  ValidateArsConfig(c.ars);
  const sim::RobotModel model = sim::LoadRobotModel(robots_dir, c.robot);
  const Gait gait = ParseGait(c.gait);
  (void)gait;
  const int dim = ThetaSize(c, model);
  const int in_dim = ActorObsDim(model.num_dofs()) + kPhaseFeatures;
  const sim::SimulationSpec sim_spec = SimSpec(c);
  std::filesystem::create_directories(out_dir);
  const auto ckpt_file = out_dir / "checkpoint.json";

  TrainResult res;
  res.theta = Eigen::VectorXd::Zero(dim);
  res.stat = RunningStat(in_dim);
  Eigen::VectorXd best_theta = res.theta, best_mean = Eigen::VectorXd::Zero(in_dim),
                  best_std = Eigen::VectorXd::Ones(in_dim);
  int best_iteration = 0;
  double wall_before = 0;
  const bool resumed = resume && std::filesystem::exists(ckpt_file);
  if (resumed) {
    std::ifstream in(ckpt_file);
    const Json ck = Json::parse(in);
    if (ck.at("result_key") != ResultKey(c))
      throw std::invalid_argument(ckpt_file.string() +
                                  ": checkpoint was made with different settings");
    res.theta = JsonVec(ck.at("theta"));
    res.stat = RunningStat::FromJson(ck.at("normalizer"));
    res.iteration = ck.at("iteration").get<int>();
    for (const auto& row : ck.at("curve")) res.curve.push_back(CurveRowFromJson(row));
    const auto& b = ck.at("best");
    res.best_eval = NumberOrNan(b.at("eval_reward"));
    if (std::isnan(res.best_eval)) res.best_eval = -INFINITY;
    best_theta = JsonVec(b.at("theta"));
    best_mean = JsonVec(b.at("mean"));
    best_std = JsonVec(b.at("std"));
    best_iteration = b.at("iteration").get<int>();
    wall_before = ck.value("wall_s", 0.0);
    if (res.theta.size() != dim) throw std::runtime_error("checkpoint: theta size mismatch");
    if (progress) *progress << "resuming at iteration " << res.iteration << "\n";
  } else if (resume && progress) {
    *progress << "no checkpoint in " << out_dir.string() << ": starting fresh\n";
  }
  // Loaded on resume too: the policy's provenance names the parent.
  Parent parent;
  if (!c.init_from.empty())
    parent = LoadParent(c, dim, in_dim, c.feedback_bias ? model.num_dofs() + kNumModulations : 0);
  const bool from_parent = !resumed && !c.init_from.empty();
  if (from_parent) {
    res.theta = parent.theta;
    res.stat = parent.stat;
  }
  WriteFileAtomic(out_dir / "config.json", TrainConfigToJson(c).dump(2) + "\n");

  const int n_dir = c.ars.num_directions;
  const auto t_start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  };
  const int first_iteration = res.iteration;
  double rollouts_total = res.curve.empty() ? 0 : res.curve.back().rollouts;

  auto save = [&] {
    Json ck;
    ck["format"] = "solobench-ars-checkpoint";
    ck["iteration"] = res.iteration;
    ck["result_key"] = ResultKey(c);
    ck["theta"] = VecJson(res.theta);
    ck["normalizer"] = res.stat.ToJson();
    ck["best"] = {{"iteration", best_iteration},
                  {"eval_reward", NumberOrNull(res.best_eval)},
                  {"theta", VecJson(best_theta)},
                  {"mean", VecJson(best_mean)},
                  {"std", VecJson(best_std)}};
    ck["wall_s"] = wall_before + elapsed();
    Json rows = Json::array();
    for (const auto& r : res.curve) rows.push_back(CurveRowJson(r));
    ck["curve"] = rows;
    WriteFileAtomic(ckpt_file, ck.dump() + "\n");
    WriteCurve(res.curve, out_dir / "learning_curve.csv");
    // The policy: the best evaluated snapshot (the final θ before any evaluation).
    const bool have_best = std::isfinite(res.best_eval);
    TgPolicyParams p = have_best ? ParamsFromTheta(c, model, best_theta, best_mean, best_std)
                                 : ParamsFromTheta(c, model, res.theta, res.stat.Mean(),
                                                   res.stat.Std(c.obs_min_std));
    p.provenance = {
        {"method", "ARS V2-t (Mania et al. 2018) over a PMTG policy (Iscen et al. 2018)"},
        {"trainer", "solobench train"},
        {"seed", c.seed},
        {"iteration", have_best ? best_iteration : res.iteration},
        {"iterations_run", res.iteration},
        {"eval_reward", NumberOrNull(res.best_eval)},
        {"wall_s", wall_before + elapsed()},
        {"config", TrainConfigToJson(c)}};
    if (!c.init_from.empty())
      p.provenance["parent"] = {{"checkpoint", c.init_from},
                                {"iteration", parent.iteration},
                                {"eval_reward", NumberOrNull(parent.eval_reward)}};
    for (auto it = provenance.begin(); it != provenance.end(); ++it) p.provenance[it.key()] = *it;
    if (!res.curve.empty())
      p.provenance["final_curve"] = {{"iteration", res.curve.back().iteration},
                                     {"mean_reward", res.curve.back().mean_reward},
                                     {"max_reward", res.curve.back().max_reward}};
    SaveTgPolicy(p, out_dir / "policy.json");
  };

  // Runs the held-out evaluation episodes of the current θ into row's eval columns; the best
  // evaluated snapshot becomes the policy.
  auto evaluate = [&](CurveRow* row) {
    const Eigen::VectorXd m2 = res.stat.Mean(), s2 = res.stat.Std(c.obs_min_std);
    const TgPolicy policy(ParamsFromTheta(c, model, res.theta, m2, s2), model);
    const double eval_s = c.eval_s > 0 ? c.eval_s : c.rollout_s;
    std::vector<RolloutResult> ev(c.eval_episodes);
    ParallelFor(c.eval_episodes, c.threads, [&](int e) {
      const uint64_t seed = core::DeriveSeed({c.seed, kEvalStream, static_cast<uint64_t>(e)});
      ev[e] = Rollout(model, policy, sim_spec, seed, DrawCommand(c, seed), eval_s, c.reward, false);
    });
    double sum = 0, alive = 0;
    for (const auto& r : ev) {
      sum += r.ret;
      alive += r.fell ? 0 : 1;
    }
    row->eval_reward = sum / c.eval_episodes;
    row->eval_survival = alive / c.eval_episodes;
    if (row->eval_reward > res.best_eval) {
      res.best_eval = row->eval_reward;
      best_theta = res.theta;
      best_mean = m2;
      best_std = s2;
      best_iteration = res.iteration;
    }
  };
  // A run started from a parent evaluates its start first: the snapshot to beat.
  if (from_parent && c.eval_episodes > 0) {
    CurveRow start;
    evaluate(&start);
    rollouts_total += c.eval_episodes;
    if (progress)
      *progress << "starting from " << c.init_from << " (its iteration " << parent.iteration
                << "): eval " << start.eval_reward << " (surv "
                << static_cast<int>(100 * start.eval_survival) << "%)\n"
                << std::flush;
  }

  while (res.iteration < c.iterations) {
    if (cancel && cancel->load()) break;
    const int it = res.iteration;
    const Eigen::VectorXd mean = res.stat.Mean();
    const Eigen::VectorXd sd = res.stat.Std(c.obs_min_std);
    const auto dirs = SampleDirections(c.seed, it, n_dir, dim);
    std::vector<RolloutResult> results(2 * n_dir);
    const auto t_it = std::chrono::steady_clock::now();
    ParallelFor(2 * n_dir, c.threads, [&](int job) {
      const int i = job / 2;
      const double sign = job % 2 == 0 ? 1.0 : -1.0;
      const uint64_t seed =
          core::DeriveSeed({c.seed, static_cast<uint64_t>(it), static_cast<uint64_t>(i)});
      const TgPolicy policy(
          ParamsFromTheta(c, model, res.theta + sign * c.ars.noise_std * dirs[i], mean, sd), model);
      results[job] =
          Rollout(model, policy, sim_spec, seed, DrawCommand(c, seed), c.rollout_s, c.reward, true);
    });
    std::vector<double> rp(n_dir), rm(n_dir);
    CurveRow row;
    row.max_reward = -INFINITY;
    for (int i = 0; i < n_dir; ++i) {
      rp[i] = results[2 * i].ret;
      rm[i] = results[2 * i + 1].ret;
      row.mean_reward += rp[i] + rm[i];
      row.max_reward = std::max({row.max_reward, rp[i], rm[i]});
    }
    row.mean_reward /= 2.0 * n_dir;
    res.theta = ArsStep(res.theta, dirs, rp, rm, c.ars, &row.reward_std);
    for (const auto& r : results) res.stat.Merge(r.stat);
    res.iteration = it + 1;
    row.iteration = res.iteration;
    double n_rollouts = 2.0 * n_dir;

    const bool last = res.iteration == c.iterations;
    if (c.eval_episodes > 0 && (res.iteration % c.eval_every == 0 || last)) {
      evaluate(&row);
      n_rollouts += c.eval_episodes;
    }
    const double it_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_it).count();
    rollouts_total += n_rollouts;
    row.rollouts = rollouts_total;
    row.wall_s = wall_before + elapsed();
    row.rollouts_per_s = it_s > 0 ? n_rollouts / it_s : 0;
    res.curve.push_back(row);
    if (progress) {
      const double per_it = elapsed() / (res.iteration - first_iteration);
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "iter %d/%d  mean %.2f  max %.2f  eval %s  best %.2f  rollouts/s %.1f  "
                    "elapsed %s  ETA %s\n",
                    res.iteration, c.iterations, row.mean_reward, row.max_reward,
                    std::isfinite(row.eval_reward)
                        ? (std::to_string(row.eval_reward).substr(0, 7) + " (surv " +
                           std::to_string(static_cast<int>(100 * row.eval_survival)) + "%)")
                              .c_str()
                        : "-",
                    std::isfinite(res.best_eval) ? res.best_eval : NAN, row.rollouts_per_s,
                    Duration(row.wall_s).c_str(),
                    Duration(per_it * (c.iterations - res.iteration)).c_str());
      *progress << buf << std::flush;
    }
    if (res.iteration % c.checkpoint_every == 0 || last) save();
  }
  save();
  return res;
}

}  // namespace solobench::train
