#include "harness/run/progress.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

namespace solobench::run {
namespace {

TEST(Progress, LogModePrintsAtMostOnceAMinuteAndAlwaysAFinalLine) {
  std::ostringstream out;
  Progress p(10, out, /*interactive=*/false);
  for (int i = 1; i <= 5; ++i) p.Update(i, 0);
  EXPECT_EQ(out.str(), "");  // less than a minute has passed
  p.Finish(10, 2, false);
  EXPECT_TRUE(std::regex_search(
      out.str(),
      std::regex(
          R"(^\[10/10\] 100\.0%  [0-9.]+ episodes/s  elapsed 0:00  ETA 0:00  \(2 not survived\)\n$)")))
      << out.str();
}

TEST(Progress, InterruptedSaysWhatWasKept) {
  std::ostringstream out;
  Progress p(10, out, false);
  p.Finish(3, 0, true);
  EXPECT_NE(out.str().find("interrupted: 3 finished episodes kept"), std::string::npos);
}

TEST(Progress, TerminalModeRedrawsInPlace) {
  std::ostringstream out;
  Progress p(4, out, /*interactive=*/true);
  p.Finish(4, 0, false);
  EXPECT_EQ(out.str().rfind("\r[4/4]", 0), 0u) << out.str();
}

}  // namespace
}  // namespace solobench::run
