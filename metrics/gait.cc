#include "metrics/gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "metrics/statistics.h"
#include "metrics/window.h"

namespace solobench::metrics {

namespace {

// Flips the shortest interior run (one with runs on both sides) shorter than min_run, until
// none is left; the first and last runs are cut by the window and say nothing about chatter.
std::vector<bool> Debounce(std::vector<bool> c, int min_run) {
  for (;;) {
    size_t best_begin = 0, best_end = 0;
    for (size_t b = 0, e = 0; b < c.size(); b = e) {
      for (e = b; e < c.size() && c[e] == c[b];) ++e;
      const bool interior = b > 0 && e < c.size();
      const bool shorter = best_end == 0 || e - b < best_end - best_begin;
      if (interior && e - b < static_cast<size_t>(min_run) && shorter) {
        best_begin = b;
        best_end = e;
      }
    }
    if (best_end == 0) return c;
    for (size_t i = best_begin; i < best_end; ++i) c[i] = !c[i];
  }
}

// Sample indices where the foot lands: in contact, and not at the previous sample.
std::vector<size_t> Touchdowns(const std::vector<bool>& c) {
  std::vector<size_t> td;
  for (size_t i = 1; i < c.size(); ++i) {
    if (c[i] && !c[i - 1]) td.push_back(i);
  }
  return td;
}

double DutyFactor(const std::vector<bool>& c, const std::vector<size_t>& td) {
  const size_t begin = td.size() >= 2 ? td.front() : 0;
  const size_t end = td.size() >= 2 ? td.back() : c.size();
  if (end <= begin) return kNaN;
  const auto n =
      std::count(c.begin() + static_cast<long>(begin), c.begin() + static_cast<long>(end), true);
  return static_cast<double>(n) / static_cast<double>(end - begin);
}

double Period(const std::vector<double>& t_s, const std::array<std::vector<size_t>, kNumFeet>& td) {
  std::vector<double> intervals;
  for (const auto& foot : td) {
    for (size_t i = 1; i < foot.size(); ++i) intervals.push_back(t_s[foot[i]] - t_s[foot[i - 1]]);
  }
  const double rough = Median(intervals);
  std::vector<double> near;
  for (double dt : intervals) {
    if (dt >= 0.5 * rough && dt <= 1.5 * rough) near.push_back(dt);
  }
  return Mean(near);
}

// Circular mean of (t − nearest reference touchdown) / period over the foot's touchdowns.
double PhaseOffset(const std::vector<double>& foot_t, const std::vector<double>& ref_t,
                   double period_s) {
  if (foot_t.empty() || ref_t.empty() || !(period_s > 0)) return kNaN;
  double sum_cos = 0, sum_sin = 0;
  for (double t : foot_t) {
    const auto after = std::lower_bound(ref_t.begin(), ref_t.end(), t);
    double nearest = after == ref_t.end() ? ref_t.back() : *after;
    if (after != ref_t.begin() && std::abs(t - *(after - 1)) < std::abs(t - nearest)) {
      nearest = *(after - 1);
    }
    const double angle = 2 * std::numbers::pi * (t - nearest) / period_s;
    sum_cos += std::cos(angle);
    sum_sin += std::sin(angle);
  }
  const double cycles = std::atan2(sum_sin, sum_cos) / (2 * std::numbers::pi);
  return cycles < 0 ? cycles + 1 : cycles;
}

// Distance between two phases on the unit circle of cycles, in [0, 0.5].
double PhaseDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1 - d);
}

bool Matches(const FootArray& offset, const FootArray& pattern, double tol) {
  for (int k = 0; k < kNumFeet; ++k) {
    if (!(PhaseDistance(offset[k], pattern[k]) <= tol)) return false;
  }
  return true;
}

// Each foot a quarter cycle from the others: rounding to quarters hits all four.
bool IsFourBeat(const FootArray& offset, double tol) {
  std::array<bool, 4> taken{};
  for (double phase : offset) {
    if (!std::isfinite(phase)) return false;
    const double quarters = std::round(phase * 4);
    const int q = static_cast<int>(quarters) % 4;
    if (!(PhaseDistance(phase, quarters / 4) <= tol) || taken[q]) return false;
    taken[q] = true;
  }
  return true;
}

}  // namespace

const char* ToString(GaitType type) {
  switch (type) {
    case GaitType::kUnknown:
      return "unknown";
    case GaitType::kStand:
      return "stand";
    case GaitType::kTrot:
      return "trot";
    case GaitType::kBound:
      return "bound";
    case GaitType::kPace:
      return "pace";
    case GaitType::kWalk:
      return "walk";
    case GaitType::kPronk:
      return "pronk";
  }
  return "unknown";
}

GaitType GaitTypeFromCode(double code) {
  if (!(code >= 0 && code <= static_cast<double>(GaitType::kPronk))) return GaitType::kUnknown;
  return static_cast<GaitType>(static_cast<int>(std::round(code)));
}

GaitType ExpectedGaitType(const std::string& name) {
  if (name == "trot") return GaitType::kTrot;
  if (name == "leap" || name == "bound") return GaitType::kBound;
  if (name == "crawl" || name == "walk") return GaitType::kWalk;
  if (name == "pace") return GaitType::kPace;
  if (name == "pronk") return GaitType::kPronk;
  if (name == "stand") return GaitType::kStand;
  return GaitType::kUnknown;
}

GaitType ClassifyGait(const FootArray& duty_factor, const FootArray& phase_offset_cycle,
                      const GaitOptions& options) {
  const double tol = options.phase_tolerance_cycle;
  //                                          FL   FR   HL   HR
  if (Matches(phase_offset_cycle, FootArray{0.0, 0.5, 0.5, 0.0}, tol)) return GaitType::kTrot;
  if (Matches(phase_offset_cycle, FootArray{0.0, 0.0, 0.5, 0.5}, tol)) return GaitType::kBound;
  if (Matches(phase_offset_cycle, FootArray{0.0, 0.5, 0.0, 0.5}, tol)) return GaitType::kPace;
  if (Matches(phase_offset_cycle, FootArray{0.0, 0.0, 0.0, 0.0}, tol)) return GaitType::kPronk;
  const double mean_duty = (duty_factor[0] + duty_factor[1] + duty_factor[2] + duty_factor[3]) / 4;
  if (IsFourBeat(phase_offset_cycle, tol) && mean_duty > options.walk_min_duty_factor) {
    return GaitType::kWalk;
  }
  return GaitType::kUnknown;
}

GaitPattern AnalyzeContacts(const std::vector<double>& t_s,
                            const std::array<std::vector<bool>, kNumFeet>& contact,
                            const GaitOptions& options) {
  GaitPattern pattern;
  for (int k = 0; k < kNumFeet; ++k) {
    if (contact[k].size() != t_s.size()) {
      throw std::invalid_argument(std::string("AnalyzeContacts: foot ") + kFootOrder[k] + " has " +
                                  std::to_string(contact[k].size()) + " contact flags for " +
                                  std::to_string(t_s.size()) + " sample times");
    }
  }
  if (t_s.size() < kMinWindowSamples) return pattern;
  pattern.analyzed = true;
  // chatter out, then touchdowns and duty factors per foot
  std::array<std::vector<bool>, kNumFeet> c;
  std::array<std::vector<size_t>, kNumFeet> td;
  bool all_planted = true;
  for (int k = 0; k < kNumFeet; ++k) {
    c[k] = Debounce(contact[k], options.min_run_samples);
    td[k] = Touchdowns(c[k]);
    pattern.duty_factor[k] = DutyFactor(c[k], td[k]);
    all_planted = all_planted && std::all_of(c[k].begin(), c[k].end(), [](bool b) { return b; });
  }
  if (all_planted) {
    pattern.type = GaitType::kStand;
    return pattern;
  }
  // one period for all feet; phases against FL's touchdowns
  pattern.period_s = Period(t_s, td);
  std::array<std::vector<double>, kNumFeet> td_t;
  for (int k = 0; k < kNumFeet; ++k) {
    for (size_t i : td[k]) td_t[k].push_back(t_s[i]);
  }
  for (int k = 0; k < kNumFeet; ++k) {
    pattern.phase_offset_cycle[k] = PhaseOffset(td_t[k], td_t[0], pattern.period_s);
  }
  if (!td_t[0].empty()) pattern.phase_offset_cycle[0] = 0;
  pattern.type = ClassifyGait(pattern.duty_factor, pattern.phase_offset_cycle, options);
  return pattern;
}

GaitPattern AnalyzeGait(const Trajectory& trajectory, double steady_start_s,
                        const GaitOptions& options) {
  // where each foot of kFootOrder sits in the samples' per-foot vectors
  std::array<size_t, kNumFeet> index{0, 1, 2, 3};
  if (!trajectory.foot_names.empty()) {
    for (int k = 0; k < kNumFeet; ++k) {
      const auto& names = trajectory.foot_names;
      const auto it = std::find(names.begin(), names.end(), kFootOrder[k]);
      if (it == names.end()) {
        std::string got;
        for (const auto& n : names) got += (got.empty() ? "" : ", ") + n;
        throw std::invalid_argument(std::string("AnalyzeGait: no foot named ") + kFootOrder[k] +
                                    " in foot_names [" + got + "]");
      }
      index[k] = static_cast<size_t>(it - names.begin());
    }
  }
  const auto window = SteadyWindow(trajectory, steady_start_s);
  // a trajectory that recorded no contacts has no gait to speak of
  if (!window.empty() && window.front().foot_contact.empty()) return {};
  std::vector<double> t_s;
  std::array<std::vector<bool>, kNumFeet> contact;
  for (const TrajectorySample& s : window) {
    t_s.push_back(s.t_s);
    for (int k = 0; k < kNumFeet; ++k) {
      if (index[k] >= s.foot_contact.size()) {
        throw std::invalid_argument("AnalyzeGait: sample at t = " + std::to_string(s.t_s) +
                                    " has " + std::to_string(s.foot_contact.size()) +
                                    " contact flags, foot " + kFootOrder[k] + " is number " +
                                    std::to_string(index[k] + 1));
      }
      contact[k].push_back(s.foot_contact[index[k]]);
    }
  }
  return AnalyzeContacts(t_s, contact, options);
}

}  // namespace solobench::metrics
