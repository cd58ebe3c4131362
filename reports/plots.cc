#include "reports/plots.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "metrics/turning.h"

namespace solobench::reports {

namespace {

namespace fs = std::filesystem;

// A figure before it is drawn: the script's body (inside the terminal loop) and its data.
struct Figure {
  std::string title;
  std::vector<std::string> body;  // gnuplot commands, the last one the plot command
  std::ostringstream data;        // BASE.dat
  int blocks = 0;                 // data blocks written so far (gnuplot's `index`)
  std::vector<std::string> series;
  std::vector<std::string> skipped;
};

// A gnuplot double-quoted string literal: backslash escapes are interpreted inside.
std::string Quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A data-file comment line: no newline may escape it.
std::string Comment(const std::string& text) {
  std::string out = "# ";
  for (char c : text) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out + "\n";
}

// Starts a data block; returns its gnuplot index.
int BeginBlock(Figure& f, const std::string& what) {
  if (f.blocks > 0) f.data << "\n\n";
  f.data << Comment("series: " + what);
  return f.blocks++;
}

// gnuplot warns ("empty x range") and pads by itself when every value is equal; an explicit
// range around the value says the same without the warning.
void FixDegenerateRange(Figure& f, const char* axis, const std::vector<double>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) return;
  const double mid = 0.5 * (lo + hi);
  if (hi - lo > 1e-9 * std::max(1.0, std::fabs(mid))) return;
  const double pad = std::max(1.0, 0.1 * std::fabs(mid));
  f.body.push_back(std::string("set ") + axis + "range [" + Num(mid - pad) + ":" + Num(mid + pad) +
                   "]");
}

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

std::string JoinPlot(const std::vector<std::string>& items) {
  std::string out = "plot ";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", \\\n       " : "") + items[i];
  return out;
}

void WriteFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

PlotResult Draw(Figure& f, const fs::path& dir, const std::string& base,
                const PlotOptions& options) {
  if (base.empty() || base != PlotFileName(base))
    throw std::invalid_argument("plot base name \"" + base +
                                "\" is not file-safe (PlotFileName gives \"" + PlotFileName(base) +
                                "\")");
  if (!options.svg && !options.png)
    throw std::invalid_argument("PlotOptions: neither svg nor png asked for");
  fs::create_directories(dir);
  PlotResult r;
  r.title = f.title;
  r.series = f.series;
  r.skipped = f.skipped;
  r.script = dir / (base + ".gp");
  r.data = dir / (base + ".dat");
  WriteFile(r.data, f.data.str());

  std::string formats;
  if (options.svg) formats += "svg";
  if (options.png) formats += formats.empty() ? "png" : " png";
  const std::string size =
      std::to_string(options.width_px) + "," + std::to_string(options.height_px);
  std::ostringstream gp;
  gp << "# " << base << ".gp: written by solobench; the numbers are in " << base << ".dat.\n"
     << "# Edit and run `gnuplot " << base << ".gp` in this folder to restyle the figure.\n"
     << "set encoding utf8\n"
     << "data = " << Quote(base + ".dat") << "\n"
     << "do for [fmt in " << Quote(formats) << "] {\n"
     << "  if (fmt eq \"svg\") {\n"
     << "    set terminal svg size " << size
     << " fixed noenhanced font \"sans,12\" background \"#ffffff\"\n"
     << "  } else {\n"
     << "    if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
     << "      set terminal pngcairo size " << size
     << " noenhanced font \"sans,10\" background \"#ffffff\"\n"
     << "    } else {\n"
     << "      set terminal png size " << size << " noenhanced\n"
     << "    }\n"
     << "  }\n"
     << "  set output " << Quote(base + ".") << " . fmt\n"
     << "  set title " << Quote(f.title) << "\n"
     << "  set grid\n";
  for (const auto& line : f.body) gp << "  " << line << "\n";
  gp << "  unset output\n"
     << "}\n";
  WriteFile(r.script, gp.str());

  const ProcessResult run = RunProcess({options.gnuplot, base + ".gp"}, dir);
  if (run.exit_status != 0 || !Trim(run.err).empty())
    throw std::runtime_error("gnuplot " + r.script.string() + " failed (exit status " +
                             std::to_string(run.exit_status) + "): " + Trim(run.err));
  if (options.svg) r.svg = dir / (base + ".svg");
  if (options.png) r.png = dir / (base + ".png");
  for (const auto& p : {r.svg, r.png})
    if (!p.empty() && (!fs::exists(p) || fs::file_size(p) == 0))
      throw std::runtime_error("gnuplot " + r.script.string() + " wrote no " + p.string());
  return r;
}

PlotResult DrawOrThrow(Figure& f, const char* what, const fs::path& dir, const std::string& base,
                       const PlotOptions& options) {
  if (f.series.empty()) {
    std::string why;
    for (const auto& s : f.skipped) why += (why.empty() ? "" : "; ") + s;
    throw std::invalid_argument(std::string(what) + ": nothing to plot" +
                                (why.empty() ? "" : " (" + why + ")"));
  }
  return Draw(f, dir, base, options);
}

const std::vector<double>* Column(const SeriesTable& t, const std::string& name) {
  const auto it = t.values.find(name);
  return it == t.values.end() ? nullptr : &it->second;
}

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
    std::vector<Eigen::Vector2d> window;
    for (size_t k = 0; k < t->size(); ++k) {
      f.data << Num((*x)[k]) << " " << Num((*y)[k]) << "\n";
      xs.push_back((*x)[k]);
      ys.push_back((*y)[k]);
      if ((*t)[k] >= steady_start_s && std::isfinite((*x)[k]) && std::isfinite((*y)[k]))
        window.emplace_back((*x)[k], (*y)[k]);
    }
    // as metrics::ComputeTurning: a path shorter than kMinTurningPathLength_m is sway, not a turn
    double length_m = 0;
    for (size_t k = 1; k < window.size(); ++k) length_m += (window[k] - window[k - 1]).norm();
    const bool moved = length_m >= metrics::kMinTurningPathLength_m;
    const metrics::CircleFit fit = moved ? metrics::FitCircle(window) : metrics::CircleFit{};
    const bool circle = !fit.straight && std::isfinite(fit.radius_m) && fit.center_W.allFinite();
    std::string note = fit.straight ? " (straight)" : " (no fit)";
    if (!moved) note = " (no fit: path < " + Num(metrics::kMinTurningPathLength_m) + " m)";
    if (circle) note = "";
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

// The row's keys other than `except`, joined by spaces.
std::string SeriesName(const AggregateRow& row, const std::string& except) {
  std::string out;
  for (const auto& [column, value] : row.keys)
    if (column != except) out += (out.empty() ? "" : " ") + value;
  return out.empty() ? "all" : out;
}

void RequireColumn(const std::vector<AggregateRow>& rows, const std::string& column,
                   const char* what) {
  for (const auto& r : rows)
    if (!r.HasKey(column))
      throw std::invalid_argument(std::string(what) + ": rows have no group column \"" + column +
                                  "\"");
}

Figure SurvivalFigure(const std::vector<AggregateRow>& rows, const std::string& condition_column,
                      const std::string& title) {
  RequireColumn(rows, condition_column, "PlotSurvival");
  Figure f;
  f.title =
      title.empty() ? "survival per " + condition_column + " (mean ± std over repeats)" : title;
  std::vector<std::string> series, conditions;
  std::map<std::pair<std::string, std::string>, const AggregateRow*> cell;
  for (const auto& r : rows) {
    const std::string s = SeriesName(r, condition_column);
    const std::string& c = r.Key(condition_column);
    if (std::find(series.begin(), series.end(), s) == series.end()) series.push_back(s);
    if (std::find(conditions.begin(), conditions.end(), c) == conditions.end())
      conditions.push_back(c);
    cell[{s, c}] = &r;
  }
  BeginBlock(f, "survival_pct per condition: label, then mean std for each series");
  std::string header = "# condition";
  for (const auto& s : series) header += " | " + s + " mean std";
  f.data << Comment(header.substr(2));
  for (const auto& c : conditions) {
    f.data << Quote(c);
    for (const auto& s : series) {
      const auto it = cell.find({s, c});
      const double mean = it == cell.end() ? NAN : it->second->survival_mean_pct;
      const double std = it == cell.end() ? NAN : it->second->survival_std_pct;
      f.data << " " << Num(mean) << " " << Num(std::isfinite(std) ? std : 0.0);
    }
    f.data << "\n";
  }
  std::vector<std::string> items;
  for (size_t k = 0; k < series.size(); ++k) {
    const int col = 2 + 2 * static_cast<int>(k);
    std::string item = (k == 0 ? "data" : "''") + std::string(" using ") + std::to_string(col) +
                       ":" + std::to_string(col + 1) + (k == 0 ? ":xtic(1)" : "") + " title " +
                       Quote(series[k]);
    items.push_back(item);
    f.series.push_back(series[k]);
  }
  f.body.push_back("set style data histogram");
  f.body.push_back("set style histogram errorbars gap 1 lw 1");
  f.body.push_back("set style fill solid 0.6 border -1");
  f.body.push_back("set boxwidth 0.9");
  f.body.push_back("set yrange [0:110]");
  f.body.push_back("set ylabel \"survival (%)\"");
  f.body.push_back("set xlabel " + Quote(condition_column));
  f.body.push_back("set key outside right top");
  if (conditions.size() > 4) f.body.push_back("set xtics rotate by -30");
  if (!items.empty()) f.body.push_back(JoinPlot(items));
  return f;
}

std::optional<double> FirstNumber(const std::string& text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool sign = (c == '-' || c == '+') && i + 1 < text.size() &&
                      (std::isdigit(static_cast<unsigned char>(text[i + 1])) || text[i + 1] == '.');
    if (!sign && !std::isdigit(static_cast<unsigned char>(c))) continue;
    char* end = nullptr;
    const double v = std::strtod(text.c_str() + i, &end);
    if (end != text.c_str() + i) return v;
  }
  return std::nullopt;
}

// The swept number and what remains of the label (the other "k=v" words).
std::optional<double> SweptValue(const std::string& text, const std::string& key,
                                 std::string* rest) {
  if (key.empty()) return FirstNumber(text);
  std::istringstream words(text);
  std::optional<double> value;
  for (std::string w; words >> w;) {
    if (w.rfind(key + "=", 0) == 0) {
      value = FirstNumber(w.substr(key.size() + 1));
    } else {
      *rest += (rest->empty() ? "" : " ") + w;
    }
  }
  return value;
}

Figure SweepFigure(const std::vector<AggregateRow>& rows, const SweepSpec& spec,
                   const std::string& title) {
  RequireColumn(rows, spec.x_column, "PlotSweep");
  const bool survival = spec.metric == "survival";
  std::string unit = survival ? "%" : "";
  if (!survival)
    for (const auto& r : rows)
      if (const auto* m = r.FindMetric(spec.metric)) unit = m->info.unit;
  Figure f;
  const std::string x_label = !spec.x_label.empty()
                                  ? spec.x_label
                                  : (!spec.label_key.empty() ? spec.label_key : spec.x_column);
  f.title = title.empty() ? spec.metric + " against " + x_label : title;
  // series -> (x, mean, spread), in first-seen order
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::array<double, 3>>> points;
  for (const auto& r : rows) {
    std::string rest;
    const auto x = SweptValue(r.Key(spec.x_column), spec.label_key, &rest);
    std::string name = SeriesName(r, spec.x_column);
    if (!rest.empty()) name = (name == "all" ? "" : name + " ") + rest;
    if (!x) {
      f.skipped.push_back(name + ": no number in \"" + r.Key(spec.x_column) + "\"");
      continue;
    }
    double mean = NAN, spread = NAN;
    if (survival) {
      mean = r.survival_mean_pct, spread = r.survival_std_pct;
    } else if (const auto* m = r.FindMetric(spec.metric)) {
      mean = m->mean, spread = m->std;
    }
    if (!std::isfinite(mean)) continue;
    if (!points.count(name)) order.push_back(name);
    points[name].push_back({*x, mean, std::isfinite(spread) ? spread : 0.0});
  }
  std::vector<std::string> items;
  std::vector<double> xs, ys;
  for (const auto& name : order) {
    auto& p = points[name];
    std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
    const int i = BeginBlock(f, name + " (x mean std)");
    for (const auto& [x, mean, spread] : p) {
      f.data << Num(x) << " " << Num(mean) << " " << Num(spread) << "\n";
      xs.push_back(x);
      ys.push_back(mean - spread);
      ys.push_back(mean + spread);
    }
    items.push_back("data index " + std::to_string(i) + " using 1:2:3 with yerrorlines lw 1.5 lc " +
                    std::to_string(f.series.size() + 1) + " title " + Quote(name));
    f.series.push_back(name);
  }
  for (const auto& r : rows)
    if (!survival && !r.FindMetric(spec.metric)) {
      f.skipped.push_back(spec.metric + ": not among the rows' metrics");
      break;
    }
  f.body.push_back("set xlabel " + Quote(x_label));
  f.body.push_back("set ylabel " + Quote(spec.metric + (unit.empty() ? "" : " (" + unit + ")")));
  f.body.push_back("set key outside right top");
  f.body.push_back("set offsets graph 0.03, graph 0.03, 0, 0");
  FixDegenerateRange(f, "x", xs);
  FixDegenerateRange(f, "y", ys);
  if (!items.empty()) f.body.push_back(JoinPlot(items));
  return f;
}

Figure LearningFigure(const std::vector<LearningCurve>& curves, const std::string& title) {
  Figure f;
  f.title = title.empty() ? "learning curves" : title;
  std::vector<std::string> items;
  std::vector<double> xs, ys;
  for (const auto& c : curves) {
    const auto* it = Column(c.table, "iteration");
    const auto* mean = Column(c.table, "mean_reward");
    const auto* best = Column(c.table, "best_reward");
    if (!it || !mean || it->empty()) {
      f.skipped.push_back(c.label + ": no iteration, mean_reward samples");
      continue;
    }
    const int i = BeginBlock(f, c.label + " (iteration mean_reward best_reward)");
    for (size_t k = 0; k < it->size(); ++k) {
      f.data << Num((*it)[k]) << " " << Num((*mean)[k]) << " " << Num(best ? (*best)[k] : NAN)
             << "\n";
      xs.push_back((*it)[k]);
      ys.push_back((*mean)[k]);
      if (best) ys.push_back((*best)[k]);
    }
    const std::string colour = std::to_string(f.series.size() + 1);
    const std::string src = "data index " + std::to_string(i);
    items.push_back(src + " using 1:2 with lines lw 1.5 lc " + colour + " title " +
                    Quote(c.label + " mean reward"));
    if (best)
      items.push_back(src + " using 1:3 with lines lw 1 dt 2 lc " + colour + " title " +
                      Quote(c.label + " best reward"));
    f.series.push_back(c.label);
  }
  f.body.push_back("set xlabel \"iteration\"");
  f.body.push_back("set ylabel \"reward\"");
  f.body.push_back("set key outside right top");
  FixDegenerateRange(f, "x", xs);
  FixDegenerateRange(f, "y", ys);
  f.body.push_back(JoinPlot(items));
  return f;
}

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

std::vector<PlotResult> PlotResults(const std::vector<metrics::EpisodeRecord>& records,
                                    const ResultPlotsRequest& request, const fs::path& dir) {
  std::vector<PlotResult> out;
  const PlotOptions& options = request.options;
  auto draw = [&](Figure& f, const std::string& base) {
    if (!f.series.empty()) out.push_back(Draw(f, dir, PlotFileName(base), options));
  };

  // survival and sweeps, per scenario
  std::vector<std::string> scenarios;
  for (const auto& r : records)
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
  std::sort(scenarios.begin(), scenarios.end(), NaturalLess);
  for (const auto& scenario : scenarios) {
    std::vector<metrics::EpisodeRecord> mine;
    for (const auto& r : records)
      if (r.scenario == scenario) mine.push_back(r);
    AggregateOptions by;
    by.group_by = {"robot", "variant", "condition_label"};
    for (const auto& m : request.sweep_metrics)
      if (m != "survival")
        if (const auto* info = metrics::FindMetric(m)) by.metrics.push_back(*info);
    if (by.metrics.empty()) by.bootstrap.resamples = 1;  // the plots show no intervals
    const auto rows = GroupBy(mine, by);
    PlotOptions titled = options;
    titled.title =
        options.title.empty() ? scenario + ": survival (mean ± std over repeats)" : options.title;
    Figure survival = SurvivalFigure(rows, "condition_label", titled.title);
    draw(survival, "survival_" + scenario);
    std::set<double> xs;
    for (const auto& r : rows)
      if (const auto x = FirstNumber(r.Key("condition_label"))) xs.insert(*x);
    if (xs.size() < 2) continue;
    for (const auto& m : request.sweep_metrics) {
      SweepSpec spec;
      spec.metric = m;
      Figure sweep = SweepFigure(rows, spec, options.title.empty() ? scenario + ": " + m : "");
      draw(sweep, "sweep_" + m + "_" + scenario);
    }
  }

  // trajectory figures, per (scenario, gait, condition), first kept episode per robot/variant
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
    const std::string title = options.title.empty() ? group : options.title;
    Figure yaw = YawRateFigure(by_group[group], title + ": commanded vs actual yaw rate");
    draw(yaw, "yaw_rate_" + group);
    Figure path = BasePathFigure(by_group[group], request.steady_start_s,
                                 title + ": base paths and fitted circles");
    draw(path, "base_path_" + group);
  }

  // learning curves
  std::vector<LearningCurve> curves;
  for (const auto& [label, file] : request.learning_curves)
    if (fs::exists(file)) curves.push_back({label, ReadTable(file)});
  if (!curves.empty()) {
    Figure f = LearningFigure(curves, options.title);
    draw(f, "learning_curves");
  }
  return out;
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
