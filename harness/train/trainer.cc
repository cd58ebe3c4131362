#include "harness/train/trainer.h"
#include "harness/core/json_reader.h"
#include "harness/core/output_file.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "harness/core/rng.h"
#include "harness/train/checkpoint.h"
#include "harness/train/parallel.h"
#include "harness/train/rollout.h"

namespace solobench::train {

namespace {

using Json = nlohmann::ordered_json;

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
  const int outputs = n + policy::kNumModulations;
  return kNumTgParams + outputs * (policy::ActorObsDim(n) + policy::kPhaseFeatures) +
         (c.feedback_bias ? outputs : 0);
}

policy::TgPolicyParams ParamsFromTheta(const TrainConfig& c, const sim::RobotModel& model,
                                       const Eigen::VectorXd& theta, const Eigen::VectorXd& mean,
                                       const Eigen::VectorXd& std) {
  if (theta.size() != ThetaSize(c, model))
    throw std::invalid_argument("theta has " + std::to_string(theta.size()) + " values, expected " +
                                std::to_string(ThetaSize(c, model)));
  const policy::FootSpace space = policy::ParseFootSpace(c.foot_space);
  policy::TgPolicyParams p = policy::DefaultTgParams(model, policy::ParseGait(c.gait), space);
  for (const auto& [name, value] : c.tg_init) policy::SetTgParam(&p.tg, name, value);
  if (c.gait_shape) p.shape = *c.gait_shape;
  const auto& s = c.tg_scale;
  p.tg.frequency_hz += s[0] * theta[0];
  if (space == policy::FootSpace::kCartesian) {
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

// One training run, step by step: Start (fresh, resumed or from a parent), then Iterate until
// done, each iteration maybe evaluated and saved. The steps share the run's state, kept here.
class Trainer {
 public:
  Trainer(const TrainConfig& c, const std::filesystem::path& robots_dir,
          const std::filesystem::path& out_dir, std::ostream* progress, const Json& provenance)
      : c_(c),
        model_(sim::LoadRobotModel(robots_dir, c.robot)),
        dim_(ThetaSize(c, model_)),
        in_dim_(policy::ActorObsDim(model_.num_dofs()) + policy::kPhaseFeatures),
        sim_spec_(TrainingSimSpec(c)),
        out_dir_(out_dir),
        ckpt_file_(out_dir / "checkpoint.json"),
        progress_(progress),
        provenance_(provenance),
        best_theta_(Eigen::VectorXd::Zero(dim_)),
        best_mean_(Eigen::VectorXd::Zero(in_dim_)),
        best_std_(Eigen::VectorXd::Ones(in_dim_)) {
    policy::ParseGait(c.gait);  // throws for an unknown gait, before any file is written
    std::filesystem::create_directories(out_dir);
    res_.theta = Eigen::VectorXd::Zero(dim_);
    res_.stat = RunningStat(in_dim_);
  }

  // θ and the normalizer to start from: the checkpoint's (resume), the parent's (init_from) or
  // zero; a run from a parent evaluates its start first, the snapshot to beat.
  void Start(bool resume) {
    const bool resumed = resume && std::filesystem::exists(ckpt_file_);
    if (resumed) {
      Resume();
    } else if (resume && progress_) {
      *progress_ << "no checkpoint in " << out_dir_.string() << ": starting fresh\n";
    }
    // Loaded on resume too: the policy's provenance names the parent.
    if (!c_.init_from.empty())
      parent_ = LoadParent(c_, dim_, in_dim_,
                           c_.feedback_bias ? model_.num_dofs() + policy::kNumModulations : 0);
    const bool from_parent = !resumed && !c_.init_from.empty();
    if (from_parent) {
      res_.theta = parent_.theta;
      res_.stat = parent_.stat;
    }
    core::WriteFileAtomically(out_dir_ / "config.json", TrainConfigToJson(c_).dump(2) + "\n");
    t_start_ = std::chrono::steady_clock::now();
    first_iteration_ = res_.iteration;
    rollouts_total_ = res_.curve.empty() ? 0 : res_.curve.back().rollouts;
    if (from_parent && c_.eval_episodes > 0) {
      CurveRow start;
      Evaluate(&start);
      rollouts_total_ += c_.eval_episodes;
      if (progress_)
        *progress_ << "starting from " << c_.init_from << " (its iteration " << parent_.iteration
                   << "): eval " << start.eval_reward << " (surv "
                   << static_cast<int>(100 * start.eval_survival) << "%)\n"
                   << std::flush;
    }
  }

  bool Done() const { return res_.iteration >= c_.iterations; }

  // One ARS update from 2 · num_directions rollouts, evaluated every eval_every iterations and at
  // the last, then its curve row and progress line; saved every checkpoint_every iterations.
  void Iterate() {
    const auto t_it = std::chrono::steady_clock::now();
    CurveRow row = Update();
    double n_rollouts = 2.0 * c_.ars.num_directions;
    const bool last = res_.iteration == c_.iterations;
    if (c_.eval_episodes > 0 && (res_.iteration % c_.eval_every == 0 || last)) {
      Evaluate(&row);
      n_rollouts += c_.eval_episodes;
    }
    const double it_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_it).count();
    rollouts_total_ += n_rollouts;
    row.rollouts = rollouts_total_;
    row.wall_s = wall_before_ + Elapsed();
    row.rollouts_per_s = it_s > 0 ? n_rollouts / it_s : 0;
    res_.curve.push_back(row);
    if (progress_) *progress_ << ProgressLine(row) << std::flush;
    if (res_.iteration % c_.checkpoint_every == 0 || last) Save();
  }

  // checkpoint.json, learning_curve.csv and policy.json (the best evaluated snapshot; the
  // current θ before any evaluation).
  void Save() const {
    Json ck;
    ck["format"] = "solobench-ars-checkpoint";
    ck["iteration"] = res_.iteration;
    ck["result_key"] = ResultKey(c_);
    ck["theta"] = VecJson(res_.theta);
    ck["normalizer"] = res_.stat.ToJson();
    ck["best"] = {{"iteration", best_iteration_},
                  {"eval_reward", NumberOrNull(res_.best_eval)},
                  {"theta", VecJson(best_theta_)},
                  {"mean", VecJson(best_mean_)},
                  {"std", VecJson(best_std_)}};
    ck["wall_s"] = wall_before_ + Elapsed();
    Json rows = Json::array();
    for (const auto& r : res_.curve) rows.push_back(CurveRowJson(r));
    ck["curve"] = rows;
    core::WriteFileAtomically(ckpt_file_, ck.dump() + "\n");
    WriteCurve(res_.curve, out_dir_ / "learning_curve.csv");
    policy::SaveTgPolicy(PolicyToSave(), out_dir_ / "policy.json");
  }

  const TrainResult& result() const { return res_; }

 private:
  double Elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count();
  }

  void Resume() {
    const Json ck = core::ReadJsonFile(ckpt_file_.string());
    if (ck.at("result_key") != ResultKey(c_))
      throw std::invalid_argument(ckpt_file_.string() +
                                  ": checkpoint was made with different settings");
    res_.theta = JsonVec(ck.at("theta"));
    res_.stat = RunningStat::FromJson(ck.at("normalizer"));
    res_.iteration = ck.at("iteration").get<int>();
    for (const auto& row : ck.at("curve")) res_.curve.push_back(CurveRowFromJson(row));
    const auto& b = ck.at("best");
    res_.best_eval = NumberOrNan(b.at("eval_reward"));
    if (std::isnan(res_.best_eval)) res_.best_eval = -INFINITY;
    best_theta_ = JsonVec(b.at("theta"));
    best_mean_ = JsonVec(b.at("mean"));
    best_std_ = JsonVec(b.at("std"));
    best_iteration_ = b.at("iteration").get<int>();
    wall_before_ = ck.value("wall_s", 0.0);
    if (res_.theta.size() != dim_) throw std::runtime_error("checkpoint: theta size mismatch");
    if (progress_) *progress_ << "resuming at iteration " << res_.iteration << "\n";
  }

  // The ARS step of this iteration: both θ ± νδ_i of every direction rolled out, θ moved, the
  // normalizer fed with every input the rollouts saw.
  CurveRow Update() {
    const int it = res_.iteration, n_dir = c_.ars.num_directions;
    const Eigen::VectorXd mean = res_.stat.Mean();
    const Eigen::VectorXd sd = res_.stat.Std(c_.obs_min_std);
    const auto dirs = SampleDirections(c_.seed, it, n_dir, dim_);
    std::vector<RolloutResult> results(2 * n_dir);
    ParallelFor(2 * n_dir, c_.threads, [&](int job) {
      const int i = job / 2;
      const double sign = job % 2 == 0 ? 1.0 : -1.0;
      const uint64_t seed =
          core::DeriveSeed({c_.seed, static_cast<uint64_t>(it), static_cast<uint64_t>(i)});
      const policy::TgPolicy tg(
          ParamsFromTheta(c_, model_, res_.theta + sign * c_.ars.noise_std * dirs[i], mean, sd),
          model_);
      results[job] = Rollout(model_, tg, sim_spec_, seed, DrawCommand(c_, seed), c_.rollout_s,
                             c_.reward, true);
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
    res_.theta = ArsStep(res_.theta, dirs, rp, rm, c_.ars, &row.reward_std);
    for (const auto& r : results) res_.stat.Merge(r.stat);
    res_.iteration = it + 1;
    row.iteration = res_.iteration;
    return row;
  }

  // The held-out evaluation episodes of the current θ into row's eval columns; the best
  // evaluated snapshot becomes the policy.
  void Evaluate(CurveRow* row) {
    const Eigen::VectorXd m2 = res_.stat.Mean(), s2 = res_.stat.Std(c_.obs_min_std);
    const policy::TgPolicy tg(ParamsFromTheta(c_, model_, res_.theta, m2, s2), model_);
    const double eval_s = c_.eval_s > 0 ? c_.eval_s : c_.rollout_s;
    std::vector<RolloutResult> ev(c_.eval_episodes);
    ParallelFor(c_.eval_episodes, c_.threads, [&](int e) {
      const uint64_t seed = core::DeriveSeed({c_.seed, kEvalStream, static_cast<uint64_t>(e)});
      ev[e] = Rollout(model_, tg, sim_spec_, seed, DrawCommand(c_, seed), eval_s, c_.reward, false);
    });
    double sum = 0, alive = 0;
    for (const auto& r : ev) {
      sum += r.ret;
      alive += r.fell ? 0 : 1;
    }
    row->eval_reward = sum / c_.eval_episodes;
    row->eval_survival = alive / c_.eval_episodes;
    if (row->eval_reward > res_.best_eval) {
      res_.best_eval = row->eval_reward;
      best_theta_ = res_.theta;
      best_mean_ = m2;
      best_std_ = s2;
      best_iteration_ = res_.iteration;
    }
  }

  policy::TgPolicyParams PolicyToSave() const {
    const bool have_best = std::isfinite(res_.best_eval);
    policy::TgPolicyParams p = have_best
                                   ? ParamsFromTheta(c_, model_, best_theta_, best_mean_, best_std_)
                                   : ParamsFromTheta(c_, model_, res_.theta, res_.stat.Mean(),
                                                     res_.stat.Std(c_.obs_min_std));
    p.provenance = {
        {"method", "ARS V2-t (Mania et al. 2018) over a PMTG policy (Iscen et al. 2018)"},
        {"trainer", "solobench train"},
        {"seed", c_.seed},
        {"iteration", have_best ? best_iteration_ : res_.iteration},
        {"iterations_run", res_.iteration},
        {"eval_reward", NumberOrNull(res_.best_eval)},
        {"wall_s", wall_before_ + Elapsed()},
        {"config", TrainConfigToJson(c_)}};
    if (!c_.init_from.empty())
      p.provenance["parent"] = {{"checkpoint", c_.init_from},
                                {"iteration", parent_.iteration},
                                {"eval_reward", NumberOrNull(parent_.eval_reward)}};
    for (auto it = provenance_.begin(); it != provenance_.end(); ++it) p.provenance[it.key()] = *it;
    if (!res_.curve.empty())
      p.provenance["final_curve"] = {{"iteration", res_.curve.back().iteration},
                                     {"mean_reward", res_.curve.back().mean_reward},
                                     {"max_reward", res_.curve.back().max_reward}};
    return p;
  }

  std::string ProgressLine(const CurveRow& row) const {
    const double per_it = Elapsed() / (res_.iteration - first_iteration_);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "iter %d/%d  mean %.2f  max %.2f  eval %s  best %.2f  rollouts/s %.1f  "
                  "elapsed %s  ETA %s\n",
                  res_.iteration, c_.iterations, row.mean_reward, row.max_reward,
                  std::isfinite(row.eval_reward)
                      ? (std::to_string(row.eval_reward).substr(0, 7) + " (surv " +
                         std::to_string(static_cast<int>(100 * row.eval_survival)) + "%)")
                            .c_str()
                      : "-",
                  std::isfinite(res_.best_eval) ? res_.best_eval : NAN, row.rollouts_per_s,
                  Duration(row.wall_s).c_str(),
                  Duration(per_it * (c_.iterations - res_.iteration)).c_str());
    return buf;
  }

  const TrainConfig& c_;
  const sim::RobotModel model_;
  const int dim_, in_dim_;
  const sim::SimulationSpec sim_spec_;
  const std::filesystem::path out_dir_, ckpt_file_;
  std::ostream* progress_;
  const Json& provenance_;

  TrainResult res_;
  Eigen::VectorXd best_theta_, best_mean_, best_std_;
  int best_iteration_ = 0;
  double wall_before_ = 0;  // of the runs before a resume
  Parent parent_;
  std::chrono::steady_clock::time_point t_start_;
  int first_iteration_ = 0;
  double rollouts_total_ = 0;
};

}  // namespace

TrainResult Train(const TrainConfig& c, const std::filesystem::path& robots_dir,
                  const std::filesystem::path& out_dir, bool resume, std::ostream* progress,
                  const std::atomic<bool>* cancel, const Json& provenance) {
  ValidateArsConfig(c.ars);
  Trainer trainer(c, robots_dir, out_dir, progress, provenance);
  trainer.Start(resume);
  while (!trainer.Done()) {
    if (cancel && cancel->load()) break;
    trainer.Iterate();
  }
  trainer.Save();
  return trainer.result();
}

}  // namespace solobench::train
