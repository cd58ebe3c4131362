// Reporter: the one lifecycle every output format follows (google/benchmark, Catch2):
//
//   Begin(context)  once, with the run's provenance;
//   Add(rows)       any number of times, one table per grouping (rows of one GroupBy);
//   AddRecords(rs)  any number of times, per-episode rows, for formats that want them;
//   End()           once; the reporter finishes its output and flushes nothing it does not own.
//
// A reporter writes to a std::ostream it is given and never owns, so tests read a string and
// the CLI can send each format to its own file (run::WriteOutputs, one file per format of
// reports/formats.h). Calls out of order throw std::logic_error: a report with a missing header or
// a table after the closing brace is worse than a crash.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "metrics/record.h"
#include "reports/aggregate.h"
#include "reports/provenance.h"

namespace solobench::reports {

class Reporter {
 public:
  virtual ~Reporter() = default;

  void Begin(const RunContext& context) {
    if (state_ != State::kNew) throw std::logic_error("Reporter: Begin called twice");
    state_ = State::kOpen;
    OnBegin(context);
  }
  // title: a heading or caption; empty: DefaultTitle(rows).
  void Add(const std::vector<AggregateRow>& rows, const std::string& title = "") {
    RequireOpen("Add");
    OnAdd(rows, title.empty() ? DefaultTitle(rows) : title);
  }
  void AddRecords(const std::vector<metrics::EpisodeRecord>& records) {
    RequireOpen("AddRecords");
    OnRecords(records);
  }
  void End() {
    RequireOpen("End");
    state_ = State::kEnded;
    OnEnd();
  }

 protected:
  virtual void OnBegin(const RunContext& context) = 0;
  virtual void OnAdd(const std::vector<AggregateRow>& rows, const std::string& title) = 0;
  virtual void OnRecords(const std::vector<metrics::EpisodeRecord>& /*records*/) {}
  virtual void OnEnd() {}

  // For format-specific additions (LaTeX's paper layouts) that obey the same lifecycle.
  void RequireOpen(const char* call) const {
    if (state_ == State::kNew)
      throw std::logic_error(std::string("Reporter: ") + call + " before Begin");
    if (state_ == State::kEnded)
      throw std::logic_error(std::string("Reporter: ") + call + " after End");
  }

 private:
  enum class State { kNew, kOpen, kEnded };
  State state_ = State::kNew;
};

// --- number formatting shared by the formats ---

// Every bit of a double (%.17g round-trips); non-finite values spelled "nan", "inf", "-inf"
// so that the C library's "-nan" never reaches a file.
inline std::string FormatFull(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

inline std::string FormatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return FormatFull(value);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

// Decimals for a mean shown with its spread: enough for two significant digits of the spread,
// or three of the value when there is no spread, between 0 and 6. People compare rows by eye;
// more digits than the spread supports only hide the difference that matters.
inline int DisplayDecimals(double value, double spread) {
  const double basis = std::isfinite(spread) && spread > 0 ? spread : std::fabs(value);
  const int significant = std::isfinite(spread) && spread > 0 ? 2 : 3;
  if (!std::isfinite(basis) || basis == 0) return 2;
  const int decimals = significant - 1 - static_cast<int>(std::floor(std::log10(basis)));
  return decimals < 0 ? 0 : (decimals > 6 ? 6 : decimals);
}

}  // namespace solobench::reports
