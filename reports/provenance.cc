#include "reports/provenance.h"

#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string_view>

namespace solobench::reports {

namespace {

// Single-quoted for /bin/sh: a ' inside becomes '\'' (close, escaped quote, reopen).
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool NeedsQuotes(const std::string& s) {
  if (s.empty()) return true;
  for (unsigned char c : s)
    if (!(std::isalnum(c) ||
          std::string_view("-_./=:,+@%").find(static_cast<char>(c)) != std::string_view::npos))
      return true;
  return false;
}

// Runs a command through the shell and returns its stdout; ok is false on a non-zero exit.
std::string Capture(const std::string& command, bool& ok) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ok = false;
    return out;
  }
  std::array<char, 256> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  ok = pclose(pipe) == 0;
  return out;
}

// --no-optional-locks: `git status` would otherwise refresh the index and take
// .git/index.lock in the user's tree, racing their own git commands; provenance only reads.
std::string Git(const std::string& source_dir, const std::string& args, bool& ok) {
  return Capture(
      "git --no-optional-locks -C " + ShellQuote(source_dir) + " " + args + " 2>/dev/null", ok);
}

}  // namespace

std::string GitCommit(const std::string& source_dir) {
  bool ok = false;
  std::string out = Git(source_dir, "rev-parse HEAD", ok);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return ok && !out.empty() ? out : "unknown";
}

bool GitDirty(const std::string& source_dir, const std::vector<std::string>& exclude) {
  bool ok = false;
  std::string args = "status --porcelain --untracked-files=no";
  std::string pathspec;
  for (const std::string& path : exclude) {
    // git refuses a pathspec outside the work tree (and the status would read clean): a
    // folder outside the source tree excludes nothing.
    const auto inside = std::filesystem::weakly_canonical(path).lexically_relative(
        std::filesystem::weakly_canonical(source_dir));
    if (!path.empty() && !inside.empty() && *inside.begin() != "..")
      pathspec += " " + ShellQuote(":(exclude)" + inside.string());
  }
  if (!pathspec.empty()) args += " -- ." + pathspec;
  const std::string out = Git(source_dir, args, ok);
  return ok && !out.empty();
}

std::string HostName() {
  std::array<char, 256> buf{};
  if (gethostname(buf.data(), buf.size() - 1) != 0 || buf[0] == '\0') return "unknown";
  return buf.data();
}

std::string CompilerName() {
#if defined(__clang__)
  return "clang " + std::to_string(__clang_major__) + "." + std::to_string(__clang_minor__) + "." +
         std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
  return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "unknown";
#endif
}

std::string FormatUtc(std::chrono::system_clock::time_point time) {
  const std::time_t t = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&t, &utc);
  std::array<char, 32> buf{};
  std::strftime(buf.data(), buf.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf.data();
}

std::string JoinCommandLine(const std::vector<std::string>& args) {
  std::string out;
  for (size_t i = 0; i < args.size(); ++i)
    out += (i ? " " : "") + (NeedsQuotes(args[i]) ? ShellQuote(args[i]) : args[i]);
  return out;
}

RunContext CollectProvenance(const std::string& source_dir,
                             const std::vector<std::string>& command_line) {
  RunContext context;
#ifdef SOLOBENCH_VERSION
  context.solobench_version = SOLOBENCH_VERSION;
#endif
#ifdef SOLOBENCH_BUILD_TYPE
  context.build_type = SOLOBENCH_BUILD_TYPE;
#endif
  if (!source_dir.empty()) {
    context.git_commit = GitCommit(source_dir);
    context.git_dirty = context.git_commit != "unknown" && GitDirty(source_dir);
  }
  context.compiler = CompilerName();
  context.host = HostName();
  context.start_time_utc = FormatUtc(std::chrono::system_clock::now());
  context.command_line = JoinCommandLine(command_line);
  return context;
}

std::vector<std::string> TableNotes(const RunContext& context) {
  std::vector<std::string> notes;
  for (const auto& s : context.scenarios)
    if (!s.table_note.empty()) notes.push_back(s.name + ": " + s.table_note);
  return notes;
}

}  // namespace solobench::reports
