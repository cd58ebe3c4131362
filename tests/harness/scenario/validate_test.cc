// ValidateFiles: the `solobench validate` entry point prints one line per error and exits 0 or 2.
#include "harness/scenario/validate.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace solobench::scenario {
namespace {

namespace fs = std::filesystem;

class ValidateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("solobench_validate_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  int Validate(const std::vector<std::string>& files) {
    out_.str("");
    return ValidateFiles(files, fs::path(SOLOBENCH_SOURCE_DIR) / "robots", out_);
  }

  fs::path dir_;
  std::ostringstream out_;
};

TEST_F(ValidateTest, ValidFilesPrintNothing) {
  const std::string good = Write("good.json", R"({"name": "g", "robots": [{"robot": "solo9"}]})");
  const std::string shipped = std::string(SOLOBENCH_SOURCE_DIR) + "/scenarios/paper/pushes.json";
  EXPECT_EQ(Validate({good, shipped}), 0);
  EXPECT_EQ(out_.str(), "");
}

TEST_F(ValidateTest, EveryErrorOfEveryFileIsALine) {
  const std::string good = Write("good.json", R"({"name": "g", "robots": [{"robot": "solo9"}]})");
  const std::string bad = Write("bad.json", R"({"name": "b", "robots": [{"robot": "solo7"}],
                                               "episodes": 0})");
  const std::string none = (dir_ / "none.json").string();
  EXPECT_EQ(Validate({bad, good, none}), 2);
  EXPECT_EQ(out_.str(), bad +
                            ": /robots/0/robot: expected one of the robots \"solo12\", \"solo8\", "
                            "\"solo9\", got \"solo7\"\n" +
                            bad + ": /episodes: expected integer in [1, 1000000], got 0\n" + none +
                            ": expected a readable scenario file, got no such file\n");
}

TEST_F(ValidateTest, SweepCombinationsAreExpanded) {
  const std::string file = Write("s.json", R"({"name": "s", "robots": [{"robot": "solo8"}],
    "sweep": {"grid": [{"path": "/physics_hz", "values": [1000, 1500]},
                       {"path": "/control_hz", "values": [50, 40]}]}})");
  EXPECT_EQ(Validate({file}), 2);
  EXPECT_EQ(out_.str(), file +
                            ": condition physics_hz=1500 control_hz=40: /control_hz: expected a "
                            "divisor of physics_hz (1500), got 40\n");
}

}  // namespace
}  // namespace solobench::scenario
