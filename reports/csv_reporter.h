// CsvReporter: one RFC 4180 table for spreadsheets and pandas: a header line, then one line per
// group (Add) or per episode (AddRecords), numbers at full precision (%.17g, "nan" for NaN).
//
// CSV has no place for a preamble, so provenance travels in columns: every line starts with
// schema_version, solobench_version and git_commit. Files from several runs can then be
// concatenated (minus their headers) without losing which build produced which line.
//
// One stream holds one table: a later Add whose columns differ from the first throws
// std::logic_error; use one CsvReporter per grouping.
#pragma once

#include <ostream>

#include "reports/reporter.h"

namespace solobench::reports {

struct CsvOptions {
  bool provenance_columns = true;
};

class CsvReporter : public Reporter {
 public:
  explicit CsvReporter(std::ostream& out, CsvOptions options = {}) : out_(out), options_(options) {}

 protected:
  void OnBegin(const RunContext& context) override;
  void OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) override;
  void OnRecords(const std::vector<metrics::EpisodeRecord>& records) override;

 private:
  // Writes the header the first time; afterwards checks that this table has the same one.
  void Header(const std::vector<std::string>& columns);
  void Line(std::vector<std::string> cells);

  std::ostream& out_;
  CsvOptions options_;
  std::vector<std::string> provenance_;  // the provenance cells, from Begin
  std::vector<std::string> header_;      // empty until the first table
};

// A field as RFC 4180 wants it: quoted when it holds a comma, a quote, CR or LF, with each
// quote doubled.
std::string CsvField(const std::string& field);

}  // namespace solobench::reports
