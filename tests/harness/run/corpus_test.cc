// The malformed-input corpus (tests/harness/scenario/corpus): every NAME.json is refused by the
// planning pass, the one `validate` and `run` share, with exactly the lines of NAME.expected
// (paths relative to corpus/, the source tree's as <src>/). It covers the scenario schema and
// rules, the files a scenario refers to (policy files, manifests, control rates) and broken
// robots (corpus/robots: the shipped ones linked, and broken copies of solo8). To review a
// deliberate change of wording, run with SOLOBENCH_UPDATE_CORPUS=1 and read the diff.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/run/plan.h"

namespace solobench::run {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/scenario/corpus";

std::string ReadCorpusFile(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Actual(const fs::path& file) {
  PlanOptions options;
  options.robots_dir = kCorpus / "robots";
  std::string text;
  for (std::string line : MakePlan({file}, options).problems) {
    for (const auto& [prefix, by] :
         {std::pair<std::string, std::string>{kCorpus.string() + "/", ""},
          {std::string(SOLOBENCH_SOURCE_DIR) + "/", "<src>/"}}) {
      for (size_t at = line.find(prefix); at != std::string::npos; at = line.find(prefix, at))
        line.replace(at, prefix.size(), by), at += by.size();
    }
    text += line + "\n";
  }
  return text;
}

TEST(CorpusTest, EveryMalformedFileGivesItsExpectedLines) {
  const bool update = std::getenv("SOLOBENCH_UPDATE_CORPUS") != nullptr;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const fs::path expected_file = fs::path(entry.path()).replace_extension(".expected");
    const std::string actual = Actual(entry.path());
    SCOPED_TRACE(entry.path().filename().string());
    EXPECT_FALSE(actual.empty()) << "loads without errors";
    if (update) {
      std::ofstream(expected_file) << actual;
      continue;
    }
    ASSERT_TRUE(fs::exists(expected_file)) << "no " << expected_file.filename();
    EXPECT_EQ(actual, ReadCorpusFile(expected_file));
  }
  EXPECT_GE(files, 150);
}

TEST(CorpusTest, EveryExpectedFileHasItsScenario) {
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".expected") continue;
    EXPECT_TRUE(fs::exists(fs::path(entry.path()).replace_extension(".json")))
        << entry.path().filename();
  }
}

}  // namespace
}  // namespace solobench::run
