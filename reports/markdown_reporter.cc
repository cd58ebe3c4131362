#include "reports/markdown_reporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/text_table.h"

namespace solobench::reports {

namespace {

// A cell must stay on one line and must not end its column early.
std::string MdCell(const std::string& text) {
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

// No "± 0" where the spread is undefined (one repeat, one episode): the mean alone.
std::string MeanStd(double mean, double std, int decimals) {
  if (!std::isfinite(mean)) return "—";
  if (!std::isfinite(std)) return FormatFixed(mean, decimals);
  return FormatFixed(mean, decimals) + " ± " + FormatFixed(std, decimals);
}

// Values left out (survivors' NaN, and the episodes that did not survive) are part of the
// answer: a cell says how many remained.
bool Partial(const MetricSummary& m) { return m.nan_count + m.fell_count + m.broken_count > 0; }

// A terminal's cell: three significant digits, the std to two.
std::string BriefMetricCell(const MetricSummary& m) {
  if (m.count == 0 || !std::isfinite(m.mean)) return "—";
  char buf[64];
  if (std::isfinite(m.std))
    std::snprintf(buf, sizeof buf, "%.3g ± %.2g", m.mean, m.std);
  else
    std::snprintf(buf, sizeof buf, "%.3g", m.mean);
  return Partial(m) ? std::string(buf) + " (n=" + std::to_string(m.count) + ")" : buf;
}

// A metric's name without its unit suffix ("forward_speed_error_m_s" -> "forward_speed_error"),
// for a terminal's header; the unit is said under the table.
std::string BriefMetricName(const metrics::MetricInfo& info) {
  for (const char* suffix : {"_m_s", "_rad_s", "_rad", "_pct", "_m", "_s"}) {
    const std::string sfx = suffix;
    if (info.name.size() > sfx.size() &&
        info.name.compare(info.name.size() - sfx.size(), sfx.size(), sfx) == 0)
      return info.name.substr(0, info.name.size() - sfx.size());
  }
  return info.name;
}

std::string MetricCell(const MetricSummary& m) {
  if (m.count == 0 || !std::isfinite(m.mean)) return "—";
  std::string cell = MeanStd(m.mean, m.std, DisplayDecimals(m.mean, m.std));
  if (Partial(m)) cell += " (n=" + std::to_string(m.count) + ")";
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
  notes_ = TableNotes(c);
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
  // brief: a key that every row shares is said once above the table, not in every row
  std::vector<bool> shown(columns.size(), true);
  bool shown_episodes = true;
  if (!full && rows.size() > 1) {
    std::string shared;
    for (size_t c = 0; c < columns.size(); ++c) {
      shown[c] = std::any_of(rows.begin(), rows.end(), [&](const AggregateRow& r) {
        return r.keys[c].second != rows.front().keys[c].second;
      });
      const std::string& value = rows.front().keys[c].second;
      if (!shown[c] && !value.empty())  // an empty key (no sweep) says nothing
        shared += (shared.empty() ? "" : ", ") + columns[c] + " " + value;
    }
    const bool same_episodes = std::all_of(rows.begin(), rows.end(), [&](const AggregateRow& r) {
      return r.episodes == rows.front().episodes;
    });
    if (same_episodes) {
      shown_episodes = false;
      shared += (shared.empty() ? "" : ", ") + std::to_string(rows.front().episodes) + " episodes";
    }
    if (!shared.empty()) out_ << "All rows: " << shared << ".\n\n";
  }
  std::vector<std::string> header;
  for (size_t c = 0; c < columns.size(); ++c)
    if (shown[c])
      header.push_back(!full && columns[c] == "condition_label" ? "condition" : columns[c]);
  const size_t key_columns = header.size();
  if (shown_episodes) header.push_back("episodes");
  if (full) header.push_back("repeats");
  header.push_back(full ? "survival (%, ↑)" : "survival %↑");  // a terminal's is narrow
  header.push_back(std::to_string(ci_pct) + " % CI");
  if (full)
    for (const char* h : {"survived", "fell", "diverged", "error"}) header.push_back(h);
  if (options_.metrics)
    for (const auto& m : rows.front().metrics)
      header.push_back(full ? MarkdownMetricHeader(m.info) : BriefMetricName(m.info));

  TextTable table(header);
  for (size_t c = 0; c < key_columns; ++c) table.SetAlign(c, TextTable::Align::kLeft);
  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (size_t c = 0; c < row.keys.size(); ++c)
      if (shown[c]) cells.push_back(MdCell(row.keys[c].second));
    if (shown_episodes) cells.push_back(std::to_string(row.episodes));
    if (full) cells.push_back(std::to_string(row.repeats));
    // two decimals, as the paper prints its tables; a terminal's table makes do with fewer
    cells.push_back(MeanStd(row.survival_mean_pct, row.survival_std_pct, full ? 2 : 1));
    cells.push_back("[" + FormatFixed(row.survival_ci_pct.low, full ? 1 : 0) + ", " +
                    FormatFixed(row.survival_ci_pct.high, full ? 1 : 0) + "]");
    if (full)
      for (int n : {row.status.survived, row.status.fell, row.status.diverged, row.status.error})
        cells.push_back(std::to_string(n));
    if (options_.metrics)
      for (const auto& m : row.metrics) cells.push_back(full ? MetricCell(m) : BriefMetricCell(m));
    table.AddRow(std::move(cells));
  }
  table.Print(out_, /*markdown=*/true);
  if (!full && options_.metrics && !rows.front().metrics.empty()) {
    std::string units;
    for (const auto& m : rows.front().metrics)
      units += (units.empty() ? "" : ", ") + BriefMetricName(m.info) + " " +
               (m.info.unit.empty() ? "(no unit)" : m.info.unit) +
               (m.info.direction == metrics::Direction::kLowerIsBetter    ? " (lower is better)"
                : m.info.direction == metrics::Direction::kHigherIsBetter ? " (higher is better)"
                                                                          : "");
    out_ << "\nUnits: " << units << ".\n";
  }
  out_ << "\n" << kAggregationRule << "\n\n";
  for (const auto& note : notes_) out_ << "Note (" << note << ")\n\n";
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
    table.AddRow({MdCell(r->scenario), MdCell(r->robot), MdCell(r->variant), MdCell(r->gait),
                  MdCell(r->condition_label), std::to_string(r->repeat), std::to_string(r->episode),
                  std::to_string(r->seed), MdCell(core::ToString(r->status)),
                  FormatFixed(r->end_time_s, 2), MdCell(r->reason)});
  table.Print(out_, /*markdown=*/true);
  out_ << "\n";
}

}  // namespace solobench::reports
