#include "reports/plots_internal.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace solobench::reports::detail {

namespace {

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

}  // namespace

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

std::vector<std::string> SweptAxes(const std::vector<AggregateRow>& rows,
                                   const std::string& column) {
  std::vector<std::string> keys;
  std::map<std::string, std::set<double>> values;
  for (const auto& r : rows) {
    if (!r.HasKey(column)) continue;
    std::istringstream words(r.Key(column));
    for (std::string w; words >> w;) {
      const size_t eq = w.find('=');
      if (eq == std::string::npos || eq == 0) continue;
      const auto x = FirstNumber(w.substr(eq + 1));
      if (!x) continue;
      const std::string key = w.substr(0, eq);
      if (!values.count(key)) keys.push_back(key);
      values[key].insert(*x);
    }
  }
  std::vector<std::string> out;
  for (const auto& k : keys)
    if (values[k].size() >= 2) out.push_back(k);
  std::stable_sort(out.begin(), out.end(), [&](const std::string& a, const std::string& b) {
    return values[a].size() > values[b].size();
  });
  return out;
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

}  // namespace solobench::reports::detail
