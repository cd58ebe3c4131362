// `validate` refuses exactly what `run` refuses before its first episode: for every malformed
// scenario of the corpus, both exit 2 with the same problem lines, and `run` writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/e2e/solobench_process.h"
#include "tests/temp_dir.h"

namespace solobench::validate_run_e2e {
namespace {

namespace fs = std::filesystem;

// run's message is validate's lines, the first one after "solobench: error: ".
std::string WithoutRunPrefix(std::string text) {
  const std::string prefix = "solobench: error: ";
  if (text.rfind(prefix, 0) == 0) text.erase(0, prefix.size());
  return text;
}

TEST(ValidateRunE2E, BothRefuseEveryCorpusFileWithTheSameLines) {
  const fs::path corpus = fs::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/scenario/corpus";
  const fs::path out = testing::ProcessTempDir("solobench_validate_run_") / "out";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    SCOPED_TRACE(entry.path().filename().string());
    const testing::CliResult validate = testing::RunSolobench("validate " + entry.path().string());
    const testing::CliResult run =
        testing::RunSolobench("run " + entry.path().string() + " --out " + out.string());
    EXPECT_EQ(validate.exit_code, 2) << validate.output;
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_FALSE(validate.output.empty());
    EXPECT_EQ(WithoutRunPrefix(run.output), validate.output);
    EXPECT_FALSE(fs::exists(out)) << "run wrote a results folder for a file it refused";
  }
  EXPECT_GE(files, 150);
}

}  // namespace
}  // namespace solobench::validate_run_e2e
