// The multi-axis sliding mesh (cfd/sliding_interface.hpp) on a box with three rotor zones: a
// coaxial pair (rotor_0 below rotor_1, touching on a common disc) spinning in opposite senses
// at different speeds, and rotor_2 on a perpendicular axis elsewhere.
#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/sliding_interface.hpp"
#include "cfd/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

namespace {

using namespace cfd;

const std::vector<std::string> interface_names{"interface_rotor_0", "interface_rotor_1", "interface_rotor_0_rotor_1",
                                               "interface_rotor_2"};

Mesh rotor_box(BoundaryKind outer, double h = 0.3, double hr = 0.15) {
  PatchKinds kinds{{"outer", outer}};
  for (const std::string& name : interface_names) kinds[name] = BoundaryKind::interface;
  MeshElements elements = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", h}, {"hr", hr}}, kinds);
  separate_zones_at_interfaces(elements);
  return build_mesh(elements);
}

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

double max_deviation(const Solver& solver, const Mesh& mesh, const Primitive& expected) {
  double deviation = 0.0;
  for (Index c = 0; c < mesh.cell_count(); ++c)
    for (int k = 0; k < variable_count; ++k)
      deviation = std::max(deviation, std::abs(solver.primitive(c)[k] - expected[k]));
  return deviation;
}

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
            << ", components " << d.components << ", CG iterations " << d.max_solver_iterations << ", consistency defect "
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

}  // namespace
