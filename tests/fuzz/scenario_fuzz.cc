// Fuzz target: the scenario loader. An input is a scenario file, checked the way
// `solobench validate` checks one: run::MakePlan (load, extends, schema, rules, every sweep
// point, each robot model and policy it names), whose problems are lines, not exceptions.
//
// The file is written into a copy of the source tree's layout, scenarios/fuzz/ beside links to
// every shipped scenario, every file of the loader's test corpus and robots/, so that the
// relative paths those seeds use ("extends": "base.json" or "../paper/base.json", policies
// under "../../robots/") resolve and the fuzzer reaches past them into merging and policies.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "harness/run/plan.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace fs = std::filesystem;

// Links to every .json file of `folder` in `into`.
void LinkJsonFiles(const fs::path& folder, const fs::path& into) {
  for (const auto& file : fs::directory_iterator(folder))
    if (file.path().extension() == ".json")
      fs::create_symlink(file.path(), into / file.path().filename());
}

// TEMP/.../tree/{robots -> the source's robots, scenarios/<folder> -> the source's folders,
// scenarios/fuzz/<a link to every shipped scenario and corpus file>}; returns scenarios/fuzz.
fs::path MakeTree() {
  const fs::path source = SOLOBENCH_SOURCE_DIR;
  const fs::path tree = solobench::fuzz::WorkDir("tree");
  const fs::path fuzz = tree / "scenarios" / "fuzz";
  fs::remove_all(tree);
  fs::create_directories(fuzz);
  fs::create_directory_symlink(source / "robots", tree / "robots");
  for (const auto& folder : fs::directory_iterator(source / "scenarios")) {
    if (!folder.is_directory()) continue;
    fs::create_directory_symlink(folder.path(), tree / "scenarios" / folder.path().filename());
    LinkJsonFiles(folder.path(), fuzz);
  }
  LinkJsonFiles(source / "tests/harness/scenario/corpus", fuzz);  // names unlike the shipped ones
  return fuzz;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace solobench;
  static const fs::path folder = MakeTree();
  const fs::path file = folder / "input.json";
  fuzz::WriteFile(file, fuzz::AsText(data, size));
  try {
    run::PlanOptions options;
    options.robots_dir = testing::kRobots;
    run::MakePlan({file}, options);
  } catch (const std::exception&) {
    // MakePlan turns a file's problems into lines; an exception is still a message, not a crash
  }
  return 0;
}
