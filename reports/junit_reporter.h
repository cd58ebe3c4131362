// JUnitReporter: JUnit XML for CI systems, one <testsuite> per scenario and one <testcase> per
// episode: passed when it survived, a <failure> when it fell or diverged (message: the rule
// that ended it), an <error> when it could not run. CI dashboards then show which robot,
// variant and condition lost an episode, and why.
#pragma once

#include <ostream>

#include "reports/reporter.h"

namespace solobench::reports {

class JUnitReporter : public Reporter {
 public:
  // `planned`: the episodes the run set out to run (0: unknown). When fewer rows are given (an
  // interrupted or failed run), the file says so with an <error> test case, so that CI never
  // reads a partial run as green.
  explicit JUnitReporter(std::ostream& out, size_t planned = 0) : out_(out), planned_(planned) {}

 protected:
  void OnBegin(const RunContext& context) override;
  void OnAdd(const std::vector<AggregateRow>&, const std::string&) override {}
  void OnRecords(const std::vector<metrics::EpisodeRecord>& records) override;
  void OnEnd() override;

 private:
  std::ostream& out_;
  size_t planned_;
  RunContext context_;
  std::vector<metrics::EpisodeRecord> records_;
};

// Text safe in an XML or HTML attribute or element: & < > " ' escaped, control characters
// dropped.
std::string XmlEscape(const std::string& text);

}  // namespace solobench::reports
