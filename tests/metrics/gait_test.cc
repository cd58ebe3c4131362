#include "metrics/gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

TEST(Gait, ClassifierTolerance) {
  const FootArray duty = {0.6, 0.6, 0.6, 0.6};
  EXPECT_EQ(ClassifyGait(duty, {0.0, 0.45, 0.56, 0.95}), GaitType::kTrot);
  EXPECT_EQ(ClassifyGait(duty, {0.0, 0.35, 0.5, 0.0}), GaitType::kUnknown);
  GaitOptions loose;
  loose.phase_tolerance_cycle = 0.2;
  EXPECT_EQ(ClassifyGait(duty, {0.0, 0.35, 0.5, 0.0}, loose), GaitType::kTrot);
  EXPECT_EQ(ClassifyGait(duty, {0.0, std::nan(""), 0.5, 0.0}), GaitType::kUnknown);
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

}  // namespace
}  // namespace solobench::metrics
