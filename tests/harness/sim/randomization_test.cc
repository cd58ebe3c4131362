#include "harness/sim/randomization.h"

#include <gtest/gtest.h>

namespace solobench::sim {
namespace {

using core::Rng;

TEST(Distribution, ConstantAndUniform) {
  Rng r(1);
  EXPECT_EQ(Distribution::Constant(2.5).Sample(r), 2.5);
  const Distribution u = Distribution::Uniform(0.2, 2.5);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 2000; ++i) {
    const double v = u.Sample(r);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, 0.2);
  EXPECT_LT(hi, 2.5);
  EXPECT_LT(lo, 0.25);
  EXPECT_GT(hi, 2.45);
}

TEST(Distribution, ConstantConsumesOneDrawSoOtherDrawsStayAligned) {
  RandomizationSpec a, b;
  b.friction = Distribution::Uniform(0.2, 2.5);  // only friction differs
  b.added_base_mass_kg = a.added_base_mass_kg = Distribution::Uniform(-0.7, 1.5);
  Rng ra(5), rb(5);
  const EpisodeParams pa = SampleEpisodeParams(a, 8, ra);
  const EpisodeParams pb = SampleEpisodeParams(b, 8, rb);
  EXPECT_EQ(pa.friction, 1.0);
  EXPECT_NE(pb.friction, 1.0);
  EXPECT_EQ(pa.added_base_mass_kg, pb.added_base_mass_kg);
}

TEST(Randomization, PaperTableIRanges) {
  const RandomizationSpec s = RandomizationSpec::PaperTableI();
  EXPECT_EQ(s.friction.Min(), 0.2);
  EXPECT_EQ(s.friction.Max(), 2.5);
  EXPECT_EQ(s.added_base_mass_kg.Min(), -0.7);
  EXPECT_EQ(s.added_base_mass_kg.Max(), 1.5);
  EXPECT_EQ(s.com_shift_m.Max(), 0.015);
  EXPECT_EQ(s.joint_angle_scale.Min(), 0.9);
  EXPECT_EQ(s.joint_angle_scale.Max(), 1.1);
  Rng r(2);
  const EpisodeParams p = SampleEpisodeParams(s, 12, r);
  EXPECT_EQ(p.joint_angle_scale.size(), 12);
  EXPECT_LE(p.base_ang_vel_rad_s.cwiseAbs().maxCoeff(), 0.5);
}

}  // namespace
}  // namespace solobench::sim
