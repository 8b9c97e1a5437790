// Mass properties from the geometry: OCC integrals against the closed forms of
// flight::compute_mass_properties on simple solids, against exact tetrahedron sums of a mesh
// of the same solid, and on the vehicles. One Gmsh geometry per test (process).

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/vehicle_geometry.hpp"
#include "flight/vehicle.hpp"

namespace {

const char* const isolated_rotor_path = FLIGHT_SOURCE_DIR "/vehicles/isolated_rotor.json";
const char* const sd03_path = FLIGHT_SOURCE_DIR "/vehicles/sd03.json";

flight::Solid box(const Eigen::Vector3d& center, const Eigen::Vector3d& edges) {
  flight::Solid s;
  s.kind = flight::Solid::Kind::box;
  s.center_m = center;
  s.size_m = edges;
  return s;
}

flight::Solid ellipsoid(const Eigen::Vector3d& center, const Eigen::Vector3d& semi_axes) {
  flight::Solid s = box(center, semi_axes);
  s.kind = flight::Solid::Kind::ellipsoid;
  return s;
}

flight::Solid cylinder(const Eigen::Vector3d& center, double radius, double length,
                       const Eigen::Vector3d& axis) {
  flight::Solid s = box(center, {radius, length, 0.0});
  s.kind = flight::Solid::Kind::cylinder;
  s.axis = axis.normalized();
  return s;
}

// Relative agreement of everything: mass, volume, centre of mass, full inertia tensor.
void expect_same(const flight::MassProperties& a, const flight::MassProperties& b,
                 double relative) {
  EXPECT_NEAR(a.volume_m3, b.volume_m3, relative * b.volume_m3);
  const double length = std::cbrt(b.volume_m3);
  EXPECT_LT((a.center_of_mass_m - b.center_of_mass_m).norm(), relative * length)
      << a.center_of_mass_m.transpose() << " vs " << b.center_of_mass_m.transpose();
  const double scale = b.inertia_kg_m2.norm();
  EXPECT_LT((a.inertia_kg_m2 - b.inertia_kg_m2).norm(), relative * scale)
      << a.inertia_kg_m2 << "\nvs\n"
      << b.inertia_kg_m2;
}

TEST(OccMassProperties, OffsetBoxMatchesTheClosedForm) {
  const std::vector<flight::Solid> solids{box({0.3, -0.2, 1.1}, {2.0, 0.5, 0.8})};
  expect_same(cfd::occ_mass_properties(solids, 50.0), flight::compute_mass_properties(solids, 50.0),
              1e-9);
}

TEST(OccMassProperties, EllipsoidMatchesTheClosedForm) {
  const std::vector<flight::Solid> solids{ellipsoid({-0.4, 0.1, 0.2}, {1.3, 0.7, 0.5})};
  // OCC stretches the sphere into a B-spline solid and integrates it with fixed-order Gauss
  // rules: the volume agrees to 1e-4, the moments of inertia only to about 0.6 %.
  expect_same(cfd::occ_mass_properties(solids, 400.0),
              flight::compute_mass_properties(solids, 400.0), 0.01);
}

TEST(OccMassProperties, TiltedCylinderMatchesTheClosedFormProductsOfInertiaIncluded) {
  const std::vector<flight::Solid> solids{cylinder({0.5, 0.2, -0.3}, 0.2, 1.5, {1.0, 1.0, -0.5})};
  const flight::MassProperties closed = flight::compute_mass_properties(solids, 10.0);
  ASSERT_GT(std::abs(closed.inertia_kg_m2(0, 1)), 0.1);  // the tilt gives real products
  expect_same(cfd::occ_mass_properties(solids, 10.0), closed, 1e-6);
}

TEST(OccMassProperties, DisjointSolidsCombineByTheParallelAxisTheorem) {
  const std::vector<flight::Solid> solids{box({2.0, 0.0, 0.0}, {0.5, 0.5, 0.5}),
                                          ellipsoid({-1.0, 0.5, 0.0}, {0.4, 0.3, 0.2}),
                                          cylinder({0.0, -1.0, 1.0}, 0.1, 1.0, {0.0, 1.0, 1.0})};
  expect_same(cfd::occ_mass_properties(solids, 20.0), flight::compute_mass_properties(solids, 20.0),
              1e-3);
}

TEST(TetrahedraMassProperties, MeshedBoxIsExact) {
  const std::vector<flight::Solid> solids{box({0.3, -0.2, 1.1}, {2.0, 0.5, 0.8})};
  expect_same(cfd::tetrahedra_mass_properties(cfd::mesh_solids(solids, 0.2), 50.0),
              flight::compute_mass_properties(solids, 50.0), 1e-9);
}

TEST(TetrahedraMassProperties, MeshedTiltedCylinderConvergesToTheClosedForm) {
  const std::vector<flight::Solid> solids{cylinder({0.5, 0.2, -0.3}, 0.2, 1.5, {1.0, 1.0, -0.5})};
  // An inscribed polyhedron: a few tenths of a percent at 3 cm on a 20 cm radius.
  expect_same(cfd::tetrahedra_mass_properties(cfd::mesh_solids(solids, 0.03), 10.0),
              flight::compute_mass_properties(solids, 10.0), 0.01);
}

TEST(GeometryMassProperties, IsolatedRotorOccIntegralsAgreeWithItsTetrahedra) {
  const flight::Vehicle vehicle =
      flight::load_vehicle(isolated_rotor_path, flight::RotorCountRule::one_to_eight);
  const cfd::GeometryOptions options;
  const flight::MassProperties occ = cfd::geometry_mass_properties(vehicle, options);
  // Blades and hub column only (the file's solids are stand-ins swallowed by the hub). The
  // blades are curved (spline sections), which straight-sided tetrahedra approach at about
  // h^1.6: inertia 1.2 % off at 2 cm, 0.4 % at 1 cm, under 1 % from about 1 cm on.
  const flight::MassProperties tets = cfd::tetrahedra_mass_properties(
      cfd::mesh_airframe_solid(vehicle, options, 0.007), vehicle.mass_kg);
  expect_same(tets, occ, 0.01);
  EXPECT_DOUBLE_EQ(occ.mass_kg, vehicle.mass_kg);
}

TEST(GeometryMassProperties, Sd03AgreesWithTheSimpleSolidsWithinTheirModellingDifference) {
  // The simple estimate counts overlaps twice and has discs for the blades; the geometry has
  // the union and the real blades: a few percent apart, not more.
  const flight::Vehicle vehicle = flight::load_vehicle(sd03_path);
  cfd::GeometryOptions quick;  // fewer blade facets: OCC booleans on 16 blades take tens of seconds
  quick.section_points_per_side = 6;
  quick.span_stations = 3;
  const flight::MassProperties geometry = cfd::geometry_mass_properties(vehicle, quick);
  const flight::MassProperties& simple = vehicle.mass_properties;
  EXPECT_DOUBLE_EQ(geometry.mass_kg, 400.0);
  EXPECT_NEAR(geometry.volume_m3, simple.volume_m3, 0.03 * simple.volume_m3);
  EXPECT_LT((geometry.center_of_mass_m - simple.center_of_mass_m).norm(), 0.01);
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(geometry.inertia_kg_m2(axis, axis), simple.inertia_kg_m2(axis, axis),
                0.05 * simple.inertia_kg_m2(axis, axis));
  // Symmetric airframe, symmetric rotor layout: products of inertia small against the diagonal.
  EXPECT_LT(std::abs(geometry.inertia_kg_m2(0, 1)), 0.01 * geometry.inertia_kg_m2(0, 0));
}

}  // namespace
