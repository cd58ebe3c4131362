// `solobench validate FILE...`: loads each scenario as a run would (extends, schema, checks,
// every sweep point) and prints every problem.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace solobench::scenario {

// Prints one line per error ("FILE: /pointer: expected ..., got ...") to `out`, nothing for a
// valid file; returns 0 when every file is valid, else 2 (the CLI's exit code for bad input).
int ValidateFiles(const std::vector<std::string>& files, const std::filesystem::path& robots_dir,
                  std::ostream& out);

}  // namespace solobench::scenario
