// The solobench command line: subcommands registered on one CLI11 app.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

namespace solobench::cli {

// Exit codes, the same for every command (the README's table):
inline constexpr int kExitOk = 0;             // done
inline constexpr int kExitFailed = 1;         // done, and the work failed: episodes ended in error
inline constexpr int kExitBadInput = 2;       // bad input, every problem listed; nothing ran
inline constexpr int kExitWriteFailed = 3;    // an output could not be written; nothing good lost
inline constexpr int kExitInterrupted = 130;  // Ctrl-C; finished episodes kept for --resume

// Options every subcommand shares.
struct GlobalOptions {
  std::filesystem::path robots_dir;  // robots/ folder (default: the source tree's)
};

// Each subcommand adds itself to `app`; the callback runs it and sets the exit code.
void AddRobotsCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddStandCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddBenchCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddRunCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddReportCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddValidateCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddPolicyCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddRenderCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddTrainCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddSchemaCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);
void AddCheckCommand(CLI::App& app, const GlobalOptions& global, int& exit_code);

// Entry point: parses, runs, and turns exceptions into a message and an exit code:
// core::WriteError is kExitWriteFailed, any other exception and every command-line error
// kExitBadInput.
int Main(int argc, char** argv);

}  // namespace solobench::cli
