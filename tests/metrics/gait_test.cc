#include "metrics/gait.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tests/metrics/synthetic.h"

namespace solobench::metrics {
namespace {

using synthetic::MakeTrajectory;
constexpr double kPhaseTol = 0.02;  // cycles
constexpr double kDutyTol = 0.02;

Trajectory Periodic(double period_s, const FootArray& duty, const FootArray& offset) {
  return MakeTrajectory(15.0,
                        [&](TrajectorySample& s) { synthetic::Gait(s, period_s, duty, offset); });
}

double PhaseError(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1 - d);
}

void ExpectPattern(const GaitPattern& p, GaitType type, double period_s, const FootArray& duty,
                   const FootArray& offset) {
  EXPECT_TRUE(p.analyzed);
  EXPECT_EQ(p.type, type) << ToString(p.type) << " instead of " << ToString(type);
  EXPECT_NEAR(p.period_s, period_s, 0.01 * period_s);
  for (int k = 0; k < kNumFeet; ++k) {
    EXPECT_NEAR(p.duty_factor[k], duty[k], kDutyTol) << kFootOrder[k];
    EXPECT_LE(PhaseError(p.phase_offset_cycle[k], offset[k]), kPhaseTol)
        << kFootOrder[k] << ": " << p.phase_offset_cycle[k] << " instead of " << offset[k];
  }
}

struct Case {
  const char* name;
  GaitType type;
  FootArray duty, offset;  // FL, FR, HL, HR
};
const Case kCases[] = {
    {"trot", GaitType::kTrot, {0.6, 0.6, 0.6, 0.6}, {0.0, 0.5, 0.5, 0.0}},
    {"bound", GaitType::kBound, {0.4, 0.4, 0.35, 0.35}, {0.0, 0.0, 0.5, 0.5}},
    {"pace", GaitType::kPace, {0.55, 0.55, 0.55, 0.55}, {0.0, 0.5, 0.0, 0.5}},
    {"walk", GaitType::kWalk, {0.75, 0.75, 0.75, 0.75}, {0.0, 0.5, 0.75, 0.25}},
    {"pronk", GaitType::kPronk, {0.3, 0.3, 0.3, 0.3}, {0.0, 0.0, 0.0, 0.0}},
};

TEST(Gait, ClassifiesPatternsOnTheControlGrid) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    ExpectPattern(AnalyzeGait(Periodic(0.4, c.duty, c.offset), 5.0), c.type, 0.4, c.duty, c.offset);
  }
}

TEST(Gait, ClassifiesPatternsWhosePeriodIsOffTheGrid) {
  // 0.437 s is no whole number of 0.02 s steps: touchdowns land up to a step late
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    ExpectPattern(AnalyzeGait(Periodic(0.437, c.duty, c.offset), 5.0), c.type, 0.437, c.duty,
                  c.offset);
  }
}

TEST(Gait, ContactChatterIsIgnored) {
  const Case& trot = kCases[0];
  Trajectory traj = Periodic(0.4, trot.duty, trot.offset);
  std::mt19937 rng(11);
  std::uniform_int_distribution<size_t> sample(1, traj.samples.size() - 2);
  for (int i = 0; i < 60; ++i) {
    // one-step flickers: a stance foot briefly losing contact, a swing foot grazing
    const size_t at = sample(rng);
    const int foot = i % 4;
    if (traj.samples[at - 1].foot_contact[foot] == traj.samples[at + 1].foot_contact[foot]) {
      traj.samples[at].foot_contact[foot] = !traj.samples[at].foot_contact[foot];
    }
  }
  ExpectPattern(AnalyzeGait(traj, 5.0), GaitType::kTrot, 0.4, trot.duty, trot.offset);
  GaitOptions no_debounce;
  no_debounce.min_run_samples = 1;
  EXPECT_NE(AnalyzeGait(traj, 5.0, no_debounce).period_s, AnalyzeGait(traj, 5.0).period_s);
}

TEST(Gait, StandingRobotIsStand) {
  const GaitPattern p = AnalyzeGait(MakeTrajectory(15.0), 5.0);
  EXPECT_TRUE(p.analyzed);
  EXPECT_EQ(p.type, GaitType::kStand);
  for (double d : p.duty_factor) EXPECT_EQ(d, 1.0);
  EXPECT_TRUE(std::isnan(p.period_s));
}

TEST(Gait, FourBeatWithShortStanceIsNotAWalk) {
  const GaitPattern p =
      AnalyzeGait(Periodic(0.4, {0.3, 0.3, 0.3, 0.3}, {0.0, 0.5, 0.75, 0.25}), 5.0);
  EXPECT_EQ(p.type, GaitType::kUnknown);
  EXPECT_LE(PhaseError(p.phase_offset_cycle[2], 0.75), kPhaseTol);
}

TEST(Gait, AFootThatNeverLandsIsUnknown) {
  const Trajectory traj = MakeTrajectory(15.0, [](TrajectorySample& s) {
    synthetic::Gait(s, 0.4, {0.6, 0.6, 0.6, 0.6}, {0.0, 0.5, 0.5, 0.0});
    s.foot_contact[3] = false;  // HR held up
  });
  const GaitPattern p = AnalyzeGait(traj, 5.0);
  EXPECT_EQ(p.type, GaitType::kUnknown);
  EXPECT_TRUE(std::isnan(p.phase_offset_cycle[3]));
  EXPECT_EQ(p.duty_factor[3], 0.0);
}

TEST(Gait, FeetAreFoundByName) {
  // samples store the feet HR, HL, FR, FL; the walk's offsets must follow the names
  const Case& walk = kCases[3];
  Trajectory traj = MakeTrajectory(15.0, [&](TrajectorySample& s) {
    synthetic::Gait(s, 0.4, walk.duty, walk.offset);
    s.foot_contact = {s.foot_contact[3], s.foot_contact[2], s.foot_contact[1], s.foot_contact[0]};
  });
  traj.foot_names = {"HR", "HL", "FR", "FL"};
  ExpectPattern(AnalyzeGait(traj, 5.0), GaitType::kWalk, 0.4, walk.duty, walk.offset);
  traj.foot_names = {"HR", "HL", "FR", "LF"};
  EXPECT_THROW(AnalyzeGait(traj, 5.0), std::invalid_argument);
}

// The label of an ideal square-wave pattern: its correlations from IdealPairCorrelations.
GaitType Ideal(const FootArray& duty, const FootArray& offset) {
  return ClassifyGait(duty, offset, IdealPairCorrelations(duty, offset));
}

TEST(Gait, IdealCorrelations) {
  // a walk at duty 0.75, feet a quarter apart: every pair −1/3; a trot's diagonals +1
  for (double r : IdealPairCorrelations({0.75, 0.75, 0.75, 0.75}, {0.0, 0.5, 0.75, 0.25}))
    EXPECT_NEAR(r, -1.0 / 3, 1e-12);
  const PairArray trot = IdealPairCorrelations({0.5, 0.5, 0.5, 0.5}, {0.0, 0.5, 0.5, 0.0});
  EXPECT_NEAR(trot[4], 1.0, 1e-12);
  EXPECT_NEAR(trot[5], 1.0, 1e-12);
  EXPECT_NEAR(trot[0], -1.0, 1e-12);
  // the correlations a recorded pattern shows are those of its square waves
  const FootArray duty = {0.55, 0.6, 0.6, 0.55}, offset = {0.0, 0.45, 0.4, 0.9};
  const GaitPattern p = AnalyzeGait(Periodic(0.4, duty, offset), 5.0);
  const PairArray ideal = IdealPairCorrelations(duty, offset);
  for (int k = 0; k < kNumPairs; ++k) EXPECT_NEAR(p.pair_correlation[k], ideal[k], 0.03) << k;
}

TEST(Gait, ClassifierBands) {
  const FootArray duty = {0.6, 0.6, 0.6, 0.6};
  //                    FL   FR    HL    HR
  EXPECT_EQ(Ideal(duty, {0.0, 0.45, 0.56, 0.95}), GaitType::kTrot);
  // trots whose hind feet land 0.1–0.15 cycle early are trots, at the shipped trots' duty
  // factors too, and with the diagonal front foot a little late
  for (const FootArray& d : {duty, FootArray{0.5, 0.45, 0.6, 0.6}}) {
    for (double lead : {0.1, 0.125, 0.15}) {
      EXPECT_EQ(Ideal(d, {0.0, 0.5, 0.5 - lead, 1.0 - lead}), GaitType::kTrot) << lead;
      EXPECT_EQ(Ideal(d, {0.0, 0.56, 0.5 - lead, 1.0 - lead}), GaitType::kTrot) << lead;
    }
  }
  // a disturbed trot is no four-beat walk, though each foot is within 0.1 of its own quarter:
  // FR and HL still land together
  EXPECT_NE(Ideal(duty, {0.0, 0.445, 0.347, 0.805}), GaitType::kWalk);
  EXPECT_NE(Ideal({0.5, 0.5, 0.5, 0.5}, {0.0, 0.445, 0.347, 0.805}), GaitType::kWalk);
  // nor is a pushed trot whose front feet only touch down, evenly spaced as its beats are
  // (square waves make it a trot: HR's long stance covers all of FL's)
  EXPECT_EQ(Ideal({0.36, 0.34, 0.68, 0.67}, {0.0, 0.52, 0.3, 0.8}), GaitType::kTrot);
  // bounds whatever the front-to-hind lag; walks in either footfall order, or uneven
  EXPECT_EQ(Ideal({0.37, 0.32, 0.47, 0.55}, {0.0, 0.97, 0.35, 0.41}), GaitType::kBound);
  EXPECT_EQ(Ideal(duty, {0.0, 0.03, 0.62, 0.6}), GaitType::kBound);
  // the shipped crawl: front feet a fifth of a cycle apart, hind feet too, long stances
  EXPECT_EQ(Ideal({0.7, 0.58, 0.65, 0.58}, {0.0, 0.22, 0.52, 0.72}), GaitType::kWalk);
  EXPECT_EQ(Ideal({0.7, 0.6, 0.7, 0.6}, {0.0, 0.18, 0.5, 0.68}), GaitType::kUnknown);
  EXPECT_EQ(Ideal({0.4, 0.4, 0.6, 0.6}, {0.0, 0.13, 0.45, 0.47}), GaitType::kBound);
  const FootArray walk = {0.75, 0.75, 0.75, 0.75};
  EXPECT_EQ(Ideal(walk, {0.0, 0.5, 0.75, 0.25}), GaitType::kWalk);
  EXPECT_EQ(Ideal(walk, {0.0, 0.5, 0.25, 0.75}), GaitType::kWalk);
  EXPECT_EQ(Ideal({0.65, 0.7, 0.75, 0.7}, {0.0, 0.22, 0.41, 0.65}), GaitType::kWalk);
  EXPECT_EQ(Ideal({0.4, 0.4, 0.4, 0.4}, {0.0, 0.5, 0.25, 0.75}), GaitType::kUnknown);
  // three beats: FL and FR together, the hind feet a third of a cycle apart
  EXPECT_EQ(Ideal(duty, {0.0, 0.0, 0.33, 0.66}), GaitType::kUnknown);
  EXPECT_EQ(Ideal({0.3, 0.3, 0.3, 0.3}, {0.05, 0.0, 0.98, 0.02}), GaitType::kPronk);
  EXPECT_EQ(Ideal(duty, {0.0, 0.5, 0.5, 0.0}), GaitType::kTrot);
  EXPECT_EQ(Ideal(duty, {0.0, 0.5, 0.0, 0.5}), GaitType::kPace);
  PairArray r = IdealPairCorrelations(duty, {0.0, 0.5, 0.5, 0.0});
  r[2] = std::nan("");
  EXPECT_EQ(ClassifyGait(duty, {0.0, 0.5, 0.5, 0.0}, r), GaitType::kUnknown);
}

// The labels met, in order, as `pattern(x)` slides x from 0 to 0.25 at equal duty factors d.
std::string LabelsAlong(double d, const std::function<FootArray(double)>& pattern) {
  const FootArray duty = {d, d, d, d};
  std::string labels;
  for (int i = 0; i <= 2500; ++i) {
    const std::string label = ToString(Ideal(duty, pattern(0.25 * i / 2500)));
    if (labels.empty() || !labels.ends_with(label + " ")) labels += label + " ";
  }
  return labels;
}

// Splitting a bound's pairs (front feet s apart, hind feet too) turns it into the crawl's
// four beats through unknown, each once.
TEST(Gait, BoundToWalkCrossesUnknownOnce) {
  for (double d : {0.6, 0.65, 0.7}) {
    EXPECT_EQ(LabelsAlong(d,
                          [](double s) {
                            return FootArray{0.0, s, 0.5, 0.5 + s};
                          }),
              "bound unknown walk ")
        << d;
  }
}

// Sliding the hind feet from a trot (lead 0) to a walk (lead 0.25) crosses trot, then unknown,
// then walk, each once: the two-beat and four-beat bands never touch, so no rounding can turn
// a trot into a walk.
TEST(Gait, TrotToWalkCrossesUnknownOnce) {
  for (double d : {0.6, 0.65, 0.75}) {
    EXPECT_EQ(LabelsAlong(d,
                          [](double l) {
                            return FootArray{0.0, 0.5, 0.5 - l, 1.0 - l};
                          }),
              "trot unknown walk ")
        << d;
  }
}

TEST(Gait, NotAnalyzedWithoutAWindowOrContacts) {
  EXPECT_FALSE(AnalyzeGait(MakeTrajectory(3.0), 5.0).analyzed);
  Trajectory no_contacts =
      MakeTrajectory(15.0, [](TrajectorySample& s) { s.foot_contact.clear(); });
  no_contacts.foot_names.clear();
  EXPECT_FALSE(AnalyzeGait(no_contacts, 5.0).analyzed);
}

TEST(Gait, LabelsAndCodesRoundTrip) {
  for (int code = 0; code <= 6; ++code) {
    EXPECT_EQ(static_cast<int>(GaitTypeFromCode(code)), code);
  }
  EXPECT_STREQ(ToString(GaitTypeFromCode(2.0)), "trot");
  EXPECT_STREQ(ToString(GaitType::kStand), "stand");
  EXPECT_EQ(GaitTypeFromCode(std::nan("")), GaitType::kUnknown);
  EXPECT_EQ(GaitTypeFromCode(42), GaitType::kUnknown);
}

}  // namespace
}  // namespace solobench::metrics

namespace solobench::metrics {
namespace {

TEST(ExpectedGaitType, PolicyGaitsToLabels) {
  EXPECT_EQ(ExpectedGaitType("trot"), GaitType::kTrot);
  EXPECT_EQ(ExpectedGaitType("leap"), GaitType::kBound);
  EXPECT_EQ(ExpectedGaitType("bound"), GaitType::kBound);
  EXPECT_EQ(ExpectedGaitType("crawl"), GaitType::kWalk);
  EXPECT_EQ(ExpectedGaitType("walk"), GaitType::kWalk);
  EXPECT_EQ(ExpectedGaitType("pronk"), GaitType::kPronk);
  EXPECT_EQ(ExpectedGaitType("none"), GaitType::kUnknown);
  EXPECT_EQ(ExpectedGaitType(""), GaitType::kUnknown);
}

// Recorded contact patterns of the shipped trot, leap and crawl policies, calm and pushed
// (tests/metrics/data/gait_patterns.txt says where they come from).
struct Recorded {
  std::string header;
  std::vector<std::string> allowed;
  std::array<std::vector<bool>, kNumFeet> contact;
};

std::vector<Recorded> ReadRecorded() {
  std::ifstream in(std::filesystem::path(SOLOBENCH_SOURCE_DIR) /
                   "tests/metrics/data/gait_patterns.txt");
  std::vector<Recorded> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "pattern") {
      out.push_back({line, {}, {}});
      const std::string labels = line.substr(line.find(" expect ") + 8);
      for (size_t b = 0, e; b <= labels.size(); b = e + 1) {
        e = labels.find('|', b);
        if (e == std::string::npos) e = labels.size();
        out.back().allowed.push_back(labels.substr(b, e - b));
      }
      continue;
    }
    const auto foot = std::find(kFootOrder.begin(), kFootOrder.end(), first);
    if (out.empty() || foot == kFootOrder.end()) throw std::runtime_error("bad line: " + line);
    std::string flags;
    words >> flags;
    for (char c : flags) out.back().contact[foot - kFootOrder.begin()].push_back(c == '1');
  }
  return out;
}

TEST(Gait, RecordedPatternsOfTheShippedPolicies) {
  const std::vector<Recorded> recorded = ReadRecorded();
  ASSERT_GE(recorded.size(), 40u);
  std::map<std::string, int> calm_total;
  int pushed = 0;
  for (const Recorded& r : recorded) {
    std::vector<double> t_s;
    for (size_t i = 0; i < r.contact[0].size(); ++i) t_s.push_back(5.0 + 0.02 * i);
    const GaitPattern p = AnalyzeContacts(t_s, r.contact);
    const std::string label = ToString(p.type);
    EXPECT_NE(std::find(r.allowed.begin(), r.allowed.end(), label), r.allowed.end())
        << r.header << ": " << label;
    if (r.header.find(" paper_pushes ") != std::string::npos) {
      ++pushed;
      continue;
    }
    ++calm_total[r.allowed[0]];
  }
  EXPECT_GE(pushed, 20);
  for (const char* gait : {"trot", "bound", "walk"}) EXPECT_GE(calm_total[gait], 6) << gait;
}

}  // namespace
}  // namespace solobench::metrics
