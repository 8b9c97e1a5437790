// The multi-axis sliding mesh (cfd/sliding_interface.hpp) on a box with three rotor zones: a
// coaxial pair (rotor_0 below rotor_1, touching on a common disc) spinning in opposite senses
// at different speeds, and rotor_2 on a perpendicular axis elsewhere.
#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/sliding_interface.hpp"
#include "cfd/solver.hpp"
#include "solver_checks.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "flight/vehicle.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>

namespace {

using namespace cfd;

const std::vector<std::string> interface_names{"interface_rotor_0", "interface_rotor_1", "interface_rotor_0_rotor_1",
                                               "interface_rotor_2"};

// Every meshing names its sizes: Gmsh keeps parser numbers from one session to the next in a
// process, so a default in the .geo would take the last test's value.
MeshElements rotor_box_elements(BoundaryKind outer, double h = 0.3, double hr = 0.15) {
  PatchKinds kinds{{"outer", outer}};
  for (const std::string& name : interface_names) kinds[name] = BoundaryKind::interface;
  MeshElements elements = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", h}, {"hr", hr}}, kinds);
  separate_zones_at_interfaces(elements);
  return elements;
}

Mesh rotor_box(BoundaryKind outer, double h = 0.3, double hr = 0.15) { return build_mesh(rotor_box_elements(outer, h, hr)); }


// Speeds [rad per time unit]: tip speeds 0.6 to 0.9 c at these radii.
std::vector<RotatingZone> spinning_zones(double scale = 1.0) {
  return {{"rotor_0", Vec3(-0.4, 0.0, 0.0), Vec3::UnitZ(), 2.0 * scale, RotationSense::counter_clockwise},
          {"rotor_1", Vec3(-0.4, 0.0, 0.0), Vec3::UnitZ(), 3.0 * scale, RotationSense::clockwise},
          {"rotor_2", Vec3(0.45, 0.0, 0.1), Vec3::UnitY(), 2.5 * scale, RotationSense::counter_clockwise}};
}

SolverConfig fixed_inner_iterations(int iterations) {
  SolverConfig config;
  config.min_inner_iterations = iterations;
  config.max_inner_iterations = iterations;
  return config;
}

using test::max_deviation;

std::array<double, variable_count> totals(const Solver& solver, const Mesh& mesh) {
  std::array<double, variable_count> sum{};
  for (Index c = 0; c < mesh.cell_count(); ++c)
    for (int k = 0; k < variable_count; ++k) sum[k] += mesh.cell_volume[c] * solver.conserved()[c][k];
  return sum;
}

TEST(SlidingMesh, FluidAtRestStaysAtRestWithZonesSpinningAtDifferentSpeedsAndSenses) {
  SlidingMesh sliding(rotor_box(BoundaryKind::far_field), spinning_zones());
  Solver solver(sliding, fixed_inner_iterations(6));
  for (int step = 0; step < 25; ++step) solver.step(0.05);
  EXPECT_GT(std::abs(sliding.angle(1)), 1.0);  // the zones really turned, by a non-conforming angle
  const InterfaceDiagnostics& d = sliding.diagnostics();
  std::cout << "cells " << sliding.mesh().cell_count() << ", pieces " << d.pieces << ", rim links " << d.rim_links
            << ", components " << d.components << ", consistency defect "
            << d.consistency_defect << ", closure defect " << d.closure_defect << ", largest correction "
            << d.largest_correction << ", max deviation " << max_deviation(solver, sliding.mesh(), fluid_at_rest()) << "\n";
  EXPECT_LT(max_deviation(solver, sliding.mesh(), fluid_at_rest()), 1e-12);
  EXPECT_LT(sliding.diagnostics().closure_defect, 1e-12);
}

TEST(SlidingMesh, FluidAtRestStaysAtRestWhenTheWholeDomainAlsoMovesAndTurns) {
  SlidingMesh sliding(rotor_box(BoundaryKind::far_field), spinning_zones());
  Solver solver(sliding, fixed_inner_iterations(6));
  for (int step = 0; step < 20; ++step) {
    const double t = 0.05 * step;
    solver.set_rigid_motion(Vec3(0.1 + 0.1 * t, -0.05, 0.03 * std::sin(5 * t)), Vec3(0.3 * std::cos(3 * t), -0.4, 0.2 + t));
    solver.step(0.05);
  }
  EXPECT_LT(max_deviation(solver, sliding.mesh(), fluid_at_rest()), 1e-12);
}

TEST(SlidingMesh, UniformFreeStreamStaysUniformThroughSpinningZonesAndATranslatingDomain) {
  SlidingMesh sliding(rotor_box(BoundaryKind::far_field), spinning_zones());
  Solver solver(sliding, fixed_inner_iterations(6));
  const Primitive wind = free_stream(0.4, Vec3(1.0, 0.3, -0.2).normalized());
  solver.set_free_stream(wind);
  solver.set_state([&](const Vec3&) { return wind; });
  solver.set_rigid_motion(Vec3(-0.2, 0.1, 0.05), Vec3::Zero());
  for (int step = 0; step < 25; ++step) solver.step(0.05);
  EXPECT_LT(max_deviation(solver, sliding.mesh(), wind), 1e-12);
}

TEST(SlidingMesh, ClosedBoxWithSpinningZonesConservesMassAndEnergyToRoundOff) {
  SlidingMesh sliding(rotor_box(BoundaryKind::slip_wall), spinning_zones());
  SolverConfig config = fixed_inner_iterations(4);
  // One global pseudo time step: every stage conserves exactly (dual_time.hpp), so what is
  // measured is the flux balance of the faces and pieces.
  config.pseudo_time_step = PseudoTimeStep::global;
  Solver solver(sliding, config);
  solver.set_state([](const Vec3& x) {
    const double bump = std::exp(-4.0 * (x - Vec3(-0.3, 0.1, 0.0)).squaredNorm());
    return Primitive{1.0 + 0.3 * bump, 0.2 * x.y(), -0.2 * x.x(), 0.1 * bump, (1.0 + 0.4 * bump) / heat_capacity_ratio};
  });
  const auto before = totals(solver, sliding.mesh());
  for (int step = 0; step < 20; ++step) solver.step(0.05);
  const auto after = totals(solver, sliding.mesh());
  EXPECT_NEAR(after[0], before[0], 1e-13 * before[0]) << "mass";
  EXPECT_NEAR(after[4], before[4], 1e-13 * before[4]) << "energy";
  // The fluid did move (the test would pass trivially on a frozen state).
  double change = 0.0;
  SlidingMesh reference(rotor_box(BoundaryKind::slip_wall), spinning_zones());
  for (Index c = 0; c < sliding.mesh().cell_count(); ++c) change = std::max(change, std::abs(solver.primitive(c)[4] - 1.0 / heat_capacity_ratio));
  EXPECT_GT(change, 1e-3);
}

// One zone of a separated mesh as its own MeshElements, as read_gmsh_elements gives for each
// zone's MSH file: the zone's cells, all nodes (unused ones are harmless), the boundary faces of
// its cells.
MeshElements zone_part(const MeshElements& whole, Index zone) {
  MeshElements part;
  part.node_position = whole.node_position;
  part.zone_names = {whole.zone_names[static_cast<std::size_t>(zone)]};
  part.patches = whole.patches;
  std::vector<char> used(whole.node_position.size(), 0);
  for (Index c = 0; c < whole.cell_count(); ++c) {
    if (whole.cell_zone[c] != zone) continue;
    const std::span<const Index> nodes(whole.cell_node.data() + whole.cell_node_offset[c],
                                       static_cast<std::size_t>(whole.cell_node_offset[c + 1] - whole.cell_node_offset[c]));
    for (const Index n : nodes) used[static_cast<std::size_t>(n)] = 1;
    part.add_cell(whole.cell_type[c], nodes, 0);
  }
  for (Index b = 0; b < whole.boundary_face_count(); ++b) {
    const std::span<const Index> nodes(whole.boundary_face_node.data() + whole.boundary_face_node_offset[b],
                                       static_cast<std::size_t>(whole.boundary_face_node_offset[b + 1] -
                                                                whole.boundary_face_node_offset[b]));
    bool mine = true;
    for (const Index n : nodes) mine = mine && used[static_cast<std::size_t>(n)];
    if (mine) part.add_boundary_face(nodes, whole.boundary_face_patch[b]);
  }
  return part;
}

// Each zone on its own, as the mesh tool writes one file per zone.
std::vector<MeshElements> zone_parts(const MeshElements& whole) {
  std::vector<MeshElements> parts;
  for (Index zone = 0; zone < static_cast<Index>(whole.zone_names.size()); ++zone) parts.push_back(zone_part(whole, zone));
  return parts;
}

// The mesh tool's situation: each zone meshed on its own, so the two sides of every interface
// (rims included) are different meshes of the same surfaces from the start. Here the fuselage
// zone comes from a coarse meshing and the rotor zones from a finer one.
Mesh independently_meshed_zones(BoundaryKind outer) {
  PatchKinds kinds{{"outer", outer}};
  for (const std::string& name : interface_names) kinds[name] = BoundaryKind::interface;
  MeshElements coarse = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", 0.3}, {"hr", 0.17}}, kinds);
  MeshElements fine = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", 0.3}, {"hr", 0.12}}, kinds);
  separate_zones_at_interfaces(coarse);
  separate_zones_at_interfaces(fine);
  std::vector<MeshElements> parts;
  for (Index zone = 0; zone < static_cast<Index>(coarse.zone_names.size()); ++zone) {
    const bool fuselage = coarse.zone_names[static_cast<std::size_t>(zone)] == "fuselage_zone";
    parts.push_back(zone_part(fuselage ? coarse : fine, zone));
  }
  return build_mesh(join_zone_elements(parts));
}

TEST(SlidingMesh, UniformFlowStaysUniformOnIndependentlyMeshedZones) {
  SlidingMesh sliding(independently_meshed_zones(BoundaryKind::far_field), spinning_zones());
  Solver solver(sliding, fixed_inner_iterations(6));
  const Primitive wind = free_stream(0.3, Vec3(0.2, -1.0, 0.4).normalized());
  solver.set_free_stream(wind);
  solver.set_state([&](const Vec3&) { return wind; });
  for (int step = 0; step < 20; ++step) {
    solver.set_rigid_motion(Vec3(0.1, 0.0, -0.05), Vec3::Zero());
    solver.step(0.05);
  }
  const InterfaceDiagnostics& d = sliding.diagnostics();
  std::cout << "independently meshed: cells " << sliding.mesh().cell_count() << ", pieces " << d.pieces
            << ", rim links " << d.rim_links << ", consistency defect " << d.consistency_defect << ", closure defect "
            << d.closure_defect << ", max deviation " << max_deviation(solver, sliding.mesh(), wind) << "\n";
  EXPECT_LT(max_deviation(solver, sliding.mesh(), wind), 1e-12);
  EXPECT_LT(d.closure_defect, 1e-12);
}

TEST(SlidingMesh, ClosedBoxOfIndependentlyMeshedZonesConservesMassAndEnergy) {
  SlidingMesh sliding(independently_meshed_zones(BoundaryKind::slip_wall), spinning_zones());
  SolverConfig config = fixed_inner_iterations(4);
  config.pseudo_time_step = PseudoTimeStep::global;
  Solver solver(sliding, config);
  solver.set_state([](const Vec3& x) {
    const double bump = std::exp(-4.0 * (x - Vec3(0.3, 0.0, 0.1)).squaredNorm());
    return Primitive{1.0 + 0.3 * bump, -0.1 * x.z(), 0.0, 0.1 * x.x(), (1.0 + 0.4 * bump) / heat_capacity_ratio};
  });
  const auto before = totals(solver, sliding.mesh());
  for (int step = 0; step < 15; ++step) solver.step(0.05);
  const auto after = totals(solver, sliding.mesh());
  std::cout << "closed box, independently meshed: relative mass change " << (after[0] - before[0]) / before[0]
            << ", energy " << (after[4] - before[4]) / before[4] << "\n";
  EXPECT_NEAR(after[0], before[0], 1e-13 * before[0]) << "mass";
  EXPECT_NEAR(after[4], before[4], 1e-13 * before[4]) << "energy";
}

// An arm's end against a rotor zone (as on the coarse sd03 mesh): a patch of the fuselage side
// of rotor_2's cylinder is a wall, not an interface, so part of the rotor side has no fluid
// across. Its uncovered remainder becomes a slip wall that closes the cells, so a fluid at rest
// stays at rest with the zones turned to non-conforming angles, and the closed box conserves
// its mass with the zones spinning.
Mesh rotor_box_with_arm_end(BoundaryKind outer) {
  PatchKinds kinds{{"outer", outer}};
  for (const std::string& name : interface_names) kinds[name] = BoundaryKind::interface;
  MeshElements elements = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", 0.3}, {"hr", 0.15}}, kinds);
  separate_zones_at_interfaces(elements);
  std::vector<Index> node_zone(elements.node_position.size(), -1);
  for (Index c = 0; c < elements.cell_count(); ++c)
    for (Index k = elements.cell_node_offset[c]; k < elements.cell_node_offset[c + 1]; ++k)
      node_zone[static_cast<std::size_t>(elements.cell_node[k])] = elements.cell_zone[c];
  const Index fuselage = static_cast<Index>(std::find(elements.zone_names.begin(), elements.zone_names.end(), "fuselage_zone") -
                                            elements.zone_names.begin());
  const Index rotor_2_interface = static_cast<Index>(
      std::find_if(elements.patches.begin(), elements.patches.end(), [](const PatchSpec& p) { return p.name == "interface_rotor_2"; }) -
      elements.patches.begin());
  elements.patches.push_back({"arm_end", BoundaryKind::slip_wall});
  const Vec3 arm_axis_point(0.73, 0.0, 0.1);  // where an arm along x would meet rotor_2's cylinder
  for (Index b = 0; b < elements.boundary_face_count(); ++b) {
    if (elements.boundary_face_patch[b] != rotor_2_interface) continue;
    Vec3 centroid = Vec3::Zero();
    bool fuselage_side = true;
    const Index first = elements.boundary_face_node_offset[b], end = elements.boundary_face_node_offset[b + 1];
    for (Index k = first; k < end; ++k) {
      const Index n = elements.boundary_face_node[k];
      centroid += elements.node_position[static_cast<std::size_t>(n)] / static_cast<double>(end - first);
      fuselage_side = fuselage_side && node_zone[static_cast<std::size_t>(n)] == fuselage;
    }
    if (fuselage_side && (centroid - arm_axis_point).norm() < 0.15)
      elements.boundary_face_patch[b] = static_cast<Index>(elements.patches.size() - 1);
  }
  return build_mesh(elements);
}

TEST(SlidingMesh, UncoveredPartOfAnInterfaceIsAWallThatKeepsTheFluidAtRest) {
  SlidingMesh sliding(rotor_box_with_arm_end(BoundaryKind::far_field), spinning_zones());
  SolverConfig config = fixed_inner_iterations(6);
  Solver solver(sliding, config);
  const std::vector<double> turned{0.4, -0.9, 1.3};
  sliding.set_angles(turned);
  for (std::size_t i = 0; i < turned.size(); ++i) sliding.set_angular_speed(i, 0.0);
  solver.refresh_sliding_geometry();
  for (int step = 0; step < 15; ++step) solver.step(0.05);
  const InterfaceDiagnostics& d = sliding.diagnostics();
  std::cout << "arm end: wall remainders " << d.wall_remainders << ", closure defect " << d.closure_defect
            << ", max deviation " << max_deviation(solver, sliding.mesh(), fluid_at_rest()) << "\n";
  EXPECT_GT(d.wall_remainders, 3u);
  EXPECT_LT(d.closure_defect, 1e-12);
  EXPECT_LT(max_deviation(solver, sliding.mesh(), fluid_at_rest()), 1e-12);
}

TEST(SlidingMesh, ClosedBoxWithAnArmEndConservesMassWithZonesSpinning) {
  SlidingMesh sliding(rotor_box_with_arm_end(BoundaryKind::slip_wall), spinning_zones());
  SolverConfig config = fixed_inner_iterations(4);
  config.pseudo_time_step = PseudoTimeStep::global;
  Solver solver(sliding, config);
  solver.set_state([](const Vec3& x) {
    const double bump = std::exp(-4.0 * (x - Vec3(0.6, 0.0, 0.1)).squaredNorm());
    return Primitive{1.0 + 0.3 * bump, 0.1, 0.0, -0.05, (1.0 + 0.4 * bump) / heat_capacity_ratio};
  });
  const auto before = totals(solver, sliding.mesh());
  for (int step = 0; step < 15; ++step) solver.step(0.05);
  const auto after = totals(solver, sliding.mesh());
  EXPECT_GT(sliding.diagnostics().wall_remainders, 3u);
  EXPECT_NEAR(after[0], before[0], 1e-13 * before[0]) << "mass";
}

// The pieces' fluxes are computed in parallel and gathered per cell in piece order, so the
// result does not depend on the number of threads, bit for bit.
TEST(SlidingMesh, ResultsAreTheSameBitForBitForOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    SlidingMesh sliding(rotor_box(BoundaryKind::far_field), spinning_zones());
    Solver solver(sliding, fixed_inner_iterations(3));
    solver.set_free_stream(free_stream(0.3, Vec3::UnitX()));
    solver.set_state([](const Vec3& x) {
      return Primitive{1.0 + 0.2 * std::exp(-4.0 * x.squaredNorm()), 0.3, 0.0, 0.0, 1.0 / heat_capacity_ratio};
    });
    for (int step = 0; step < 4; ++step) solver.step(0.05);
    return solver.conserved();
  };
  const std::vector<Conserved> one = run(1);
  const std::vector<Conserved> two = run(2);
  ASSERT_EQ(one.size(), two.size());
  std::size_t different = 0;
  for (std::size_t c = 0; c < one.size(); ++c) different += one[c] == two[c] ? 0 : 1;
  EXPECT_EQ(different, 0u);
}

// A smooth density blob at constant pressure, advected by a uniform stream through rotor_2's
// interfaces (and past the coaxial pair): with the zones spinning it must come out as it does
// with them at rest (conforming interfaces, where the pieces are the faces), and its error
// against the exact advected blob must be of one size inside and outside the rotor zone.
struct BlobRun {
  double rms_error_rotor = 0.0, rms_error_outside = 0.0;  // against the exact solution, near the blob
  double max_error = 0.0;
};

// The same box as one conforming single-zone mesh for the plain solver: the interface faces are
// interior faces there (their patches stay, empty).
Mesh single_zone_box() {
  PatchKinds kinds{{"outer", BoundaryKind::far_field}};
  for (const std::string& name : interface_names) kinds[name] = BoundaryKind::interface;
  MeshElements elements = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", 0.3}, {"hr", 0.15}}, kinds);
  MeshElements single = elements;
  single.boundary_face_node_offset = {0};
  single.boundary_face_node.clear();
  single.boundary_face_patch.clear();
  for (Index b = 0; b < elements.boundary_face_count(); ++b) {
    if (elements.patches[static_cast<std::size_t>(elements.boundary_face_patch[b])].kind == BoundaryKind::interface) continue;
    single.add_boundary_face(std::span<const Index>(elements.boundary_face_node.data() + elements.boundary_face_node_offset[b],
                                                    static_cast<std::size_t>(elements.boundary_face_node_offset[b + 1] -
                                                                             elements.boundary_face_node_offset[b])),
                             elements.boundary_face_patch[b]);
  }
  for (PatchSpec& patch : single.patches) patch.kind = BoundaryKind::far_field;
  return build_mesh(single);
}

enum class BlobCase { single_zone, zones_at_rest, zones_spinning };

BlobRun advect_blob(BlobCase which) {
  std::unique_ptr<SlidingMesh> sliding;
  std::unique_ptr<Mesh> single;
  // Inner iterations enough to converge each step (with fewer, the rotor zones' larger wave
  // speeds relative to the moving faces leave their cells less converged than at rest).
  const SolverConfig config = fixed_inner_iterations(20);
  std::unique_ptr<Solver> solver_owner;
  if (which == BlobCase::single_zone) {
    single = std::make_unique<Mesh>(single_zone_box());
    solver_owner = std::make_unique<Solver>(*single, config);
  } else {
    sliding = std::make_unique<SlidingMesh>(rotor_box(BoundaryKind::far_field),
                                            spinning_zones(which == BlobCase::zones_spinning ? 1.0 : 0.0));
    solver_owner = std::make_unique<Solver>(*sliding, config);
  }
  Solver& solver = *solver_owner;
  const double mach = 0.5;
  const Primitive wind = free_stream(mach, Vec3::UnitX());
  const Vec3 start(0.0, 0.0, 0.1);
  auto exact = [&](const Vec3& x, double t) {
    const Vec3 centre = start + Vec3(mach * t, 0.0, 0.0);
    Primitive w = wind;
    w[0] = 1.0 + 0.2 * std::exp(-(x - centre).squaredNorm() / (0.35 * 0.35));
    return w;
  };
  solver.set_free_stream(wind);
  solver.set_state([&](const Vec3& x) { return exact(x, 0.0); });
  const double dt = 0.05;
  const int steps = 18;
  for (int step = 0; step < steps; ++step) solver.step(dt);
  const Mesh& mesh = sliding ? sliding->mesh() : *single;
  const double t = dt * steps;
  const Vec3 centre = start + Vec3(mach * t, 0.0, 0.0);
  BlobRun run;
  double sum_rotor = 0.0, sum_outside = 0.0;
  int count_rotor = 0, count_outside = 0;
  // The single-zone mesh has the same zones (physical volumes), just not separated.
  const Zone& rotor_2 = *std::find_if(mesh.zones.begin(), mesh.zones.end(), [](const Zone& z) { return z.name == "rotor_2"; });
  for (Index c = 0; c < mesh.cell_count(); ++c) {
    if ((mesh.cell_centroid[c] - centre).norm() > 0.45) continue;
    const double error = solver.primitive(c)[0] - exact(mesh.cell_centroid[c], t)[0];
    run.max_error = std::max(run.max_error, std::abs(error));
    const bool in_rotor = c >= rotor_2.first_cell && c < rotor_2.first_cell + rotor_2.cell_count;
    (in_rotor ? sum_rotor : sum_outside) += error * error;
    ++(in_rotor ? count_rotor : count_outside);
  }
  run.rms_error_rotor = std::sqrt(sum_rotor / count_rotor);
  run.rms_error_outside = std::sqrt(sum_outside / count_outside);
  return run;
}

TEST(SlidingMesh, SmoothBlobPassesSpinningInterfacesAsItPassesZonesAtRest) {
  const BlobRun single = advect_blob(BlobCase::single_zone);
  const BlobRun at_rest = advect_blob(BlobCase::zones_at_rest);
  const BlobRun spinning = advect_blob(BlobCase::zones_spinning);
  std::cout << "blob RMS error near the blob, single-zone mesh: rotor cells " << single.rms_error_rotor << ", outside "
            << single.rms_error_outside << ", largest " << single.max_error << "\n";
  std::cout << "blob RMS error near the blob, at rest: rotor " << at_rest.rms_error_rotor << ", outside "
            << at_rest.rms_error_outside << "; spinning: rotor " << spinning.rms_error_rotor << ", outside "
            << spinning.rms_error_outside << "; largest error at rest " << at_rest.max_error << ", spinning "
            << spinning.max_error << "\n";
  // Zones at rest (conforming interfaces, pieces = faces) are the single-zone mesh again, up to
  // the piece centroids lying on the true cylinder rather than on the facets.
  EXPECT_LT(at_rest.rms_error_rotor, 1.05 * single.rms_error_rotor);
  EXPECT_LT(at_rest.rms_error_outside, 1.05 * single.rms_error_outside);
  // Spinning adds little to the discretisation error of the zones at rest...
  EXPECT_LT(spinning.rms_error_rotor, 1.3 * at_rest.rms_error_rotor);
  EXPECT_LT(spinning.rms_error_outside, 1.3 * at_rest.rms_error_outside);
  // ... and the error is of one size on both sides of the interface (no jump there).
  EXPECT_LT(spinning.rms_error_rotor, 2.0 * spinning.rms_error_outside);
  EXPECT_LT(spinning.rms_error_outside, 2.0 * spinning.rms_error_rotor);
  // Nowhere a local jump: the largest error (cells move, so they are compared with the exact
  // blob where they are, not with each other) is not larger than at rest.
  EXPECT_LT(spinning.max_error, 1.3 * at_rest.max_error);
}

// The overlap pieces tile every interface face at several angles: the overlap areas of a
// face's pieces add up to its area (exactly for planar discs away from the rim; to the
// chord-versus-arc difference on the faceted cylinder), and the corrected area vectors add up
// to the face's area vector to round-off.
TEST(SlidingMesh, OverlapPiecesTileEveryInterfaceFaceAtSeveralAngles) {
  SlidingMesh sliding(rotor_box(BoundaryKind::far_field), spinning_zones());
  const Mesh& mesh = sliding.mesh();
  for (const double base : {0.0, 0.13, 0.77, 2.9}) {
    const std::vector<double> angles{base, -1.7 * base, 0.6 * base};
    sliding.set_angles(angles);
    std::vector<double> face_speed(static_cast<std::size_t>(mesh.face_count()));
    sliding.update_interfaces(Vec3::Zero(), Vec3::Zero(), face_speed);
    std::map<Index, double> covered;
    std::map<Index, Vec3> summed;
    for (const OverlapPiece& p : sliding.pieces()) {
      covered[p.face_a] += p.overlap_area;
      covered[p.face_b] += p.overlap_area;
      summed.try_emplace(p.face_a, Vec3::Zero()).first->second += p.area_vector;
      summed.try_emplace(p.face_b, Vec3::Zero()).first->second -= p.area_vector;
    }
    std::size_t interface_faces = 0;
    double worst_tiling = 0.0, worst_closure = 0.0;
    for (Index f = mesh.interior_face_count; f < mesh.face_count(); ++f) {
      if (!sliding.is_interface_face(f)) continue;
      ++interface_faces;
      const double area = mesh.face_area_vector[f].norm();
      // The curvature mismatch allowed for a face of longest edge L on a radius R: a rim
      // sliver between two chords, at most L times the sagitta L^2/(8R), and on the cylinder
      // the chord-versus-arc difference of the face, area (L/R)^2/8 at most.
      double longest = 0.0;
      for (Index i = mesh.face_node_offset[f]; i < mesh.face_node_offset[f + 1]; ++i) {
        const Index j = i + 1 < mesh.face_node_offset[f + 1] ? i + 1 : mesh.face_node_offset[f];
        longest = std::max(longest, (mesh.node_position[mesh.face_node[i]] - mesh.node_position[mesh.face_node[j]]).norm());
      }
      const double radius = 0.28;  // the smallest rotor zone radius
      const double allowed = longest * longest * longest / (8.0 * radius) + area * longest * longest / (8.0 * radius * radius);
      worst_tiling = std::max(worst_tiling, std::abs(covered[f] - area) / allowed);
      worst_closure = std::max(worst_closure, (summed[f] - mesh.face_area_vector[f]).norm() / area);
    }
    std::cout << "angle " << base << ": " << interface_faces << " interface faces, " << sliding.pieces().size()
              << " pieces, worst tiling error / curvature bound " << worst_tiling << ", worst closure " << worst_closure << "\n";
    EXPECT_EQ(covered.size(), interface_faces) << "every interface face has pieces";
    EXPECT_LT(worst_closure, 1e-12);
    EXPECT_LT(worst_tiling, 1.0);
    if (base == 0.0) {
      // Conforming: one piece per face pair (plus the rim links), each of the face's own area.
      EXPECT_EQ(sliding.pieces().size(), interface_faces / 2 + sliding.diagnostics().rim_links);
    }
  }
}

// The zone files of the mesh tool joined into one mesh: the same cells and interfaces as the
// mesh split in code.
TEST(SlidingMesh, ZoneFilesJoinIntoOneMultiZoneMesh) {
  const MeshElements whole = rotor_box_elements(BoundaryKind::far_field);
  const Mesh joined = build_mesh(join_zone_elements(zone_parts(whole)));
  const Mesh reference = build_mesh(whole);
  EXPECT_EQ(joined.cell_count(), reference.cell_count());
  EXPECT_EQ(joined.face_count(), reference.face_count());
  ASSERT_EQ(joined.zones.size(), 4u);
  for (std::size_t z = 0; z < 4; ++z) EXPECT_EQ(joined.zones[z].cell_count, reference.zones[z].cell_count);
  SlidingMesh sliding(joined, spinning_zones());
  EXPECT_EQ(sliding.diagnostics().pieces, 0u);  // nothing computed before the first update
  std::vector<double> speed(static_cast<std::size_t>(joined.face_count()));
  sliding.update_interfaces(Vec3::Zero(), Vec3::Zero(), speed);
  EXPECT_LT(sliding.diagnostics().closure_defect, 1e-12);
}

// A coaxial pair's common disc as flight_mesh writes it: one patch per zone file, each side
// under its own name. Without the pair the one-sided patches are refused; with the InterfacePair
// (what the zone manifest says) they are one interface and every face closes.
TEST(SlidingMesh, OneSidedInterfacePatchesAreOneInterfaceOnlyWhenAPairNamesThem) {
  std::vector<MeshElements> parts = zone_parts(rotor_box_elements(BoundaryKind::far_field));
  bool renamed = false;
  for (MeshElements& part : parts)
    if (part.zone_names.at(0) == "rotor_1")
      for (PatchSpec& patch : part.patches)
        if (patch.name == "interface_rotor_0_rotor_1") {
          patch.name = "interface_rotor_1_rotor_0";
          renamed = true;
        }
  ASSERT_TRUE(renamed);
  const Mesh joined = build_mesh(join_zone_elements(parts));
  EXPECT_THROW(SlidingMesh(joined, spinning_zones()), std::invalid_argument);
  SlidingMesh sliding(joined, spinning_zones(), {{"interface_rotor_0_rotor_1", "interface_rotor_1_rotor_0"}});
  std::vector<double> speed(static_cast<std::size_t>(joined.face_count()));
  sliding.update_interfaces(Vec3::Zero(), Vec3::Zero(), speed);
  EXPECT_GT(sliding.diagnostics().pieces, 0u);
  EXPECT_LT(sliding.diagnostics().closure_defect, 1e-12);
}

// The real thing on a small scale: flight_mesh's zone files of the isolated rotor (coarse
// preset: the rotor zone with its blades and hub column, and the zone around it up to the far
// field, each meshed on its own, so nothing conforms), read with read_zone_files. With the
// zone turned to a non-conforming angle the fluid at rest stays at rest (the blades at rest
// too, so only an interface that did not close could move it), and with the rotor spinning
// the interfaces still close to round-off.
TEST(SlidingMesh, FlightMeshZoneFilesOfTheIsolatedRotorCloseAtAnyAngle) {
  const flight::Vehicle vehicle =
      flight::load_vehicle(FLIGHT_VEHICLES_DIR "/isolated_rotor.json", flight::RotorCountRule::one_to_eight);
  const MeshPreset preset = mesh_preset("coarse");
  const std::string dir = CFD_SLIDING_WORK_DIR "/isolated_rotor_coarse";
  std::filesystem::create_directories(dir);
  std::vector<std::string> paths;
  for (const std::string& zone : zone_names(vehicle)) {
    paths.push_back(dir + "/" + zone + ".msh");
    mesh_zone(vehicle, preset, zone, paths.back());
  }
  const RotorZone rotor = rotor_zones(vehicle, preset.geometry).at(0);
  SlidingMesh sliding(read_zone_files(paths, vehicle_patch_kinds(vehicle)),
                      {{"rotor_0", rotor.hub_m, rotor.axis, 0.0, RotationSense::counter_clockwise}});
  Solver solver(sliding, fixed_inner_iterations(5));
  const std::vector<double> turned{0.37};
  sliding.set_angles(turned);
  solver.refresh_sliding_geometry();
  for (int step = 0; step < 5; ++step) solver.step(0.05);
  const InterfaceDiagnostics& d = sliding.diagnostics();
  std::cout << "isolated rotor: cells " << sliding.mesh().cell_count() << ", pieces " << d.pieces << ", closure defect "
            << d.closure_defect << ", max deviation " << max_deviation(solver, sliding.mesh(), fluid_at_rest()) << "\n";
  EXPECT_GT(d.pieces, 1000u);
  EXPECT_LT(d.closure_defect, 1e-12);
  EXPECT_LT(max_deviation(solver, sliding.mesh(), fluid_at_rest()), 1e-12);
  sliding.set_angular_speed(0, 3.0);
  for (int step = 0; step < 3; ++step) {
    solver.step(0.05);
    EXPECT_LT(sliding.diagnostics().closure_defect, 1e-12);
  }
}

}  // namespace

// The implicit inner iterations (LU-SGS) on the spinning zones: every dual-time step converges by
// three orders, and the flow is the explicit march's converged flow (both solve R* = 0).
TEST(SlidingMesh, ImplicitInnerIterationsConvergeToTheExplicitMarchsFlow) {
  auto run = [](PseudoTimeSolver pseudo) {
    auto sliding = std::make_unique<SlidingMesh>(rotor_box(BoundaryKind::far_field), spinning_zones());
    SolverConfig config;
    config.max_inner_iterations = 150;
    config.inner_residual_drop = 1e-4;
    config.pseudo_time_solver = pseudo;
    config.cfl = pseudo == PseudoTimeSolver::lusgs ? 100.0 : 1.0;
    Solver solver(*sliding, config);
    const Primitive stream = free_stream(0.1, Vec3(1.0, 0.0, 0.0));
    solver.set_free_stream(stream);
    solver.set_state([&](const Vec3& x) {  // a pressure pulse on the coaxial pair
      Primitive w = stream;
      w[4] *= 1.0 + 0.1 * std::exp(-(x - Vec3(-0.4, 0.0, 0.0)).squaredNorm() / 0.05);
      return w;
    });
    int most_iterations = 0;
    for (int step = 0; step < 6; ++step) {
      const IterationReport r = solver.step(0.05);
      EXPECT_TRUE(r.converged) << "step " << step << ": " << r.first_residual << " -> " << r.last_residual;
      most_iterations = std::max(most_iterations, r.iterations);
    }
    std::vector<Primitive> w;
    for (Index c = 0; c < sliding->mesh().cell_count(); ++c) w.push_back(solver.primitive(c));
    return std::make_pair(w, most_iterations);
  };
  const auto [implicit, implicit_iterations] = run(PseudoTimeSolver::lusgs);
  const auto [explicit_flow, explicit_iterations] = run(PseudoTimeSolver::runge_kutta);
  std::printf("most inner iterations per step: LU-SGS %d, two-stage RK %d\n", implicit_iterations, explicit_iterations);
  double deviation = 0.0;
  for (std::size_t c = 0; c < implicit.size(); ++c)
    deviation = std::max(deviation, std::abs(implicit[c][4] - explicit_flow[c][4]));
  // The pulse is 0.071 in pressure; both answers are converged to 1e-4 of the initial residual.
  std::printf("largest pressure difference %.2e\n", deviation);
  EXPECT_LT(deviation, 2e-4);
}
