// `solobench run FILE…`: scenarios in, a results folder out (results.sqlite, reports, episode
// exports). Ctrl-C stops cleanly: finished episodes are kept and --resume continues.
#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "harness/cli/cli.h"
#include "harness/cli/run_scenarios.h"
#include "harness/core/output_file.h"
#include "harness/run/outputs.h"
#include "harness/run/plan.h"
#include "render/episode_render.h"
#include "reports/formats.h"
#include "reports/json_reporter.h"
#include "reports/provenance.h"
#include "reports/trajectory_csv.h"

namespace solobench::cli {

namespace {

std::atomic<bool> g_interrupted{false};

// Where the tables go when a caller prints its own summary instead.
std::ostream& null_stream() {
  static std::ostream sink(nullptr);
  return sink;
}

// First Ctrl-C: finish cleanly. Second: the default action (the user means it).
void OnSigint(int) {
  if (g_interrupted.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

// index.csv: which kept trajectory file belongs to which episode.
void WriteTrajectoryIndex(const std::vector<metrics::EpisodeRecord>& records,
                          const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir)) return;
  core::OutputFile index(dir / "index.csv");
  reports::WriteTrajectoryIndexHeader(index.stream());
  for (const auto& r : records)
    if (std::filesystem::exists(dir / (r.job_hash + ".csv")))
      reports::WriteTrajectoryIndexLine(r, r.job_hash + ".csv", index.stream());
  index.Commit();
}

// Renders chosen episodes into DIR/renders/: an MP4 and a still at the middle (the end, for an
// episode that did not survive: the moment it fell), named with the job hash so the HTML
// report's failed-episode gallery finds them.
void RenderChosen(const std::vector<run::EpisodeJob>& jobs,
                  const std::vector<metrics::EpisodeRecord>& records,
                  const run::RunResources& resources, const RunCliOptions& o,
                  const std::map<std::string, scenario::RenderSection>& looks,
                  const std::filesystem::path& dir) {
  std::map<std::string, const metrics::EpisodeRecord*> by_hash;
  for (const auto& r : records) by_hash[r.job_hash] = &r;
  const std::set<std::string> first = run::FirstJobsPerGroup(jobs, o.render);
  int rendered = 0;
  for (const auto& job : jobs) {
    const auto it = by_hash.find(job.job_hash);
    if (it == by_hash.end()) continue;  // not finished (interrupted)
    const bool failed = it->second->status != core::EpisodeStatus::kSurvived;
    if (!first.count(job.job_hash) && !(o.render_failed && failed)) continue;
    render::RenderRequest req;
    const scenario::RenderSection& look = looks.at(job.scenario);
    req.raster.width = look.width;
    req.raster.height = look.height;
    req.raster.terrain_shading = look.terrain_shading == "checker"
                                     ? render::TerrainShading::kChecker
                                     : render::TerrainShading::kHeight;
    req.camera.mode = render::ParseCameraMode(look.camera);
    req.fps = look.fps;
    req.out_dir = dir / "renders";
    req.stem = job.robot + "-" + job.variant + "_" + job.gait + "_r" + std::to_string(job.repeat) +
               "e" + std::to_string(job.episode) + "_" + job.job_hash.substr(0, 8);
    req.mp4 = true;
    req.stills_s = {failed ? it->second->end_time_s : 0.5 * job.spec.duration_s};
    const run::JobResources r = run::ResourcesFor(job, resources);
    render::RenderEpisodes({{r.model, r.policy, job.spec, job.seed}}, req);
    ++rendered;
  }
  if (rendered)
    std::cerr << "rendered " << rendered << " episodes into " << (dir / "renders").string() << "\n";
}

// A run with broken episodes never passes silently: exit 1 and say how many and why.
int ReportErrorEpisodes(const std::vector<metrics::EpisodeRecord>& records,
                        const std::filesystem::path& dir) {
  size_t errors = 0;
  const metrics::EpisodeRecord* first = nullptr;
  for (const auto& r : records) {
    if (r.status != core::EpisodeStatus::kError) continue;
    if (!first) first = &r;
    ++errors;
  }
  if (errors == 0) return kExitOk;
  std::cerr << "solobench run: " << errors << " of " << records.size()
            << " episodes ended in error (first: " << first->robot << " " << first->variant << " "
            << first->gait << " " << first->condition_label << ": " << first->reason
            << "); their rows are in " << (dir / "results.sqlite").string() << "\n";
  return kExitFailed;
}

// What the planned scenarios say about the outputs: provenance, formats, grouping, looks.
struct RunOutputs {
  reports::RunContext context;
  std::vector<std::string> formats;
  std::vector<std::string> group_by;
  std::map<std::string, scenario::RenderSection> looks;  // per scenario name
};

RunOutputs OutputsOf(const run::Plan& plan, const RunCliOptions& o,
                     const std::vector<std::string>& argv) {
  RunOutputs r;
  r.context = reports::CollectProvenance(SOLOBENCH_SOURCE_DIR, argv);
  for (const run::PlannedScenario& planned : plan.scenarios) {
    const scenario::LoadedScenario& loaded = planned.loaded;
    const scenario::OutputSpec& outputs = loaded.spec.outputs;
    r.context.scenarios.push_back({loaded.spec.name, planned.hash, outputs.summary_metrics,
                                   outputs.paper_table.table, outputs.paper_table.terrain,
                                   outputs.table_note});
    r.looks[loaded.spec.name] = loaded.spec.render;
    r.context.seeds.push_back(loaded.spec.seed);
    for (const auto& f : outputs.formats) r.formats.push_back(reports::CanonicalFormat(f));
    if (r.group_by.empty()) {
      if (o.files.size() > 1) r.group_by.push_back("scenario");
      for (const auto k : loaded.spec.outputs.group_by) {
        const std::string key = scenario::GroupKeyNames()[static_cast<size_t>(k)];
        r.group_by.push_back(key == "condition" ? "condition_label" : key);
      }
    }
  }
  if (!o.formats.empty()) r.formats = reports::ParseFormats(o.formats);
  return r;
}

// The episodes on every worker, Ctrl-C handled; a run that throws marks itself failed (its
// stored rows stay, and --resume and the reports know), then rethrows.
run::RunSummary RunEpisodes(const run::Plan& plan, run::ResultStore& store, int64_t run_id,
                            const run::RunOptions& ro) {
  std::signal(SIGINT, OnSigint);
  run::RunSummary summary;
  try {
    summary = run::RunJobs(plan.jobs, plan.resources, store, run_id, ro);
  } catch (...) {
    try {
      store.EndRun(run_id, "failed");
    } catch (const std::exception&) {  // the store itself may be what failed
    }
    throw;
  }
  std::signal(SIGINT, SIG_DFL);
  store.EndRun(run_id, summary.interrupted ? "interrupted" : "complete");
  if (summary.skipped) std::cerr << summary.skipped << " episodes were already stored\n";
  return summary;
}

}  // namespace

int RunScenarios(const RunCliOptions& o, const GlobalOptions& global,
                 const std::vector<std::string>& argv, RunOutcome* outcome) {
  run::PlanOptions plan_options;
  plan_options.sets = o.sets;
  plan_options.robots_dir = global.robots_dir;
  plan_options.expand.episodes_override = o.episodes;
  if (!o.shard.empty()) run::ParseShard(o.shard, &plan_options.expand);

  // plan everything first: a bad file fails now, with every problem listed
  const run::Plan plan = run::MakePlan({o.files.begin(), o.files.end()}, plan_options);
  run::ThrowIfProblems(plan);
  const std::vector<run::EpisodeJob>& jobs = plan.jobs;
  const RunOutputs outputs = OutputsOf(plan, o, argv);
  const std::filesystem::path dir =
      o.out.empty() ? std::filesystem::path("results") / outputs.context.scenarios.front().name
                    : std::filesystem::path(o.out);
  const auto db = dir / "results.sqlite";
  if (std::filesystem::exists(db) && !o.resume)
    throw std::runtime_error(db.string() +
                             " exists: add --resume to continue that run, or choose another --out");
  core::CreateDirectories(dir);

  run::ResultStore store(db);
  const int64_t run_id = store.BeginRun(outputs.context.command_line,
                                        reports::ToJson(outputs.context).dump(), jobs.size());
  run::RunOptions ro;
  ro.threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  ro.cancel = &g_interrupted;
  ro.progress = &std::cerr;
  ro.interactive = run::Progress::InteractiveStderr();
  ro.keep_trajectories = run::FirstJobsPerGroup(jobs, o.trajectories);
  ro.trajectory_dir = dir / "trajectories";
  std::cerr << "solobench run: " << jobs.size() << " episodes on " << ro.threads << " threads -> "
            << db.string() << "\n";
  const run::RunSummary summary = RunEpisodes(plan, store, run_id, ro);

  // reports cover this run's jobs: everything stored for them, resumed ones included
  std::set<std::string> mine;
  for (const auto& j : jobs) mine.insert(j.job_hash);
  std::vector<metrics::EpisodeRecord> records;
  for (auto& r : store.Records())
    if (mine.count(r.job_hash)) records.push_back(std::move(r));
  WriteTrajectoryIndex(records, ro.trajectory_dir);
  if (o.render > 0 || o.render_failed)
    RenderChosen(jobs, records, plan.resources, o, outputs.looks, dir);
  run::OutputRequest req;
  req.dir = dir;
  req.formats = outputs.formats;
  req.group_by = outputs.group_by;
  req.run_provenance = store.RunProvenance();
  req.robots_dir = global.robots_dir;
  req.planned_episodes = jobs.size();
  const auto written =
      run::WriteOutputs(records, outputs.context, req, o.quiet_tables ? null_stream() : std::cout);
  std::cerr << "wrote";
  for (const auto& p : written) std::cerr << " " << p.filename().string();
  std::cerr << " in " << dir.string() << "\n";
  const int code = summary.interrupted ? kExitInterrupted : ReportErrorEpisodes(records, dir);
  if (outcome) {
    outcome->records = std::move(records);
    outcome->dir = dir;
  }
  return code;
}

void AddRunCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto o = std::make_shared<RunCliOptions>();
  auto* cmd =
      app.add_subcommand("run", "Run scenarios: episodes on all cores into a results folder");
  cmd->add_option("files", o->files, "scenario files")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", o->out, "results folder (default: results/<scenario name>)");
  cmd->add_option("-j,--jobs", o->threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", o->sets, "override a field: PATH=VALUE (JSON pointer or dotted path)");
  cmd->add_option("--episodes", o->episodes, "episodes per repeat instead of the scenario's")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", o->resume, "continue the run in --out, skipping stored episodes");
  cmd->add_option("--shard", o->shard, "run only shard i of N (i/N), for job arrays");
  cmd->add_option("--format", o->formats,
                  "report formats, comma-separated: md,csv,json,tex,html,junit");
  cmd->add_option("--render", o->render,
                  "render the first N episodes of each group into DIR/renders/ (MP4 + still)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--render-failed", o->render_failed,
                "render every episode that did not survive (still at the moment it ended)");
  cmd->add_option("--trajectories", o->trajectories,
                  "episodes per group whose series go to DIR/trajectories/ (plots, renders)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o, &global, &exit_code, cmd] {
    std::vector<std::string> argv = {"solobench", "run"};
    for (const auto& a : cmd->remaining()) argv.push_back(a);
    for (const auto& f : o->files) argv.push_back(f);
    for (const auto& s : o->sets) argv.push_back("--set=" + s);
    if (o->resume) argv.push_back("--resume");
    if (!o->out.empty()) argv.push_back("--out=" + o->out);
    if (!o->shard.empty()) argv.push_back("--shard=" + o->shard);
    if (o->episodes) argv.push_back("--episodes=" + std::to_string(o->episodes));
    exit_code = RunScenarios(*o, global, argv, nullptr);
  });
}

}  // namespace solobench::cli
