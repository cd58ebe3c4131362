// A fuzz target without libFuzzer: runs its LLVMFuzzerTestOneInput once on every file under
// the folders (or files) given, in name order, as libFuzzer runs a corpus. The default build
// links each target with this main, so ctest re-checks every seed and every input that once
// crashed a target (tests/fuzz/regressions/) with any compiler, sanitizers or not.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

// The inputs under `path`, sorted; hidden files (.gitkeep) are none.
std::vector<fs::path> Inputs(const fs::path& path) {
  std::vector<fs::path> files;
  if (fs::is_regular_file(path)) return {path};
  for (const auto& e : fs::recursive_directory_iterator(path))
    if (e.is_regular_file() && e.path().filename().string().front() != '.')
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FOLDER_OR_FILE...\n", argv[0]);
    return 2;
  }
  size_t count = 0;
  for (int i = 1; i < argc; ++i) {
    if (!fs::exists(argv[i])) {
      std::fprintf(stderr, "%s: no such file or folder\n", argv[i]);
      return 2;
    }
    for (const fs::path& file : Inputs(argv[i])) {
      // the name first, so that the log of a crash says which input it was
      std::fprintf(stderr, "%s\n", file.c_str());
      std::ifstream in(file, std::ios::binary);
      const std::string bytes{std::istreambuf_iterator<char>(in), {}};
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      ++count;
    }
  }
  // an empty corpus would pass while checking nothing
  if (count == 0) {
    std::fprintf(stderr, "no inputs under the folders given\n");
    return 1;
  }
  std::fprintf(stderr, "%zu inputs ran\n", count);
  return 0;
}
