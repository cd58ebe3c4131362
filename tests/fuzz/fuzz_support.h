// What the fuzz targets share: a folder of this process's own for the files an input becomes,
// and how one input holds two files (robot.json and its URDF, a manifest and its network).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <utility>

#include "tests/source_paths.h"
#include "tests/temp_dir.h"

namespace solobench::fuzz {

// TEMP/solobench_fuzz_<pid>/`name`, created on first use and removed at exit. Each input is
// written over the last one's files, so the folder stays the size of one input.
inline std::filesystem::path WorkDir(const std::string& name) {
  const std::filesystem::path dir = testing::ProcessTempDir("solobench_fuzz_") / name;
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `bytes` to `file`, replacing what was there.
inline void WriteFile(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string_view AsText(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The line between the two files of a two-file input (tests/fuzz/make-seeds writes it). A line
// of its own keeps the seeds readable, and nothing in a JSON file or a URDF looks like it.
inline constexpr std::string_view kNextFile = "\n--solobench-fuzz-next-file--\n";

// The bytes before the first kNextFile and those after it; without one, the whole input is the
// first file and the second is empty (so every input is still a test of the first loader).
inline std::pair<std::string_view, std::string_view> SplitInput(std::string_view input) {
  const size_t at = input.find(kNextFile);
  if (at == std::string_view::npos) return {input, {}};
  return {input.substr(0, at), input.substr(at + kNextFile.size())};
}

}  // namespace solobench::fuzz
