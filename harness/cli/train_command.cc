// `solobench train`: ARS training of a tg (PMTG) policy for one robot and gait, and
// `solobench train --evaluate POLICY`: its held-out evaluation (see harness/train/trainer.h).
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

#include "harness/cli/cli.h"
#include "harness/core/json_reader.h"
#include "harness/core/output_file.h"
#include "harness/sim/robot_model.h"
#include "harness/train/evaluation.h"
#include "harness/train/trainer.h"
#include "reports/provenance.h"

namespace solobench::cli {

namespace {

std::atomic<bool> g_train_interrupted{false};
void OnTrainSigint(int) {
  if (g_train_interrupted.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

struct TrainCliOptions {
  std::string robot, gait, out, config, evaluate;
  uint64_t seed = 0;
  int iterations = -1, threads = 0, episodes = 20;
  bool seed_set = false, resume = false;
  double duration_s = 15;
};

int Evaluate(const TrainCliOptions& o, const GlobalOptions& global) {
  const policy::TgPolicyParams p = policy::LoadTgPolicy(o.evaluate);
  const sim::RobotModel model = sim::LoadRobotModel(global.robots_dir, p.robot);
  const uint64_t seed = o.seed_set ? o.seed : 12345;
  std::cout << "evaluating " << o.evaluate << " (" << p.robot << " " << policy::ToString(p.gait)
            << "): " << o.episodes << " episodes of " << o.duration_s
            << " s per command, flat ground, Table I randomization, seed " << seed << "\n";
  for (const auto& [vx, yaw] : {std::pair{0.6, -0.4}, std::pair{0.6, 0.0}}) {
    const auto s = train::Evaluate(model, p, vx, yaw, o.episodes, seed, o.duration_s, o.threads);
    train::PrintEvaluation(s, std::cout);
  }
  return 0;
}

int Train(const TrainCliOptions& o, const GlobalOptions& global, const std::string& cmdline) {
  train::TrainConfig c;
  if (!o.config.empty()) {
    c = train::TrainConfigFromJson(core::ReadJsonFile(o.config), o.config);
  }
  if (!o.robot.empty()) c.robot = o.robot;
  if (!o.gait.empty()) c.gait = o.gait;
  if (o.seed_set) c.seed = o.seed;
  if (o.iterations >= 0) c.iterations = o.iterations;
  if (o.threads > 0) c.threads = o.threads;
  // validates the merged config
  c = train::TrainConfigFromJson(train::TrainConfigToJson(c), "train config (file and flags)");
  const std::filesystem::path out = o.out.empty()
                                        ? std::filesystem::path("train") / (c.robot + "_" + c.gait)
                                        : std::filesystem::path(o.out);
  std::filesystem::create_directories(out);
  std::cout << "training " << c.robot << " " << c.gait << " with ARS: seed " << c.seed << ", "
            << c.iterations << " iterations of " << 2 * c.ars.num_directions << " rollouts of "
            << c.rollout_s << " s, into " << out.string() << "\n"
            << std::flush;
  reports::RunContext ctx = reports::CollectProvenance(SOLOBENCH_SOURCE_DIR, {});
  if (ctx.git_commit != "unknown") {
    // Training reads the robot models and its config, and at most the parent checkpoint its
    // config names (init_from), whose folder records how that was made: the policy folders (its
    // own output among them) do not make the source dirty.
    std::vector<std::string> exclude{out.string()};
    const auto robots = std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "robots";
    std::error_code ec;
    for (const auto& robot : std::filesystem::directory_iterator(robots, ec))
      if (std::filesystem::is_directory(robot.path() / "policies"))
        exclude.push_back((robot.path() / "policies").string());
    ctx.git_dirty = reports::GitDirty(SOLOBENCH_SOURCE_DIR, exclude);
  }
  g_train_interrupted = false;
  auto old = std::signal(SIGINT, OnTrainSigint);
  const auto t0 = std::chrono::steady_clock::now();
  // Where the policy came from, beyond what the trainer knows: the source commit (dirty when
  // tracked files outside the output folder differ), the version and the command.
  const nlohmann::ordered_json provenance = {{"git_commit", ctx.git_commit},
                                             {"git_dirty", ctx.git_dirty},
                                             {"solobench_version", ctx.solobench_version},
                                             {"command", cmdline}};
  const auto res = train::Train(c, global.robots_dir, out, o.resume, &std::cout,
                                &g_train_interrupted, provenance);
  std::signal(SIGINT, old);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    // a resumed run adds its lines to the earlier ones, and the file is still replaced whole
    std::string error;
    const std::string before =
        o.resume ? core::ReadText((out / "command.txt").string(), &error) : "";
    std::ostringstream f;
    f << before << "command: " << cmdline << "\nseed: " << c.seed
      << "\niterations: " << res.iteration << "\nwall_s: " << wall
      << (o.resume ? " (this resumed part)" : "") << "\n";
    core::WriteFileAtomically(out / "command.txt", f.str());
  }
  std::cout << "done: " << res.iteration << " iterations, best eval reward " << res.best_eval
            << ", wall " << wall << " s; policy " << (out / "policy.json").string() << "\n";
  return g_train_interrupted ? 130 : 0;
}

}  // namespace

void AddTrainCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto o = std::make_shared<TrainCliOptions>();
  auto* cmd = app.add_subcommand(
      "train", "train a tg (PMTG) locomotion policy with augmented random search, or evaluate one");
  cmd->add_option("--robot", o->robot, "robot (default: the config's, solo8)");
  cmd->add_option("--gait", o->gait, "trot, leap or crawl (default: the config's, trot)");
  cmd->add_option("--seed", o->seed, "training seed (or evaluation seed)")
      ->each([o](const std::string&) { o->seed_set = true; });
  cmd->add_option("--iterations", o->iterations, "ARS iterations");
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores)");
  cmd->add_option("--out", o->out, "output folder (default: train/<robot>_<gait>)");
  cmd->add_flag("--resume", o->resume, "continue from --out's checkpoint.json");
  cmd->add_option("--config", o->config, "training config JSON (every hyperparameter)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--evaluate", o->evaluate, "evaluate this tg policy file instead of training")
      ->check(CLI::ExistingFile);
  cmd->add_option("--episodes", o->episodes, "evaluation episodes per command (default 20)");
  cmd->add_option("--duration", o->duration_s, "evaluation episode length, s (default 15)");
  cmd->callback([o, &global, &exit_code] {
    if (!o->evaluate.empty()) {
      exit_code = Evaluate(*o, global);
      return;
    }
    std::string line = "solobench train";
    if (!o->robot.empty()) line += " --robot " + o->robot;
    if (!o->gait.empty()) line += " --gait " + o->gait;
    if (o->seed_set) line += " --seed " + std::to_string(o->seed);
    if (o->iterations >= 0) line += " --iterations " + std::to_string(o->iterations);
    if (o->threads > 0) line += " --threads " + std::to_string(o->threads);
    if (!o->out.empty()) line += " --out " + o->out;
    if (o->resume) line += " --resume";
    if (!o->config.empty()) line += " --config " + o->config;
    exit_code = Train(*o, global, line);
  });
}

}  // namespace solobench::cli
