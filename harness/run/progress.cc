#include "harness/run/progress.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace solobench::run {

namespace {

std::string Clock(double s) {
  if (!(s >= 0) || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

}  // namespace

Progress::Progress(size_t total, std::ostream& out, bool interactive)
    : total_(total),
      out_(out),
      interactive_(interactive),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

bool Progress::InteractiveStderr() {
  const char* ci = std::getenv("CI");
  return isatty(STDERR_FILENO) && !(ci && std::strcmp(ci, "true") == 0);
}

void Progress::Update(size_t done, size_t failed) {
  const auto now = std::chrono::steady_clock::now();
  const auto every = interactive_ ? std::chrono::milliseconds(200) : std::chrono::seconds(60);
  if (now - last_ < every) return;
  last_ = now;
  Print(done, failed, false);
}

void Progress::Finish(size_t done, size_t failed, bool interrupted) {
  Print(done, failed, true);
  if (interrupted) out_ << "interrupted: " << done << " finished episodes kept\n";
  out_.flush();
}

void Progress::Print(size_t done, size_t failed, bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : -1;
  char line[160];
  std::snprintf(line, sizeof line, "[%zu/%zu] %5.1f%%  %.2f episodes/s  elapsed %s  ETA %s%s", done,
                total_, total_ ? 100.0 * done / total_ : 100.0, rate, Clock(elapsed).c_str(),
                final_line ? "0:00" : Clock(eta).c_str(),
                failed ? ("  (" + std::to_string(failed) + " not survived)").c_str() : "");
  if (interactive_) {
    out_ << "\r" << line << "\033[K" << (final_line ? "\n" : "");
  } else {
    out_ << line << "\n";
  }
  out_.flush();
}

}  // namespace solobench::run
