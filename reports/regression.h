// The comparison `solobench check` makes: each group of a run against its baseline
// (baseline.h), metric by metric, with the verdict, the numbers and the test behind it; and the
// two outputs a CI job publishes: JUnit XML (one test case per group × metric, the numbers in
// the message) and a Markdown summary for a pull-request comment, worst first.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "reports/aggregate.h"
#include "reports/baseline.h"

namespace solobench::reports {

enum class Verdict { kRegressed, kImproved, kWithin, kSkipped };
const char* ToString(Verdict v);  // "regressed", "improved", "within tolerance", "skipped"

struct CheckResult {
  std::string group, metric;
  Verdict verdict = Verdict::kSkipped;
  bool rate = false;
  double baseline = metrics::kNaN, value = metrics::kNaN;  // rate fraction or metric mean
  double low = metrics::kNaN, high = metrics::kNaN;        // the run's interval of its value
  // rates: the baseline's interval too (Wilson's, at the comparison's confidence)
  double baseline_low = metrics::kNaN, baseline_high = metrics::kNaN;
  double p_value = metrics::kNaN;     // the test's own two-sided p; NaN: no test
  double p_adjusted = metrics::kNaN;  // Benjamini-Hochberg's, over the comparison's tests
  int worse = 0;                      // +1 the change is the worse way, -1 the better, 0 none
  bool beyond = false;                // the change exceeds the check's tolerance
  long n_baseline = 0, n = 0;
  std::string message;  // "solo9 default trot push=0.7 survival 72 % < baseline 86 % (p = 0.003)"
};

struct CheckSummary {
  std::vector<CheckResult> results;  // worst first: regressions by p-value, improvements, within
  int regressions = 0, improvements = 0;
};

// Compares every group of `rows` (grouped as the baseline's) with the baseline's group of the
// same label, for each metric the baseline checks. Throws std::invalid_argument listing the
// baseline's groups that `rows` lacks (the suite no longer has them: bad input, not a
// regression). Groups the run has and the baseline lacks are compared with nothing and listed
// as skipped. `confidence` sets the reported intervals; the verdicts compare p-values adjusted
// for the number of tests (Benjamini-Hochberg) with the baseline's significance.
CheckSummary CompareWithBaseline(const std::vector<AggregateRow>& rows, const Baseline& baseline,
                                 double confidence = 0.95);

void WriteCheckJUnit(const CheckSummary& summary, const std::string& suite, std::ostream& out);
void WriteCheckMarkdown(const CheckSummary& summary, const Baseline& baseline, std::ostream& out);

}  // namespace solobench::reports
