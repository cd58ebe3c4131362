#include "reports/plots_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "metrics/tracking.h"
#include "metrics/turning.h"

namespace solobench::reports::detail {

namespace {

// Equal x and y spans around the data, at least kMinTurningPathLength_m wide: with
// `set size ratio -1`, a robot that barely moved in one direction would otherwise give a
// degenerate range or gnuplot's "extreme aspect ratio" warning.
void SquareRange(Figure& f, const std::vector<double>& xs, const std::vector<double>& ys) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) continue;
    x0 = std::min(x0, xs[i]), x1 = std::max(x1, xs[i]);
    y0 = std::min(y0, ys[i]), y1 = std::max(y1, ys[i]);
  }
  if (!std::isfinite(x0)) return;
  const double half =
      std::max(0.5 * metrics::kMinTurningPathLength_m, 0.55 * std::max(x1 - x0, y1 - y0));
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  f.body.push_back("set xrange [" + Num(cx - half) + ":" + Num(cx + half) + "]");
  f.body.push_back("set yrange [" + Num(cy - half) + ":" + Num(cy + half) + "]");
}

}  // namespace

Figure YawRateFigure(const std::vector<TrajectorySeries>& series, const std::string& title) {
  Figure f;
  f.title = title.empty() ? "commanded vs actual yaw rate" : title;
  std::vector<std::string> items;
  std::vector<double> ys;
  for (const auto& s : series) {
    const auto* t = Column(s.table, "t_s");
    const auto* yaw = Column(s.table, "yaw_rate_rad_s");
    const auto* cmd = Column(s.table, "cmd_yaw_rate_rad_s");
    if (!t || !yaw || !cmd || t->empty()) {
      f.skipped.push_back(s.label + ": no t_s, yaw_rate_rad_s, cmd_yaw_rate_rad_s samples");
      continue;
    }
    const int i = BeginBlock(f, s.label + " (t_s yaw_rate_rad_s cmd_yaw_rate_rad_s)");
    for (size_t k = 0; k < t->size(); ++k) {
      f.data << Num((*t)[k]) << " " << Num((*yaw)[k]) << " " << Num((*cmd)[k]) << "\n";
      ys.push_back((*yaw)[k]);
      ys.push_back((*cmd)[k]);
    }
    const int colour = static_cast<int>(f.series.size()) + 1;
    const std::string src = "data index " + std::to_string(i);
    items.push_back(src + " using 1:2 with lines lw 1.5 lc " + std::to_string(colour) + " title " +
                    Quote(s.label + " actual"));
    items.push_back(src + " using 1:3 with lines lw 1.5 dt 2 lc " + std::to_string(colour) +
                    " title " + Quote(s.label + " commanded"));
    f.series.push_back(s.label);
  }
  f.body.push_back("set xlabel \"time (s)\"");
  f.body.push_back("set ylabel \"yaw rate (rad/s)\"");
  f.body.push_back("set key outside right top");
  FixDegenerateRange(f, "y", ys);
  f.body.push_back(JoinPlot(items));
  return f;
}

Figure BasePathFigure(const std::vector<TrajectorySeries>& series, double steady_start_s,
                      const std::string& title) {
  Figure f;
  f.title = title.empty() ? "base paths and fitted circles" : title;
  std::vector<std::string> items;
  std::vector<double> xs, ys;
  for (const auto& s : series) {
    const auto* t = Column(s.table, "t_s");
    const auto* x = Column(s.table, "x_m");
    const auto* y = Column(s.table, "y_m");
    if (!t || !x || !y || t->empty()) {
      f.skipped.push_back(s.label + ": no t_s, x_m, y_m samples");
      continue;
    }
    const int colour = static_cast<int>(f.series.size()) + 1;
    const int path = BeginBlock(f, s.label + " path (x_m y_m)");
    const auto* yaw = Column(s.table, "yaw_rad");
    std::vector<Eigen::Vector2d> window;
    std::vector<double> heading;
    for (size_t k = 0; k < t->size(); ++k) {
      f.data << Num((*x)[k]) << " " << Num((*y)[k]) << "\n";
      xs.push_back((*x)[k]);
      ys.push_back((*y)[k]);
      if ((*t)[k] >= steady_start_s && std::isfinite((*x)[k]) && std::isfinite((*y)[k])) {
        window.emplace_back((*x)[k], (*y)[k]);
        // the CSV's ZYX yaw is the heading (the base x axis projected on the ground)
        heading.push_back(yaw && k < yaw->size() ? (*yaw)[k] : 0.0);
      }
    }
    // the metrics' own analysis and gates (metrics::AnalyzeTurn): a circle is drawn only for
    // a path whose turning_radius_m is reported
    const metrics::TurningMetrics turn =
        metrics::AnalyzeTurn(window, metrics::UnwrapAngles(heading));
    const metrics::CircleFit& fit = turn.fit;
    const bool circle = yaw && turn.circle && fit.center_W.allFinite();
    std::string note;  // why a path has no circle drawn, in its key entry
    if (!yaw) {
      note = " (no yaw_rad column)";
    } else if (std::isnan(turn.path_length_m)) {
      note = " (no fit: path < " + Num(metrics::kMinTurningPathLength_m) + " m)";
    } else if (std::abs(turn.swept_angle_rad) < metrics::kMinSweptAngle_rad) {
      note = " (no circle: turned " + Num(turn.swept_angle_rad) + " rad)";
    } else if (!circle) {
      note = " (no circle: fit RMS " + Num(turn.fit_rms_m) + " m)";
    }
    items.push_back("data index " + std::to_string(path) + " using 1:2 with lines lw 1.5 lc " +
                    std::to_string(colour) + " title " + Quote(s.label + note));
    if (circle) {
      char radius[64];
      std::snprintf(radius, sizeof radius, "%.3g", fit.radius_m);
      const int c =
          BeginBlock(f, s.label + " fitted circle, r = " + Num(fit.radius_m) + " m, centre (" +
                            Num(fit.center_W.x()) + ", " + Num(fit.center_W.y()) + ") m (x_m y_m)");
      constexpr int kSegments = 180;
      for (int k = 0; k <= kSegments; ++k) {
        const double a = 2 * std::numbers::pi * k / kSegments;
        const double cx = fit.center_W.x() + fit.radius_m * std::cos(a);
        const double cy = fit.center_W.y() + fit.radius_m * std::sin(a);
        f.data << Num(cx) << " " << Num(cy) << "\n";
        xs.push_back(cx);
        ys.push_back(cy);
      }
      items.push_back("data index " + std::to_string(c) + " using 1:2 with lines lw 1 dt 3 lc " +
                      std::to_string(colour) + " title " +
                      Quote(s.label + " fit r = " + radius + " m"));
    }
    f.series.push_back(s.label);
  }
  f.body.push_back("set xlabel \"x (m)\"");
  f.body.push_back("set ylabel \"y (m)\"");
  f.body.push_back("set size ratio -1");
  f.body.push_back("set key outside right top");
  SquareRange(f, xs, ys);
  f.body.push_back(JoinPlot(items));
  return f;
}

}  // namespace solobench::reports::detail
