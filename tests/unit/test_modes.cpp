// Modes of known linear systems.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fdyn/analysis/modes.hpp"

namespace fdyn {
namespace {

// x'' + 2 zeta w x' + w^2 x = 0: lambda = -zeta w +- i w sqrt(1 - zeta^2).
TEST(Modes, DampedOscillator) {
  const double w = 2.0, z = 0.3;
  Mat A(2, 2);
  A << 0, 1, -w * w, -2 * z * w;
  const auto m = modes(A, {{"x", "m"}, {"v", "m/s"}});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(m[0].oscillatory);
  EXPECT_NEAR(m[0].natural_frequency, w, 1e-12);
  EXPECT_NEAR(m[0].damping_ratio, z, 1e-12);
  EXPECT_NEAR(m[0].period, 2 * std::numbers::pi / (w * std::sqrt(1 - z * z)), 1e-12);
  EXPECT_NEAR(m[0].time_to_half, std::numbers::ln2 / (z * w), 1e-12);
  EXPECT_EQ(m[0].time_to_double, 0.0);
}

TEST(Modes, RealRootsSortedAndDominantStates) {
  Mat A(3, 3);
  A << 0.5, 0, 0, 0, -2.0, 0, 0, 0, -0.1;
  const auto ev = sorted_eigenvalues(A);
  EXPECT_DOUBLE_EQ(ev[0].real(), 0.5);
  EXPECT_DOUBLE_EQ(ev[1].real(), -0.1);
  EXPECT_DOUBLE_EQ(ev[2].real(), -2.0);
  const auto m = modes(A, {{"a", "1"}, {"b", "1"}, {"c", "1"}});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_NEAR(m[0].time_to_double, std::numbers::ln2 / 0.5, 1e-12);
  ASSERT_EQ(m[0].dominant.size(), 1u);
  EXPECT_EQ(m[0].dominant[0].first, "a");
  EXPECT_EQ(m[2].dominant[0].first, "b");
}

// A neutral mode computed with round-off (real part 1e-14 against eigenvalues of order 1) has no
// time to double or half and zero damping ratio, not ln2/1e-14 s and -1; a slow real mode just above
// the threshold (1e-6 1/s) keeps its time to double; a neutral oscillation has zero damping.
TEST(Modes, RoundOffNeutralModeIsNeutral) {
  Mat A = Mat::Zero(4, 4);
  A(0, 0) = 1e-14;
  A(1, 1) = 1e-6;
  A(2, 3) = 1.0;
  A(3, 2) = -4.0;
  const auto m = modes(A, {{"psi", "rad"}, {"y", "m"}, {"x", "m"}, {"v", "m/s"}});
  ASSERT_EQ(m.size(), 3u);
  int neutral_real = 0, slow = 0, oscillation = 0;
  for (const Mode& k : m) {
    if (k.oscillatory) {
      ++oscillation;
      EXPECT_EQ(k.damping_ratio, 0.0);
      EXPECT_NEAR(k.natural_frequency, 2.0, 1e-12);
      EXPECT_EQ(k.time_to_double, 0.0);
    } else if (k.eigenvalue.real() > 1e-9) {
      ++slow;
      EXPECT_NEAR(k.time_to_double, std::numbers::ln2 / 1e-6, 1e-3);
    } else {
      ++neutral_real;
      EXPECT_EQ(k.time_to_double, 0.0);
      EXPECT_EQ(k.time_to_half, 0.0);
      EXPECT_EQ(k.damping_ratio, 0.0);
      EXPECT_EQ(k.natural_frequency, 0.0);
    }
  }
  EXPECT_EQ(neutral_real, 1);
  EXPECT_EQ(slow, 1);
  EXPECT_EQ(oscillation, 1);
}

}  // namespace
}  // namespace fdyn
