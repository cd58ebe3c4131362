#include "reports/plots.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "reports/plots_internal.h"

namespace solobench::reports {

namespace {

namespace fs = std::filesystem;

using detail::BasePathFigure;
using detail::Draw;
using detail::DrawOrThrow;
using detail::Figure;
using detail::FirstNumber;
using detail::LearningFigure;
using detail::SurvivalFigure;
using detail::SweepFigure;
using detail::SweptAxes;
using detail::YawRateFigure;

// One CSV line split into fields, with "" quoting.
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

// job_hash -> trajectory file, from index.csv.
std::map<std::string, fs::path> TrajectoryIndex(const fs::path& dir) {
  std::map<std::string, fs::path> out;
  std::ifstream in(dir / "index.csv");
  if (!in) return out;
  std::string line;
  if (!std::getline(in, line)) return out;
  const auto header = SplitCsv(line);
  const auto file_col = std::find(header.begin(), header.end(), "file") - header.begin();
  const auto hash_col = std::find(header.begin(), header.end(), "job_hash") - header.begin();
  const auto n = static_cast<std::ptrdiff_t>(header.size());
  if (file_col == n || hash_col == n) return out;
  while (std::getline(in, line)) {
    const auto fields = SplitCsv(line);
    if (static_cast<std::ptrdiff_t>(fields.size()) != n) continue;
    out[fields[hash_col]] = dir / fields[file_col];
  }
  return out;
}

SeriesTable ReadTable(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  try {
    return ReadSeriesCsv(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(p.string() + ": " + e.what());
  }
}

std::string RobotVariant(const metrics::EpisodeRecord& r) {
  return r.variant.empty() || r.variant == "default" ? r.robot : r.robot + " " + r.variant;
}

}  // namespace

std::vector<fs::path> PlotResult::Files() const {
  std::vector<fs::path> out = {data, script};
  if (!svg.empty()) out.push_back(svg);
  if (!png.empty()) out.push_back(png);
  return out;
}

PlotResult PlotYawRate(const std::vector<TrajectorySeries>& series, const fs::path& dir,
                       const std::string& base, const PlotOptions& options) {
  Figure f = YawRateFigure(series, options.title);
  return DrawOrThrow(f, "PlotYawRate", dir, base, options);
}

PlotResult PlotBasePaths(const std::vector<TrajectorySeries>& series, const fs::path& dir,
                         const std::string& base, double steady_start_s,
                         const PlotOptions& options) {
  Figure f = BasePathFigure(series, steady_start_s, options.title);
  return DrawOrThrow(f, "PlotBasePaths", dir, base, options);
}

PlotResult PlotSurvival(const std::vector<AggregateRow>& rows, const std::string& condition_column,
                        const fs::path& dir, const std::string& base, const PlotOptions& options) {
  Figure f = SurvivalFigure(rows, condition_column, options.title);
  return DrawOrThrow(f, "PlotSurvival", dir, base, options);
}

PlotResult PlotSweep(const std::vector<AggregateRow>& rows, const SweepSpec& spec,
                     const fs::path& dir, const std::string& base, const PlotOptions& options) {
  Figure f = SweepFigure(rows, spec, options.title);
  return DrawOrThrow(f, "PlotSweep", dir, base, options);
}

PlotResult PlotLearningCurves(const std::vector<LearningCurve>& curves, const fs::path& dir,
                              const std::string& base, const PlotOptions& options) {
  Figure f = LearningFigure(curves, options.title);
  return DrawOrThrow(f, "PlotLearningCurves", dir, base, options);
}

namespace {

// Draws figures into one folder, keeping those that have something to show.
struct Drawer {
  const fs::path& dir;
  const PlotOptions& options;
  std::vector<PlotResult> out;
  void operator()(Figure& f, const std::string& base) {
    if (!f.series.empty()) out.push_back(Draw(f, dir, PlotFileName(base), options));
  }
};

// One scenario's survival figure and, where its conditions run along a number, one sweep
// figure per requested metric.
void ScenarioFigures(const std::string& scenario, const std::vector<metrics::EpisodeRecord>& mine,
                     const ResultPlotsRequest& request, Drawer& draw) {
  const PlotOptions& options = request.options;
  AggregateOptions by;
  // Gaits apart where the scenario runs several: a trot's survival and a crawl's are not one
  // figure's point.
  std::set<std::string> gaits;
  for (const auto& r : mine) gaits.insert(r.gait);
  by.group_by = {"robot", "variant"};
  if (gaits.size() > 1) by.group_by.push_back("gait");
  by.group_by.push_back("condition_label");
  for (const auto& m : request.sweep_metrics)
    if (m != "survival")
      if (const auto* info = metrics::FindMetric(m)) by.metrics.push_back(*info);
  if (by.metrics.empty()) by.bootstrap.resamples = 1;  // the plots show no intervals
  const auto rows = GroupBy(mine, by);
  const std::string title =
      options.title.empty() ? scenario + ": survival (mean ± std over repeats)" : options.title;
  Figure survival = SurvivalFigure(rows, "condition_label", title);
  draw(survival, "survival_" + scenario);
  // A grid over several axes labels its points "yaw=-0.4 friction=0.5": the figure runs
  // along the axis with the most values, the other axes' words joining the series names.
  // One axis, or labels without KEY=: the first number in the label.
  const std::vector<std::string> axes = SweptAxes(rows, "condition_label");
  std::string label_key;
  if (axes.size() >= 2) {
    label_key = axes.front();
  } else {
    std::set<double> xs;
    for (const auto& r : rows)
      if (const auto x = FirstNumber(r.Key("condition_label"))) xs.insert(*x);
    if (xs.size() < 2) return;
  }
  for (const auto& m : request.sweep_metrics) {
    SweepSpec spec;
    spec.metric = m;
    spec.label_key = label_key;
    Figure sweep = SweepFigure(rows, spec, options.title.empty() ? scenario + ": " + m : "");
    draw(sweep, "sweep_" + m + "_" + scenario);
  }
}

// Per (scenario, gait, condition), from the first kept trajectory of each robot and variant:
// the yaw rate against its command, and the base paths with their fitted circles.
void TrajectoryFigures(const std::vector<metrics::EpisodeRecord>& records,
                       const ResultPlotsRequest& request, Drawer& draw) {
  const auto index = TrajectoryIndex(request.trajectories_dir);
  std::vector<std::string> groups;
  std::map<std::string, std::vector<TrajectorySeries>> by_group;
  std::set<std::string> seen;
  for (const auto& r : records) {
    const auto it = index.find(r.job_hash);
    if (it == index.end() || !fs::exists(it->second)) continue;
    const std::string group = r.scenario + " " + r.gait + " " + r.condition_label;
    if (!seen.insert(group + "\n" + RobotVariant(r)).second) continue;
    if (!by_group.count(group)) groups.push_back(group);
    by_group[group].push_back({RobotVariant(r), ReadTable(it->second)});
  }
  for (const auto& group : groups) {
    const std::string title = request.options.title.empty() ? group : request.options.title;
    Figure yaw = YawRateFigure(by_group[group], title + ": commanded vs actual yaw rate");
    draw(yaw, "yaw_rate_" + group);
    Figure path = BasePathFigure(by_group[group], request.steady_start_s,
                                 title + ": base paths and fitted circles");
    draw(path, "base_path_" + group);
  }
}

}  // namespace

std::vector<PlotResult> PlotResults(const std::vector<metrics::EpisodeRecord>& records,
                                    const ResultPlotsRequest& request, const fs::path& dir) {
  Drawer draw{dir, request.options, {}};
  std::vector<std::string> scenarios;
  for (const auto& r : records)
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
  std::sort(scenarios.begin(), scenarios.end(), NaturalLess);
  for (const auto& scenario : scenarios) {
    std::vector<metrics::EpisodeRecord> mine;
    for (const auto& r : records)
      if (r.scenario == scenario) mine.push_back(r);
    ScenarioFigures(scenario, mine, request, draw);
  }
  TrajectoryFigures(records, request, draw);
  std::vector<LearningCurve> curves;
  for (const auto& [label, file] : request.learning_curves)
    if (fs::exists(file)) curves.push_back({label, ReadTable(file)});
  if (!curves.empty()) {
    Figure f = LearningFigure(curves, request.options.title);
    draw(f, "learning_curves");
  }
  return draw.out;
}

std::string PlotFileName(const std::string& text) {
  std::string out;
  bool gap = false;
  for (char c : text) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
    if (keep) {
      if (gap && !out.empty()) out += '_';
      out += c;
      gap = false;
    } else {
      gap = true;
    }
  }
  if (gap && !out.empty()) out += '_';
  return out;
}

bool GnuplotAvailable(const std::string& gnuplot) {
  return RunProcess({gnuplot, "--version"}).exit_status == 0;
}

}  // namespace solobench::reports
