// RunProcess: a child program run to completion with its output captured: gnuplot for the
// plots, and Chromium and ffprobe in the tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace solobench::reports {

struct ProcessResult {
  int exit_status = -1;  // the exit code; 128 + signal when killed; -1 when it did not start
  std::string out;       // standard output
  std::string err;       // standard error
};
// Runs argv[0] (searched on PATH) with the arguments in `cwd` (empty: the current folder),
// standard input from /dev/null, and waits for it. Shared with the tests, which start Chromium.
ProcessResult RunProcess(const std::vector<std::string>& argv,
                         const std::filesystem::path& cwd = {});

}  // namespace solobench::reports
