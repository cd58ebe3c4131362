// Paths of the source tree that tests read (robots, scenarios), fixed at configure time.
#pragma once

#include <filesystem>

namespace solobench::testing {

inline const std::filesystem::path kRobots = std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "robots";

}  // namespace solobench::testing
