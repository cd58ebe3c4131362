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

#include "harness/episode/episode.h"
#include "harness/sim/rng.h"
#include "harness/sim/simulation.h"
#include "metrics/gait.h"

namespace solobench::train {

namespace {

using Json = nlohmann::ordered_json;

// Runs fn(0..n-1) on up to `threads` threads; rethrows the first job's exception (by index).
void ParallelFor(int n, int threads, const std::function<void(int)>& fn) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, n);
  std::vector<std::exception_ptr> errors(n);
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (int i = next++; i < n; i = next++) {
        try {
          fn(i);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    });
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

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
  sim::Rng rng(sim::DeriveSeed({rollout_seed, kCommandStream}));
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
  return j;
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

Json TrainConfigToJson(const TrainConfig& c) {
  Json j;
  j["robot"] = c.robot;
  j["gait"] = c.gait;
  j["variant"] = c.variant;
  j["seed"] = c.seed;
  j["iterations"] = c.iterations;
  j["threads"] = c.threads;
  j["ars"] = {{"method", "ARS V2-t (Mania et al. 2018): normalized observations, top-b"},
              {"num_directions", c.ars.num_directions},
              {"top_directions", c.ars.top_directions},
              {"step_size", c.ars.step_size},
              {"noise_std", c.ars.noise_std}};
  j["reward"] = RewardConfigToJson(c.reward);
  j["rollout_s"] = c.rollout_s;
  j["vx_min"] = c.vx_min;
  j["vx_max"] = c.vx_max;
  j["yaw_min"] = c.yaw_min;
  j["yaw_max"] = c.yaw_max;
  j["table_i"] = c.table_i;
  j["physics_dt_s"] = c.physics_dt_s;
  j["decimation"] = c.decimation;
  j["eval_every"] = c.eval_every;
  j["eval_episodes"] = c.eval_episodes;
  j["checkpoint_every"] = c.checkpoint_every;
  j["obs_min_std"] = c.obs_min_std;
  j["kp_Nm_per_rad"] = c.kp_Nm_per_rad;
  j["kd_Nm_s_per_rad"] = c.kd_Nm_s_per_rad;
  j["feedback_scale_rad"] = c.feedback_scale_rad;
  j["tg_scale"] = c.tg_scale;
  return j;
}

TrainConfig TrainConfigFromJson(const Json& j) {
  TrainConfig c;
  if (!j.is_object()) throw std::invalid_argument("train config must be a JSON object");
  static const std::set<std::string> known = {"robot",
                                              "gait",
                                              "variant",
                                              "seed",
                                              "iterations",
                                              "threads",
                                              "ars",
                                              "reward",
                                              "rollout_s",
                                              "vx_min",
                                              "vx_max",
                                              "yaw_min",
                                              "yaw_max",
                                              "table_i",
                                              "physics_dt_s",
                                              "decimation",
                                              "eval_every",
                                              "eval_episodes",
                                              "checkpoint_every",
                                              "obs_min_std",
                                              "kp_Nm_per_rad",
                                              "kd_Nm_s_per_rad",
                                              "feedback_scale_rad",
                                              "tg_scale"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key()))
      throw std::invalid_argument("train config: unknown key '" + it.key() + "'");
  try {
    c.robot = j.value("robot", c.robot);
    c.gait = j.value("gait", c.gait);
    c.variant = j.value("variant", c.variant);
    c.seed = j.value("seed", c.seed);
    c.iterations = j.value("iterations", c.iterations);
    c.threads = j.value("threads", c.threads);
    if (j.contains("ars")) {
      const auto& a = j["ars"];
      c.ars.num_directions = a.value("num_directions", c.ars.num_directions);
      c.ars.top_directions = a.value("top_directions", c.ars.top_directions);
      c.ars.step_size = a.value("step_size", c.ars.step_size);
      c.ars.noise_std = a.value("noise_std", c.ars.noise_std);
    }
    if (j.contains("reward")) c.reward = RewardConfigFromJson(j["reward"]);
    c.rollout_s = j.value("rollout_s", c.rollout_s);
    c.vx_min = j.value("vx_min", c.vx_min);
    c.vx_max = j.value("vx_max", c.vx_max);
    c.yaw_min = j.value("yaw_min", c.yaw_min);
    c.yaw_max = j.value("yaw_max", c.yaw_max);
    c.table_i = j.value("table_i", c.table_i);
    c.physics_dt_s = j.value("physics_dt_s", c.physics_dt_s);
    c.decimation = j.value("decimation", c.decimation);
    c.eval_every = j.value("eval_every", c.eval_every);
    c.eval_episodes = j.value("eval_episodes", c.eval_episodes);
    c.checkpoint_every = j.value("checkpoint_every", c.checkpoint_every);
    c.obs_min_std = j.value("obs_min_std", c.obs_min_std);
    c.kp_Nm_per_rad = j.value("kp_Nm_per_rad", c.kp_Nm_per_rad);
    c.kd_Nm_s_per_rad = j.value("kd_Nm_s_per_rad", c.kd_Nm_s_per_rad);
    c.feedback_scale_rad = j.value("feedback_scale_rad", c.feedback_scale_rad);
    if (j.contains("tg_scale")) {
      const auto v = j["tg_scale"].get<std::vector<double>>();
      if (v.size() != kNumTgParams)
        throw std::invalid_argument("train config: tg_scale must hold " +
                                    std::to_string(kNumTgParams) + " values, got " +
                                    std::to_string(v.size()));
      std::copy(v.begin(), v.end(), c.tg_scale.begin());
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("train config: ") + e.what());
  }
  ValidateArsConfig(c.ars);
  ParseGait(c.gait);
  if (!(c.rollout_s > 0)) throw std::invalid_argument("train config: rollout_s must be > 0");
  if (c.iterations < 0) throw std::invalid_argument("train config: iterations must be >= 0");
  if (c.eval_every < 1 || c.checkpoint_every < 1 || c.eval_episodes < 0)
    throw std::invalid_argument("train config: eval_every, checkpoint_every >= 1");
  return c;
}

int ThetaSize(const sim::RobotModel& model) {
  const int n = model.num_dofs();
  return kNumTgParams + (n + kNumModulations) * (ActorObsDim(n) + kPhaseFeatures);
}

TgPolicyParams ParamsFromTheta(const TrainConfig& c, const sim::RobotModel& model,
                               const Eigen::VectorXd& theta, const Eigen::VectorXd& mean,
                               const Eigen::VectorXd& std) {
  if (theta.size() != ThetaSize(model))
    throw std::invalid_argument("theta has " + std::to_string(theta.size()) + " values, expected " +
                                std::to_string(ThetaSize(model)));
  TgPolicyParams p = DefaultTgParams(model, ParseGait(c.gait));
  const auto& s = c.tg_scale;
  p.tg.frequency_hz += s[0] * theta[0];
  p.tg.stride_rad += s[1] * theta[1];
  p.tg.stride_per_mps += s[2] * theta[2];
  p.tg.lift_rad += s[3] * theta[3];
  p.tg.turn_per_radps += s[4] * theta[4];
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
  p.obs_mean = mean;
  p.obs_std = std;
  p.kp_Nm_per_rad = c.kp_Nm_per_rad;
  p.kd_Nm_s_per_rad = c.kd_Nm_s_per_rad;
  p.feedback_scale_rad = c.feedback_scale_rad;
  return p;
}

RolloutResult Rollout(const sim::RobotModel& model, const TgPolicy& policy,
                      const sim::SimulationSpec& sim_spec, uint64_t seed,
                      const episode::CommandSample& command, double duration_s,
                      const RewardConfig& reward, bool collect_stats) {
  RolloutResult out;
  out.stat = RunningStat(policy.params().num_inputs());
  sim::Simulation sim(model, sim_spec, seed);
  const auto state = policy.NewEpisode();
  auto& ts = static_cast<TgState&>(*state);
  const double foot_r = model.spec.feet.empty() ? 0.0 : model.spec.feet[0].radius_m;
  const long steps = std::lround(duration_s / sim.control_dt_s());
  std::vector<sim::JointCommand> action;
  Eigen::VectorXd target(model.num_dofs());
  TrackedSpeeds tracked;  // the filter starts from rest, as the robot does
  for (long k = 0; k < steps; ++k) {
    const Eigen::VectorXd prev = ts.prev_target;
    policy.Act(ts, sim.state(), command, &action);
    if (collect_stats) out.stat.Push(ts.last_input);
    for (int i = 0; i < model.num_dofs(); ++i) target[i] = action[i].q_target_rad;
    const sim::Termination t = sim.ControlStep(action);
    if (t.done() && t.status != sim::EpisodeStatus::kSurvived) {
      out.fell = true;
      break;
    }
    tracked = FilterSpeeds(reward, tracked, InstantSpeeds(sim.state()), sim.control_dt_s());
    const RewardTerms r = StepReward(reward, sim.state(), command, tracked, target, prev, ts.swing,
                                     ts.swing_progress, foot_r);
    out.ret += r.total();
    ++out.steps;
  }
  return out;
}

TrainResult Train(const TrainConfig& c, const std::filesystem::path& robots_dir,
                  const std::filesystem::path& out_dir, bool resume, std::ostream* progress,
                  const std::atomic<bool>* cancel) {
  ValidateArsConfig(c.ars);
  const sim::RobotModel model = sim::LoadRobotModel(robots_dir, c.robot);
  const Gait gait = ParseGait(c.gait);
  (void)gait;
  const int dim = ThetaSize(model);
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
  if (resume && std::filesystem::exists(ckpt_file)) {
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
    SaveTgPolicy(p, out_dir / "policy.json");
  };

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
          sim::DeriveSeed({c.seed, static_cast<uint64_t>(it), static_cast<uint64_t>(i)});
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
      const Eigen::VectorXd m2 = res.stat.Mean(), s2 = res.stat.Std(c.obs_min_std);
      const TgPolicy policy(ParamsFromTheta(c, model, res.theta, m2, s2), model);
      std::vector<RolloutResult> ev(c.eval_episodes);
      ParallelFor(c.eval_episodes, c.threads, [&](int e) {
        const uint64_t seed = sim::DeriveSeed({c.seed, kEvalStream, static_cast<uint64_t>(e)});
        ev[e] = Rollout(model, policy, sim_spec, seed, DrawCommand(c, seed), c.rollout_s, c.reward,
                        false);
      });
      double sum = 0, alive = 0;
      for (const auto& r : ev) {
        sum += r.ret;
        alive += r.fell ? 0 : 1;
      }
      row.eval_reward = sum / c.eval_episodes;
      row.eval_survival = alive / c.eval_episodes;
      n_rollouts += c.eval_episodes;
      if (row.eval_reward > res.best_eval) {
        res.best_eval = row.eval_reward;
        best_theta = res.theta;
        best_mean = m2;
        best_std = s2;
        best_iteration = res.iteration;
      }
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

EvaluationSummary Evaluate(const sim::RobotModel& model, const TgPolicyParams& params,
                           double vx_cmd, double yaw_cmd, int episodes, uint64_t seed,
                           double duration_s, int threads) {
  const TgPolicy policy(params, model);
  episode::EpisodeSpec spec;
  spec.sim.terrain.kind = sim::TerrainKind::kFlat;
  spec.sim.randomization = sim::RandomizationSpec::PaperTableI();
  spec.commands.kind = episode::CommandKind::kConstant;
  spec.commands.vx_m_s = vx_cmd;
  spec.commands.yaw_rate_rad_s = yaw_cmd;
  spec.duration_s = duration_s;
  spec.metrics.expected_gait = ToString(params.gait);
  std::vector<std::map<std::string, double>> m(episodes);
  std::vector<bool> survived(episodes);
  ParallelFor(episodes, threads, [&](int e) {
    const auto out = episode::RunEpisode(
        model, policy, spec, sim::DeriveSeed({seed, kEvalStream, 1000 + static_cast<uint64_t>(e)}));
    m[e] = out.metrics;
    survived[e] = out.status == sim::EpisodeStatus::kSurvived;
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
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "command vx %.2f m/s, yaw %.2f rad/s: survival %d/%d (%.1f %%); forward speed "
                "mean %.3f m/s (error %.3f, MAE %.3f); yaw rate mean %.3f rad/s "
                "(error %.3f, MAE %.3f); waist RMS %.3f rad; gait %s, recognised %.0f %%\n",
                s.vx_cmd, s.yaw_cmd, s.survived, s.episodes,
                s.episodes ? 100.0 * s.survived / s.episodes : 0.0, s.forward_speed_mean,
                s.forward_speed_error, s.forward_speed_mae, s.yaw_rate_mean, s.yaw_rate_error,
                s.yaw_rate_mae, s.waist_rms,
                s.majority_gait.empty() ? "-" : s.majority_gait.c_str(), 100.0 * s.gait_match);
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
