// The files a run leaves in its output folder, written by `run` when it ends and by `report`
// from the store at any time, so both give the same files (formats: reports/formats.h):
//   report.md, report.csv, report.json, report.tex, paper_tables.tex, html/, junit.xml
//   episodes.csv, episodes.jsonl   every stored episode row, for pandas (always)
// and the console table: each group's survival with its interval and the few metrics the
// scenarios name (outputs.summary_metrics), narrow enough for a terminal; the files hold every
// metric.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "metrics/record.h"
#include "reports/provenance.h"

namespace solobench::run {

struct OutputRequest {
  std::filesystem::path dir;
  std::vector<std::string> formats = {"md", "csv", "json"};  // canonical (reports::Formats)
  std::vector<std::string> group_by;  // record columns; empty: scenario, robot, variant, gait,
                                      // condition_label
  // html: every run's provenance (ResultStore::RunProvenance), and the robots folder whose
  // policies' learning curves it draws (empty: none).
  std::vector<std::string> run_provenance;
  std::filesystem::path robots_dir;
  // junit: the episodes the run planned (ResultStore::PlannedJobs); more than the records
  // given marks the file incomplete. 0: unknown.
  size_t planned_episodes = 0;
};

// Writes the files and prints the summary table (without provenance) to `console`. Returns the
// paths written.
std::vector<std::filesystem::path> WriteOutputs(const std::vector<metrics::EpisodeRecord>& records,
                                                const reports::RunContext& context,
                                                const OutputRequest& request,
                                                std::ostream& console);

// The learning curves of the (robot, gait) pairs the records hold, where training left one
// (robots_dir/ROBOT/policies/GAIT/learning_curve.csv), each (label "solo9 trot", file).
std::vector<std::pair<std::string, std::filesystem::path>> LearningCurves(
    const std::vector<metrics::EpisodeRecord>& records, const std::filesystem::path& robots_dir);

// The console table's metrics: the scenarios' summary_metrics in order, each once, or the
// schema's default when none names any.
std::vector<std::string> SummaryMetrics(const reports::RunContext& context);

}  // namespace solobench::run
