// The malformed-scenario corpus: every corpus/NAME.json fails to load with exactly the lines
// of corpus/NAME.expected (file names relative to corpus/). To review a deliberate change of
// wording, run with SOLOBENCH_UPDATE_CORPUS=1 and read the diff of the .expected files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/scenario/scenario_load.h"

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/scenario/corpus";

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Actual(const fs::path& file) {
  LoadOptions options;
  options.robots_dir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";
  std::string text;
  for (std::string line : CheckScenarioFile(file, options)) {
    const std::string prefix = kCorpus.string() + "/";
    for (size_t at = line.find(prefix); at != std::string::npos; at = line.find(prefix))
      line.erase(at, prefix.size());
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
    EXPECT_EQ(actual, Read(expected_file));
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
}  // namespace solobench::scenario
