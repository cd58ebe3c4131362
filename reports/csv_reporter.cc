#include "reports/csv_reporter.h"

#include <algorithm>
#include <set>

#include "metrics/row_schema.h"

namespace solobench::reports {

namespace {

const char* const kProvenanceColumns[] = {"schema_version", "solobench_version", "git_commit"};

// Metric columns are "<name>_<statistic>"; names end in their unit, statistics come last.
const char* const kMetricStatistics[] = {"mean",      "std",        "median",
                                         "ci_low",    "ci_high",    "count",
                                         "nan_count", "fell_count", "broken_count"};

// One key field of an episode row as a cell: numbers in full precision, the status by name.
std::string Cell(const std::string& v) { return v; }
std::string Cell(int v) { return std::to_string(v); }
std::string Cell(uint64_t v) { return std::to_string(v); }
std::string Cell(core::EpisodeStatus v) { return core::ToString(v); }
std::string Cell(double v) { return FormatFull(v); }

}  // namespace

std::string CsvField(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void CsvReporter::OnBegin(const RunContext& context) {
  if (options_.provenance_columns)
    provenance_ = {std::to_string(context.schema_version), context.solobench_version,
                   context.git_commit + (context.git_dirty ? "-dirty" : "")};
}

void CsvReporter::Header(const std::vector<std::string>& columns) {
  std::vector<std::string> header;
  if (options_.provenance_columns)
    header.assign(std::begin(kProvenanceColumns), std::end(kProvenanceColumns));
  header.insert(header.end(), columns.begin(), columns.end());
  if (header_.empty()) {
    header_ = header;
    std::string line;
    for (size_t i = 0; i < header.size(); ++i) line += (i ? "," : "") + CsvField(header[i]);
    out_ << line << "\r\n";
  } else if (header != header_) {
    throw std::logic_error(
        "CsvReporter: a stream holds one table and this one has other columns; use one "
        "CsvReporter per grouping");
  }
}

void CsvReporter::Line(std::vector<std::string> cells) {
  cells.insert(cells.begin(), provenance_.begin(), provenance_.end());
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + CsvField(cells[i]);
  out_ << line << "\r\n";  // RFC 4180 ends lines with CRLF
}

void CsvReporter::OnAdd(const std::vector<AggregateRow>& rows, const std::string& /*title*/) {
  if (rows.empty()) return;  // no header to check an empty table against
  std::vector<std::string> columns = GroupColumns(rows);
  for (const char* c :
       {"episodes", "repeats", "survived", "fell", "diverged", "error", "survival_mean_pct",
        "survival_std_pct", "survival_ci_low_pct", "survival_ci_high_pct"})
    columns.push_back(c);
  for (const auto& m : rows.front().metrics)
    for (const char* s : kMetricStatistics) columns.push_back(m.info.name + "_" + s);
  Header(columns);

  for (const auto& row : rows) {
    std::vector<std::string> cells;
    for (const auto& key : row.keys) cells.push_back(key.second);
    for (int n : {row.episodes, row.repeats, row.status.survived, row.status.fell,
                  row.status.diverged, row.status.error})
      cells.push_back(std::to_string(n));
    for (double v : {row.survival_mean_pct, row.survival_std_pct, row.survival_ci_pct.low,
                     row.survival_ci_pct.high})
      cells.push_back(FormatFull(v));
    for (const auto& m : row.metrics) {
      for (double v : {m.mean, m.std, m.median, m.mean_ci.low, m.mean_ci.high})
        cells.push_back(FormatFull(v));
      cells.push_back(std::to_string(m.count));
      cells.push_back(std::to_string(m.nan_count));
      cells.push_back(std::to_string(m.fell_count));
      cells.push_back(std::to_string(m.broken_count));
    }
    Line(std::move(cells));
  }
}

void CsvReporter::OnRecords(const std::vector<metrics::EpisodeRecord>& records) {
  if (records.empty()) return;
  std::vector<std::string> columns;
  metrics::VisitRowFields(records.front(),
                          [&](const char* name, const auto&) { columns.push_back(name); });
  // the union of metric names, less those the row has as a field (end_time_s: one column)
  std::set<std::string> names;
  for (const auto& r : records)
    for (const auto& [name, value] : r.metrics)
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) names.insert(name);
  columns.insert(columns.end(), names.begin(), names.end());
  Header(columns);

  for (const auto& r : records) {
    std::vector<std::string> cells;
    metrics::VisitRowFields(r, [&](const char*, const auto& v) { cells.push_back(Cell(v)); });
    for (const auto& name : names) {
      const auto it = r.metrics.find(name);
      cells.push_back(it == r.metrics.end() ? "" : FormatFull(it->second));
    }
    Line(std::move(cells));
  }
}

}  // namespace solobench::reports
