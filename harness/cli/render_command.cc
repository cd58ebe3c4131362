// `solobench render FILE`: replays episodes of a scenario and draws them (PNG stills, MP4,
// GIF, a top-down picture of the base paths). The jobs are those `solobench run` would run, so
// --job takes a job_hash from results.sqlite and the replay is that stored episode.
#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

#include "harness/cli/cli.h"
#include "harness/run/plan.h"
#include "render/episode_render.h"

namespace solobench::cli {

namespace {

struct RenderCliOptions {
  std::string file;
  std::vector<std::string> sets;
  int episode = -1;
  std::string job;
  std::vector<std::string> robots, variants, gaits, conditions;
  bool side_by_side = false;
  std::string stills;
  bool mp4 = false, gif = false, paths = false;
  // empty / 0: the scenario's `render` section decides
  double fps = 0;
  std::string size;
  std::string camera;
  std::string terrain_shading;
  std::string out;
};

bool Keep(const std::vector<std::string>& allowed, const std::string& value) {
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

std::string Safe(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  return s;
}

std::string JobLine(const run::EpisodeJob& j, size_t k) {
  std::ostringstream s;
  s << "  " << k << ": " << j.robot << "/" << j.variant << " " << j.gait
    << (j.condition_label.empty() ? "" : " [" + j.condition_label + "]") << " repeat " << j.repeat
    << " episode " << j.episode << " seed " << j.seed << " job " << j.job_hash;
  return s.str();
}

// The jobs to draw: the filtered job the options name (--job, --episode), and with
// --side-by-side every filtered job meeting the same episode (seed, condition, gait), in job
// order.
struct Chosen {
  const run::EpisodeJob* job;
  std::vector<const run::EpisodeJob*> shown;
};
Chosen ChooseJobs(const RenderCliOptions& o, const std::vector<run::EpisodeJob>& all) {
  std::vector<const run::EpisodeJob*> jobs;
  for (const auto& j : all)
    if (Keep(o.robots, j.robot) && Keep(o.variants, j.variant) && Keep(o.gaits, j.gait) &&
        Keep(o.conditions, j.condition_label))
      jobs.push_back(&j);
  if (jobs.empty()) throw std::runtime_error(o.file + ": no job matches the filters");
  const run::EpisodeJob* chosen = nullptr;
  if (!o.job.empty()) {
    // a whole hash or a prefix that names one job
    for (const auto* j : jobs) {
      if (j->job_hash.rfind(o.job, 0) != 0) continue;
      if (chosen) throw std::runtime_error("--job " + o.job + " matches several jobs");
      chosen = j;
    }
    if (!chosen)
      throw std::runtime_error("--job " + o.job + ": no job of " + o.file +
                               " (after the filters) has this hash");
  } else {
    const size_t k = o.episode < 0 ? 0 : static_cast<size_t>(o.episode);
    if (k >= jobs.size()) {
      std::string list;
      for (size_t i = 0; i < jobs.size() && i < 20; ++i) list += "\n" + JobLine(*jobs[i], i);
      throw std::runtime_error("--episode " + std::to_string(k) + ": only " +
                               std::to_string(jobs.size()) + " jobs match:" + list);
    }
    chosen = jobs[k];
  }
  // side by side: every filtered job meeting the same episode (seed, condition, gait)
  if (!o.side_by_side) return {chosen, {chosen}};
  Chosen out{chosen, {}};
  for (const auto* j : jobs)  // in job order, the chosen one among them
    if (j->seed == chosen->seed && j->condition == chosen->condition && j->gait == chosen->gait &&
        j->repeat == chosen->repeat && j->episode == chosen->episode)
      out.shown.push_back(j);
  return out;
}

// What to draw and where: the scenario's render section, with the options over it.
render::RenderRequest RequestFor(const RenderCliOptions& o, const scenario::ScenarioSpec& spec,
                                 const std::vector<const run::EpisodeJob*>& shown) {
  render::RenderRequest req;
  const scenario::RenderSection& look = spec.render;
  const std::string size_text =
      o.size.empty() ? std::to_string(look.width) + "x" + std::to_string(look.height) : o.size;
  const std::string terrain_shading =
      o.terrain_shading.empty() ? look.terrain_shading : o.terrain_shading;
  int w = 0, h = 0;
  char x = 0;
  std::istringstream size(size_text);
  if (!(size >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0)
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT such as 640x480, got " + size_text);
  req.raster.width = w;
  req.raster.height = h;
  if (terrain_shading != "height" && terrain_shading != "checker")
    throw std::invalid_argument("--terrain-shading: expected height or checker, got " +
                                terrain_shading);
  req.raster.terrain_shading = terrain_shading == "checker" ? render::TerrainShading::kChecker
                                                            : render::TerrainShading::kHeight;
  req.camera.mode = render::ParseCameraMode(o.camera.empty() ? look.camera : o.camera);
  req.fps = o.fps > 0 ? o.fps : look.fps;
  req.mp4 = o.mp4;
  req.gif = o.gif;
  req.paths = o.paths;
  if (!o.stills.empty()) {
    std::istringstream list(o.stills);
    for (std::string t; std::getline(list, t, ',');) {
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(t, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != t.size() || v < 0)
        throw std::invalid_argument("--stills: expected times in seconds such as 1,2.5, got " + t);
      req.stills_s.push_back(v);
    }
  }
  if (!req.mp4 && !req.gif && req.stills_s.empty() && !req.paths) req.mp4 = true;
  req.out_dir =
      o.out.empty() ? std::filesystem::path("renders") / spec.name : std::filesystem::path(o.out);
  std::string stem;
  for (const auto* j : shown) stem += (stem.empty() ? "" : "_vs_") + j->robot + "-" + j->variant;
  const run::EpisodeJob& chosen = *shown.front();  // they share gait, condition and episode
  stem += "_" + chosen.gait;
  if (!chosen.condition_label.empty()) stem += "_" + chosen.condition_label;
  stem += "_r" + std::to_string(chosen.repeat) + "e" + std::to_string(chosen.episode);
  req.stem = Safe(stem);
  return req;
}

int Render(const RenderCliOptions& o, const GlobalOptions& global) {
  run::PlanOptions options;
  options.sets = o.sets;
  options.robots_dir = global.robots_dir;
  const run::Plan plan = run::MakePlan({o.file}, options);
  run::ThrowIfProblems(plan);
  const Chosen choice = ChooseJobs(o, plan.jobs);
  const std::vector<const run::EpisodeJob*>& shown = choice.shown;
  const run::EpisodeJob* chosen = choice.job;
  const render::RenderRequest req = RequestFor(o, plan.scenarios.front().loaded.spec, shown);
  std::vector<render::RenderSubject> subjects;
  for (const auto* j : shown) {
    const run::JobResources r = run::ResourcesFor(*j, plan.resources);
    subjects.push_back({r.model, r.policy, j->spec, j->seed});
    std::cerr << "solobench render:" << JobLine(*j, chosen->index).substr(1) << "\n";
  }
  const render::RenderResult res = render::RenderEpisodes(subjects, req);
  for (size_t i = 0; i < res.outcomes.size(); ++i)
    std::cerr << "  " << shown[i]->robot << "/" << shown[i]->variant << ": "
              << core::ToString(res.outcomes[i].status) << " at "
              << res.outcomes[i].trajectory.end_time_s << " s"
              << (res.outcomes[i].reason.empty() ? "" : " (" + res.outcomes[i].reason + ")")
              << "\n";
  std::cerr << "  replay " << res.simulate_s << " s, drawing " << res.draw_s << " s (" << res.frames
            << " video frames)\n";
  for (const auto& f : res.written) std::cout << f.string() << "\n";
  return 0;
}

}  // namespace

void AddRenderCommand(CLI::App& app, const GlobalOptions& global, int& exit_code) {
  auto o = std::make_shared<RenderCliOptions>();
  auto* cmd = app.add_subcommand(
      "render", "Replay episodes of a scenario and draw them: PNG stills, MP4, GIF, base paths");
  cmd->add_option("file", o->file, "scenario file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", o->sets, "override a field: PATH=VALUE (as for run)");
  auto* episode = cmd->add_option("--episode", o->episode,
                                  "index into the expanded job list, after the filters (default 0)")
                      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--job", o->job, "the job with this job_hash (results.sqlite), or a prefix")
      ->excludes(episode);
  cmd->add_option("--robot", o->robots, "keep jobs of these robots");
  cmd->add_option("--variant", o->variants, "keep jobs of these variants");
  cmd->add_option("--gait", o->gaits, "keep jobs of these gaits");
  cmd->add_option("--condition", o->conditions, "keep jobs of these sweep labels (push=0.5)");
  cmd->add_flag("--side-by-side", o->side_by_side,
                "draw every filtered job of the same episode (seed) side by side");
  cmd->add_option("--stills", o->stills, "PNG stills at these times, s: 1,2.5");
  cmd->add_flag("--mp4", o->mp4, "write an MP4 (the default when nothing else is asked)");
  cmd->add_flag("--gif", o->gif, "write a GIF");
  cmd->add_flag("--paths", o->paths, "write a top-down picture of the base paths and circles");
  cmd->add_option("--fps", o->fps, "video frame rate (default: the scenario's render.fps)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--size", o->size,
                  "size of one picture, WIDTHxHEIGHT (default: the scenario's render section)");
  cmd->add_option("--camera", o->camera, "follow, fixed or top (default: the scenario's)");
  cmd->add_option("--terrain-shading", o->terrain_shading,
                  "height or checker (default: the scenario's)");
  cmd->add_option("-o,--out", o->out, "output folder (default: renders/<scenario name>)");
  cmd->callback([o, &global, &exit_code] { exit_code = Render(*o, global); });
}

}  // namespace solobench::cli
