// The exact solutions used as references are themselves checked against published numbers
// and their defining properties.
#include "exact_solutions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cfd_test {
namespace {

TEST(ExactRiemann, SodStarStateMatchesToro) {
  // Toro, Riemann Solvers, table 4.2, test 1: p* = 0.30313, u* = 0.92745.
  const ExactRiemann sod({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4);
  EXPECT_NEAR(sod.star_pressure(), 0.30313, 5e-6);
  EXPECT_NEAR(sod.star_velocity(), 0.92745, 5e-6);
  // Star densities: 0.42632 left of the contact, 0.26557 right of it (Toro's figure 4.7 data).
  EXPECT_NEAR(sod.sample(0.5).rho, 0.42632, 5e-5);
  EXPECT_NEAR(sod.sample(1.2).rho, 0.26557, 5e-5);
  EXPECT_DOUBLE_EQ(sod.sample(-2.0).rho, 1.0);
  EXPECT_DOUBLE_EQ(sod.sample(2.0).rho, 0.125);
}

TEST(ExactRiemann, StrongShockTestMatchesToro) {
  // Toro table 4.2, test 3: p* = 460.894, u* = 19.5975.
  const ExactRiemann blast({1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 1.4);
  EXPECT_NEAR(blast.star_pressure(), 460.894, 1e-3);
  EXPECT_NEAR(blast.star_velocity(), 19.5975, 1e-4);
}

TEST(SimpleWave, KeepsTheLeftRunningInvariantAndIsCarriedAlongCharacteristics) {
  auto u0 = [](double x) { return 0.1 * std::exp(-x * x / 0.0225); };
  const SimpleWave wave(u0, 1.4);
  const double t = 0.4;
  for (double xi = -0.5; xi <= 0.5; xi += 0.05) {
    const double x = xi + (1.0 + 1.2 * u0(xi)) * t;
    const State1D s = wave.at(x, t);
    EXPECT_NEAR(s.u, u0(xi), 1e-12);
    const double c = std::sqrt(1.4 * s.p / s.rho);
    EXPECT_NEAR(s.u - 5.0 * c, -5.0, 1e-12);  // u - 2c/(gamma-1) of the rest state
    EXPECT_NEAR(s.p, std::pow(s.rho, 1.4) / 1.4, 1e-13);  // isentropic
  }
}

}  // namespace
}  // namespace cfd_test
