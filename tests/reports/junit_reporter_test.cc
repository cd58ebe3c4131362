#include "reports/junit_reporter.h"

#include <gtest/gtest.h>

#include <sstream>

namespace solobench::reports {
namespace {

metrics::EpisodeRecord Episode(const std::string& scenario, const std::string& status,
                               const std::string& reason, int episode) {
  metrics::EpisodeRecord r;
  r.job_hash = "h" + std::to_string(episode);
  r.scenario = scenario;
  r.robot = "solo9";
  r.variant = "free";
  r.gait = "trot";
  r.condition_label = "push=0.5";
  r.episode = episode;
  r.seed = 40 + episode;
  r.status = *core::ParseStatus(status);
  r.reason = reason;
  r.end_time_s = 3.5;
  r.wall_s = 0.25;
  return r;
}

TEST(JUnitReporter, OneCasePerEpisodeFailuresCarryTheReason) {
  std::ostringstream out;
  JUnitReporter j(out);
  RunContext c;
  c.start_time_utc = "2026-12-12T00:00:00Z";
  c.host = "ci";
  c.git_commit = "abc";
  j.Begin(c);
  j.AddRecords({Episode("pushes", "survived", "", 0),
                Episode("pushes", "fell", "base_front ground contact 3.2 N", 1),
                Episode("pushes", "error", "policy file <missing> & \"gone\"", 2),
                Episode("turning", "survived", "", 3)});
  j.End();
  const std::string xml = out.str();
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", 0), 0u);
  EXPECT_NE(xml.find("<testsuite name=\"pushes\" tests=\"3\" failures=\"1\" errors=\"1\" "
                     "time=\"0.750\" timestamp=\"2026-12-12T00:00:00Z\" hostname=\"ci\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testsuite name=\"turning\" tests=\"1\" failures=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("<testcase classname=\"pushes.solo9.free.trot\" name=\"push=0.5 repeat 0 "
                     "episode 0\" time=\"0.250\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("<failure type=\"fell\" message=\"base_front ground contact 3.2 N\">seed "
                     "41, ended at 3.500 s, job h1</failure>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<error type=\"error\" message=\"policy file &lt;missing&gt; &amp; "
                     "&quot;gone&quot;\">"),
            std::string::npos);
  EXPECT_EQ(xml.substr(xml.size() - 14), "</testsuites>\n");
}

TEST(JUnitReporter, XmlEscapeDropsControlCharacters) {
  EXPECT_EQ(XmlEscape(std::string("a\x01<b>'") + "\n"), "a&lt;b&gt;&#39;\n");
}

}  // namespace
}  // namespace solobench::reports
