// Progress of a long run: episodes done, rate and ETA. On a terminal one line redrawn in place
// (at most a few times a second); in CI logs (not a terminal, or CI=true) one line a minute, so
// logs stay readable.
#pragma once

#include <chrono>
#include <ostream>

namespace solobench::run {

class Progress {
 public:
  Progress(size_t total, std::ostream& out, bool interactive);
  // Call whenever counts change; prints only when due.
  void Update(size_t done, size_t failed);
  // Final line, always printed.
  void Finish(size_t done, size_t failed, bool interrupted);
  // Whether standard error is a terminal and CI is not set.
  static bool InteractiveStderr();

 private:
  void Print(size_t done, size_t failed, bool final_line);
  size_t total_;
  std::ostream& out_;
  bool interactive_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace solobench::run
