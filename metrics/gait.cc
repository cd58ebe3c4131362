#include "metrics/gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// Circular mean of the foot's touchdown phases within the reference foot's strides: a
// touchdown at t in [ref_k, ref_k+1) has phase (t − ref_k) / (ref_k+1 − ref_k). Local, so
// neither an error in the period nor stride-to-stride variation accumulates, and free of
// ties: every t has exactly one bracketing stride.
double PhaseOffset(const std::vector<double>& foot_t, const std::vector<double>& ref_t) {
  double sum_cos = 0, sum_sin = 0;
  int n = 0;
  for (double t : foot_t) {
    const auto after = std::upper_bound(ref_t.begin(), ref_t.end(), t);
    if (after == ref_t.begin() || after == ref_t.end()) continue;  // outside FL's strides
    const double before = *(after - 1);
    const double angle = 2 * std::numbers::pi * (t - before) / (*after - before);
    sum_cos += std::cos(angle);
    sum_sin += std::sin(angle);
    ++n;
  }
  if (n == 0) return kNaN;
  const double cycles = std::atan2(sum_sin, sum_cos) / (2 * std::numbers::pi);
  return cycles < 0 ? cycles + 1 : cycles;
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double Wrap01(double x) { return x - std::floor(x); }

// Pearson's r of two 0/1 series; NaN when either never changes.
double Correlation(const std::vector<bool>& a, const std::vector<bool>& b) {
  const double n = static_cast<double>(a.size());
  double sa = 0, sb = 0, sab = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    sb += b[i];
    sab += a[i] && b[i];
  }
  const double pa = sa / n, pb = sb / n;
  const double var = pa * (1 - pa) * pb * (1 - pb);
  if (!(var > 0)) return kNaN;
  return (sab / n - pa * pb) / std::sqrt(var);
}

// A group's separation: its weaker pair minus the strongest pair outside it.
double Separation(const PairArray& r, int first_pair) {
  const double inside = std::min(r[first_pair], r[first_pair + 1]);
  double outside = -kInfinity;
  for (int p = 0; p < kNumPairs; ++p)
    if (p != first_pair && p != first_pair + 1) outside = std::max(outside, r[p]);
  return inside - outside;
}

// Distance between two phases on the circle of cycles, in [0, 0.5].
double PhaseLag(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

// Length of the overlap of stance arcs [a, a + da) and [b, b + db) on the unit circle.
double ArcOverlap(double a, double da, double b, double db) {
  double overlap = 0;
  for (int shift = -1; shift <= 1; ++shift) {
    const double lo = std::max(a, b + shift), hi = std::min(a + da, b + db + shift);
    overlap += std::max(0.0, hi - lo);
  }
  return overlap;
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
                      const PairArray& r, const GaitOptions& options) {
  for (double x : r)
    if (!std::isfinite(x)) return GaitType::kUnknown;
  FootArray phase;
  for (int k = 0; k < kNumFeet; ++k) {
    if (!std::isfinite(phase_offset_cycle[k])) return GaitType::kUnknown;
    phase[k] = Wrap01(phase_offset_cycle[k]);
  }
  if (*std::min_element(r.begin(), r.end()) >= options.pronk_min_correlation)
    return GaitType::kPronk;
  // each group by its first pair in kFootPairs: how far it stands out by correlation
  constexpr int kTransverse = 0, kLateral = 2, kDiagonal = 4;
  const double transverse = Separation(r, kTransverse), lateral = Separation(r, kLateral),
               diagonal = Separation(r, kDiagonal);
  // the larger of the front pair's and the hind pair's touchdown lags
  const double transverse_lag =
      std::max(PhaseLag(phase[0], phase[1]), PhaseLag(phase[2], phase[3]));
  if (diagonal >= options.min_two_beat_separation) return GaitType::kTrot;
  if (lateral >= options.min_two_beat_separation) return GaitType::kPace;
  if (transverse >= options.min_two_beat_separation &&
      transverse_lag <= options.max_bound_pair_lag_cycle)
    return GaitType::kBound;
  // a walk: no group nearly together (between the bands: unknown) ...
  if (std::max(diagonal, lateral) > options.max_walk_separation) return GaitType::kUnknown;
  if (transverse > options.max_walk_separation &&
      transverse_lag < options.min_walk_transverse_lag_cycle)
    return GaitType::kUnknown;
  // ... every foot mostly down, and the touchdowns apart
  for (int k = 0; k < kNumFeet; ++k)
    if (!(duty_factor[k] > options.walk_min_duty_factor)) return GaitType::kUnknown;
  std::sort(phase.begin(), phase.end());
  double smallest_gap = 1.0 - phase[3] + phase[0];
  for (int k = 0; k + 1 < kNumFeet; ++k)
    smallest_gap = std::min(smallest_gap, phase[k + 1] - phase[k]);
  return smallest_gap >= options.min_beat_gap_cycle ? GaitType::kWalk : GaitType::kUnknown;
}

PairArray IdealPairCorrelations(const FootArray& duty, const FootArray& offset) {
  PairArray r;
  for (int p = 0; p < kNumPairs; ++p) {
    const int a = kFootPairs[p][0], b = kFootPairs[p][1];
    const double both = ArcOverlap(Wrap01(offset[a]), duty[a], Wrap01(offset[b]), duty[b]);
    const double var = duty[a] * (1 - duty[a]) * duty[b] * (1 - duty[b]);
    r[p] = var > 0 ? (both - duty[a] * duty[b]) / std::sqrt(var) : kNaN;
  }
  return r;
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
    pattern.phase_offset_cycle[k] = PhaseOffset(td_t[k], td_t[0]);
  }
  if (td_t[0].size() >= 2) pattern.phase_offset_cycle[0] = 0;
  for (int p = 0; p < kNumPairs; ++p)
    pattern.pair_correlation[p] = Correlation(c[kFootPairs[p][0]], c[kFootPairs[p][1]]);
  pattern.type = ClassifyGait(pattern.duty_factor, pattern.phase_offset_cycle,
                              pattern.pair_correlation, options);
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
