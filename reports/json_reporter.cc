#include "reports/json_reporter.h"

#include <type_traits>

#include "metrics/row_schema.h"

namespace solobench::reports {

namespace {

using nlohmann::ordered_json;

// nlohmann writes NaN as null already; being explicit keeps that from depending on a setting
ordered_json Number(double value) { return std::isfinite(value) ? ordered_json(value) : nullptr; }

// metric.h declares ToString(Direction), but the JSON words are part of this schema
const char* DirectionName(metrics::Direction d) {
  switch (d) {
    case metrics::Direction::kHigherIsBetter:
      return "higher";
    case metrics::Direction::kLowerIsBetter:
      return "lower";
    case metrics::Direction::kNeither:
      break;
  }
  return "neither";
}

ordered_json Bootstrap(const BootstrapOptions& b) {
  ordered_json j;
  j["method"] = "percentile, resampling episodes, SplitMix64 restarted per interval";
  j["resamples"] = b.resamples;
  j["seed"] = b.seed;
  j["confidence"] = b.confidence;
  return j;
}

}  // namespace

ordered_json ToJson(const RunContext& c) {
  ordered_json j;
  j["solobench_version"] = c.solobench_version;
  j["git_commit"] = c.git_commit;
  j["git_dirty"] = c.git_dirty;
  j["build_type"] = c.build_type;
  j["compiler"] = c.compiler;
  j["host"] = c.host;
  j["start_time_utc"] = c.start_time_utc;
  j["command_line"] = c.command_line;
  j["scenarios"] = ordered_json::array();
  for (const auto& s : c.scenarios) {
    ordered_json e = {{"name", s.name}, {"hash", s.hash}};
    if (!s.summary_metrics.empty()) e["summary_metrics"] = s.summary_metrics;
    if (!s.paper_table.empty()) e["paper_table"] = s.paper_table;
    if (!s.paper_terrain.empty()) e["paper_terrain"] = s.paper_terrain;
    if (!s.table_note.empty()) e["table_note"] = s.table_note;
    j["scenarios"].push_back(e);
  }
  j["seeds"] = c.seeds;
  return j;
}

RunContext ContextFromJson(const nlohmann::json& j) {
  RunContext c;
  if (!j.is_object()) return c;
  c.solobench_version = j.value("solobench_version", c.solobench_version);
  c.git_commit = j.value("git_commit", c.git_commit);
  c.git_dirty = j.value("git_dirty", false);
  c.build_type = j.value("build_type", c.build_type);
  c.compiler = j.value("compiler", c.compiler);
  c.host = j.value("host", c.host);
  c.start_time_utc = j.value("start_time_utc", "");
  c.command_line = j.value("command_line", "");
  if (j.contains("scenarios") && j["scenarios"].is_array())
    for (const auto& s : j["scenarios"])
      c.scenarios.push_back({s.value("name", ""), s.value("hash", ""),
                             s.value("summary_metrics", std::vector<std::string>{}),
                             s.value("paper_table", ""), s.value("paper_terrain", ""),
                             s.value("table_note", "")});
  if (j.contains("seeds")) c.seeds = j["seeds"].get<std::vector<uint64_t>>();
  return c;
}

ordered_json ToJson(const AggregateRow& row) {
  ordered_json j;
  j["keys"] = ordered_json::object();
  for (const auto& [column, value] : row.keys) j["keys"][column] = value;
  j["episodes"] = row.episodes;
  j["repeats"] = row.repeats;
  j["status"] = {{"survived", row.status.survived},
                 {"fell", row.status.fell},
                 {"diverged", row.status.diverged},
                 {"error", row.status.error}};
  j["survival_pct"] = {{"mean", Number(row.survival_mean_pct)},
                       {"std", Number(row.survival_std_pct)},
                       {"ci_low", Number(row.survival_ci_pct.low)},
                       {"ci_high", Number(row.survival_ci_pct.high)}};
  j["metrics"] = ordered_json::object();
  for (const auto& m : row.metrics) {
    j["metrics"][m.info.name] = {{"unit", m.info.unit},
                                 {"direction", DirectionName(m.info.direction)},
                                 {"count", m.count},
                                 {"nan_count", m.nan_count},
                                 {"fell_count", m.fell_count},
                                 {"broken_count", m.broken_count},
                                 {"mean", Number(m.mean)},
                                 {"std", Number(m.std)},
                                 {"median", Number(m.median)},
                                 {"ci_low", Number(m.mean_ci.low)},
                                 {"ci_high", Number(m.mean_ci.high)}};
  }
  return j;
}

ordered_json ToJson(const metrics::EpisodeRecord& r) {
  ordered_json j;
  auto field = [&j](const char* name, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, core::EpisodeStatus>)
      j[name] = core::ToString(v);
    else if constexpr (std::is_same_v<T, double>)
      j[name] = Number(v);
    else
      j[name] = v;
  };
  metrics::VisitRowFields(r, field);
  j["metrics"] = ordered_json::object();
  for (const auto& [name, value] : r.metrics) j["metrics"][name] = Number(value);
  return j;
}

void JsonReporter::OnBegin(const RunContext& context) {
  document_ = ordered_json::object();
  document_["schema_version"] = context.schema_version;
  document_["provenance"] = ToJson(context);
  document_["tables"] = ordered_json::array();
  document_["episodes"] = ordered_json::array();
}

void JsonReporter::OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) {
  ordered_json table;
  table["title"] = title;
  table["group_by"] = GroupColumns(rows);
  table["bootstrap"] = rows.empty() ? ordered_json(nullptr) : Bootstrap(rows.front().bootstrap);
  table["aggregation_rule"] = kAggregationRule;
  table["groups"] = ordered_json::array();
  for (const auto& row : rows) table["groups"].push_back(ToJson(row));
  document_["tables"].push_back(std::move(table));
}

void JsonReporter::OnRecords(const std::vector<metrics::EpisodeRecord>& records) {
  for (const auto& r : records) document_["episodes"].push_back(ToJson(r));
}

void JsonReporter::OnEnd() {
  // invalid UTF-8 in a reason string must not lose the whole report
  out_ << document_.dump(indent_, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
       << "\n";
}

}  // namespace solobench::reports
