// The airframe's loads per component (resolved/airframe_components.hpp) on triangulated solids
// with known answers, and the steady criterion of the stopped-rotor airframe study.
#include "resolved/airframe_components.hpp"

#include "geometry/vehicle_geometry.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

namespace flight::resolved {
namespace {

constexpr double pi = std::numbers::pi;

Solid ellipsoid(const Eigen::Vector3d& c, const Eigen::Vector3d& semi_axes, const std::string& name) {
  return {Solid::Kind::ellipsoid, c, semi_axes, Eigen::Vector3d::UnitX(), name};
}
Solid cylinder(const Eigen::Vector3d& c, double radius, double length, const Eigen::Vector3d& axis,
               const std::string& name) {
  return {Solid::Kind::cylinder, c, {radius, length, 0.0}, axis.normalized(), name};
}
Solid box(const Eigen::Vector3d& c, const Eigen::Vector3d& edges, const std::string& name) {
  return {Solid::Kind::box, c, edges, Eigen::Vector3d::UnitX(), name};
}

TEST(AirframeDistance, IsZeroOnEachSurfaceAndTheOffsetAlongTheNormal) {
  const Solid e = ellipsoid({1, 2, 3}, {1.3, 0.7, 0.5}, "body");
  for (double t : {0.1, 0.9, 2.0, 4.0}) {
    const Eigen::Vector3d on(1.3 * std::cos(t) * std::sin(1.1), 0.7 * std::sin(t) * std::sin(1.1), 0.5 * std::cos(1.1));
    EXPECT_NEAR(distance_to_surface(e, Eigen::Vector3d(1, 2, 3) + on), 0.0, 1e-12);
  }
  // On a sphere the first-order distance is exact, inside and outside.
  const Solid sphere = ellipsoid({0, 0, 0}, {2, 2, 2}, "ball");
  EXPECT_NEAR(distance_to_surface(sphere, {0, 2.5, 0}), 0.5, 1e-12);
  EXPECT_NEAR(distance_to_surface(sphere, {1.0, 0, 0}), 1.0, 1e-12);
  // Near an ellipsoid's pole: the normal offset.
  EXPECT_NEAR(distance_to_surface(e, Eigen::Vector3d(1, 2, 3) + Eigen::Vector3d(0, 0, 0.51)), 0.01, 1e-3);

  const Solid c = cylinder({0, 0, 0}, 0.1, 2.0, {1, 1, 0}, "arm");
  const Eigen::Vector3d a = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR(distance_to_surface(c, 0.3 * a + Eigen::Vector3d(0, 0, 0.1)), 0.0, 1e-12);   // side
  EXPECT_NEAR(distance_to_surface(c, 0.3 * a + Eigen::Vector3d(0, 0, 0.25)), 0.15, 1e-12); // off the side
  EXPECT_NEAR(distance_to_surface(c, 0.3 * a + Eigen::Vector3d(0, 0, 0.04)), 0.06, 1e-12); // inside, nearer the side
  EXPECT_NEAR(distance_to_surface(c, 1.2 * a), 0.2, 1e-12);                                 // beyond the cap
  EXPECT_NEAR(distance_to_surface(c, 0.98 * a), 0.02, 1e-12);                               // inside, near the cap
  // Beyond the cap's rim: the distance to the rim circle.
  EXPECT_NEAR(distance_to_surface(c, 1.3 * a + Eigen::Vector3d(0, 0, 0.5)), std::hypot(0.3, 0.4), 1e-12);

  const Solid b = box({0, -1, 0}, {2.2, 0.06, 0.06}, "skid");
  EXPECT_NEAR(distance_to_surface(b, {0.5, -1.0, 0.03}), 0.0, 1e-12);
  EXPECT_NEAR(distance_to_surface(b, {0.5, -1.0, 0.01}), 0.02, 1e-12);
  EXPECT_NEAR(distance_to_surface(b, {1.1 + 0.3, -1.0 + 0.03 + 0.4, 0.0}), 0.5, 1e-12);  // off an edge
}

// A closed triangulated surface: each triangle's centroid and area vector (outward).
struct Triangle {
  Eigen::Vector3d a, b, c;
  Eigen::Vector3d centroid() const { return (a + b + c) / 3.0; }
  Eigen::Vector3d area() const { return 0.5 * (b - a).cross(c - a); }
};

// A UV sphere of the given radius about c (outward triangles), n_theta x n_phi quads, the poles fanned.
std::vector<Triangle> sphere_triangles(const Eigen::Vector3d& c, double r, int n_theta, int n_phi) {
  const auto point = [&](int i, int j) {
    const double theta = pi * i / n_theta, phi = 2.0 * pi * j / n_phi;
    return Eigen::Vector3d(c + r * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::cos(theta),
                                                   std::sin(theta) * std::sin(phi)));
  };
  std::vector<Triangle> t;
  for (int i = 0; i < n_theta; ++i)
    for (int j = 0; j < n_phi; ++j) {
      const Eigen::Vector3d p00 = point(i, j), p01 = point(i, j + 1), p10 = point(i + 1, j), p11 = point(i + 1, j + 1);
      if (i > 0) t.push_back({p00, p01, p10});
      if (i < n_theta - 1) t.push_back({p01, p11, p10});
    }
  return t;
}

// An axis-aligned box's 12 outward triangles.
std::vector<Triangle> box_triangles(const Eigen::Vector3d& c, const Eigen::Vector3d& edges) {
  std::vector<Triangle> t;
  const Eigen::Vector3d h = 0.5 * edges;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3d corner[4];
      const int su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        corner[k] = c;
        corner[k][axis] += side * h[axis];
        corner[k][u] += su[k] * h[u];
        corner[k][v] += sv[k] * h[v];
      }
      // u x v = axis: counter-clockwise in (u, v) is outward on the + side.
      if (side > 0) {
        t.push_back({corner[0], corner[1], corner[2]});
        t.push_back({corner[0], corner[2], corner[3]});
      } else {
        t.push_back({corner[0], corner[2], corner[1]});
        t.push_back({corner[0], corner[3], corner[2]});
      }
    }
  return t;
}

// The volume of a closed triangulated surface as the signed tetrahedra from the origin.
double enclosed_volume(const std::vector<Triangle>& t) {
  double v = 0.0;
  for (const Triangle& x : t) v += x.a.dot(x.b.cross(x.c)) / 6.0;
  return v;
}

// Faces under the gauge pressure p(x) = p0 + g . x: the fluid's force on the wall is p A n with n
// out of the fluid, into the solid: -p times the solid's outward area vector.
std::vector<WallFaceForce> faces_under(const std::vector<Triangle>& t, double p0, const Eigen::Vector3d& g) {
  std::vector<WallFaceForce> faces;
  for (const Triangle& x : t) faces.push_back({x.centroid(), -(p0 + g.dot(x.centroid())) * x.area()});
  return faces;
}

TEST(AirframeSplit, UniformPressureLeavesEveryClosedComponentWithoutForceAndALinearOneItsVolumeTimesTheGradient) {
  const std::vector<Solid> solids{ellipsoid({0, 0, 0}, {1, 1, 1}, "fuselage"), box({3, 0, 0}, {0.5, 0.4, 2.0}, "skid")};
  const std::vector<Triangle> ball = sphere_triangles({0, 0, 0}, 1.0, 24, 48), brick = box_triangles({3, 0, 0}, {0.5, 0.4, 2.0});
  std::vector<Triangle> all = ball;
  all.insert(all.end(), brick.begin(), brick.end());

  const AirframeSplit uniform = split_airframe(solids, faces_under(all, 35.0, Eigen::Vector3d::Zero()), 0.05);
  ASSERT_EQ(uniform.solids.size(), 2u);
  EXPECT_EQ(uniform.solids[0].faces, ball.size());
  EXPECT_EQ(uniform.solids[1].faces, brick.size());
  for (const ComponentForce& c : uniform.solids) EXPECT_LT(c.force_N.norm(), 1e-11) << c.name;
  EXPECT_LT(uniform.total_N.norm(), 1e-11);

  // p = p0 + g . x, exact at the centroids for the midpoint rule: the force on each closed
  // component is -V g (buoyancy), V its polyhedron's volume.
  const Eigen::Vector3d g(12.0, -3.0, 5.0);
  const AirframeSplit linear = split_airframe(solids, faces_under(all, 35.0, g), 0.05);
  const Eigen::Vector3d ball_force = -enclosed_volume(ball) * g;
  const Eigen::Vector3d brick_force = -(0.5 * 0.4 * 2.0) * g;
  EXPECT_LT((linear.solids[0].force_N - ball_force).norm(), 1e-10 * ball_force.norm());
  EXPECT_LT((linear.solids[1].force_N - brick_force).norm(), 1e-10 * brick_force.norm());
  // The components add up to the wall's total (to round-off: the sums run in another order).
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const ComponentForce& c : linear.groups) sum += c.force_N;
  EXPECT_LT((sum - linear.total_N).norm(), 1e-12 * linear.total_N.norm());
  EXPECT_LE(linear.worst_distance_m, 1.0 - std::cos(pi / 24));  // a facet's centroid lies inside its sphere
}

TEST(AirframeSplit, GroupsTheSolidsByKindAndName) {
  const std::vector<Solid> solids{cylinder({0, 0, 0}, 0.06, 3.0, {1, 0, 1}, "arm FL-RR"),
                                  ellipsoid({0, 0, 0}, {1.3, 0.7, 0.5}, "fuselage"),
                                  cylinder({0, 0, 0}, 0.06, 3.0, {1, 0, -1}, "arm FR-RL"),
                                  cylinder({1.3, 0.3, 1.3}, 0.1, 0.5, {0, 1, 0}, "motor nacelle FR"),
                                  box({0, -1.27, 0.6}, {2.2, 0.06, 0.06}, "Skid right"),
                                  box({0, 2, 0}, {1, 1, 1}, "antenna"),
                                  box({0, 4, 0}, {1, 1, 1}, "")};
  const AirframeSplit split = split_airframe(solids, {}, 0.1);
  std::vector<std::string> names;
  for (const auto& g : split.groups) names.push_back(g.name);
  EXPECT_EQ(names, (std::vector<std::string>{"arms", "fuselage", "nacelles", "skids", "antenna", "solid 6"}));
  EXPECT_EQ(split.solids[6].name, "solid 6");
}

TEST(AirframeSplit, SplitsTheSd03AirframeIntoItsFourGroupsWithoutThePropellerDiscs) {
  const Vehicle v = load_vehicle(std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json");
  const std::vector<Solid> solids = solids_in_body_frame(cfd::fuselage_solids(v), v.mass_properties.center_of_mass_m);
  EXPECT_EQ(solids.size(), v.airframe.size() - v.rotors.size());  // the eight propeller stand-ins dropped
  std::set<std::string> groups;
  for (std::size_t i = 0; i < solids.size(); ++i) groups.insert(component_group(solids[i], i));
  EXPECT_EQ(groups, (std::set<std::string>{"fuselage", "arms", "nacelles", "skids"}));
  EXPECT_NEAR(solids[0].center_m.y(), -v.mass_properties.center_of_mass_m.y(), 1e-15);
}

TEST(AirframeSplit, RefusesAFaceFarFromEverySolidAndNoSolids) {
  const std::vector<Solid> solids{ellipsoid({0, 0, 0}, {1, 1, 1}, "fuselage")};
  const std::vector<WallFaceForce> far{{{0, 0, 1.5}, {0, 0, 1}}};
  try {
    split_airframe(solids, far, 0.1);
    FAIL() << "a face 0.5 m off the only solid was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall face 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fuselage"), std::string::npos) << e.what();
  }
  EXPECT_THROW(split_airframe({}, far, 0.1), std::invalid_argument);
}

TEST(SteadyWindow, JudgesTheSpanOfTheLastValuesAgainstTheMeanOrTheFloor) {
  SteadyWindow w(4, 0.01, 1.0);
  for (double x : {500.0, 300.0, 200.0}) w.add(x);
  EXPECT_FALSE(w.steady());  // not a full window
  EXPECT_TRUE(std::isinf(w.relative_span()));
  for (double x : {100.4, 99.6, 100.4}) w.add(x);  // last four: 200, 100.4, 99.6, 100.4
  EXPECT_FALSE(w.steady());
  w.add(99.6);  // 100.4, 99.6, 100.4, 99.6: span 0.8 of a mean of 100
  EXPECT_NEAR(w.relative_span(), 0.008, 1e-12);
  EXPECT_TRUE(w.steady());
  EXPECT_NEAR(w.mean(), 100.0, 1e-12);

  SteadyWindow wide(4, 0.01, 1.0);
  for (double x : {101.2, 98.8, 101.2, 98.8, 101.2}) wide.add(x);  // +-1.2 %: never steady
  EXPECT_FALSE(wide.steady());

  SteadyWindow near_zero(3, 0.01, 1.0);  // +-0.004 N about zero: judged against the 1 N floor
  for (double x : {0.004, -0.004, 0.004}) near_zero.add(x);
  EXPECT_TRUE(near_zero.steady());

  EXPECT_THROW(SteadyWindow(1, 0.01, 1.0), std::invalid_argument);
  EXPECT_THROW(SteadyWindow(4, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SteadyWindow(4, 0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(w.add(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace flight::resolved
