// The implicit pseudo-time solver (LU-SGS, cfd/lusgs.hpp) inside the Euler solver: a steady
// subsonic sphere converges by the default two orders within a bounded number of iterations at
// CFL 100, which the explicit march cannot take, and to the explicit march's answer on the front half (the
// converged state is R = 0 whatever the pseudo-time scheme).
#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/solver.hpp"
#include "test_support/box_mesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cfd {
namespace {

constexpr double mach = 0.3;

// Area-weighted wall pressure in 18-degree bands of the angle from the front stagnation point.
std::array<double, 10> pressure_bands(const Solver& solver, const Mesh& mesh) {
  std::array<double, 10> sum{}, area{};
  for (const Patch& patch : mesh.patches) {
    if (patch.name != "body") continue;
    for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
      const Vec3& x = mesh.face_centroid[f];
      const int band = std::min(9, static_cast<int>(std::acos(-x.x() / x.norm()) / (std::numbers::pi / 10.0)));
      const double a = mesh.face_area_vector[f].norm();
      sum[band] += a * solver.wall_pressure(f);
      area[band] += a;
    }
  }
  for (int b = 0; b < 10; ++b) sum[b] /= area[b];
  return sum;
}

TEST(ImplicitSolver, SteadySphereConvergesTwoOrdersAtCfl100ToTheExplicitAnswer) {
  const PatchKinds kinds{{"body", BoundaryKind::slip_wall}, {"farfield", BoundaryKind::far_field}};
  const Mesh mesh = build_mesh(mesh_geo_file(CFD_TEST_DIR "/sphere_far_field.geo", {{"h0", 0.1}}, kinds));
  const Primitive stream = free_stream(mach, Vec3(1.0, 0.0, 0.0));
  auto converge = [&](PseudoTimeSolver pseudo, double cfl, int iterations, double drop) {
    SolverConfig config;
    config.time_mode = TimeMode::steady;
    config.pseudo_time_solver = pseudo;
    config.cfl = cfl;
    auto solver = std::make_unique<Solver>(mesh, config);
    solver->set_free_stream(stream);
    solver->set_state([&](const Vec3&) { return stream; });
    const IterationReport report = solver->iterate_steady(iterations, drop);
    return std::make_pair(std::move(solver), report);
  };
  // Measured: two orders after about 200 LU-SGS iterations (the explicit march at CFL 2.5
  // needs about 400, and diverges above 5).
  const auto [implicit, implicit_report] = converge(PseudoTimeSolver::lusgs, 100.0, 300, 1e-2);
  EXPECT_TRUE(implicit_report.converged) << implicit_report.first_residual << " -> " << implicit_report.last_residual;
  EXPECT_LT(implicit_report.iterations, 300);
  std::printf("LU-SGS: two orders in %d iterations\n", implicit_report.iterations);
  // Both converged further (the explicit answer to 3.3 orders, where it stalls) agree.
  const auto [deep, deep_report] = converge(PseudoTimeSolver::lusgs, 100.0, 800, 1e-3);
  const auto [reference, reference_report] = converge(PseudoTimeSolver::runge_kutta, 2.5, 1500, 1e-3);
  ASSERT_TRUE(deep_report.converged);
  ASSERT_TRUE(reference_report.converged);
  const auto a = pressure_bands(*deep, mesh), b = pressure_bands(*reference, mesh);
  const double dynamic_pressure = 0.5 * mach * mach;
  for (int band = 0; band < 10; ++band) {
    std::printf("band %d: Cp %.4f (LU-SGS) %.4f (RK)\n", band, (a[band] - stream[4]) / dynamic_pressure,
                (b[band] - stream[4]) / dynamic_pressure);
    // The front half only: behind the equator this coarse Euler solution separates numerically.
    // 0.02 in Cp is under 1 % of the front half's Cp range (2.25): the steady residual of the
    // smooth limiter stalls near 3.3 orders, so both states keep an unconverged part of about
    // that size (measured: at most 0.012 apart), while an operator that converged to another
    // state would miss by the tenths that separate Cp bands.
    if (band < 5) {
      EXPECT_NEAR(a[band], b[band], 0.02 * dynamic_pressure) << "band " << band;
    }
  }
}

// Where the residual lives (Solver::residual_shares, printed by fluid_rig --log-steps). Air at
// rest in a closed box is an exact steady solution (R = 0 in every cell); a pressure bump in one
// cell makes a residual only where the second-order stencil reaches it: the cell, its face
// neighbours and theirs, two layers. Bumped in the middle of an 8^3 box those cells are three
// layers from every wall, so the whole residual is interior; bumped in a cell on a wall, wall
// cells carry a share and the shares still add up to one.
TEST(ImplicitSolver, ResidualSharesSayWhichCellsHoldTheResidual) {
  const Mesh mesh = build_mesh(box_hexahedra(8, 8, 8, Vec3(0, 0, 0), Vec3(1, 1, 1)));
  const Primitive rest{1.0, 0.0, 0.0, 0.0, 1.0 / heat_capacity_ratio};
  auto shares_with_bump_at = [&](const Vec3& where, PseudoTimeSolver pseudo) {
    SolverConfig config;
    config.time_mode = TimeMode::steady;
    config.pseudo_time_solver = pseudo;
    Solver solver(mesh, config);
    solver.set_free_stream(rest);
    solver.set_state([&](const Vec3& x) {
      Primitive w = rest;
      if ((x - where).norm() < 0.01) w[4] *= 1.01;
      return w;
    });
    EXPECT_FALSE(solver.residual_shares()) << "no shares before any iteration";
    solver.iterate_steady(0, 1e-2);  // one residual evaluation, no update
    return solver.residual_shares();
  };
  const double centre = 4.5 / 8.0, wall_cell = 0.5 / 8.0;
  const auto inside = shares_with_bump_at(Vec3(centre, centre, centre), PseudoTimeSolver::lusgs);
  ASSERT_TRUE(inside);
  ASSERT_EQ(inside->zone.size(), 1u);
  EXPECT_DOUBLE_EQ(inside->zone[0], 1.0);
  EXPECT_DOUBLE_EQ(inside->interior, 1.0);
  EXPECT_EQ(inside->wall, 0.0);
  EXPECT_EQ(inside->far_field, 0.0);
  EXPECT_EQ(inside->interface, 0.0);
  const auto at_wall = shares_with_bump_at(Vec3(wall_cell, centre, centre), PseudoTimeSolver::lusgs);
  ASSERT_TRUE(at_wall);
  EXPECT_GT(at_wall->wall, 0.1);
  EXPECT_GT(at_wall->interior, 0.0);
  EXPECT_NEAR(at_wall->wall + at_wall->interior + at_wall->far_field + at_wall->interface, 1.0, 1e-12);
  // The two-stage march keeps no per-cell residual: no shares.
  EXPECT_FALSE(shares_with_bump_at(Vec3(centre, centre, centre), PseudoTimeSolver::runge_kutta));
}

}  // namespace
}  // namespace cfd
