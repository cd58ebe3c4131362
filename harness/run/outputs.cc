#include "harness/run/outputs.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "harness/core/output_file.h"
#include "metrics/metric.h"
#include "reports/csv_reporter.h"
#include "reports/html_report.h"
#include "reports/json_reporter.h"
#include "reports/junit_reporter.h"
#include "reports/latex_reporter.h"
#include "reports/markdown_reporter.h"

namespace solobench::run {

namespace {

// Columns that make a readable table; the CSV and JSON files carry every metric.
const std::vector<std::string> kTableMetrics = {
    "yaw_rate_mean_rad_s",    "yaw_rate_error_rad_s",    "yaw_rate_mae_rad_s",
    "forward_speed_mean_m_s", "forward_speed_error_m_s", "forward_speed_mae_m_s",
    "turning_radius_m",       "base_roll_rms_rad",       "foot_slip_m_s",
    "cost_of_transport",      "waist_angle_rms_rad",     "gait_match"};

std::vector<metrics::MetricInfo> Infos(const std::vector<std::string>& names) {
  std::vector<metrics::MetricInfo> out;
  for (const auto& n : names)
    if (const metrics::MetricInfo* m = metrics::FindMetric(n)) out.push_back(*m);
  return out;
}

std::vector<metrics::MetricInfo> AllInfos() {
  std::vector<metrics::MetricInfo> out;
  for (const auto& m : metrics::MetricCatalog())
    if (m.name != "survived") out.push_back(m);  // survival has its own columns
  return out;
}

// The paper's Tables II and III from the records of the scenarios that declare them
// (outputs.paper_table), with the published numbers beside ours; false when none does.
bool WritePaperTables(const std::vector<metrics::EpisodeRecord>& records,
                      const reports::RunContext& context, std::ostream& out) {
  std::map<std::string, const reports::ScenarioInfo*> declared;
  reports::TableIILayout layout;
  layout.with_published = true;
  for (const auto& s : context.scenarios) {
    declared[s.name] = &s;
    if (s.paper_table == "II" && std::find(layout.terrain_order.begin(), layout.terrain_order.end(),
                                           s.paper_terrain) == layout.terrain_order.end()) {
      layout.terrain_names[s.name] = s.paper_terrain;
      layout.terrain_order.push_back(s.paper_terrain);
    }
  }
  std::vector<metrics::EpisodeRecord> terrain, pushes;
  for (const auto& r : records) {
    const auto it = declared.find(r.scenario);
    if (it == declared.end()) continue;
    if (it->second->paper_table == "II" && r.variant == "default") terrain.push_back(r);
    if (it->second->paper_table == "III") pushes.push_back(r);
  }
  if (terrain.empty() && pushes.empty()) return false;
  // a scenario's table note goes into the caption of the table its groups fill
  std::string notes_ii, notes_iii;
  for (const auto& s : context.scenarios) {
    if (s.table_note.empty()) continue;
    if (s.paper_table == "II") notes_ii += " " + s.name + ": " + s.table_note;
    if (s.paper_table == "III") notes_iii += " " + s.name + ": " + s.table_note;
  }
  layout.caption += notes_ii.empty() ? "" : "." + notes_ii;
  reports::LatexReporter tex(out, /*metrics=*/false);
  tex.Begin(context);
  if (!terrain.empty()) {
    reports::AggregateOptions by;
    by.group_by = {"scenario", "gait", "robot"};  // step heights pooled, as the paper's row
    tex.AddTableII(reports::GroupBy(terrain, by), layout);
  }
  if (!pushes.empty()) {
    reports::AggregateOptions by;
    by.group_by = {"robot", "variant", "condition_label"};
    reports::TableIIILayout table_iii;
    table_iii.with_published = true;
    table_iii.caption += notes_iii.empty() ? "" : "." + notes_iii;
    tex.AddTableIII(reports::GroupBy(pushes, by), table_iii);
  }
  tex.End();
  return true;
}

// html/index.html with its plots, renders and learning curves; returns the page's path.
std::filesystem::path WriteHtml(const std::vector<metrics::EpisodeRecord>& records,
                                const reports::RunContext& context, const OutputRequest& request);

// The console's narrow table: survival, its interval and the summary metrics of each group
// (provenance and every other metric are in the files).
void PrintSummary(const std::vector<metrics::EpisodeRecord>& records,
                  const reports::RunContext& context, const std::vector<std::string>& group_by,
                  std::ostream& console) {
  reports::AggregateOptions summary;
  summary.group_by = group_by;
  summary.metrics = Infos(SummaryMetrics(context));
  reports::MarkdownOptions brief;
  brief.provenance = false;
  brief.brief = true;
  reports::MarkdownReporter md(console, brief);
  md.Begin(context);
  md.Add(reports::GroupBy(records, summary));
  md.End();
}

}  // namespace

std::vector<std::pair<std::string, std::filesystem::path>> LearningCurves(
    const std::vector<metrics::EpisodeRecord>& records, const std::filesystem::path& robots_dir) {
  std::vector<std::pair<std::string, std::filesystem::path>> out;
  for (const auto& r : records) {
    const auto file = robots_dir / r.robot / "policies" / r.gait / "learning_curve.csv";
    const std::string label = r.robot + " " + r.gait;
    bool seen = false;
    for (const auto& [l, f] : out) seen |= l == label;
    if (!seen && !r.gait.empty() && std::filesystem::exists(file)) out.emplace_back(label, file);
  }
  return out;
}

namespace {

std::filesystem::path WriteHtml(const std::vector<metrics::EpisodeRecord>& records,
                                const reports::RunContext& context, const OutputRequest& request) {
  reports::HtmlReportRequest html;
  html.results_dir = request.dir;
  if (!request.group_by.empty()) html.groupings = {request.group_by};
  html.run_provenance = request.run_provenance;
  html.plot_request.trajectories_dir = request.dir / "trajectories";
  if (!request.robots_dir.empty())
    html.plot_request.learning_curves = LearningCurves(records, request.robots_dir);
  return reports::WriteHtmlReport(records, context, html, request.dir / "html").index;
}

}  // namespace

std::vector<std::string> SummaryMetrics(const reports::RunContext& context) {
  std::vector<std::string> names;
  for (const auto& s : context.scenarios)
    for (const auto& m : s.summary_metrics)
      if (std::find(names.begin(), names.end(), m) == names.end()) names.push_back(m);
  if (names.empty()) names = {"forward_speed_error_m_s", "yaw_rate_error_rad_s"};
  return names;
}

std::vector<std::filesystem::path> WriteOutputs(const std::vector<metrics::EpisodeRecord>& records,
                                                const reports::RunContext& context,
                                                const OutputRequest& request,
                                                std::ostream& console) {
  core::CreateDirectories(request.dir);
  std::vector<std::string> group_by = request.group_by;
  if (group_by.empty()) group_by = {"scenario", "robot", "variant", "gait", "condition_label"};
  reports::AggregateOptions table;
  table.group_by = group_by;
  table.metrics = Infos(kTableMetrics);
  const auto table_rows = reports::GroupBy(records, table);
  reports::AggregateOptions full = table;
  full.metrics = AllInfos();
  const auto full_rows = reports::GroupBy(records, full);

  std::vector<std::filesystem::path> written;
  auto want = [&](const std::string& f) {
    return std::find(request.formats.begin(), request.formats.end(), f) != request.formats.end();
  };
  // one file through one reporter: Begin, the body's tables, End
  auto emit = [&](const char* name, auto make, auto body) {
    core::OutputFile file(request.dir / name);
    auto reporter = make(file.stream());
    reporter.Begin(context);
    body(reporter);
    reporter.End();
    file.Commit();
    written.push_back(file.path());
  };
  if (want("md"))
    emit(
        "report.md", [](std::ostream& o) { return reports::MarkdownReporter(o); },
        [&](reports::Reporter& r) {
          r.Add(table_rows);
          r.AddRecords(records);
        });
  if (want("csv"))
    emit(
        "report.csv", [](std::ostream& o) { return reports::CsvReporter(o); },
        [&](reports::Reporter& r) { r.Add(full_rows); });
  if (want("json"))
    emit(
        "report.json", [](std::ostream& o) { return reports::JsonReporter(o); },
        [&](reports::Reporter& r) {
          r.Add(full_rows);
          r.AddRecords(records);
        });
  if (want("tex"))
    emit(
        "report.tex", [](std::ostream& o) { return reports::LatexReporter(o); },
        [&](reports::Reporter& r) { r.Add(table_rows); });
  if (want("html")) written.push_back(WriteHtml(records, context, request));
  if (want("junit"))
    emit(
        "junit.xml",
        [&](std::ostream& o) { return reports::JUnitReporter(o, request.planned_episodes); },
        [&](reports::Reporter& r) { r.AddRecords(records); });
  if (want("tex")) {
    std::ostringstream paper;
    if (WritePaperTables(records, context, paper)) {
      const auto p = request.dir / "paper_tables.tex";
      core::WriteFileAtomically(p, paper.str());
      written.push_back(p);
    }
  }
  emit(
      "episodes.csv", [](std::ostream& o) { return reports::CsvReporter(o, {false}); },
      [&](reports::Reporter& r) { r.AddRecords(records); });
  {
    core::OutputFile file(request.dir / "episodes.jsonl");
    for (const auto& r : records) file.stream() << reports::ToJson(r).dump() << "\n";
    file.Commit();
    written.push_back(file.path());
  }
  PrintSummary(records, context, group_by, console);
  return written;
}

}  // namespace solobench::run
