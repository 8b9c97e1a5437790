// Uniform-density mass properties of the airframe solids, against textbook formulas and
// against a second implementation: Monte-Carlo integration over the same solids with its own
// point-in-solid tests (no shared formula), compared within five standard errors.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "flight/vehicle.hpp"
#include "solid_geometry.hpp"

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using flight::MassProperties;
using flight::Solid;
using flight_test::enclosing_half_width;
using flight_test::solid_contains;

constexpr double pi = 3.14159265358979323846;

Solid ellipsoid(const Vector3d& center, const Vector3d& semi_axes) {
  Solid s;
  s.kind = Solid::Kind::ellipsoid;
  s.center_m = center;
  s.size_m = semi_axes;
  s.axis = Vector3d::Zero();
  return s;
}

Solid box(const Vector3d& center, const Vector3d& edges) {
  Solid s = ellipsoid(center, edges);
  s.kind = Solid::Kind::box;
  return s;
}

Solid cylinder(const Vector3d& center, double radius, double length, const Vector3d& axis) {
  Solid s;
  s.kind = Solid::Kind::cylinder;
  s.center_m = center;
  s.size_m = Vector3d(radius, length, 0.0);
  s.axis = axis.normalized();
  return s;
}

// ----------------------------------------------------------------------------------------
// The second implementation: sample a box that encloses the solid uniformly and average the
// integrands of volume, first and second moments over the points inside.
// ----------------------------------------------------------------------------------------

// Deterministic uniform numbers in [0, 1) from the top 53 bits of a 64-bit Mersenne twister,
// so the samples do not depend on the standard library's distribution code.
class UniformSampler {
 public:
  explicit UniformSampler(std::uint64_t seed) : engine_(seed) {}
  double next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

// One Monte-Carlo estimate with its standard error.
struct Estimate {
  double value = 0.0;
  double standard_error = 0.0;
};

// The ten integrals over the solids (per unit density) about a reference point: volume,
// first moment (3), and the inertia tensor's six components
// I_ij = integral of (delta_ij |r|^2 - r_i r_j) dV with r measured from `reference`.
struct MonteCarloMoments {
  Estimate volume;
  std::array<Estimate, 3> first_moment;
  std::array<std::array<Estimate, 3>, 3> inertia;
};

// Samples the box [lower, upper]; the integrand at a point is weighted by how many of the
// solids contain it (overlaps count twice, as compute_mass_properties documents).
MonteCarloMoments monte_carlo(const std::vector<Solid>& solids, const Vector3d& lower,
                              const Vector3d& upper, const Vector3d& reference, long samples,
                              std::uint64_t seed) {
  UniformSampler uniform(seed);
  const Vector3d span = upper - lower;
  const double box_volume = span.prod();
  std::array<double, 13> sum{}, sum_squares{};
  for (long n = 0; n < samples; ++n) {
    const Vector3d point =
        lower + span.cwiseProduct(Vector3d(uniform.next(), uniform.next(), uniform.next()));
    int count = 0;
    for (const Solid& s : solids) count += solid_contains(s, point) ? 1 : 0;
    if (count == 0) continue;
    const Vector3d r = point - reference;
    const Matrix3d inertia_density = r.squaredNorm() * Matrix3d::Identity() - r * r.transpose();
    std::array<double, 13> f{};
    f[0] = 1.0;
    for (int i = 0; i < 3; ++i) f[1 + i] = point[i];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f[4 + 3 * i + j] = inertia_density(i, j);
    for (std::size_t k = 0; k < f.size(); ++k) {
      sum[k] += count * f[k];
      sum_squares[k] += (count * f[k]) * (count * f[k]);
    }
  }
  const auto estimate = [&](std::size_t k) {
    const double mean = sum[k] / samples;
    const double variance = sum_squares[k] / samples - mean * mean;
    return Estimate{box_volume * mean, box_volume * std::sqrt(variance / samples)};
  };
  MonteCarloMoments m;
  m.volume = estimate(0);
  for (int i = 0; i < 3; ++i) m.first_moment[i] = estimate(1 + i);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.inertia[i][j] = estimate(4 + 3 * i + j);
  return m;
}

MonteCarloMoments monte_carlo_one(const Solid& s, long samples, std::uint64_t seed) {
  const Vector3d half = enclosing_half_width(s);
  return monte_carlo({s}, s.center_m - half, s.center_m + half, s.center_m, samples, seed);
}

constexpr double tolerance_in_standard_errors = 5.0;
constexpr long samples_per_solid = 2'000'000;

// compute_mass_properties scales to a mass; with mass = volume the density is 1 and its
// output is directly comparable with the per-unit-density integrals.
void expect_matches_monte_carlo(const Solid& s, std::uint64_t seed) {
  const MassProperties exact = flight::compute_mass_properties({s}, 1.0);
  const double volume = exact.volume_m3;
  const MassProperties unit_density = flight::compute_mass_properties({s}, volume);
  const MonteCarloMoments mc = monte_carlo_one(s, samples_per_solid, seed);
  const double k = tolerance_in_standard_errors;
  EXPECT_NEAR(volume, mc.volume.value, k * mc.volume.standard_error);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(volume * exact.center_of_mass_m[i], mc.first_moment[i].value,
                k * mc.first_moment[i].standard_error + 1e-12)
        << "first moment " << i;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(unit_density.inertia_kg_m2(i, j), mc.inertia[i][j].value,
                  k * mc.inertia[i][j].standard_error + 1e-12)
          << "inertia (" << i << ", " << j << ")";
  // The comparison is sharp: the statistical error is well under a percent.
  EXPECT_LT(mc.inertia[0][0].standard_error, 3e-3 * unit_density.inertia_kg_m2(0, 0));
}

TEST(MassProperties, EllipsoidMatchesMonteCarloIntegration) {
  expect_matches_monte_carlo(ellipsoid(Vector3d(0.3, -0.2, 0.5), Vector3d(1.3, 0.7, 0.5)), 11);
}

TEST(MassProperties, BoxMatchesMonteCarloIntegration) {
  expect_matches_monte_carlo(box(Vector3d(-1.0, 0.5, 2.0), Vector3d(2.2, 0.3, 0.8)), 12);
}

TEST(MassProperties, AxisAlignedCylinderMatchesMonteCarloIntegration) {
  expect_matches_monte_carlo(cylinder(Vector3d(1.3, 0.3, -1.3), 0.4, 0.5, Vector3d::UnitY()), 13);
}

TEST(MassProperties, ObliqueCylinderMatchesMonteCarloIntegrationWithProductsOfInertia) {
  const Solid s = cylinder(Vector3d(0.2, 0.1, -0.4), 0.3, 2.0, Vector3d(1.0, 0.6, -0.8));
  // The rotation into body axes gives products of inertia, so they are really tested.
  const MassProperties p = flight::compute_mass_properties({s}, 1.0);
  ASSERT_GT(std::abs(p.inertia_kg_m2(0, 1)), 0.01 * p.inertia_kg_m2.trace());
  ASSERT_GT(std::abs(p.inertia_kg_m2(1, 2)), 0.01 * p.inertia_kg_m2.trace());
  expect_matches_monte_carlo(s, 14);
}

// Sum of independent estimates: values add, variances add.
void accumulate(Estimate& total, const Estimate& part) {
  total.value += part.value;
  total.standard_error = std::hypot(total.standard_error, part.standard_error);
}

// Several solids, each sampled in its own enclosing box (so a thin disc is sampled as well
// as the fuselage) with the moments taken about the composite's centre of mass; the sum
// counts overlaps twice, as compute_mass_properties documents.
// `sharpness`: the largest relative error of a principal moment the comparison may miss.
void expect_composite_matches_monte_carlo(const std::vector<Solid>& solids, double mass_kg,
                                          long samples_per_part, std::uint64_t seed,
                                          double sharpness) {
  const MassProperties p = flight::compute_mass_properties(solids, mass_kg);
  MonteCarloMoments mc;
  for (const Solid& s : solids) {
    const Vector3d half = enclosing_half_width(s);
    const MonteCarloMoments part = monte_carlo({s}, s.center_m - half, s.center_m + half,
                                               p.center_of_mass_m, samples_per_part, seed++);
    accumulate(mc.volume, part.volume);
    for (int i = 0; i < 3; ++i) accumulate(mc.first_moment[i], part.first_moment[i]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) accumulate(mc.inertia[i][j], part.inertia[i][j]);
  }
  const double k = tolerance_in_standard_errors;
  EXPECT_NEAR(p.volume_m3, mc.volume.value, k * mc.volume.standard_error);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(p.center_of_mass_m[i] * p.volume_m3, mc.first_moment[i].value,
                k * mc.first_moment[i].standard_error)
        << "first moment " << i;
  const double density = mass_kg / p.volume_m3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.inertia_kg_m2(i, j), density * mc.inertia[i][j].value,
                  k * density * mc.inertia[i][j].standard_error)
          << "inertia (" << i << ", " << j << ")";
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(k * density * mc.inertia[i][i].standard_error, sharpness * p.inertia_kg_m2(i, i));
}

TEST(MassProperties, OverlappingCompositeMatchesMonteCarloAboutTheCentreOfMass) {
  // Overlapping, differently oriented parts: checks the centre of mass, the parallel-axis
  // shifts and the density scaling together (overlaps count twice on both sides).
  expect_composite_matches_monte_carlo(
      {ellipsoid(Vector3d(0.0, 0.0, 0.0), Vector3d(1.0, 0.5, 0.4)),
       cylinder(Vector3d(0.6, 0.3, 0.2), 0.1, 2.0, Vector3d(1.0, 0.0, 1.0)),
       box(Vector3d(-0.5, -0.6, 0.0), Vector3d(1.2, 0.1, 0.5))},
      50.0, 1'000'000, 21, 1e-2);
}

TEST(MassProperties, Sd03AirframeMatchesMonteCarloOverAllItsSolids) {
  const flight::Vehicle vehicle =
      flight::load_vehicle(std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json");
  expect_composite_matches_monte_carlo(vehicle.airframe, vehicle.mass_kg, 300'000, 100,
                                       2e-2);  // the thin oblique arms fill 5 % of their boxes
}

// ----------------------------------------------------------------------------------------
// Textbook formulas.
// ----------------------------------------------------------------------------------------

TEST(MassProperties, SolidSphereHasTwoFifthsMRSquared) {
  const double radius = 0.8, mass = 12.0;
  const MassProperties p = flight::compute_mass_properties(
      {ellipsoid(Vector3d(1, 2, 3), Vector3d::Constant(radius))}, mass);
  EXPECT_NEAR(p.volume_m3, 4.0 / 3.0 * pi * radius * radius * radius, 1e-14);
  EXPECT_TRUE(p.inertia_kg_m2.isApprox(0.4 * mass * radius * radius * Matrix3d::Identity(), 1e-14));
  EXPECT_TRUE(p.center_of_mass_m.isApprox(Vector3d(1, 2, 3), 1e-15));
}

TEST(MassProperties, CubeHasMASquaredOverSix) {
  const double edge = 0.5, mass = 3.0;
  const MassProperties p =
      flight::compute_mass_properties({box(Vector3d::Zero(), Vector3d::Constant(edge))}, mass);
  EXPECT_TRUE(p.inertia_kg_m2.isApprox(mass * edge * edge / 6.0 * Matrix3d::Identity(), 1e-14));
}

TEST(MassProperties, TiltedCylinderHasTextbookPrincipalMomentsAboutItsAxis) {
  const double radius = 0.2, length = 1.5, mass = 7.0;
  const Vector3d axis = Vector3d(0.3, -0.5, 0.8).normalized();
  const MassProperties p = flight::compute_mass_properties(
      {cylinder(Vector3d(0.1, 0.0, 0.0), radius, length, axis)}, mass);
  const double axial = mass * radius * radius / 2.0;  // m R^2 / 2
  const double transverse =
      mass * (3.0 * radius * radius + length * length) / 12.0;          // m (3R^2 + h^2) / 12
  EXPECT_TRUE((p.inertia_kg_m2 * axis).isApprox(axial * axis, 1e-13));  // the axis is principal
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eigen(p.inertia_kg_m2);
  EXPECT_NEAR(eigen.eigenvalues()(0), axial, 1e-13 * transverse);
  EXPECT_NEAR(eigen.eigenvalues()(1), transverse, 1e-13 * transverse);
  EXPECT_NEAR(eigen.eigenvalues()(2), transverse, 1e-13 * transverse);
}

TEST(MassProperties, LongThinCylinderTendsToTheRodFormula) {
  const double length = 3.0, mass = 2.0;
  const MassProperties p = flight::compute_mass_properties(
      {cylinder(Vector3d::Zero(), 1e-4, length, Vector3d::UnitX())}, mass);
  const double radius_term = mass * 1e-4 * 1e-4;  // [kg m^2] m R^2, what the rod formula omits
  EXPECT_NEAR(p.inertia_kg_m2(1, 1), mass * length * length / 12.0, radius_term);  // m L^2 / 12
  EXPECT_NEAR(p.inertia_kg_m2(2, 2), mass * length * length / 12.0, radius_term);
  EXPECT_LT(p.inertia_kg_m2(0, 0), radius_term);
}

TEST(MassProperties, DumbbellOfTwoSpheresFollowsTheParallelAxisTheorem) {
  const double radius = 0.1, half_distance = 1.0, mass = 10.0;
  const MassProperties p = flight::compute_mass_properties(
      {ellipsoid(Vector3d(-half_distance, 1.0, 0.0), Vector3d::Constant(radius)),
       ellipsoid(Vector3d(half_distance, 1.0, 0.0), Vector3d::Constant(radius))},
      mass);
  const double each = mass / 2.0;
  EXPECT_TRUE(p.center_of_mass_m.isApprox(Vector3d(0.0, 1.0, 0.0), 1e-15));
  EXPECT_NEAR(p.inertia_kg_m2(0, 0), 2.0 * 0.4 * each * radius * radius, 1e-13);
  EXPECT_NEAR(p.inertia_kg_m2(1, 1),
              2.0 * (0.4 * each * radius * radius + each * half_distance * half_distance), 1e-13);
  EXPECT_NEAR(p.inertia_kg_m2(2, 2), p.inertia_kg_m2(1, 1), 1e-13);
}

TEST(MassProperties, CentreOfMassIsTheVolumeWeightedCentroid) {
  // A 1 m^3 cube at x = 0 and a 3 m^3 box at x = 4: the centre is at x = 3.
  const MassProperties p = flight::compute_mass_properties(
      {box(Vector3d(0, 0, 0), Vector3d(1, 1, 1)), box(Vector3d(4, 0, 0), Vector3d(3, 1, 1))}, 8.0);
  EXPECT_NEAR(p.volume_m3, 4.0, 1e-15);
  EXPECT_NEAR(p.center_of_mass_m.x(), 3.0, 1e-15);
  EXPECT_EQ(p.mass_kg, 8.0);
}

TEST(MassProperties, RefusesNoSolidsOrNoMass) {
  EXPECT_THROW(flight::compute_mass_properties({}, 1.0), std::invalid_argument);
  EXPECT_THROW(flight::compute_mass_properties({box(Vector3d::Zero(), Vector3d::Ones())}, 0.0),
               std::invalid_argument);
}

}  // namespace
