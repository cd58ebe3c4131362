// The include graph follows the layers of docs/architecture.md: a source file includes headers
// of its own folder or of a lower layer, never of a higher one or of another folder on its own
// layer (render never includes run/, run never includes train/, ...).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

// Folder -> layer, lowest first. A folder may include only itself and lower layers.
const std::map<std::string, int> kLayers = {
    {"harness/core", 0},  {"robots", 1},          {"metrics", 1},        {"reports", 2},
    {"harness/sim", 2},   {"harness/episode", 3}, {"harness/policy", 4}, {"harness/scenario", 4},
    {"harness/train", 5}, {"render", 5},          {"harness/run", 5},    {"harness/cli", 6},
    {"harness", 7},  // main.cc
};

// The folder of kLayers that holds `path` (relative to the source tree), or "".
std::string FolderOf(const std::string& path) {
  std::string best;
  for (const auto& [folder, layer] : kLayers)
    if (path.rfind(folder + "/", 0) == 0 && folder.size() > best.size()) best = folder;
  return best;
}

TEST(Layering, NoIncludeReachesUpOrAcross) {
  const fs::path root = SOLOBENCH_SOURCE_DIR;
  const std::regex include(R"re(^\s*#\s*include\s+"([^"]+)")re");
  int files = 0;
  for (const auto& [folder, layer] : kLayers) {
    for (const auto& e : fs::directory_iterator(root / folder)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cc" && ext != ".h") continue;
      ++files;
      const std::string from = fs::relative(e.path(), root).string();
      std::ifstream in(e.path());
      std::smatch m;
      for (std::string line; std::getline(in, line);) {
        if (!std::regex_search(line, m, include)) continue;
        const std::string to = FolderOf(m[1]);
        if (to.empty() || to == folder) continue;
        EXPECT_LT(kLayers.at(to), layer) << from << " includes " << m[1] << ": layer "
                                         << kLayers.at(to) << " is not below " << layer;
      }
    }
  }
  EXPECT_GT(files, 150) << "the source folders were not found under " << root;
}

TEST(Layering, TheCheckFindsAViolation) {
  // the rule itself: render (5) may not include run (5); run (5) may include policy (4)
  EXPECT_EQ(FolderOf("render/episode_render.h"), "render");
  EXPECT_EQ(FolderOf("harness/run/plan.h"), "harness/run");
  EXPECT_EQ(FolderOf("harness/main.cc"), "harness");
  EXPECT_FALSE(kLayers.at(FolderOf("harness/run/job.h")) < kLayers.at("render"));
  EXPECT_TRUE(kLayers.at(FolderOf("harness/policy/backends.h")) < kLayers.at("harness/run"));
}

}  // namespace
