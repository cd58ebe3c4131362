#include "reports/markdown_reporter.h"

#include <algorithm>

#include "reports/text_table.h"

namespace solobench::reports {

namespace {

// A cell must stay on one line and must not end its column early.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string MeanStd(double mean, double std, int decimals) {
  return FormatFixed(mean, decimals) + " ± " + FormatFixed(std, decimals);
}

std::string MetricCell(const MetricSummary& m) {
  if (m.count == 0) return "—";
  std::string cell = MeanStd(m.mean, m.std, DisplayDecimals(m.mean, m.std));
  // values left out are part of the answer: say how many remained
  if (m.nan_count > 0) cell += " (n=" + std::to_string(m.count) + ")";
  return cell;
}

}  // namespace

std::string MarkdownMetricHeader(const metrics::MetricInfo& info) {
  std::string arrow;
  if (info.direction == metrics::Direction::kHigherIsBetter) arrow = "↑";
  if (info.direction == metrics::Direction::kLowerIsBetter) arrow = "↓";
  std::string inside = info.unit;
  if (!arrow.empty()) inside += (inside.empty() ? "" : ", ") + arrow;
  return inside.empty() ? info.name : info.name + " (" + inside + ")";
}

void MarkdownReporter::OnBegin(const RunContext& c) {
  out_ << "# " << options_.heading << "\n\n";
  if (!options_.provenance) return;
  out_ << "- solobench " << c.solobench_version << ", commit " << c.git_commit
       << (c.git_dirty ? " (dirty)" : "") << ", " << c.build_type << " build, " << c.compiler
       << "\n";
  out_ << "- host " << c.host << ", started " << c.start_time_utc << "\n";
  if (!c.command_line.empty()) out_ << "- command: `" << c.command_line << "`\n";
  if (!c.scenarios.empty()) {
    out_ << "- scenarios:";
    for (size_t i = 0; i < c.scenarios.size(); ++i)
      out_ << (i ? ", " : " ") << c.scenarios[i].name << " (" << c.scenarios[i].hash << ")";
    out_ << "\n";
  }
  if (!c.seeds.empty()) {
    out_ << "- seeds:";
    for (size_t i = 0; i < c.seeds.size(); ++i) out_ << (i ? ", " : " ") << c.seeds[i];
    out_ << "\n";
  }
  out_ << "- schema " << c.schema_version << "\n\n";
}

void MarkdownReporter::OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) {
  out_ << "## " << title << "\n\n";
  if (rows.empty()) {
    out_ << "No episodes.\n\n";
    return;
  }
  const auto columns = GroupColumns(rows);
  const int ci_pct = static_cast<int>(std::lround(rows.front().bootstrap.confidence * 100));

  const bool full = !options_.brief;
  std::vector<std::string> header = columns;
  header.push_back("episodes");
  if (full) header.push_back("repeats");
  header.push_back("survival (%)");
  header.push_back(std::to_string(ci_pct) + " % CI");
  if (full)
    for (const char* h : {"survived", "fell", "diverged", "error"}) header.push_back(h);
  if (options_.metrics)
    for (const auto& m : rows.front().metrics)
      header.push_back(full ? MarkdownMetricHeader(m.info) : m.info.name);

  TextTable table(header);
  for (size_t c = 0; c < columns.size(); ++c) table.SetAlign(c, TextTable::Align::kLeft);
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (const auto& key : row.keys) cells.push_back(Cell(key.second));
    cells.push_back(std::to_string(row.episodes));
    if (full) cells.push_back(std::to_string(row.repeats));
    // two decimals, as the paper prints its tables
    cells.push_back(MeanStd(row.survival_mean_pct, row.survival_std_pct, 2));
    cells.push_back("[" + FormatFixed(row.survival_ci_pct.low, 1) + ", " +
                    FormatFixed(row.survival_ci_pct.high, 1) + "]");
    if (full)
      for (int n : {row.status.survived, row.status.fell, row.status.diverged, row.status.error})
        cells.push_back(std::to_string(n));
    if (options_.metrics)
      for (const auto& m : row.metrics) cells.push_back(MetricCell(m));
    table.AddRow(std::move(cells));
  }
  table.Print(out_, /*markdown=*/true);
  out_ << "\n";
}

void MarkdownReporter::OnRecords(const std::vector<metrics::EpisodeRecord>& records) {
  std::vector<const metrics::EpisodeRecord*> failed;
  for (const auto& r : records)
    if (r.status != core::EpisodeStatus::kSurvived) failed.push_back(&r);
  out_ << "## Episodes that did not survive (" << failed.size() << " of " << records.size()
       << ")\n\n";
  if (failed.empty()) return;
  TextTable table({"scenario", "robot", "variant", "gait", "condition", "repeat", "episode", "seed",
                   "status", "end (s)", "reason"});
  for (size_t c : {1, 2, 3, 4, 8, 10}) table.SetAlign(c, TextTable::Align::kLeft);
  for (const auto* r : failed)
    table.AddRow({Cell(r->scenario), Cell(r->robot), Cell(r->variant), Cell(r->gait),
                  Cell(r->condition_label), std::to_string(r->repeat), std::to_string(r->episode),
                  std::to_string(r->seed), Cell(core::ToString(r->status)),
                  FormatFixed(r->end_time_s, 2), Cell(r->reason)});
  table.Print(out_, /*markdown=*/true);
  out_ << "\n";
}

}  // namespace solobench::reports
