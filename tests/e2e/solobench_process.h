// Runs the solobench binary through the shell, for the end-to-end tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace solobench::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `solobench ARGS`; `shell_prefix` comes before it on the shell's line: "ulimit -f 4;",
// "VAR=1", "PATH=dir:$PATH".
inline CliResult RunSolobench(const std::string& args, const std::string& shell_prefix = "") {
  const std::string cmd = shell_prefix + " " + SOLOBENCH_BINARY + " " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace solobench::testing
