// MarkdownReporter: the report for people: a short provenance list, one GitHub pipe table per
// grouping (survival as the paper prints it, mean ± std over repeats, with its bootstrap
// interval; each metric as mean ± std in the unit its MetricInfo names), and a list of the
// episodes that did not survive, with their reason.
#pragma once

#include <ostream>

#include "reports/reporter.h"

namespace solobench::reports {

struct MarkdownOptions {
  bool provenance = true;  // the list under the heading
  bool metrics = true;     // one column per metric after the survival columns
  bool brief = false;      // a terminal's table: no repeats and status counts, short headers
  std::string heading = "solobench report";
};

class MarkdownReporter : public Reporter {
 public:
  explicit MarkdownReporter(std::ostream& out, MarkdownOptions options = {})
      : out_(out), options_(std::move(options)) {}

 protected:
  void OnBegin(const RunContext& context) override;
  void OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) override;
  // Lists the episodes whose status is not "survived"; survivors need no line each.
  void OnRecords(const std::vector<metrics::EpisodeRecord>& records) override;

 private:
  std::ostream& out_;
  MarkdownOptions options_;
  std::vector<std::string> notes_;  // the scenarios' table notes (TableNotes)
};

// "yaw_rate_mae_rad_s (rad/s, ↓)": the unit, and an arrow saying which way is better.
std::string MarkdownMetricHeader(const metrics::MetricInfo& info);

}  // namespace solobench::reports
