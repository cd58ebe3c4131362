// A temporary folder for one test process, removed when the process exits.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

namespace solobench::testing {

// TEMP/<prefix><pid>, created on first use; every folder handed out is removed at exit, so a
// test binary leaves nothing behind (and parallel ctest processes never share one).
inline std::filesystem::path ProcessTempDir(const std::string& prefix) {
  struct Folders {
    std::map<std::string, std::filesystem::path> by_prefix;
    ~Folders() {
      std::error_code ec;
      for (const auto& [p, dir] : by_prefix) std::filesystem::remove_all(dir, ec);
    }
  };
  static Folders folders;
  auto& dir = folders.by_prefix[prefix];
  if (dir.empty())
    dir = std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace solobench::testing
