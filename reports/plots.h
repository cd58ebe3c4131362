// Plots: figures drawn by gnuplot from data files that stay beside them.
//
// Each plot function writes, into `dir`, BASE.dat (the numbers, blocks separated by two blank
// lines, one block per series, each headed by a "# series: LABEL" comment), BASE.gp (the script,
// with relative file names, which draws BASE.svg and BASE.png in one loop), then runs
// `gnuplot BASE.gp` in `dir`. A user restyles a figure by editing BASE.gp and running gnuplot
// again. gnuplot's warnings do not change its exit status, so anything it prints on stderr is an
// error here (std::runtime_error with the text), as is a non-zero exit status: a plot with an
// "empty y range" warning is a plot that says nothing.
//
// The figures (paper: Fig. 5 and Tables II–III):
//   PlotYawRate       commanded (dashed) and actual (solid) yaw rate over time, per series
//   PlotBasePaths     base paths (x, y), equal scale, with the fitted circles (metrics::FitCircle
//                     over t >= steady_start_s) and their radii in the key
//   PlotSurvival      survival per condition, mean ± std over repeats, bars per robot/variant
//   PlotSweep         a metric (or survival) against a swept number, one line per series
//   PlotLearningCurves  mean (solid) and best (dashed, when present) reward per iteration
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/record.h"
#include "reports/aggregate.h"
#include "reports/process.h"
#include "reports/trajectory_csv.h"

namespace solobench::reports {

struct PlotOptions {
  std::string gnuplot = "gnuplot";  // executable, found on PATH when it has no slash
  int width_px = 900;               // of both images
  int height_px = 560;
  bool svg = true;    // BASE.svg (terminal svg, fixed size)
  bool png = true;    // BASE.png (pngcairo when gnuplot has it, else png)
  std::string title;  // figure title; empty: the function's default
};

// What one call drew and wrote.
struct PlotResult {
  std::string title;                                 // as drawn
  std::filesystem::path script;                      // BASE.gp
  std::filesystem::path data;                        // BASE.dat
  std::filesystem::path svg;                         // empty when not asked for
  std::filesystem::path png;                         // empty when not asked for
  std::vector<std::string> series;                   // labels in the key, in drawing order
  std::vector<std::string> skipped;                  // series left out, each "label: why"
  std::vector<std::filesystem::path> Files() const;  // every file written
};

// One recorded episode for the trajectory figures.
struct TrajectorySeries {
  std::string label;  // key text, e.g. "solo9 default"
  SeriesTable table;  // ReadSeriesCsv of a trajectory CSV
};

// Uses t_s, yaw_rate_rad_s and cmd_yaw_rate_rad_s. Throws std::invalid_argument when no series
// has samples.
PlotResult PlotYawRate(const std::vector<TrajectorySeries>& series,
                       const std::filesystem::path& dir, const std::string& base,
                       const PlotOptions& options = {});

// Uses t_s, x_m, y_m. A series whose window is straight, holds too few points, or is shorter
// than metrics::kMinTurningPathLength_m (standing, swaying) is drawn without a circle and says so
// in its key ("straight", "no fit").
PlotResult PlotBasePaths(const std::vector<TrajectorySeries>& series,
                         const std::filesystem::path& dir, const std::string& base,
                         double steady_start_s = 0, const PlotOptions& options = {});

// Rows of one GroupBy whose keys include condition_column; the other keys, joined by spaces,
// name the series (bar colours), the condition values the clusters, in row order.
PlotResult PlotSurvival(const std::vector<AggregateRow>& rows, const std::string& condition_column,
                        const std::filesystem::path& dir, const std::string& base,
                        const PlotOptions& options = {});

struct SweepSpec {
  std::string x_column = "condition_label";  // the group column holding the swept value
  // The number read from the x column's text: after "KEY=" when label_key is set (the other
  // "k=v" words then join the series name), else the first number in the text.
  std::string label_key;
  std::string x_label;  // axis label; empty: label_key, else x_column
  // "survival" (mean ± std over repeats, %) or a metric name (mean ± std over episodes).
  std::string metric = "survival";
};

// Rows of one GroupBy whose keys include spec.x_column; one line with error bars per series
// (the other keys), points sorted by x. Rows whose x holds no number are skipped.
PlotResult PlotSweep(const std::vector<AggregateRow>& rows, const SweepSpec& spec,
                     const std::filesystem::path& dir, const std::string& base,
                     const PlotOptions& options = {});

// A training run's learning_curve.csv (columns iteration, mean_reward[, best_reward, ...]).
struct LearningCurve {
  std::string label;  // e.g. "solo9 trot"
  SeriesTable table;
};
PlotResult PlotLearningCurves(const std::vector<LearningCurve>& curves,
                              const std::filesystem::path& dir, const std::string& base,
                              const PlotOptions& options = {});

// --- a results folder's figures ---

struct ResultPlotsRequest {
  std::filesystem::path trajectories_dir;  // DIR/trajectories (index.csv); skipped when absent
  // Learning curves to draw, each (label, path of learning_curve.csv); missing files skipped.
  std::vector<std::pair<std::string, std::filesystem::path>> learning_curves;
  double steady_start_s = 0;  // window of the circle fits
  // Swept metrics drawn, per scenario, when its condition labels hold >= 2 distinct numbers.
  std::vector<std::string> sweep_metrics = {"survival"};
  PlotOptions options;
};

// Per scenario: survival per condition (by robot, variant); sweeps when the labels are numeric;
// per (scenario, gait, condition) with kept trajectories: yaw rate and base paths, one series
// per robot/variant (its first kept episode). Then the learning curves. Base names are
// "survival_SCENARIO", "sweep_METRIC_SCENARIO", "yaw_rate_SCENARIO_GAIT_CONDITION",
// "base_path_…", "learning_curves", made file-safe by PlotFileName.
std::vector<PlotResult> PlotResults(const std::vector<metrics::EpisodeRecord>& records,
                                    const ResultPlotsRequest& request,
                                    const std::filesystem::path& dir);

// Letters, digits, '.', '-' and '_' kept; every other run of characters becomes one '_'.
std::string PlotFileName(const std::string& text);

// True when `gnuplot --version` runs and exits 0.
bool GnuplotAvailable(const std::string& gnuplot = "gnuplot");

}  // namespace solobench::reports
