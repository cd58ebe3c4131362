// RunContext: where a set of results came from. Every machine-readable report carries it, so a
// number found in a file months later can be traced to a commit, a build and a command.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace solobench::reports {

// Bumped whenever a field of the JSON or CSV reports changes meaning or disappears.
inline constexpr int kReportSchemaVersion = 1;

// A scenario of the run, with what its reports need to know of it (the store keeps this in the
// run's provenance, so `report` needs no scenario file).
struct ScenarioInfo {
  std::string name;
  std::string hash;                          // hash of the scenario's canonical JSON (hex)
  std::vector<std::string> summary_metrics;  // the printed table's metrics; empty: the default
  std::string paper_table;                   // "II", "III" or "" (paper_tables.tex)
  std::string paper_terrain;                 // Table II: the terrain column its groups fill
  std::string table_note;                    // printed under its tables; "" for none
};

struct RunContext {
  std::string solobench_version = "unknown";
  std::string git_commit = "unknown";  // `git rev-parse HEAD` of the source tree
  bool git_dirty = false;              // tracked files differ from git_commit
  std::string build_type = "unknown";  // CMake build type, when the build says so
  std::string compiler = "unknown";    // "GCC 12.2.0", "clang 16.0.6"
  std::string host = "unknown";
  std::string start_time_utc;  // ISO 8601, "2024-05-01T12:34:56Z"
  std::string command_line;    // argv joined, quoted where a shell would need it
  std::vector<ScenarioInfo> scenarios;
  std::vector<uint64_t> seeds;  // the runs' base seeds
  int schema_version = kReportSchemaVersion;
};

// The scenarios' table notes, "name: note", in the context's order; the scenarios without
// one are left out.
std::vector<std::string> TableNotes(const RunContext& context);

// Fills what the process can know by itself: version and build type from the compile
// definitions SOLOBENCH_VERSION and SOLOBENCH_BUILD_TYPE when the build defines them (else
// "unknown"), the commit from git run in source_dir (an empty source_dir skips git), the host,
// the compiler, the current time and the command line. Scenarios and seeds are the caller's.
RunContext CollectProvenance(const std::string& source_dir,
                             const std::vector<std::string>& command_line);

// `git rev-parse HEAD` in source_dir; "unknown" when git or the repository is missing.
std::string GitCommit(const std::string& source_dir);
// True when `git status --porcelain --untracked-files=no` lists anything, leaving out the
// tracked files under each path in `exclude` (paths outside source_dir exclude nothing). A run
// that rewrites tracked outputs, such as `solobench train` into robots/ROBOT/policies/GAIT,
// names the folders it neither reads nor is built from, so that those do not count as a
// change to the source.
bool GitDirty(const std::string& source_dir, const std::vector<std::string>& exclude = {});
std::string HostName();      // gethostname, "unknown" on failure
std::string CompilerName();  // from the predefined macros of the compiler that built this
std::string FormatUtc(std::chrono::system_clock::time_point time);  // whole seconds, "Z"
// Arguments joined by spaces; one with characters a shell would split or expand is put in
// single quotes, so the line can be pasted back into a shell.
std::string JoinCommandLine(const std::vector<std::string>& args);

}  // namespace solobench::reports
