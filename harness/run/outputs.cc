#include "harness/run/outputs.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "metrics/metric.h"
#include "reports/csv_reporter.h"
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

// The paper's Tables II and III from the records of the paper's scenarios, with the published
// numbers beside ours; false when the records hold none of them.
bool WritePaperTables(const std::vector<metrics::EpisodeRecord>& records,
                      const reports::RunContext& context, std::ostream& out) {
  std::vector<metrics::EpisodeRecord> terrain, pushes;
  for (const auto& r : records) {
    if ((r.scenario == "paper_survival_uneven" || r.scenario == "paper_survival_steps") &&
        r.variant == "default")
      terrain.push_back(r);
    if (r.scenario == "paper_pushes") pushes.push_back(r);
  }
  if (terrain.empty() && pushes.empty()) return false;
  reports::LatexReporter tex(out, /*metrics=*/false);
  tex.Begin(context);
  if (!terrain.empty()) {
    reports::AggregateOptions by;
    by.group_by = {"scenario", "gait", "robot"};  // step heights pooled, as the paper's row
    reports::TableIILayout layout;
    layout.terrain_names = {{"paper_survival_uneven", "uneven ground"},
                            {"paper_survival_steps", "irregular steps"}};
    layout.terrain_order = {"uneven ground", "irregular steps"};
    layout.with_published = true;
    tex.AddTableII(reports::GroupBy(terrain, by), layout);
  }
  if (!pushes.empty()) {
    reports::AggregateOptions by;
    by.group_by = {"robot", "variant", "condition_label"};
    reports::TableIIILayout layout;
    layout.with_published = true;
    tex.AddTableIII(reports::GroupBy(pushes, by), layout);
  }
  tex.End();
  return true;
}

std::ofstream Open(const std::filesystem::path& p) {
  std::ofstream out(p, std::ios::binary);
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
  return out;
}

}  // namespace

const std::vector<std::string>& OutputFormatNames() {
  static const std::vector<std::string> names = {"md", "csv", "json", "tex", "latex", "junit"};
  return names;
}

std::vector<std::string> ParseFormats(const std::string& comma_separated) {
  std::vector<std::string> out;
  std::stringstream in(comma_separated);
  for (std::string f; std::getline(in, f, ',');) {
    if (f.empty()) continue;
    bool known = false;
    for (const auto& n : OutputFormatNames()) known |= n == f;
    if (!known)
      throw std::invalid_argument("unknown format \"" + f +
                                  "\" (allowed: md, csv, json, tex, junit)");
    out.push_back(f == "latex" ? "tex" : f);
  }
  return out;
}

std::vector<std::filesystem::path> WriteOutputs(const std::vector<metrics::EpisodeRecord>& records,
                                                const reports::RunContext& context,
                                                const OutputRequest& request,
                                                std::ostream& console) {
  std::filesystem::create_directories(request.dir);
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
    for (const auto& g : request.formats)
      if (g == f || (f == "tex" && g == "latex")) return true;
    return false;
  };
  // one file through one reporter: Begin, the body's tables, End
  auto emit = [&](const char* name, auto make, auto body) {
    const auto p = request.dir / name;
    std::ofstream out = Open(p);
    auto reporter = make(out);
    reporter.Begin(context);
    body(reporter);
    reporter.End();
    written.push_back(p);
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
  if (want("html"))  // the scenario format already names it; the HTML report comes later
    std::cerr << "solobench: the html report is not available in this version; skipped\n";
  if (want("junit"))
    emit(
        "junit.xml", [](std::ostream& o) { return reports::JUnitReporter(o); },
        [&](reports::Reporter& r) { r.AddRecords(records); });
  if (want("tex")) {
    std::ostringstream paper;
    if (WritePaperTables(records, context, paper)) {
      const auto p = request.dir / "paper_tables.tex";
      Open(p) << paper.str();
      written.push_back(p);
    }
  }
  emit(
      "episodes.csv", [](std::ostream& o) { return reports::CsvReporter(o, {false}); },
      [&](reports::Reporter& r) { r.AddRecords(records); });
  {
    const auto p = request.dir / "episodes.jsonl";
    std::ofstream out = Open(p);
    for (const auto& r : records) out << reports::ToJson(r).dump() << "\n";
    written.push_back(p);
  }
  // the console gets the tables only: provenance is in the files
  reports::MarkdownOptions brief;
  brief.provenance = false;
  reports::MarkdownReporter md(console, brief);
  md.Begin(context);
  md.Add(table_rows);
  md.End();
  return written;
}

}  // namespace solobench::run
