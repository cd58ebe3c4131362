// The files a run leaves in its output folder, written by `run` when it ends and by `report`
// from the store at any time, so both give the same files:
//   report.md     tables for people (also printed), failed episodes listed with their reason
//   report.csv    one line per group, every statistic at full precision
//   report.json   provenance, groups with every statistic, every episode
//   report.tex    booktabs tables (with "tex" / "latex" in formats)
//   paper_tables.tex  the paper's Tables II and III beside the published numbers, when the
//                 records come from scenarios/paper/ (with "tex")
//   junit.xml     one test case per episode, failed when it did not survive (with "junit")
//   episodes.csv, episodes.jsonl   every stored episode row, for pandas
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "metrics/record.h"
#include "reports/provenance.h"

namespace solobench::run {

struct OutputRequest {
  std::filesystem::path dir;
  std::vector<std::string> formats = {"md", "csv", "json"};  // md, csv, json, tex, junit
  std::vector<std::string> group_by;  // record columns; empty: scenario, robot, variant, gait,
                                      // condition_label
};

// Formats the reporters know; ParseFormats throws listing them for an unknown one.
const std::vector<std::string>& OutputFormatNames();
std::vector<std::string> ParseFormats(const std::string& comma_separated);

// Writes the files and prints the Markdown tables (without provenance) to `console`.
// Returns the paths written.
std::vector<std::filesystem::path> WriteOutputs(const std::vector<metrics::EpisodeRecord>& records,
                                                const reports::RunContext& context,
                                                const OutputRequest& request,
                                                std::ostream& console);

}  // namespace solobench::run
