#include "reports/junit_reporter.h"

#include <cstdio>
#include <map>

namespace solobench::reports {

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";  // valid in XML and in every HTML version
        break;
      default:
        if (c >= 0x20 || c == '\n' || c == '\t') out += static_cast<char>(c);
    }
  }
  return out;
}

void JUnitReporter::OnBegin(const RunContext& context) { context_ = context; }

void JUnitReporter::OnRecords(const std::vector<metrics::EpisodeRecord>& records) {
  records_.insert(records_.end(), records.begin(), records.end());
}

void JUnitReporter::OnEnd() {
  // suites in first-seen order, so the file follows the run's job order
  std::vector<std::string> order;
  std::map<std::string, std::vector<const metrics::EpisodeRecord*>> suites;
  for (const auto& r : records_) {
    if (!suites.count(r.scenario)) order.push_back(r.scenario);
    suites[r.scenario].push_back(&r);
  }
  auto seconds = [](double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", s);
    return std::string(buf);
  };
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"solobench\">\n";
  for (const auto& name : order) {
    const auto& rs = suites[name];
    int failures = 0, errors = 0;
    double time = 0;
    for (const auto* r : rs) {
      errors += r->status == core::EpisodeStatus::kError;
      failures +=
          r->status != core::EpisodeStatus::kSurvived && r->status != core::EpisodeStatus::kError;
      time += r->wall_s;
    }
    out_ << "  <testsuite name=\"" << XmlEscape(name) << "\" tests=\"" << rs.size()
         << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" time=\""
         << seconds(time) << "\" timestamp=\"" << XmlEscape(context_.start_time_utc)
         << "\" hostname=\"" << XmlEscape(context_.host) << "\">\n"
         << "    <properties>\n"
         << "      <property name=\"git_commit\" value=\"" << XmlEscape(context_.git_commit)
         << "\"/>\n      <property name=\"solobench_version\" value=\""
         << XmlEscape(context_.solobench_version) << "\"/>\n    </properties>\n";
    for (const auto* r : rs) {
      std::string classname = r->scenario + "." + r->robot + "." + r->variant;
      if (!r->gait.empty()) classname += "." + r->gait;
      std::string test = r->condition_label.empty() ? "" : r->condition_label + " ";
      test += "repeat " + std::to_string(r->repeat) + " episode " + std::to_string(r->episode);
      out_ << "    <testcase classname=\"" << XmlEscape(classname) << "\" name=\""
           << XmlEscape(test) << "\" time=\"" << seconds(r->wall_s) << "\"";
      if (r->status == core::EpisodeStatus::kSurvived) {
        out_ << "/>\n";
        continue;
      }
      const char* tag = r->status == core::EpisodeStatus::kError ? "error" : "failure";
      out_ << ">\n      <" << tag << " type=\"" << XmlEscape(core::ToString(r->status))
           << "\" message=\"" << XmlEscape(r->reason) << "\">seed " << r->seed << ", ended at "
           << seconds(r->end_time_s) << " s, job " << XmlEscape(r->job_hash) << "</" << tag
           << ">\n    </testcase>\n";
    }
    out_ << "  </testsuite>\n";
  }
  if (planned_ > records_.size()) {
    const std::string missing = std::to_string(planned_ - records_.size()) + " of " +
                                std::to_string(planned_) + " episodes did not run";
    out_ << "  <testsuite name=\"solobench.run\" tests=\"1\" failures=\"0\" errors=\"1\">\n"
         << "    <testcase classname=\"solobench.run\" name=\"incomplete\">\n"
         << "      <error type=\"incomplete\" message=\"" << XmlEscape(missing)
         << "\">the run was interrupted or failed; --resume continues it</error>\n"
         << "    </testcase>\n  </testsuite>\n";
  }
  out_ << "</testsuites>\n";
}

}  // namespace solobench::reports
