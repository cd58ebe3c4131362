#include "reports/provenance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

namespace solobench::reports {
namespace {

TEST(Provenance, GitCommitOfTheSourceTree) {
  const std::string commit = GitCommit(SOLOBENCH_SOURCE_DIR);
  if (!std::filesystem::exists(std::string(SOLOBENCH_SOURCE_DIR) + "/.git"))
    GTEST_SKIP() << "source tree is not a git checkout";
  ASSERT_EQ(commit.size(), 40u) << commit;
  EXPECT_EQ(commit.find_first_not_of("0123456789abcdef"), std::string::npos) << commit;
}

TEST(Provenance, UnknownOutsideARepository) {
  EXPECT_EQ(GitCommit("/nonexistent/solobench"), "unknown");
  EXPECT_FALSE(GitDirty("/nonexistent/solobench"));
  // a directory name a shell would mangle is passed through intact, and still fails cleanly
  EXPECT_EQ(GitCommit("/nonexistent/it's $(here)"), "unknown");
}

// A scratch repository: one committed file at the top, one in out/; editing only out/'s
// file is clean when out/ is excluded, editing the top one is not.
TEST(Provenance, DirtyLeavesOutTheExcludedFolder) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "provenance_dirty";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "out");
  const std::string q = "'" + dir.string() + "'";
  const std::string setup = "cd " + q +
                            " && git init -q && echo a > top.txt && echo b > out/policy.json"
                            " && git add -A && git -c user.name=t -c user.email=t@t commit -qm x";
  if (std::system(setup.c_str()) != 0) GTEST_SKIP() << "git is not available";
  EXPECT_FALSE(GitDirty(dir.string()));
  ASSERT_EQ(std::system(("echo c > " + q + "/out/policy.json").c_str()), 0);
  EXPECT_TRUE(GitDirty(dir.string()));
  EXPECT_FALSE(GitDirty(dir.string(), {(dir / "out").string()}));
  EXPECT_TRUE(GitDirty(dir.string(), {"/nonexistent/elsewhere"}));  // outside: excludes nothing
  ASSERT_EQ(std::system(("echo d > " + q + "/top.txt").c_str()), 0);
  EXPECT_TRUE(GitDirty(dir.string(), {(dir / "out").string()}));
  EXPECT_FALSE(GitDirty(dir.string(), {(dir / "out").string(), (dir / "top.txt").string()}));
  std::filesystem::remove_all(dir);
}

TEST(Provenance, FormatUtcIsIso8601) {
  const auto t = std::chrono::system_clock::time_point(std::chrono::seconds(1714566896));
  EXPECT_EQ(FormatUtc(t), "2024-05-01T12:34:56Z");
}

TEST(Provenance, CommandLineQuotesWhatAShellWouldSplit) {
  EXPECT_EQ(JoinCommandLine({"solobench", "run", "--out=a.json", "x y", "it's", ""}),
            "solobench run --out=a.json 'x y' 'it'\\''s' ''");
}

TEST(Provenance, CollectFillsWhatItCan) {
  const RunContext c = CollectProvenance("", {"solobench", "bench"});
  EXPECT_EQ(c.git_commit, "unknown");  // an empty source dir skips git
  EXPECT_FALSE(c.host.empty());
  EXPECT_NE(c.compiler, "unknown");
  EXPECT_EQ(c.start_time_utc.size(), 20u) << c.start_time_utc;
  EXPECT_EQ(c.command_line, "solobench bench");
  EXPECT_EQ(c.schema_version, kReportSchemaVersion);
  EXPECT_TRUE(c.scenarios.empty());  // the caller's part
  // the build passes its version and configuration to the library
  EXPECT_EQ(c.solobench_version, "0.1.0");
  EXPECT_NE(c.build_type, "unknown");
  EXPECT_FALSE(c.build_type.empty());
}

}  // namespace
}  // namespace solobench::reports
