// The report formats of a results folder: the one registry behind `run --format`, `report
// --format` and a scenario's `outputs.formats` (whose schema enum a test keeps equal to it).
//
//   md     report.md: tables for people, failed episodes listed with their reason
//   csv    report.csv: one line per group, every statistic at full precision
//   json   report.json: provenance, groups with every statistic, every episode
//   tex    report.tex: booktabs tables, and paper_tables.tex where a scenario declares a
//          paper table (alias "latex", the scenario files' spelling)
//   html   html/index.html: tables, plots, renders and the failed-episode gallery
//   junit  junit.xml: one test case per episode, failed when it did not survive
#pragma once

#include <string>
#include <vector>

namespace solobench::reports {

struct FormatInfo {
  std::string name;   // canonical: what the writers test for
  std::string alias;  // another accepted spelling, or ""
  std::string file;   // what it writes in the results folder
};

// Every format, in the order the files are written.
const std::vector<FormatInfo>& Formats();

// The canonical name of a format's name or alias; throws std::invalid_argument listing the
// formats for any other text.
std::string CanonicalFormat(const std::string& name);

// "md,csv,tex" into canonical names, empty items skipped; throws as CanonicalFormat.
std::vector<std::string> ParseFormats(const std::string& comma_separated);

}  // namespace solobench::reports
