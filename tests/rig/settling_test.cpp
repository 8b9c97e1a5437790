// The settling estimator (resolved/settling.hpp) on synthetic revolution means whose limit is
// known: exact geometric approaches (recovered to round-off), the plant file's 190 rad/s run
// that the old rule stopped while it was still falling, noisy plateaus and noisy approaches
// (the true limit inside the stated uncertainty), and the cases with no fit.

#include "resolved/settling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using flight::resolved::Asymptote;
using flight::resolved::estimate_asymptote;
using flight::resolved::SettlingOptions;

std::vector<double> geometric(double limit, double a, double r, int count) {
  std::vector<double> y;
  for (int k = 0; k < count; ++k) y.push_back(limit + a * std::pow(r, k));
  return y;
}

// The rule the plant file was made with: one revolution's mean within 1 % of the one before.
bool old_rule_settled(const std::vector<double>& y) {
  const double a = y[y.size() - 2], b = y.back();
  return std::abs(b - a) / std::abs(b) < 0.01;
}

TEST(Settling, ExactGeometricApproachGivesItsLimitToRoundOff) {
  for (const double r : {0.3, 0.7, 0.9}) {
    for (const double a : {1200.0, -300.0}) {
      // Until the last mean is about 1e-3 a from the limit (beyond, round-off would be the signal).
      const int count = std::max(8, static_cast<int>(1.0 + std::log(1e-3) / std::log(r)));
      const std::vector<double> y = geometric(400.0, a, r, count);
      const Asymptote s = estimate_asymptote(y);
      EXPECT_NEAR(s.value, 400.0, 1e-9 * 400.0) << "r " << r << " a " << a;
      EXPECT_NEAR(s.ratio, r, 1e-9) << "r " << r << " a " << a;
      // Nothing uncertain but the extrapolation's share: half the distance still to go.
      EXPECT_NEAR(s.uncertainty, 0.5 * std::abs(y.back() - 400.0), 1e-9 * 400.0);
      EXPECT_EQ(s.last, y.back());
      EXPECT_EQ(s.settled, s.uncertainty <= 0.01 * 400.0);
    }
  }
  // r = 0.7 after 30 revolutions: 1200 * 0.7^29 = 0.038 from the limit, settled.
  EXPECT_TRUE(estimate_asymptote(geometric(400.0, 1200.0, 0.7, 30)).settled);
}

TEST(Settling, OscillatingApproachToo) {
  const std::vector<double> y = geometric(50.0, 20.0, -0.6, 30);
  const Asymptote s = estimate_asymptote(y);
  EXPECT_NEAR(s.value, 50.0, 1e-9 * 50.0);
  EXPECT_NEAR(s.ratio, -0.6, 1e-9);
  EXPECT_TRUE(s.settled);
}

TEST(Settling, ConstantMeansAreSettledAtTheirValue) {
  const Asymptote s = estimate_asymptote(std::vector<double>(10, 123.25));
  EXPECT_EQ(s.value, 123.25);
  EXPECT_EQ(s.uncertainty, 0.0);
  EXPECT_TRUE(s.settled);
}

TEST(Settling, SlowGeometricApproachStillFallingIsNotSettledThoughTheOldRuleWas) {
  // Falling 0.8 % a revolution at the end, r = 0.93: the last mean is 10.6 % above the limit.
  std::vector<double> y = geometric(340.0, 1290.0, 0.93, 60);
  while (std::abs(y.back() - y[y.size() - 2]) / y.back() < 0.008) y.pop_back();
  ASSERT_TRUE(old_rule_settled(y));
  const Asymptote s = estimate_asymptote(y);
  EXPECT_NEAR(s.value, 340.0, 1e-9 * 340.0);  // the limit is found all the same
  EXPECT_GT(y.back(), 1.08 * 340.0);
  EXPECT_FALSE(s.settled);
  EXPECT_GT(s.uncertainty, 0.04 * 340.0);
}

TEST(Settling, ThePlantFilesRunAt190RadPerSecondWasNotSettled) {
  // vehicles/sd03_propeller_rig_coarse.json before 2026-12-21 (polygon blades, 3 RK iterations),
  // runs[0].revolution_mean_thrust_N [N]: stopped by the old rule (0.78 % from the revolution before) after 26 revolutions.
  const std::vector<double> y{1630.32, 1459.33, 1258.40, 1181.87, 1072.07, 972.74, 888.39, 822.70, 758.09,
                              702.27,  653.92,  611.74,  574.27,  540.69,  510.86, 485.45, 463.53, 444.23,
                              428.35,  414.65,  403.15,  393.63,  386.73,  380.81, 376.50, 373.59};
  ASSERT_TRUE(old_rule_settled(y));
  const Asymptote s = estimate_asymptote(y);
  std::printf("the plant file's 190 rad/s run after %d revolutions: last %.1f N, limit %.1f +- %.1f N, r %.3f\n",
              s.means, s.last, s.value, s.uncertainty, s.ratio);
  EXPECT_FALSE(s.settled);
  EXPECT_LT(s.value, y.back());  // still falling: the limit lies below the last mean
  EXPECT_GT(s.uncertainty, 0.01 * s.value);
}

// Gaussian noise of a given size, deterministic (a seeded Mersenne twister).
std::vector<double> with_noise(std::vector<double> y, double sigma, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double& v : y) v += noise(generator);
  return y;
}

TEST(Settling, SmallNoiseOnAPlateauIsSettledAndTheValueWithinItsUncertainty) {
  int settled = 0, covered = 0;
  const int trials = 200;
  for (int seed = 1; seed <= trials; ++seed) {
    const Asymptote s = estimate_asymptote(with_noise(std::vector<double>(12, 500.0), 0.5, seed));  // 0.1 %
    settled += s.settled;
    covered += std::abs(s.value - 500.0) <= s.uncertainty;
  }
  EXPECT_GE(settled, 0.9 * trials);
  EXPECT_GE(covered, 0.9 * trials);  // the stated uncertainty covers the true value
}

TEST(Settling, NoiseLargerThanTheToleranceIsAlmostNeverSettled) {
  // 3 % noise on each mean, 1.2 % on the mean of a window of six: settled only where the
  // scatter of a few means happens to look small (its estimate has 3 degrees of freedom).
  int settled = 0;
  for (int seed = 1; seed <= 200; ++seed)
    settled += estimate_asymptote(with_noise(std::vector<double>(12, 500.0), 15.0, seed)).settled;
  EXPECT_LE(settled, 10);
}

TEST(Settling, NoisyGeometricApproachCoversItsLimit) {
  int covered = 0;
  const int trials = 200;
  for (int seed = 1; seed <= trials; ++seed) {
    const Asymptote s = estimate_asymptote(with_noise(geometric(400.0, 600.0, 0.6, 14), 0.4, seed));  // 0.1 %
    if (std::isfinite(s.uncertainty)) covered += std::abs(s.value - 400.0) <= s.uncertainty;
  }
  EXPECT_GE(covered, 0.9 * trials);
}

TEST(Settling, NoFitWithoutEnoughMeansOrWithoutAnApproach) {
  const Asymptote few = estimate_asymptote(geometric(400.0, 100.0, 0.5, 6));  // window 6 needs 7
  EXPECT_EQ(few.value, few.last);
  EXPECT_TRUE(std::isinf(few.uncertainty));
  EXPECT_FALSE(few.settled);
  EXPECT_FALSE(estimate_asymptote(std::vector<double>{}).settled);
  std::vector<double> ramp;  // a steady drift: r = 1
  for (int k = 0; k < 20; ++k) ramp.push_back(400.0 - 0.5 * k);
  const Asymptote drift = estimate_asymptote(ramp);
  EXPECT_TRUE(std::isinf(drift.uncertainty));
  EXPECT_FALSE(drift.settled);
  EXPECT_FALSE(estimate_asymptote(geometric(400.0, -1.0, 1.02, 20)).settled);  // moving away
  // A fit now but none a revolution earlier (a steady drift that just bent): no model part, no fit.
  const Asymptote bent = estimate_asymptote(std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.2});
  EXPECT_EQ(bent.value, 5.2);
  EXPECT_TRUE(std::isinf(bent.uncertainty));
  EXPECT_FALSE(bent.settled);
}

TEST(Settling, RefusesOptionsOutOfRange) {
  const std::vector<double> y(10, 1.0);
  SettlingOptions o;
  o.window = 3;
  EXPECT_THROW(estimate_asymptote(y, o), std::invalid_argument);
  o = {};
  o.tolerance = 0.0;
  EXPECT_THROW(estimate_asymptote(y, o), std::invalid_argument);
  o = {};
  o.largest_ratio = 1.0;
  EXPECT_THROW(estimate_asymptote(y, o), std::invalid_argument);
}

}  // namespace
