#include "reports/process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace solobench::reports {

namespace fs = std::filesystem;

ProcessResult RunProcess(const std::vector<std::string>& argv, const fs::path& cwd) {
  if (argv.empty()) throw std::invalid_argument("RunProcess: no program");
  ProcessResult result;
  // output to unlinked temporary files, so neither stream can fill a pipe and stall the child
  char out_name[] = "/tmp/solobench_out_XXXXXX";
  char err_name[] = "/tmp/solobench_err_XXXXXX";
  const int out_fd = mkstemp(out_name);
  const int err_fd = mkstemp(err_name);
  if (out_fd < 0 || err_fd < 0) throw std::runtime_error("RunProcess: cannot create temp files");
  unlink(out_name);
  unlink(err_name);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string dir = cwd.string();
  const pid_t pid = fork();
  if (pid < 0) {
    close(out_fd);
    close(err_fd);
    throw std::runtime_error("RunProcess: fork failed");
  }
  if (pid == 0) {
    // child: only async-signal-safe calls until exec
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    if (!dir.empty() && chdir(dir.c_str()) != 0) _exit(126);
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) break;
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.exit_status = 128 + WTERMSIG(status);
  auto slurp = [](int fd) {
    std::string s;
    lseek(fd, 0, SEEK_SET);
    char buf[4096];
    for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) s.append(buf, static_cast<size_t>(n));
    close(fd);
    return s;
  };
  result.out = slurp(out_fd);
  result.err = slurp(err_fd);
  if (result.exit_status == 127 && result.err.empty()) result.err = "cannot run " + argv[0];
  return result;
}

}  // namespace solobench::reports
