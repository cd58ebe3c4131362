// `solobench bench`: physics throughput of the harness against a bare Bullet loop on the same
// model, measured in the same run (the machines are noisy: compare ratios, not absolutes), and
// memory per world. A benchmark prints figures; it is not a timed test.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include "harness/cli/bench_util.h"
#include "harness/cli/cli.h"
#include "harness/policy/onnx_model.h"
#include "harness/sim/simulation.h"
#include "metrics/statistics.h"
#include "render/episode_render.h"
#include "reports/text_table.h"

namespace solobench::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct BenchOptions {
  std::vector<std::string> robots;
  std::vector<std::string> terrains{"flat", "uneven"};
  double seconds = 5;  // simulated seconds per measurement
  int repeats = 5;
  int memory_worlds = 16;
  bool markdown = false;
  bool episodes = false;
  bool render = false;
  int episode_count = 4;
};

sim::SimulationSpec MakeSpec(const std::string& terrain) {
  sim::SimulationSpec spec;
  spec.terrain.kind = sim::ParseTerrainKind(terrain);
  return spec;
}

// Harness: the full control step (PD at 1 kHz, pushes, observation, termination at 50 Hz).
double HarnessStepsPerSecond(const sim::RobotModel& model, const sim::SimulationSpec& spec,
                             double seconds) {
  sim::Simulation s(model, spec, 7);
  const auto hold = s.HoldDefaultPose();
  const long control_steps = std::lround(seconds / s.control_dt_s());
  const auto t0 = Clock::now();
  for (long k = 0; k < control_steps; ++k) s.ControlStep(hold);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return control_steps * spec.decimation / wall;
}

// Memory per world: heap grown by building n simulations and stepping each 0.5 s (contact
// caches fill on the first steps), divided by n.
double BytesPerWorld(const sim::RobotModel& model, const sim::SimulationSpec& spec, int n) {
  const double before = HeapBytes();
  std::vector<std::unique_ptr<sim::Simulation>> sims;
  for (int i = 0; i < n; ++i) {
    sims.push_back(std::make_unique<sim::Simulation>(model, spec, 100 + i));
    for (int k = 0; k < 25; ++k) sims.back()->ControlStep(sims.back()->HoldDefaultPose());
  }
  return (HeapBytes() - before) / n;
}

}  // namespace

void AddBenchCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand(
      "bench", "Physics steps/s of the harness vs a bare Bullet loop, and memory per world");
  cmd->add_option("-r,--robot", o->robots, "robots (default: all)");
  cmd->add_option("-t,--terrain", o->terrains, "terrains")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "simulated seconds per measurement")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--repeats", o->repeats, "measurements per figure (median reported)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--memory-worlds", o->memory_worlds, "worlds built for the memory figure")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--markdown", o->markdown, "print a Markdown table");
  cmd->add_flag("--render", o->render,
                "rendering instead: solo9 on uneven ground, 640x480, 450 frames, draw and MP4");
  cmd->add_flag("--episodes", o->episodes,
                "episode throughput of the full harness (solo9, 15 s) with -j1 and -j2 instead");
  cmd->add_option("--episode-count", o->episode_count, "episodes per worker count")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([&global, &exit_code, o] {
    if (o->render) {
      render::RenderBenchmark(global.robots_dir, std::filesystem::temp_directory_path(), std::cout,
                              450);
      exit_code = 0;
      return;
    }
    if (o->episodes) {
      RunEpisodeBench(global.robots_dir, o->terrains, o->episode_count, o->markdown);
      exit_code = 0;
      return;
    }
    const auto names = o->robots.empty() ? robots::ListRobots(global.robots_dir) : o->robots;
    reports::TextTable t(
        {"robot", "terrain", "bare steps/s", "harness steps/s", "harness/bare", "MB/world"});
    t.SetAlign(1, reports::TextTable::Align::kLeft);
    std::cerr << "bench: 1 thread, physics 1 kHz, " << o->seconds << " s simulated x " << o->repeats
              << " repeats per figure, medians\n";
    for (const auto& name : names) {
      const sim::RobotModel model = sim::LoadRobotModel(global.robots_dir, name);
      for (const auto& terrain : o->terrains) {
        const sim::SimulationSpec spec = MakeSpec(terrain);
        std::vector<double> bare, harness;
        for (int r = 0; r < o->repeats; ++r) {  // interleaved, so drift hits both alike
          bare.push_back(BareStepsPerSecond(model, spec, o->seconds));
          harness.push_back(HarnessStepsPerSecond(model, spec, o->seconds));
        }
        const double b = metrics::Median(bare), h = metrics::Median(harness);
        const double mb = BytesPerWorld(model, spec, o->memory_worlds) / (1024.0 * 1024.0);
        using reports::Fmt;
        t.AddRow(
            {name, terrain, Fmt("%.0f", b), Fmt("%.0f", h), Fmt("%.3f", h / b), Fmt("%.2f", mb)});
        std::cerr << "  " << name << " " << terrain << " done\n";
      }
    }
    t.Print(std::cout, o->markdown);
    // the policy's share of a control step: a [128,128,128] ELU actor with 33 inputs
    const auto actor = std::filesystem::path(SOLOBENCH_SOURCE_DIR) /
                       "tests/harness/policy/fixtures/solo9_actor.onnx";
    if (std::filesystem::exists(actor)) {
      const auto model = policy::OnnxModel::Load(actor, 33);
      std::cout << "\nONNX inference, [128,128,128] ELU MLP, 33 inputs, 1 thread: "
                << reports::Fmt("%.2f", policy::MicrosecondsPerAction(*model, 20000))
                << " µs per action (median of batch means)\n";
    }
    exit_code = 0;
  });
}

}  // namespace solobench::cli
