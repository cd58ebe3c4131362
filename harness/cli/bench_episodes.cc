// `solobench bench --episodes`: episode throughput of the full harness (policy, recording,
// metrics, result store) for 15 s solo9 episodes, with 1 and 2 workers, beside the bare
// physics loop measured in the same run.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "harness/cli/bench_util.h"
#include "harness/cli/cli.h"
#include "harness/run/executor.h"
#include "metrics/statistics.h"
#include "reports/text_table.h"

namespace solobench::cli {

namespace {

struct Throughput {
  double sim_s_per_wall_s = 0;
  double episodes_per_min = 0;
  double peak_heap_mb = 0;  // heap above the start, at its highest
};

Throughput RunBatch(const std::string& robot, const std::string& terrain, int episodes, int threads,
                    const std::filesystem::path& robots_dir) {
  std::vector<run::EpisodeJob> jobs;
  for (int e = 0; e < episodes; ++e) {
    run::EpisodeJob j;
    j.index = e;
    j.scenario = "bench";
    j.robot = robot;
    j.variant = "default";
    j.policy = "pd_hold";
    j.episode = e;
    j.seed = run::EpisodeSeed(1, 0, e);
    j.spec.duration_s = 15;
    j.spec.sim.terrain.kind = sim::ParseTerrainKind(terrain);
    j.spec.sim.randomization = sim::RandomizationSpec::PaperTableI();
    run::FinalizeJob(j);
    jobs.push_back(j);
  }
  const auto db = std::filesystem::temp_directory_path() /
                  ("solobench_bench_" + std::to_string(::getpid()) + ".sqlite");
  std::filesystem::remove(db);
  Throughput t;
  {
    run::ResultStore store(db);
    const run::RunResources res = run::LoadResources(jobs, robots_dir);
    // a sampler thread tracks the heap's high-water mark during the run
    const double base = HeapBytes();
    std::atomic<bool> done{false};
    double peak = 0;
    std::thread sampler([&] {
      while (!done) {
        peak = std::max(peak, HeapBytes() - base);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
    run::RunOptions opt;
    opt.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    run::RunJobs(jobs, res, store, store.BeginRun("bench", "{}", jobs.size()), opt);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    done = true;
    sampler.join();
    t.sim_s_per_wall_s = episodes * 15.0 / wall;
    t.episodes_per_min = episodes * 60.0 / wall;
    t.peak_heap_mb = peak / (1024.0 * 1024.0);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + suffix);
  return t;
}

}  // namespace

void RunEpisodeBench(const std::filesystem::path& robots_dir,
                     const std::vector<std::string>& terrains, int episodes, bool markdown) {
  const std::string robot = "solo9";
  const sim::RobotModel model = sim::LoadRobotModel(robots_dir, robot);
  reports::TextTable t({"robot", "terrain", "bare sim s/s", "-j1 sim s/s", "-j1/bare",
                        "-j1 episodes/min", "-j2 episodes/min", "-j2/-j1", "MB/worker"});
  t.SetAlign(1, reports::TextTable::Align::kLeft);
  std::cerr << "bench --episodes: " << robot << ", 15 s episodes, Table I randomization, "
            << episodes << " per worker count; bare loop on the same model, 15 s\n";
  for (const auto& terrain : terrains) {
    // the bare loop meets the same worlds as the episodes: same randomization, same seeds
    sim::SimulationSpec spec;
    spec.terrain.kind = sim::ParseTerrainKind(terrain);
    spec.randomization = sim::RandomizationSpec::PaperTableI();
    double wall = 0;
    for (int e = 0; e < episodes; ++e)
      wall += 15.0 / (BareStepsPerSecond(model, spec, 15.0, run::EpisodeSeed(1, 0, e)) *
                      spec.physics_dt_s);
    const double bare = episodes * 15.0 / wall;
    const Throughput j1 = RunBatch(robot, terrain, episodes, 1, robots_dir);
    const Throughput j2 = RunBatch(robot, terrain, 2 * episodes, 2, robots_dir);
    using reports::Fmt;
    t.AddRow({robot, terrain, Fmt("%.1f", bare), Fmt("%.1f", j1.sim_s_per_wall_s),
              Fmt("%.3f", j1.sim_s_per_wall_s / bare), Fmt("%.1f", j1.episodes_per_min),
              Fmt("%.1f", j2.episodes_per_min),
              Fmt("%.2f", j2.episodes_per_min / j1.episodes_per_min),
              Fmt("%.1f", std::max(j1.peak_heap_mb, j2.peak_heap_mb / 2))});
    std::cerr << "  " << terrain << " done\n";
  }
  t.Print(std::cout, markdown);
}

}  // namespace solobench::cli
