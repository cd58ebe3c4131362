// Gait: the contact pattern of the four feet over the steady window.
//
// Duty factor per foot (fraction of a cycle in contact), the gait period (touchdown to
// touchdown of the same foot), each foot's touchdown phase relative to FL, and a label:
//   stand  no foot leaves the ground;
//   trot   diagonal pairs in phase (FL+HR, FR+HL), the pairs half a cycle apart;
//   bound  front pair and hind pair each in phase, half a cycle apart (the paper's "leap");
//   pace   lateral pairs in phase (FL+HL, FR+HR), half a cycle apart;
//   pronk  all four in phase;
//   walk   four-beat: the feet a quarter cycle apart in some order, mean duty factor > 0.5
//          (the paper's "crawl");
//   unknown anything else (also: a foot that never touches down, or never lifts while others do).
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
  // How far, in cycles, each foot's phase may be from a pattern's and still match it.
  double phase_tolerance_cycle = 0.1;
  double walk_min_duty_factor = 0.5;  // a four-beat gait with less is not a walk
};

struct GaitPattern {
  bool analyzed = false;  // false when the window held fewer than kMinWindowSamples samples
  GaitType type = GaitType::kUnknown;
  // Touchdown-to-touchdown time, s: the median interval over all feet, refined as the mean of
  // the intervals within ±50 % of it (so one missed step does not skew it). NaN without steps.
  double period_s = std::numeric_limits<double>::quiet_NaN();
  // Fraction of samples in contact, counted between the foot's first and last touchdown (whole
  // cycles) when it has two, else over the whole window.
  FootArray duty_factor = kNanFeet;
  // Circular mean, over the foot's touchdowns, of (t − nearest FL touchdown) / period, in
  // cycles [0, 1); FL's is 0. NaN when FL or the foot never touches down.
  FootArray phase_offset_cycle = kNanFeet;
};

// The pattern of contact flags contact[k][i] (foot k in kFootOrder, sample i at time t_s[i]).
// Throws std::invalid_argument when a foot's flags and t_s differ in length.
GaitPattern AnalyzeContacts(const std::vector<double>& t_s,
                            const std::array<std::vector<bool>, kNumFeet>& contact,
                            const GaitOptions& options = {});

// The label for given duty factors and phase offsets (stand is told from contacts, in
// AnalyzeContacts, not here).
GaitType ClassifyGait(const FootArray& duty_factor, const FootArray& phase_offset_cycle,
                      const GaitOptions& options = {});

// AnalyzeContacts over the steady window [steady_start_s, end]; not analyzed when the samples
// carry no contact flags at all. Throws std::invalid_argument when foot_names (if given) lacks
// one of kFootOrder, or a sample has too few contact flags.
GaitPattern AnalyzeGait(const Trajectory& trajectory, double steady_start_s,
                        const GaitOptions& options = {});

}  // namespace solobench::metrics
