// The body of `solobench run`, shared with `solobench check`: plan the scenario files, run their
// episodes into a results folder, write its reports.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/cli/cli.h"
#include "metrics/record.h"

namespace solobench::cli {

struct RunCliOptions {
  std::vector<std::string> files;
  std::string out;
  int threads = 0;
  std::vector<std::string> sets;
  int episodes = 0;
  bool resume = false;
  std::string shard;
  std::string formats;
  int trajectories = 1;
  int render = 0;
  bool render_failed = false;
  bool quiet_tables = false;  // leave the report tables off stdout (check prints its own)
};

// What a run leaves for a caller: the records of its jobs and the folder they are in.
struct RunOutcome {
  std::vector<metrics::EpisodeRecord> records;
  std::filesystem::path dir;
};

// `run`: returns its exit code (0, 1 when episodes ended in error, 130 on Ctrl-C); bad input
// throws, as every command's does. `argv` is recorded as the run's command line.
int RunScenarios(const RunCliOptions& o, const GlobalOptions& global,
                 const std::vector<std::string>& argv, RunOutcome* outcome);

}  // namespace solobench::cli
