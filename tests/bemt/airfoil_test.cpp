// Blade-section model: thin-airfoil zero-lift angles and a continuous polar at every angle.

#include <gtest/gtest.h>

#include <bemt/airfoil.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace {

constexpr double degree = std::numbers::pi / 180.0;

TEST(NacaZeroLiftAngle, MatchesThinAirfoilTheoryForNaca2412) {
  // Anderson, Fundamentals of Aerodynamics, Example 4.6: thin-airfoil alpha_L0 = -2.077 deg.
  EXPECT_NEAR(bemt::naca_four_digit_zero_lift_angle("2412") / degree, -2.077, 0.002);
}

TEST(NacaZeroLiftAngle, IsZeroForSymmetricSectionsAndLinearInCamber) {
  EXPECT_EQ(bemt::naca_four_digit_zero_lift_angle("0012"), 0.0);
  // Thin-airfoil theory is linear in the camber line: doubling m doubles alpha_L0.
  EXPECT_NEAR(bemt::naca_four_digit_zero_lift_angle("4412"),
              2.0 * bemt::naca_four_digit_zero_lift_angle("2412"), 1e-14);
  // Thickness does not enter.
  EXPECT_EQ(bemt::naca_four_digit_zero_lift_angle("4412"),
            bemt::naca_four_digit_zero_lift_angle("4421"));
}

TEST(NacaZeroLiftAngle, RefusesDesignationsThatAreNotFourDigits) {
  EXPECT_THROW(bemt::naca_four_digit_zero_lift_angle("23012"), std::invalid_argument);
  EXPECT_THROW(bemt::naca_four_digit_zero_lift_angle("44a2"), std::invalid_argument);
  EXPECT_THROW(bemt::naca_four_digit_zero_lift_angle("4012"), std::invalid_argument);
}

TEST(SectionPolar, LiftFollowsTheLiftSlopeBelowStallAndIsCappedAtMaximumLift) {
  const bemt::SectionPolar polar = bemt::naca_four_digit_polar("4412", {});
  const double slope = polar.constants().lift_slope_per_rad;
  const double alpha = 4.0 * degree;
  EXPECT_NEAR(polar.at(alpha).lift, slope * (alpha - polar.zero_lift_angle_rad()), 1e-14);
  EXPECT_NEAR(polar.at(polar.zero_lift_angle_rad()).drag, polar.constants().drag_at_zero_lift,
              1e-15);
  for (double a = -40.0; a <= 40.0; a += 0.5) {
    EXPECT_LE(std::abs(polar.at(a * degree).lift), polar.constants().max_lift_coefficient + 1e-12)
        << a;
  }
  EXPECT_DOUBLE_EQ(polar.at(25.0 * degree).lift, polar.constants().max_lift_coefficient);
}

TEST(SectionPolar, CoefficientsAreContinuousAndTheirDerivativesMatchFiniteDifferences) {
  const bemt::SectionPolar polar = bemt::naca_four_digit_polar("4412", {});
  const double stall =
      polar.constants().max_lift_coefficient / polar.constants().lift_slope_per_rad;
  const double kinks[] = {stall, 0.25 * std::numbers::pi,
                          0.5 * std::numbers::pi};  // |incidence| where the law changes
  const double step = 1e-4 * degree;
  for (double a = -200.0; a <= 200.0; a += 0.37) {
    const double alpha = a * degree;
    const bemt::SectionCoefficients c = polar.at(alpha);
    const bemt::SectionCoefficients ahead = polar.at(alpha + step);
    const bemt::SectionCoefficients behind = polar.at(alpha - step);
    ASSERT_TRUE(std::isfinite(c.lift) && std::isfinite(c.drag)) << a;
    EXPECT_GT(c.drag, 0.0) << a;
    // Continuity everywhere, kinks and the half-turn wrap included: a tiny step moves cl and cd
    // by no more than the steepest slopes (lift slope; broadside drag 2 sin 2 alpha) allow.
    EXPECT_LT(std::abs(ahead.lift - behind.lift), 2.0 * step * 6.0) << a;
    EXPECT_LT(std::abs(ahead.drag - behind.drag), 2.0 * step * 2.5) << a;
    const double incidence = std::remainder(alpha - polar.zero_lift_angle_rad(), std::numbers::pi);
    bool near_kink = false;
    for (const double kink : kinks)
      near_kink = near_kink || std::abs(std::abs(incidence) - kink) < 2.0 * step;
    if (near_kink) continue;
    EXPECT_NEAR((ahead.lift - behind.lift) / (2.0 * step), c.lift_per_angle, 1e-5) << a;
    EXPECT_NEAR((ahead.drag - behind.drag) / (2.0 * step), c.drag_per_angle, 1e-5) << a;
  }
}

TEST(SectionPolar, ApproachesBroadsideFlatPlateDragWhenTheFlowIsNormalToTheChord) {
  const bemt::SectionPolar polar = bemt::naca_four_digit_polar("0012", {});
  const bemt::SectionCoefficients normal = polar.at(90.0 * degree);
  EXPECT_NEAR(normal.lift, 0.0, 1e-12);
  EXPECT_NEAR(normal.drag, polar.constants().normal_plate_drag, 0.05);
}

}  // namespace
