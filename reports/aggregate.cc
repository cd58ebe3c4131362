#include "reports/aggregate.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "harness/core/rng.h"
#include "metrics/row_schema.h"
#include "metrics/statistics.h"

namespace solobench::reports {

namespace {

// The key fields a group can be made of: every text and integer field of the row schema.
std::vector<std::string> KeyColumns() {
  std::vector<std::string> names;
  const metrics::EpisodeRecord none;
  metrics::VisitRowFields(none, [&](const char* name, const auto& v) {
    if constexpr (!std::is_floating_point_v<std::decay_t<decltype(v)>>) names.push_back(name);
  });
  return names;
}

std::string Join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

std::string ConditionValue(const std::string& condition, const std::string& path) {
  const auto json = nlohmann::json::parse(condition, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded())
    throw std::invalid_argument("RecordColumn: condition is not JSON: '" + condition + "'");
  const nlohmann::json* node = &json;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!node->is_object() || !node->contains(key)) return "";
    node = &(*node)[key];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node->is_string() ? node->get<std::string>() : node->dump();
}

// A number starting at s[i] (a digit): digits with an optional ".digits" fraction.
double ReadNumber(const std::string& s, size_t& i) {
  const size_t start = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i + 1 < s.size() && s[i] == '.' && std::isdigit(static_cast<unsigned char>(s[i + 1]))) {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  }
  double value = 0;
  std::from_chars(s.data() + start, s.data() + i, value);  // locale-independent
  return value;
}

bool IsDigit(const std::string& s, size_t i) {
  return i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]));
}

struct GroupLess {
  bool operator()(const std::vector<std::string>& a, const std::vector<std::string>& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), NaturalLess);
  }
};

void CountStatus(core::EpisodeStatus status, StatusCounts& counts) {
  switch (status) {
    case core::EpisodeStatus::kSurvived:
      ++counts.survived;
      break;
    case core::EpisodeStatus::kFell:
      ++counts.fell;
      break;
    case core::EpisodeStatus::kDiverged:
      ++counts.diverged;
      break;
    case core::EpisodeStatus::kRunning:  // never stored; counted where it cannot go unseen
    case core::EpisodeStatus::kError:
      ++counts.error;
      break;
  }
}

}  // namespace

const char* const kAggregationRule =
    "Survival: mean ± std over repeats (the mean alone for one repeat); interval: Wilson's,\n"
    "over the group's episodes pooled. Metrics: mean ± std over the episodes that survived\n"
    "(n= when some are left out); phases take the circular mean and std, gait_code is not\n"
    "averaged. Episodes that fell, diverged or ended in error count in survival only; every\n"
    "row is kept.";

bool EntersMetricAggregates(core::EpisodeStatus status, const std::string& metric) {
  if (metric == "survived" || metric == "end_time_s") return true;
  return status == core::EpisodeStatus::kSurvived;
}

namespace {

AggregateRow Summarise(const std::vector<const metrics::EpisodeRecord*>& group,
                       const std::vector<metrics::MetricInfo>& infos,
                       const BootstrapOptions& bootstrap) {
  AggregateRow row;
  row.episodes = static_cast<int>(group.size());
  row.bootstrap = bootstrap;

  // survival: per-repeat rates for the paper's ±, the pooled episodes for the interval
  std::map<int, std::pair<int, int>> by_repeat;  // repeat -> (survived, episodes)
  for (const auto* r : group) {
    CountStatus(r->status, row.status);
    auto& [ok, n] = by_repeat[r->repeat];
    ok += r->status == core::EpisodeStatus::kSurvived;
    ++n;
  }
  std::vector<double> repeat_pct;
  for (const auto& [repeat, counts] : by_repeat)
    repeat_pct.push_back(100.0 * counts.first / counts.second);
  row.repeats = static_cast<int>(repeat_pct.size());
  row.survival_mean_pct = metrics::Mean(repeat_pct);
  row.survival_std_pct = repeat_pct.size() >= 2 ? metrics::StdDev(repeat_pct) : metrics::kNaN;
  const metrics::RateInterval wilson =
      metrics::WilsonInterval(row.status.survived, row.episodes, bootstrap.confidence);
  row.survival_ci_pct = {100 * wilson.low, 100 * wilson.high};

  for (const auto& info : infos) {
    MetricSummary m;
    m.info = info;
    std::vector<double> values;
    for (const auto* r : group) {
      const auto it = r->metrics.find(info.name);
      if (!EntersMetricAggregates(r->status, info.name))
        ++(r->status == core::EpisodeStatus::kFell ? m.fell_count : m.broken_count);
      else if (it == r->metrics.end() || std::isnan(it->second))
        ++m.nan_count;
      else
        values.push_back(it->second);
    }
    m.count = static_cast<int>(values.size());
    switch (metrics::ScaleOf(info.name)) {
      case metrics::Scale::kLinear:
        m.mean = metrics::Mean(values);
        m.std = values.size() >= 2 ? metrics::StdDev(values) : metrics::kNaN;
        m.median = metrics::Median(values);
        m.mean_ci = BootstrapMeanInterval(values, bootstrap);
        break;
      case metrics::Scale::kCircular:
        m.mean = metrics::CircularMeanCycle(values);
        m.std = metrics::CircularStdCycle(values);
        m.mean_ci = BootstrapCircularMeanInterval(values, bootstrap);
        break;
      case metrics::Scale::kCategorical:
        break;  // a code is not a quantity: its mean would be a category of no episode
    }
    row.metrics.push_back(std::move(m));
  }
  return row;
}

}  // namespace

const std::string& AggregateRow::Key(const std::string& column) const {
  for (const auto& [name, value] : keys)
    if (name == column) return value;
  std::vector<std::string> names;
  for (const auto& key : keys) names.push_back(key.first);
  throw std::invalid_argument("AggregateRow: no group column '" + column + "'; it has [" +
                              Join(names, ", ") + "]");
}

bool AggregateRow::HasKey(const std::string& column) const {
  return std::any_of(keys.begin(), keys.end(), [&](const auto& k) { return k.first == column; });
}

const MetricSummary* AggregateRow::FindMetric(const std::string& name) const {
  for (const auto& m : metrics)
    if (m.info.name == name) return &m;
  return nullptr;
}

std::string RecordColumn(const metrics::EpisodeRecord& r, const std::string& column) {
  std::optional<std::string> value;
  metrics::VisitRowFields(r, [&](const char* name, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, core::EpisodeStatus>) {
      if (column == name) value = core::ToString(v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (column == name) value = v;
    } else if constexpr (std::is_integral_v<T>) {
      if (column == name) value = std::to_string(v);
    }  // times are measurements, not groups
  });
  if (value) return *value;
  const std::string prefix = "condition.";
  if (column.size() > prefix.size() && column.compare(0, prefix.size(), prefix) == 0)
    return ConditionValue(r.condition, column.substr(prefix.size()));
  throw std::invalid_argument("RecordColumn: unknown column '" + column + "'; expected one of [" +
                              Join(KeyColumns(), ", ") + "] or condition.KEY");
}

std::vector<AggregateRow> GroupBy(const std::vector<metrics::EpisodeRecord>& records,
                                  const AggregateOptions& options) {
  // metric list: the caller's, or every name present, so all rows have the same columns
  std::vector<metrics::MetricInfo> infos = options.metrics;
  if (infos.empty()) {
    std::set<std::string> names;
    for (const auto& r : records)
      for (const auto& [name, value] : r.metrics) names.insert(name);
    for (const auto& name : names) infos.push_back({name, "", metrics::Direction::kNeither, ""});
  }

  std::map<std::vector<std::string>, std::vector<const metrics::EpisodeRecord*>, GroupLess> groups;
  for (const auto& r : records) {
    std::vector<std::string> key;
    for (const auto& column : options.group_by) key.push_back(RecordColumn(r, column));
    groups[key].push_back(&r);
  }

  std::vector<AggregateRow> rows;
  for (const auto& [key, group] : groups) {
    AggregateRow row = Summarise(group, infos, options.bootstrap);
    for (size_t i = 0; i < key.size(); ++i) row.keys.emplace_back(options.group_by[i], key[i]);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> GroupColumns(const std::vector<AggregateRow>& rows) {
  std::vector<std::string> columns;
  if (rows.empty()) return columns;
  for (const auto& key : rows.front().keys) columns.push_back(key.first);
  for (const auto& row : rows) {
    std::vector<std::string> these;
    for (const auto& key : row.keys) these.push_back(key.first);
    if (these != columns)
      throw std::invalid_argument("GroupColumns: rows mix groupings [" + Join(columns, ", ") +
                                  "] and [" + Join(these, ", ") + "]");
  }
  return columns;
}

std::string DefaultTitle(const std::vector<AggregateRow>& rows) {
  const auto columns = GroupColumns(rows);
  return columns.empty() ? "all episodes" : "by " + Join(columns, ", ");
}

bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a, i) && IsDigit(b, j)) {
      const double x = ReadNumber(a, i), y = ReadNumber(b, j);
      if (x != y) return x < y;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return j < b.size();  // a prefix sorts first
  return a < b;  // equal by value ("01" vs "1"): fall back so the order stays strict
}

namespace {

// The percentile interval of `statistic` over resamples of x (with replacement, SplitMix64).
template <class Statistic>
Interval BootstrapInterval(const std::vector<double>& x, const BootstrapOptions& options,
                           Statistic statistic) {
  if (options.resamples < 1)
    throw std::invalid_argument("BootstrapMeanInterval: resamples must be >= 1, got " +
                                std::to_string(options.resamples));
  if (!(options.confidence > 0 && options.confidence < 1))
    throw std::invalid_argument("BootstrapMeanInterval: confidence must be in (0, 1), got " +
                                std::to_string(options.confidence));
  if (x.empty()) return {};
  core::SplitMix64Stream rng(options.seed);
  std::vector<double> stats(static_cast<size_t>(options.resamples)), sample(x.size());
  for (double& stat : stats) {
    for (double& v : sample) v = x[rng.Below(x.size())];
    stat = statistic(sample);
  }
  const double tail = (1 - options.confidence) / 2;
  return {metrics::Quantile(stats, tail), metrics::Quantile(stats, 1 - tail)};
}

}  // namespace

Interval BootstrapMeanInterval(const std::vector<double>& x, const BootstrapOptions& options) {
  return BootstrapInterval(x, options, [](const std::vector<double>& s) {
    double sum = 0;
    for (double v : s) sum += v;
    return sum / static_cast<double>(s.size());
  });
}

Interval BootstrapCircularMeanInterval(const std::vector<double>& x,
                                       const BootstrapOptions& options) {
  const double centre = metrics::CircularMeanCycle(x);
  const Interval offsets = BootstrapInterval(x, options, [centre](const std::vector<double>& s) {
    const double d = metrics::CircularMeanCycle(s) - centre;
    return d - std::ceil(d - 0.5);  // into (−0.5, 0.5]
  });
  return {centre + offsets.low, centre + offsets.high};
}

}  // namespace solobench::reports
