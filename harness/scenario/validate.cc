#include "harness/scenario/validate.h"

#include <exception>

#include "harness/scenario/scenario_load.h"
#include "harness/scenario/sweep.h"

namespace solobench::scenario {

int ValidateFiles(const std::vector<std::string>& files, const std::filesystem::path& robots_dir,
                  std::ostream& out) {
  int status = 0;
  for (const std::string& file : files) {
    LoadOptions options;
    options.robots_dir = robots_dir;
    try {
      // expansion too: a combination of sweep values can fail where each value alone passed
      ExpandSweep(LoadScenario(file, options));
    } catch (const ScenarioError& e) {
      for (const auto& line : e.lines()) out << line << "\n";
      status = 2;
    } catch (const std::exception& e) {
      // a missing schema or robots folder is still a line about this file, not a crash
      out << file << ": expected a scenario that can be checked, got " << e.what() << "\n";
      status = 2;
    }
  }
  return status;
}

}  // namespace solobench::scenario
