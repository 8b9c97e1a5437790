// Unit tests of the pieces that need no mesh: the Roe flux, the boundary ghost states, the
// limiter functions.
#include "cfd/boundary.hpp"
#include "cfd/limiter.hpp"
#include "cfd/mesh.hpp"
#include "cfd/physics.hpp"
#include "cfd/residual.hpp"
#include "cfd/roe.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <set>
#include <string_view>

namespace cfd {
namespace {

const Vec3 oblique_normal = Vec3(0.3, -0.5, 0.8).normalized();

void expect_near_state(const Conserved& a, const Conserved& b, double tolerance) {
  for (int k = 0; k < variable_count; ++k) EXPECT_NEAR(a[k], b[k], tolerance) << "component " << k;
}

Conserved scaled(const Conserved& q, double factor) {
  Conserved r;
  for (int k = 0; k < variable_count; ++k) r[k] = q[k] * factor;
  return r;
}

TEST(Physics, ConservedAndPrimitiveVariablesRoundTrip) {
  const Primitive w{1.3, 0.2, -0.4, 0.7, 0.9};
  const Primitive back = to_primitive(to_conserved(w));
  for (int k = 0; k < variable_count; ++k) EXPECT_NEAR(back[k], w[k], 1e-15);
  EXPECT_DOUBLE_EQ(sound_speed(fluid_at_rest()), 1.0);  // the paper's nondimensionalisation
}

TEST(RoeFlux, EqualStatesGiveThePhysicalFluxOfAMovingFace) {
  const Primitive w{1.2, 0.3, -0.2, 0.5, 0.8};
  const double area = 0.7, grid_speed = 0.25;
  const RiemannFlux result = roe_flux(w, w, oblique_normal, area, grid_speed);
  // F(q).n - (x_dot.n) q, written out independently of normal_flux.
  const Conserved q = to_conserved(w);
  const double un = w[1] * oblique_normal.x() + w[2] * oblique_normal.y() + w[3] * oblique_normal.z();
  Conserved expected;
  expected[0] = q[0] * (un - grid_speed);
  for (int j = 0; j < 3; ++j) expected[1 + j] = q[1 + j] * (un - grid_speed) + w[4] * oblique_normal[j];
  expected[4] = q[4] * (un - grid_speed) + w[4] * un;
  expect_near_state(result.flux, scaled(expected, area), 1e-14);
  EXPECT_NEAR(result.max_wave_speed, std::abs(un - grid_speed) + sound_speed(w), 1e-14);
}

TEST(RoeFlux, SupersonicFlowIsFullyUpwind) {
  // All waves run from left to right: the Roe flux is the left flux, the dissipation exactly
  // cancels half the jump. (A central flux would give the mean of the two.)
  const Primitive left{1.0, 2.5, 0.1, 0.0, 1.0 / heat_capacity_ratio};
  const Primitive right{0.8, 2.3, -0.1, 0.2, 0.6};
  const Vec3 n(1.0, 0.0, 0.0);
  const RiemannFlux result = roe_flux(left, right, n, 1.0, 0.0);
  expect_near_state(result.flux, normal_flux(left, n, 0.0), 1e-13);
}

TEST(RoeFlux, StationaryContactCarriesOnlyPressure) {
  // A contact at rest (density jump, equal pressure, zero normal velocity) is an exact steady
  // solution; Roe's scheme resolves it exactly: no mass or energy crosses.
  const Primitive left{1.0, 0.0, 0.3, 0.0, 0.7};
  const Primitive right{0.2, 0.0, 0.3, 0.0, 0.7};
  const Vec3 n(1.0, 0.0, 0.0);
  const RiemannFlux result = roe_flux(left, right, n, 1.0, 0.0);
  expect_near_state(result.flux, Conserved{0.0, 0.7, 0.0, 0.0, 0.0}, 1e-14);
}

TEST(RoeFlux, GridSpeedActsAsAGalileanChangeOfFrame) {
  // In the frame moving with the face (velocity s n) the same states have velocity u - s n;
  // the mass flux is the same, the momentum flux differs by s n times the mass flux.
  const Primitive left{1.1, 0.4, 0.2, -0.3, 0.75};
  const Primitive right{0.9, 0.1, -0.1, 0.2, 0.6};
  const double s = 0.35;
  const RiemannFlux moving = roe_flux(left, right, oblique_normal, 1.0, s);
  Primitive left_shifted = left, right_shifted = right;
  for (int j = 0; j < 3; ++j) {
    left_shifted[1 + j] -= s * oblique_normal[j];
    right_shifted[1 + j] -= s * oblique_normal[j];
  }
  const RiemannFlux fixed = roe_flux(left_shifted, right_shifted, oblique_normal, 1.0, 0.0);
  EXPECT_NEAR(moving.flux[0], fixed.flux[0], 1e-14);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(moving.flux[1 + j], fixed.flux[1 + j] + s * oblique_normal[j] * fixed.flux[0], 1e-14);
  EXPECT_NEAR(moving.max_wave_speed, fixed.max_wave_speed, 1e-14);
}

TEST(RoeFlux, HartenEntropyFixIsContinuousAndBoundedBelow) {
  const double delta = 0.1;
  EXPECT_DOUBLE_EQ(harten_entropy_fix(0.0, delta), 0.5 * delta);
  EXPECT_NEAR(harten_entropy_fix(delta * (1 - 1e-12), delta), delta, 1e-12);
  EXPECT_DOUBLE_EQ(harten_entropy_fix(0.3, delta), 0.3);
}

TEST(SlipWall, MovingWallFluxCarriesNoMassAndOnlyNormalMomentum) {
  const Primitive interior{1.1, 0.3, -0.2, 0.4, 0.8};
  const double wall_speed = 0.15;
  const Primitive ghost = slip_wall_ghost(interior, oblique_normal, wall_speed);
  const RiemannFlux result = roe_flux(interior, ghost, oblique_normal, 2.0, wall_speed);
  EXPECT_NEAR(result.flux[0], 0.0, 1e-15);
  const Vec3 momentum(result.flux[1], result.flux[2], result.flux[3]);
  EXPECT_NEAR(momentum.cross(oblique_normal).norm(), 0.0, 1e-14);
  // The wall does work p_w A (x_dot.n) on the fluid.
  const double wall_pressure = momentum.dot(oblique_normal) / 2.0;
  EXPECT_NEAR(result.flux[4], wall_pressure * 2.0 * wall_speed, 1e-14);
  // Linearised Riemann wall pressure: p + rho c (u_n - x_dot.n) to first order.
  const double relative_un = normal_velocity(interior, oblique_normal) - wall_speed;
  EXPECT_NEAR(wall_pressure, interior[4] + interior[0] * sound_speed(interior) * relative_un,
              0.5 * interior[0] * relative_un * relative_un * 4.0);
}

TEST(SlipWall, TangentialGradientGhostKeepsAllButTheNormalVelocityRelativeToTheWall) {
  const Primitive interior{1.1, 0.3, -0.2, 0.4, 0.8};
  const double wall_speed = 0.05;
  const Primitive state = slip_wall_state(interior, oblique_normal, wall_speed);
  EXPECT_NEAR(normal_velocity(state, oblique_normal), wall_speed, 1e-15);
  EXPECT_EQ(state[0], interior[0]);
  EXPECT_EQ(state[4], interior[4]);
  // Half-way to the mirror image: the tangential velocity is the interior's.
  const Primitive mirror = slip_wall_ghost(interior, oblique_normal, wall_speed);
  for (int j = 1; j <= 3; ++j) EXPECT_NEAR(state[j], 0.5 * (interior[j] + mirror[j]), 1e-15);
}

TEST(FarField, FreeStreamInteriorGivesTheFreeStream) {
  const Primitive far = free_stream(0.5, Vec3(1.0, 0.2, 0.0).normalized());
  const Primitive ghost = far_field_ghost(far, far, oblique_normal, 0.0);
  for (int k = 0; k < variable_count; ++k) EXPECT_NEAR(ghost[k], far[k], 1e-15);
}

TEST(FarField, SubsonicFacesKeepTheOutgoingInvariantAndUpstreamEntropy) {
  constexpr double g = heat_capacity_ratio;
  const Primitive far = free_stream(0.3, Vec3(1.0, 0.0, 0.0));
  const Primitive interior{1.05, 0.25, 0.05, 0.0, 0.75};
  for (const double sign : {1.0, -1.0}) {  // outflow face, then inflow face
    const Vec3 n(sign, 0.0, 0.0);
    const Primitive ghost = far_field_ghost(interior, far, n, 0.0);
    const double r_plus = normal_velocity(interior, n) + 2.0 * sound_speed(interior) / (g - 1.0);
    const double r_minus = normal_velocity(far, n) - 2.0 * sound_speed(far) / (g - 1.0);
    EXPECT_NEAR(normal_velocity(ghost, n) + 2.0 * sound_speed(ghost) / (g - 1.0), r_plus, 1e-13);
    EXPECT_NEAR(normal_velocity(ghost, n) - 2.0 * sound_speed(ghost) / (g - 1.0), r_minus, 1e-13);
    const Primitive& upstream = sign > 0 ? interior : far;
    EXPECT_NEAR(ghost[4] / std::pow(ghost[0], g), upstream[4] / std::pow(upstream[0], g), 1e-13);
    EXPECT_NEAR(ghost[2], upstream[2], 1e-15);  // tangential velocity from upstream
  }
}

TEST(Limiter, FactorsKeepFaceValuesWithinTheNeighbourRange) {
  // Barth-Jespersen's condition: psi(y) <= min(1, y) for y = allowed / increment >= 0.
  for (const LimiterKind kind :
       {LimiterKind::barth_jespersen, LimiterKind::van_albada_smooth, LimiterKind::michalak_ollivier_gooch}) {
    for (double y = 0.0; y <= 10.0; y += 0.01) {
      const double factor = limiter_factor(kind, y, 1.0, 0.0);
      EXPECT_GE(factor, 0.0);
      EXPECT_LE(factor, std::min(1.0, y) + 1e-15) << "y = " << y;
      EXPECT_NEAR(limiter_factor(kind, -y, -1.0, 0.0), factor, 1e-15);  // symmetric in sign
    }
  }
  EXPECT_DOUBLE_EQ(limiter_factor(LimiterKind::van_albada_smooth, 1.0, 1.0, 0.0), 0.75);
  EXPECT_GT(limiter_factor(LimiterKind::van_albada_smooth, 100.0, 1.0, 0.0), 0.98);  // tends to 1
  // Michalak and Ollivier-Gooch: exactly 1 from y = 3/2 on, reached with zero slope.
  EXPECT_DOUBLE_EQ(limiter_factor(LimiterKind::michalak_ollivier_gooch, 1.5, 1.0, 0.0), 1.0);
  EXPECT_NEAR(limiter_factor(LimiterKind::michalak_ollivier_gooch, 1.5 - 1e-4, 1.0, 0.0), 1.0, 1e-7);
  EXPECT_NEAR(limiter_factor(LimiterKind::michalak_ollivier_gooch, 1.0, 1.0, 0.0), 23.0 / 27.0, 1e-15);
}

TEST(RoeFlux, LowMachFixChangesNothingAtOrAboveMachOne) {
  // z = min(1, M~): supersonic and sonic states see Roe's flux bit for bit.
  const Primitive left{1.0, 1.6, 0.3, -0.2, 1.0 / heat_capacity_ratio};
  const Primitive right{0.9, 1.5, 0.1, 0.2, 0.65};
  const RiemannFlux fixed = roe_flux(left, right, oblique_normal, 0.8, 0.1, {default_entropy_fix, true});
  const RiemannFlux roe = roe_flux(left, right, oblique_normal, 0.8, 0.1, {default_entropy_fix, false});
  for (int k = 0; k < variable_count; ++k) EXPECT_EQ(fixed.flux[k], roe.flux[k]) << k;
}

TEST(RoeFlux, LowMachFixScalesTheWallPressureResponseToTheFlowSpeed) {
  // A slip wall with a small normal velocity u_n into it: Roe's wall pressure is
  // p + rho u_n^2 + rho c u_n (the acoustic piston), the fixed one p + rho u_n^2 + rho |u_t| u_n
  // (the Roe average of the mirrored states has no normal velocity, so M~ = |u_t| / c).
  const Vec3 n(0.0, 1.0, 0.0);
  const double rho = 1.1, p = 0.7, un = 0.002, ut = 0.05;
  const Primitive interior{rho, ut, un, 0.0, p};
  const Primitive ghost = slip_wall_ghost(interior, n, 0.0);
  // The Roe sound speed: H is the interior's, the averaged velocity has only u_t.
  const double c = std::sqrt((heat_capacity_ratio - 1.0) * (total_enthalpy(interior) - 0.5 * ut * ut));
  const double with_fix = roe_flux(interior, ghost, n, 1.0, 0.0, {default_entropy_fix, true}).flux[2];
  const double without = roe_flux(interior, ghost, n, 1.0, 0.0, {default_entropy_fix, false}).flux[2];
  EXPECT_NEAR(with_fix, p + rho * un * un + rho * ut * un, 1e-14);
  EXPECT_NEAR(without, p + rho * un * un + rho * c * un, 1e-14);
}

TEST(RoeFlux, LowMachFixUsesTheMachNumberRelativeToAMovingFace) {
  // Fluid moving with a face that slides along itself at the fluid's speed is at rest relative
  // to it: M~ = 0, so the fix removes the acoustic velocity-jump term entirely; with the face
  // at rest, M~ = |u| / c. The two fluxes differ only through z.
  const Vec3 n(1.0, 0.0, 0.0);
  const Primitive left{1.0, 0.01, 0.3, 0.0, 1.0 / heat_capacity_ratio};
  const Primitive right{1.0, -0.01, 0.3, 0.0, 1.0 / heat_capacity_ratio};
  const RoeOptions fix{default_entropy_fix, true};
  const double moving = roe_flux(left, right, n, 1.0, 0.0, fix, Vec3(0.0, 0.3, 0.0)).flux[1];
  const double fixed_face = roe_flux(left, right, n, 1.0, 0.0, fix).flux[1];
  const double c = sound_speed(left);
  // Momentum flux p + rho u_n^2 - (acoustic term) with the jump d_un = -0.02: + rho c z 0.01.
  EXPECT_NEAR(moving, 1.0 / heat_capacity_ratio + 1e-4, 1e-6);
  EXPECT_NEAR(fixed_face - moving, 1.0 * c * (0.3 / c) * 0.01, 1e-6);
}

TEST(Limiter, SmoothRegionSwitchIsOneBelowTheThresholdZeroAboveTwiceItAndC1Between) {
  const double t = 2e-3;
  EXPECT_EQ(smooth_region_switch(0.0, t), 1.0);
  EXPECT_EQ(smooth_region_switch(t, t), 1.0);
  EXPECT_EQ(smooth_region_switch(2.0 * t, t), 0.0);
  EXPECT_EQ(smooth_region_switch(10.0 * t, t), 0.0);
  EXPECT_NEAR(smooth_region_switch(1.5 * t, t), 0.5, 1e-15);  // the cubic's midpoint
  // Monotone, and flat at both ends (C1): one-sided differences vanish with the step.
  double previous = 1.0;
  for (double r2 = t; r2 <= 2.0 * t; r2 += t / 100.0) {
    const double sigma = smooth_region_switch(r2, t);
    EXPECT_LE(sigma, previous + 1e-15);
    previous = sigma;
  }
  const double step = 1e-6 * t;
  EXPECT_NEAR((1.0 - smooth_region_switch(t + step, t)) / step, 0.0, 1e-3 / t);
  EXPECT_NEAR(smooth_region_switch(2.0 * t - step, t) / step, 0.0, 1e-3 / t);
  // The switched kind's psi is Michalak and Ollivier-Gooch's: the switch acts on top of it.
  for (double y = 0.0; y <= 3.0; y += 0.05)
    EXPECT_EQ(limiter_factor(LimiterKind::michalak_ollivier_gooch_switched, y, 1.0, 0.0),
              limiter_factor(LimiterKind::michalak_ollivier_gooch, y, 1.0, 0.0));
}

TEST(Limiter, VenkatakrishnanThresholdSwitchesLimitingOffForSmallVariations) {
  // Variations far below eps = sqrt(eps2) are not limited, large ones are as without eps.
  EXPECT_GT(limiter_factor(LimiterKind::venkatakrishnan, 0.0, 1e-4, 1e-4), 0.99);
  EXPECT_NEAR(limiter_factor(LimiterKind::venkatakrishnan, 0.5, 1.0, 1e-12),
              limiter_factor(LimiterKind::van_albada_smooth, 0.5, 1.0, 0.0), 1e-9);
  EXPECT_DOUBLE_EQ(limiter_factor(LimiterKind::none, 0.0, 1.0, 0.0), 1.0);
}

TEST(Limiter, EveryKindHasOneNameBothWays) {
  // Result files name the limiter and the wall ghosts that ran (fluid_rig --out); a kind without
  // a name, or two kinds under one, would misname a run.
  std::set<std::string_view> names;
  for (int k = 0; k <= static_cast<int>(LimiterKind::michalak_ollivier_gooch_switched); ++k) {
    const auto kind = static_cast<LimiterKind>(k);
    const std::string_view name = limiter_name(kind);
    EXPECT_NE(name, "unknown") << "kind " << k;
    LimiterKind back = LimiterKind::none;
    EXPECT_TRUE(limiter_from_name(name, back)) << name;
    EXPECT_EQ(back, kind) << name;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), std::size(limiter_names));
  LimiterKind untouched = LimiterKind::barth_jespersen;
  EXPECT_FALSE(limiter_from_name("van_albada", untouched));
  EXPECT_EQ(untouched, LimiterKind::barth_jespersen);
  EXPECT_EQ(wall_gradient_ghost_name(WallGradientGhost::mirror), "mirror");
  EXPECT_EQ(wall_gradient_ghost_name(WallGradientGhost::tangential), "tangential");
}

}  // namespace
}  // namespace cfd
