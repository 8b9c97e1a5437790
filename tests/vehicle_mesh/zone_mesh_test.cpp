// Zones meshed by cfd::mesh_zone and read back with cfd::read_gmsh into a cfd::Mesh (the
// builder refuses non-positive volumes and open cells). One geometry per test (process).

#include <cstdio>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <vector>

#include <Eigen/Geometry>

#include "cfd/mesh.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "flight/vehicle.hpp"

namespace {

constexpr double pi = std::numbers::pi;

const char* const isolated_rotor_path = FLIGHT_SOURCE_DIR "/vehicles/isolated_rotor.json";
const char* const sd03_path = FLIGHT_SOURCE_DIR "/vehicles/sd03.json";
const char* const caradonna_tung_path = FLIGHT_SOURCE_DIR "/vehicles/caradonna_tung.json";

flight::Vehicle any_rotor_count(const char* path) {
  return flight::load_vehicle(path, flight::RotorCountRule::one_to_eight);
}

std::string scratch_msh(const std::string& stem) {
  return (std::filesystem::temp_directory_path() /
          (stem + "_" + std::to_string(::getpid()) + ".msh"))
      .string();
}

// Meshes one zone with the coarse preset, reads it back, removes the file.
cfd::Mesh coarse_zone_mesh(const flight::Vehicle& vehicle, const std::string& zone) {
  const std::string path = scratch_msh(zone);
  const cfd::ZoneMeshReport report =
      cfd::mesh_zone(vehicle, cfd::mesh_preset("coarse"), zone, path);
  cfd::Mesh mesh = cfd::read_gmsh(path, cfd::vehicle_patch_kinds(vehicle));
  std::filesystem::remove(path);
  EXPECT_EQ(mesh.cell_count(), report.tetrahedra);
  return mesh;
}

const cfd::Patch* find_patch(const cfd::Mesh& mesh, const std::string& name) {
  for (const cfd::Patch& p : mesh.patches)
    if (p.name == name) return &p;
  return nullptr;
}

double patch_area_m2(const cfd::Mesh& mesh, const std::string& name) {
  const cfd::Patch* patch = find_patch(mesh, name);
  if (patch == nullptr) return 0.0;
  double area = 0.0;
  for (cfd::Index f = patch->first_face; f < patch->first_face + patch->face_count; ++f)
    area += mesh.face_area_vector[f].norm();
  return area;
}

double total_volume_m3(const cfd::Mesh& mesh) {
  double volume = 0.0;
  for (const double v : mesh.cell_volume) volume += v;
  return volume;
}

// Sum over the closed boundary of the outward area vectors: zero for a closed domain.
Eigen::Vector3d boundary_area_sum(const cfd::Mesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (cfd::Index f = mesh.interior_face_count; f < mesh.face_count(); ++f)
    sum += mesh.face_area_vector[f];
  return sum;
}

TEST(IsolatedRotorZone, MeshesIntoAValidMeshWithBladesHubAndInterface) {
  const flight::Vehicle vehicle = any_rotor_count(isolated_rotor_path);
  const cfd::Mesh mesh = coarse_zone_mesh(vehicle, "rotor_0");
  ASSERT_EQ(mesh.zones.size(), 1u);
  EXPECT_EQ(mesh.zones[0].name, "rotor_0");
  for (const double v : mesh.cell_volume) ASSERT_GT(v, 0.0);
  ASSERT_NE(find_patch(mesh, "blades_0"), nullptr);
  ASSERT_NE(find_patch(mesh, "hub_0"), nullptr);
  ASSERT_NE(find_patch(mesh, "interface_rotor_0"), nullptr);
  EXPECT_EQ(find_patch(mesh, "interface_rotor_0")->kind, cfd::BoundaryKind::interface);
  EXPECT_EQ(find_patch(mesh, "blades_0")->kind, cfd::BoundaryKind::slip_wall);
  EXPECT_LT(boundary_area_sum(mesh).norm(), 1e-9);

  // The interface is the zone cylinder's lateral surface and two annular caps.
  const flight::Propeller& prop = vehicle.propellers.front();
  const double zone_radius_m = cfd::GeometryOptions{}.zone_radius_factor * prop.radius_m;
  const double height_m = cfd::GeometryOptions{}.zone_height_m;
  const double interface_m2 =
      2 * pi * zone_radius_m * height_m +
      2 * pi * (zone_radius_m * zone_radius_m - prop.hub_radius_m * prop.hub_radius_m);
  EXPECT_NEAR(patch_area_m2(mesh, "interface_rotor_0"), interface_m2, 0.01 * interface_m2);

  // Blade wetted area: span x mean chord x the section's perimeter (a little over two chords)
  // per blade, plus the strip near the root that the curved hub surface leaves exposed inside
  // the hub radius (a chord point at offset u from the pitch axis meets the hub at
  // sqrt(rh^2 - u^2)), plus the tip face.
  const double span_m = prop.radius_m - prop.hub_radius_m;
  const double mean_chord_m = 0.5 * (prop.root_chord_m + prop.tip_chord_m);
  const auto section = cfd::naca_section_polygon(cfd::parse_naca_four_digit(prop.section), 400);
  double perimeter = 0.0;  // [chord]
  for (std::size_t k = 0; k < section.size(); ++k)
    perimeter += (section[(k + 1) % section.size()] - section[k]).norm();
  const double root_pitch_rad = (prop.collective_deg + prop.root_twist_deg) * pi / 180.0;
  double root_strip_m2 = 0.0;
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) {
    const double x = (k + 0.5) / steps;
    const double u = (x - 0.25) * prop.root_chord_m * std::cos(root_pitch_rad);
    const double rh = prop.hub_radius_m;
    root_strip_m2 += 2.0 * (rh - std::sqrt(rh * rh - u * u)) * prop.root_chord_m / steps;
  }
  const double tip_m2 = 0.685 * 0.12 * prop.tip_chord_m * prop.tip_chord_m;
  const double blades_m2 =
      prop.blade_count * (perimeter * span_m * mean_chord_m + root_strip_m2 + tip_m2);
  EXPECT_GT(perimeter, 2.0);
  EXPECT_NEAR(patch_area_m2(mesh, "blades_0"), blades_m2, 0.02 * blades_m2);
  // And roughly span x chord x 2 per blade.
  EXPECT_NEAR(patch_area_m2(mesh, "blades_0"), prop.blade_count * 2.0 * span_m * mean_chord_m,
              0.1 * prop.blade_count * 2.0 * span_m * mean_chord_m);

  // Fluid volume: zone cylinder minus hub column minus blades (section area 0.685 t c^2,
  // c linear along the span).
  const double t = 0.12;
  const double c0 = prop.root_chord_m, c1 = prop.tip_chord_m;
  const double blade_m3 = 0.685 * t * span_m * (c0 * c0 + c0 * c1 + c1 * c1) / 3.0;
  const double fluid_m3 =
      pi * height_m * (zone_radius_m * zone_radius_m - prop.hub_radius_m * prop.hub_radius_m) -
      prop.blade_count * blade_m3;
  EXPECT_NEAR(total_volume_m3(mesh), fluid_m3, 0.005 * fluid_m3);
}

// Shape of a tetrahedron: 6 sqrt(2) V / l_rms^3, 1 for the regular one, 0 for a flat one (a
// sliver: four nodes near a plane, whose volume vanishes while its edges do not).
double tetrahedron_shape(const cfd::Mesh& mesh, cfd::Index cell) {
  const cfd::Index* node = &mesh.cell_node[mesh.cell_node_offset[cell]];
  double squared_edges = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      squared_edges += (mesh.node_position[node[b]] - mesh.node_position[node[a]]).squaredNorm();
  const double rms_edge = std::sqrt(squared_edges / 6.0);
  return 6.0 * std::sqrt(2.0) * mesh.cell_volume[cell] / (rms_edge * rms_edge * rms_edge);
}

// The blade sections' smooth sides leave Gmsh no short edges to honour, so no sliver forms at
// the leading and trailing edges, the root or the tip. The ruled polygon loft of before
// (2026-12-21) failed both bounds: shape 1e-4 (43 cells under 0.01), smallest cell 1e-6 of the
// median (2.4e-12 m^3), and those cells held the largest residuals of the rotor's inner iterations.
TEST(IsolatedRotorZone, HasNoSliverTetrahedra) {
  const cfd::Mesh mesh = coarse_zone_mesh(any_rotor_count(isolated_rotor_path), "rotor_0");
  std::vector<double> volumes = mesh.cell_volume;
  std::nth_element(volumes.begin(), volumes.begin() + volumes.size() / 2, volumes.end());
  const double median_m3 = volumes[volumes.size() / 2];
  double worst_shape = 1.0, smallest_m3 = median_m3;
  int under_a_tenth = 0;
  for (cfd::Index c = 0; c < mesh.cell_count(); ++c) {
    ASSERT_EQ(mesh.cell_type[c], cfd::CellType::tetrahedron);
    const double shape = tetrahedron_shape(mesh, c);
    worst_shape = std::min(worst_shape, shape);
    smallest_m3 = std::min(smallest_m3, mesh.cell_volume[c]);
    under_a_tenth += shape < 0.1;
  }
  std::printf("rotor_0: %d cells, worst shape %.4f, %d under 0.1, smallest cell %.3g m^3 (median %.3g)\n",
              static_cast<int>(mesh.cell_count()), worst_shape, under_a_tenth, smallest_m3, median_m3);
  EXPECT_GT(worst_shape, 0.02);
  EXPECT_LT(under_a_tenth, mesh.cell_count() / 500);
  EXPECT_GT(smallest_m3, 1e-3 * median_m3);
}

// The isolated rotor turns about +y (spin +1): blade 0 lies along +x and moves towards -z, so
// its leading edge faces -z and, pitched nose up towards +y, its trailing edge lies lower.
TEST(IsolatedRotorZone, BladesFaceTheirMotionWithTheLeadingEdgeUpAtTheFilePitch) {
  const flight::Vehicle vehicle = any_rotor_count(isolated_rotor_path);
  const cfd::Mesh mesh = coarse_zone_mesh(vehicle, "rotor_0");
  const cfd::Patch* blades = find_patch(mesh, "blades_0");
  ASSERT_NE(blades, nullptr);
  // Faces of blade 0 in a thin band about r = 0.4 m: least squares y = a + b z, area-weighted.
  double w = 0, wz = 0, wy = 0, wzz = 0, wzy = 0;
  for (cfd::Index f = blades->first_face; f < blades->first_face + blades->face_count; ++f) {
    const Eigen::Vector3d c = mesh.face_centroid[f];
    if (c.x() < 0.37 || c.x() > 0.43) continue;
    const double a = mesh.face_area_vector[f].norm();
    w += a;
    wz += a * c.z();
    wy += a * c.y();
    wzz += a * c.z() * c.z();
    wzy += a * c.z() * c.y();
  }
  ASSERT_GT(w, 0.0);
  const double mean_z = wz / w;
  const double slope = (wzy / w - mean_z * wy / w) / (wzz / w - mean_z * mean_z);
  const flight::Propeller& prop = vehicle.propellers.front();
  const double fraction = (0.4 - prop.hub_radius_m) / (prop.radius_m - prop.hub_radius_m);
  const double pitch_rad = (prop.collective_deg + prop.root_twist_deg +
                            fraction * (prop.tip_twist_deg - prop.root_twist_deg)) *
                           pi / 180.0;
  EXPECT_NEAR(slope, -std::tan(pitch_rad), 0.05);  // trailing edge (+z) lower (-y)
  EXPECT_GT(mean_z, 0.0);  // most of the chord lies behind the quarter-chord pitch axis
}

// Triangle size as the edge of the equilateral triangle of the same area [m].
double equilateral_edge_m(const Eigen::Vector3d& area_vector) {
  return std::sqrt(4.0 * area_vector.norm() / std::sqrt(3.0));
}

// sizes.blade_edge_m refines the blades at the leading and trailing edges and nowhere else.
// The edges' positions come from the section's own definition, not from the mesh: blade 0 of
// the isolated rotor lies along +x and moves towards -z, chord c and pitch theta about the
// quarter chord, so at radius r its leading edge is at (y, z) = (0.25 c sin theta,
// -0.25 c cos theta) and its trailing edge at (-0.75 c sin theta, 0.75 c cos theta).
// Without the option every blade triangle is about 0.015 m (smallest 0.0072 m, 2026-12-22).
TEST(IsolatedRotorZone, BladeEdgeSizeRefinesOnlyTheLeadingAndTrailingEdgesAndKeepsTheMeshValid) {
  const flight::Vehicle vehicle = any_rotor_count(isolated_rotor_path);
  cfd::MeshPreset preset = cfd::mesh_preset("coarse");
  const double edge_m = 0.006, blade_m = preset.sizes.blade_m;
  preset.sizes.blade_edge_m = edge_m;
  const std::string path = scratch_msh("rotor_0_edges");
  cfd::mesh_zone(vehicle, preset, "rotor_0", path);
  const cfd::Mesh mesh = cfd::read_gmsh(path, cfd::vehicle_patch_kinds(vehicle));
  std::filesystem::remove(path);
  const cfd::Patch* blades = find_patch(mesh, "blades_0");
  ASSERT_NE(blades, nullptr);

  const flight::Propeller& prop = vehicle.propellers.front();
  std::vector<double> near_edges, mid_chord;  // triangle sizes [m]
  double smallest_near_leading_edge_m = 1.0;
  for (cfd::Index f = blades->first_face; f < blades->first_face + blades->face_count; ++f) {
    const Eigen::Vector3d c = mesh.face_centroid[f];
    if (c.x() < 0.25 || c.x() > 0.6 || std::abs(c.z()) > 0.2) continue;  // blade 0, inboard of the tip
    const double fraction = (c.x() - prop.hub_radius_m) / (prop.radius_m - prop.hub_radius_m);
    const double chord_m = prop.root_chord_m + fraction * (prop.tip_chord_m - prop.root_chord_m);
    const double pitch_rad = (prop.collective_deg + prop.root_twist_deg +
                              fraction * (prop.tip_twist_deg - prop.root_twist_deg)) * pi / 180.0;
    const Eigen::Vector2d yz(c.y(), c.z());
    const Eigen::Vector2d leading(0.25 * chord_m * std::sin(pitch_rad), -0.25 * chord_m * std::cos(pitch_rad));
    const Eigen::Vector2d trailing(-0.75 * chord_m * std::sin(pitch_rad), 0.75 * chord_m * std::cos(pitch_rad));
    const double to_leading_m = (yz - leading).norm(), to_trailing_m = (yz - trailing).norm();
    const double size_m = equilateral_edge_m(mesh.face_area_vector[f]);
    if (std::min(to_leading_m, to_trailing_m) < edge_m) near_edges.push_back(size_m);
    if (to_leading_m < edge_m) smallest_near_leading_edge_m = std::min(smallest_near_leading_edge_m, size_m);
    if (std::min(to_leading_m, to_trailing_m) > 0.04) mid_chord.push_back(size_m);
  }
  ASSERT_GT(near_edges.size(), 50u);
  ASSERT_GT(mid_chord.size(), 50u);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::printf("rotor_0 with %.3f m edges: %d cells; blade 0 triangles within %.3f m of an edge: %zu, median %.4f m;"
              " farther than 0.04 m: %zu, median %.4f m; smallest at the leading edge %.4f m\n",
              edge_m, static_cast<int>(mesh.cell_count()), edge_m, near_edges.size(), median(near_edges),
              mid_chord.size(), median(mid_chord), smallest_near_leading_edge_m);
  EXPECT_LT(smallest_near_leading_edge_m, edge_m);
  EXPECT_LT(median(near_edges), 1.25 * edge_m);
  EXPECT_GT(median(mid_chord), 0.85 * blade_m);  // the rest of the blade keeps the blade size

  // Still a valid mesh without slivers (the bounds of HasNoSliverTetrahedra).
  double worst_shape = 1.0;
  int under_a_tenth = 0;
  for (cfd::Index c = 0; c < mesh.cell_count(); ++c) {
    ASSERT_GT(mesh.cell_volume[c], 0.0);
    const double shape = tetrahedron_shape(mesh, c);
    worst_shape = std::min(worst_shape, shape);
    under_a_tenth += shape < 0.1;
  }
  EXPECT_GT(worst_shape, 0.02);
  EXPECT_LT(under_a_tenth, mesh.cell_count() / 500);
  EXPECT_LT(boundary_area_sum(mesh).norm(), 1e-9);
}

// A size at the blade edges above the blade size, or below 0.1 mm, is refused before meshing.
TEST(RotorZones, BladeEdgeSizeOutsideItsRangeIsRefusedNamingTheKey) {
  const flight::Vehicle vehicle = any_rotor_count(isolated_rotor_path);
  for (const double bad_m : {0.02, 5e-5, -0.004}) {
    cfd::MeshPreset preset = cfd::mesh_preset("coarse");
    preset.sizes.blade_edge_m = bad_m;
    try {
      cfd::mesh_zone(vehicle, preset, "rotor_0", scratch_msh("refused"));
      ADD_FAILURE() << "blade_edge_m " << bad_m << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("blade_edge_m"), std::string::npos) << e.what();
    }
  }
}

TEST(IsolatedRotorFuselageZone, IsTheFarFieldSphereMinusTheRotorZone) {
  const flight::Vehicle vehicle = any_rotor_count(isolated_rotor_path);
  const cfd::Mesh mesh = coarse_zone_mesh(vehicle, "fuselage_zone");
  ASSERT_EQ(mesh.zones.size(), 1u);
  EXPECT_EQ(mesh.zones[0].name, "fuselage_zone");
  ASSERT_NE(find_patch(mesh, "farfield"), nullptr);
  EXPECT_EQ(find_patch(mesh, "farfield")->kind, cfd::BoundaryKind::far_field);
  ASSERT_NE(find_patch(mesh, "interface_rotor_0"), nullptr);
  ASSERT_NE(find_patch(mesh, "hub_0"), nullptr);     // the hub column's ends
  EXPECT_EQ(find_patch(mesh, "fuselage"), nullptr);  // no airframe outside the rotor zone
  EXPECT_LT(boundary_area_sum(mesh).norm(), 1e-7);

  const cfd::GeometryOptions options;
  const flight::Propeller& prop = vehicle.propellers.front();
  const double zone_radius_m = options.zone_radius_factor * prop.radius_m;
  const double far_m = 0.5 * options.farfield_diameter_per_length * vehicle.reference_length_m;
  EXPECT_NEAR(patch_area_m2(mesh, "hub_0"), 2 * pi * prop.hub_radius_m * prop.hub_radius_m,
              0.04 * 0.0628);
  const double interface_m2 =
      2 * pi * zone_radius_m * options.zone_height_m +
      2 * pi * (zone_radius_m * zone_radius_m - prop.hub_radius_m * prop.hub_radius_m);
  EXPECT_NEAR(patch_area_m2(mesh, "interface_rotor_0"), interface_m2, 0.01 * interface_m2);
  // Far field: a polyhedron inscribed in the sphere, a little smaller than 4 pi R^2.
  const double sphere_m2 = 4 * pi * far_m * far_m;
  EXPECT_LT(patch_area_m2(mesh, "farfield"), sphere_m2);
  EXPECT_GT(patch_area_m2(mesh, "farfield"), 0.97 * sphere_m2);
}

TEST(Sd03LowerRotorZone, TouchesItsUpperPartnerAtTheCommonPlane) {
  const flight::Vehicle vehicle = flight::load_vehicle(sd03_path);
  const cfd::Mesh mesh = coarse_zone_mesh(vehicle, "rotor_1");
  ASSERT_NE(find_patch(mesh, "blades_1"), nullptr);
  ASSERT_NE(find_patch(mesh, "interface_rotor_1"), nullptr);
  ASSERT_NE(find_patch(mesh, "interface_rotor_1_rotor_0"), nullptr);
  const flight::Propeller& prop = vehicle.propellers.front();
  const double zone_radius_m = cfd::GeometryOptions{}.zone_radius_factor * prop.radius_m;
  const double common_m2 =
      pi * (zone_radius_m * zone_radius_m - prop.hub_radius_m * prop.hub_radius_m);
  EXPECT_NEAR(patch_area_m2(mesh, "interface_rotor_1_rotor_0"), common_m2, 0.01 * common_m2);
  // The common plane lies halfway between the hubs (body frame: origin at the centre of mass).
  const cfd::Patch& common = *find_patch(mesh, "interface_rotor_1_rotor_0");
  const double plane_y_m =
      0.5 * (vehicle.rotor_position_body(0).y() + vehicle.rotor_position_body(1).y());
  for (cfd::Index f = common.first_face; f < common.first_face + common.face_count; ++f)
    ASSERT_NEAR(mesh.face_centroid[f].y(), plane_y_m, 1e-6);
}

// The sd03 fuselage zone, at sizes coarser than the coarse preset to keep CI short.
TEST(Sd03FuselageZone, HasTheWallsFarFieldAndOneInterfacePerRotorZone) {
  const flight::Vehicle vehicle = flight::load_vehicle(sd03_path);
  cfd::MeshPreset quick = cfd::mesh_preset("coarse");
  quick.sizes.rotor_zone_m = 0.2;
  quick.sizes.fuselage_m = 0.2;  // Gmsh 4.8 crashes (SIGSEGV) at 0.3 m on sd03's 6 cm skids
  quick.sizes.farfield_m = 10.0;
  const std::string path = scratch_msh("sd03_fuselage_zone");
  cfd::mesh_zone(vehicle, quick, "fuselage_zone", path);
  const cfd::Mesh mesh = cfd::read_gmsh(path, cfd::vehicle_patch_kinds(vehicle));
  std::filesystem::remove(path);
  std::set<std::string> names;
  for (const cfd::Patch& p : mesh.patches) names.insert(p.name);
  std::set<std::string> expected{"farfield", "fuselage"};
  for (int i = 0; i < 8; ++i) {
    expected.insert("interface_rotor_" + std::to_string(i));
    // sd03's nacelles (y 0.05 .. 0.55 m) end inside the stacked zones (y 0 .. 0.6 m): the
    // hub columns' ends are uncovered, one per zone.
    expected.insert("hub_" + std::to_string(i));
  }
  EXPECT_EQ(names, expected);
  EXPECT_LT(boundary_area_sum(mesh).norm(), 1e-6);

  // Each zone shows the fuselage zone its lateral surface and its outer annular cap (less the
  // arm footprint of about 0.01 m^2 on the lower zones).
  const flight::Propeller& prop = vehicle.propellers.front();
  const double zone_radius_m = cfd::GeometryOptions{}.zone_radius_factor * prop.radius_m;
  const double interface_m2 =
      2 * pi * zone_radius_m * 0.3 +
      pi * (zone_radius_m * zone_radius_m - prop.hub_radius_m * prop.hub_radius_m);
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(patch_area_m2(mesh, "interface_rotor_" + std::to_string(i)), interface_m2,
                0.01 * interface_m2)
        << i;
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(patch_area_m2(mesh, "hub_" + std::to_string(i)),
                pi * prop.hub_radius_m * prop.hub_radius_m,
                0.05 * pi * prop.hub_radius_m * prop.hub_radius_m)
        << i;
  // The fuselage wall: at least the ellipsoid's surface (Thomsen's formula, 8.32 m^2, less
  // the small attachments), at most the sum of all non-propeller solids' surfaces (14.3 m^2).
  EXPECT_GT(patch_area_m2(mesh, "fuselage"), 8.0);
  EXPECT_LT(patch_area_m2(mesh, "fuselage"), 14.3);
}

TEST(RotorZones, OverlappingZonesOfDifferentUnitsAreRefused) {
  flight::Vehicle vehicle = flight::load_vehicle(sd03_path);
  vehicle.rotors[2].position_m = vehicle.rotors[0].position_m + Eigen::Vector3d(1.0, 0.0, 0.0);
  try {
    cfd::rotor_zones(vehicle, cfd::GeometryOptions{});
    FAIL() << "overlapping zones were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("FR_upper"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("may overlap"), std::string::npos) << e.what();
  }
}

TEST(RotorZones, CoaxialPairsEndAtTheirCommonPlaneAndOthersAtHalfTheZoneHeight) {
  const flight::Vehicle vehicle = flight::load_vehicle(sd03_path);
  const auto zones = cfd::rotor_zones(vehicle, cfd::GeometryOptions{});
  ASSERT_EQ(zones.size(), 8u);
  for (std::size_t unit = 0; unit < 4; ++unit) {
    const cfd::RotorZone& upper = zones[2 * unit];
    const cfd::RotorZone& lower = zones[2 * unit + 1];
    EXPECT_EQ(upper.partner_below, static_cast<int>(2 * unit + 1));
    EXPECT_EQ(lower.partner_above, static_cast<int>(2 * unit));
    EXPECT_NEAR(
        (upper.hub_m + upper.lower_m * upper.axis - (lower.hub_m + lower.upper_m * lower.axis))
            .norm(),
        0.0, 1e-12);
    EXPECT_DOUBLE_EQ(upper.upper_m, 0.15);
    EXPECT_DOUBLE_EQ(lower.lower_m, -0.15);
  }
}

// The Caradonna-Tung rotor (NASA TM-81232): two untwisted NACA 0012 blades, R 1.143 m, chord
// 0.1905 m, collective 8 degrees. Read back from its meshed blades' tip section (blade 0 spans
// +x, geometry/vehicle_geometry.cpp blade_frame): every tip node lies at x = R, its two
// farthest nodes are the leading and trailing edges (the chord and its pitch against the
// rotor plane), and the section is 12 % thick, symmetric about the chord.
TEST(CaradonnaTungRotor, VehicleFileGivesTheExperimentsBlades) {
  const flight::Vehicle vehicle = any_rotor_count(caradonna_tung_path);
  ASSERT_EQ(vehicle.rotors.size(), 1u);
  const flight::Propeller& prop = vehicle.propeller_of(vehicle.rotors[0]);
  EXPECT_EQ(prop.blade_count, 2);
  EXPECT_EQ(prop.section, "0012");
  EXPECT_DOUBLE_EQ(prop.radius_m, 1.143);
  EXPECT_DOUBLE_EQ(vehicle.reference_length_m, 2 * 1.143);
  const cfd::Mesh mesh = coarse_zone_mesh(vehicle, "rotor_0");
  const cfd::Patch* blades = find_patch(mesh, "blades_0");
  ASSERT_NE(blades, nullptr);
  std::set<cfd::Index> nodes;
  for (cfd::Index f = blades->first_face; f < blades->first_face + blades->face_count; ++f)
    for (cfd::Index k = mesh.face_node_offset[f]; k < mesh.face_node_offset[f + 1]; ++k)
      nodes.insert(mesh.face_node[k]);
  double tip_x = 0.0;
  for (const cfd::Index n : nodes) tip_x = std::max(tip_x, mesh.node_position[n].x());
  EXPECT_NEAR(tip_x, 1.143, 1e-9);
  std::vector<Eigen::Vector3d> tip;
  for (const cfd::Index n : nodes)
    if (mesh.node_position[n].x() > 1.143 - 1e-9) tip.push_back(mesh.node_position[n]);
  ASSERT_GE(tip.size(), 20u);
  Eigen::Vector3d a = tip[0], b = tip[0];
  for (const Eigen::Vector3d& p : tip)
    for (const Eigen::Vector3d& q : tip)
      if ((p - q).norm() > (a - b).norm()) a = p, b = q;
  const Eigen::Vector3d chord = a - b;
  EXPECT_NEAR(chord.norm(), 0.1905, 1e-9);
  EXPECT_NEAR(std::asin(std::abs(chord.y()) / chord.norm()) * 180.0 / pi, 8.0, 1e-6);
  // Leading edge towards the motion (spin +1 about +y moves +x towards -z) and nose up.
  const Eigen::Vector3d leading = a.z() < b.z() ? a : b, trailing = a.z() < b.z() ? b : a;
  EXPECT_GT(leading.y(), trailing.y());
  const Eigen::Vector3d along = (leading - trailing).normalized();
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitX().cross(along);  // in the tip plane
  double above = 0.0, below = 0.0;
  for (const Eigen::Vector3d& p : tip) {
    const double h = (p - trailing).dot(normal);
    above = std::max(above, h), below = std::min(below, h);
  }
  // 12 points per side (coarse preset) miss the exact 30 % chord crest by a little.
  EXPECT_NEAR((above - below) / 0.1905, 0.12, 0.004);
  EXPECT_NEAR(above, -below, 1e-9);
}

}  // namespace
