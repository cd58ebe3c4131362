// Gait: the contact pattern of the four feet over the steady window.
//
// Duty factor per foot (fraction of a cycle in contact), the gait period (touchdown to
// touchdown of the same foot), each foot's touchdown phase relative to FL, the correlation of
// each pair of feet's contact flags, and a label.
//
// The label rests on the contact cross-correlation of the six foot pairs at zero lag (Pearson's
// r of the two feet's 0/1 contact flags over the window): feet that land and lift together
// correlate near +1, feet in opposite phase near −1, feet a quarter cycle apart in a walk near
// −1/3. The pairs fall in three groups: transverse (FL+FR, HL+HR), lateral (FL+HL, FR+HR) and
// diagonal (FL+HR, FR+HL). A group stands out by its separation, the smaller correlation of its
// two pairs minus the largest of the four other pairs. Then:
//   stand   no foot leaves the ground;
//   pronk   every pair correlates at pronk_min_correlation or more;
//   trot    the diagonal group stands out by min_two_beat_separation or more;
//   pace    the lateral group does;
//   bound   the transverse group does (the paper's "leap"), and the front feet land within
//           max_bound_pair_lag_cycle of each other, the hind feet too, whatever the lag from
//           the front pair to the hind pair;
//   walk    neither the diagonal nor the lateral group stands out by more than
//           max_walk_separation, nor the transverse group unless its pairs land at least
//           min_walk_transverse_lag_cycle apart; every foot is on the ground more than
//           walk_min_duty_factor of its cycle; no two touchdowns are closer than
//           min_beat_gap_cycle (four beats, in any order: the paper's "crawl");
//   unknown anything else: a pattern between two and four beats, a disturbed trot whose front
//           feet barely touch down, a foot that never lands or never lifts while others do.
// Correlations use whole stances rather than touchdown instants, so a foot landing a control
// step early or late moves them little, and no tie between touchdowns decides anything. The
// two-beat and walk bands leave gaps between them in separation and in lag, so no rounding
// turns one gait into another: at worst it turns a gait into unknown.
// The metrics map carries the label as gait_code (GaitType's value); ToString(GaitTypeFromCode(
// code)) gives the label back.
#pragma once

#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "metrics/trajectory.h"

namespace solobench::metrics {

enum class GaitType {
  kUnknown = 0,
  kStand = 1,
  kTrot = 2,
  kBound = 3,
  kPace = 4,
  kWalk = 5,
  kPronk = 6
};
const char* ToString(
    GaitType type);  // "unknown", "stand", "trot", "bound", "pace", "walk", "pronk"
GaitType GaitTypeFromCode(double code);  // kUnknown for NaN and for codes out of range
// The label a policy's gait should show: "trot" → trot, "leap" and "bound" → bound, "crawl" and
// "walk" → walk, "pace", "pronk", "stand" → themselves; anything else (e.g. "none") kUnknown,
// meaning no expectation.
GaitType ExpectedGaitType(const std::string& gait_name);

inline constexpr int kNumFeet = 4;
// The order of every per-foot array below; feet are found in Trajectory::foot_names by these.
inline constexpr std::array<const char*, kNumFeet> kFootOrder = {"FL", "FR", "HL", "HR"};
using FootArray = std::array<double, kNumFeet>;
inline constexpr FootArray kNanFeet = {
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};

struct GaitOptions {
  // Contact or swing runs shorter than this many samples, between two longer ones, are contact
  // chatter and are merged into their neighbours.
  int min_run_samples = 2;
  // Two beats: the group's separation at least this (the shipped trots reach 0.2 and more,
  // their hind feet landing up to 0.15 cycle early) ...
  double min_two_beat_separation = 0.15;
  // ... and, for a bound, the front feet within this of each other and the hind feet too, in
  // cycles. The shipped crawl lands its front feet a fifth of a cycle apart, its hind feet
  // too, on stances of 0.6–0.7 that overlap: by correlation alone its four beats read as a
  // bound; the shipped leaps' pairs land within 0.14.
  double max_bound_pair_lag_cycle = 1.0 / 6;
  // Walk: no diagonal or lateral group standing out by more than this, nor a transverse group
  // whose pairs lag less than the next (the gaps between these and the two-beat bands are
  // unknown) ...
  double max_walk_separation = 0.1;
  double min_walk_transverse_lag_cycle = 0.2;
  // ... every foot's duty factor above this (each foot on the ground more than half its cycle:
  // the walking gaits' definition; a trot's front feet that only touch down do not walk) ...
  double walk_min_duty_factor = 0.5;
  // ... and no two touchdowns closer than this, in cycles (two control steps at a 0.35 s
  // period: what 50 Hz contact flags can tell apart).
  double min_beat_gap_cycle = 0.1;
  // Pronk: every pair at least this correlated.
  double pronk_min_correlation = 0.25;
};

// The six foot pairs, in the order of GaitPattern::pair_correlation: transverse FL+FR, HL+HR;
// lateral FL+HL, FR+HR; diagonal FL+HR, FR+HL (indices into kFootOrder).
inline constexpr int kNumPairs = 6;
inline constexpr std::array<std::array<int, 2>, kNumPairs> kFootPairs = {
    {{0, 1}, {2, 3}, {0, 2}, {1, 3}, {0, 3}, {1, 2}}};
using PairArray = std::array<double, kNumPairs>;

inline constexpr double kNaNPair = std::numeric_limits<double>::quiet_NaN();

struct GaitPattern {
  bool analyzed = false;  // false when the window held fewer than kMinWindowSamples samples
  GaitType type = GaitType::kUnknown;
  // Touchdown-to-touchdown time, s: the median interval over all feet, refined as the mean of
  // the intervals within ±50 % of it (so one missed step does not skew it). NaN without steps.
  double period_s = std::numeric_limits<double>::quiet_NaN();
  // Fraction of samples in contact, counted between the foot's first and last touchdown (whole
  // cycles) when it has two, else over the whole window.
  FootArray duty_factor = kNanFeet;
  // Pearson's r of each pair's debounced contact flags over the window, kFootPairs' order;
  // NaN for a pair with a foot whose flags never change.
  PairArray pair_correlation = {kNaNPair, kNaNPair, kNaNPair, kNaNPair, kNaNPair, kNaNPair};
  // Circular mean, over the foot's touchdowns, of its phase within the FL stride holding it:
  // (t − FL touchdown before) / (FL touchdown after − FL touchdown before), in cycles [0, 1);
  // FL's is 0. NaN when no touchdown of the foot falls between two of FL's.
  FootArray phase_offset_cycle = kNanFeet;
};

// The pattern of contact flags contact[k][i] (foot k in kFootOrder, sample i at time t_s[i]).
// Throws std::invalid_argument when a foot's flags and t_s differ in length.
GaitPattern AnalyzeContacts(const std::vector<double>& t_s,
                            const std::array<std::vector<bool>, kNumFeet>& contact,
                            const GaitOptions& options = {});

// The label for given duty factors, phase offsets and pair correlations (stand is told from
// contacts, in AnalyzeContacts, not here). A NaN correlation: unknown.
GaitType ClassifyGait(const FootArray& duty_factor, const FootArray& phase_offset_cycle,
                      const PairArray& pair_correlation, const GaitOptions& options = {});

// The pair correlations of ideal square contact waves: foot k in contact from phase
// offset[k] for duty[k] of every cycle. What a clean gait's contacts give; tests and examples
// build patterns from it.
PairArray IdealPairCorrelations(const FootArray& duty, const FootArray& offset);

// AnalyzeContacts over the steady window [steady_start_s, end]; not analyzed when the samples
// carry no contact flags at all. Throws std::invalid_argument when foot_names (if given) lacks
// one of kFootOrder, or a sample has too few contact flags.
GaitPattern AnalyzeGait(const Trajectory& trajectory, double steady_start_s,
                        const GaitOptions& options = {});

}  // namespace solobench::metrics
