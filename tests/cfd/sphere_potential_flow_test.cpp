// Subsonic steady flow past a sphere: the surface pressure coefficient on the front half
// against the analytic potential-flow value Cp = 1 - 9/4 sin^2(theta) (theta from the front
// stagnation point), and the stagnation pressure against the isentropic compressible value;
// at M 0.05, the low-Mach fix of the Roe dissipation (roe.hpp) against Roe's own.
#include "sphere_flow.hpp"

#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/physics.hpp"
#include "cfd/solver.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

namespace cfd {
namespace {

TEST(EulerSolver, SubsonicSphereFrontHalfPressureMatchesPotentialFlow) {
  // Sphere of radius 0.5 in a far field of radius 5, about 10k tetrahedra, 0.1 on the body.
  const PatchKinds kinds{{"body", BoundaryKind::slip_wall}, {"farfield", BoundaryKind::far_field}};
  const Mesh mesh = build_mesh(mesh_geo_file(CFD_TEST_DIR "/sphere_far_field.geo", {{"h0", 0.1}}, kinds));
  std::size_t body = mesh.patches.size();
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    if (mesh.patches[p].name == "body") body = p;
  ASSERT_LT(body, mesh.patches.size());

  const double mach = 0.3;
  SolverConfig config;
  config.time_mode = TimeMode::steady;
  config.cfl = 2.5;
  // Roe's own dissipation, the scheme against potential flow; the low-Mach fix is tested below
  // (with it, this explicit march at CFL 2.5 reaches a residual drop of 3.2e-3 in these 1200
  // iterations, and diverges at M 0.05).
  config.low_mach_fix = false;
  Solver solver(mesh, config);
  const Primitive stream = free_stream(mach, Vec3(1.0, 0.0, 0.0));
  solver.set_free_stream(stream);
  solver.set_state([&](const Vec3&) { return stream; });
  const IterationReport report = solver.iterate_steady(1200, 1e-4);
  // The smooth limiter lets the residual fall by about 3.3 orders, then it stalls.
  EXPECT_LT(report.last_residual, 2e-3 * report.first_residual);

  // Area-weighted Cp in 18-degree bands of theta, computed and analytic.
  constexpr int bands = 5;  // the front half, theta < 90 degrees
  std::array<double, bands> computed{}, analytic{}, area{};
  double highest_cp = -10.0;
  const Patch& patch = mesh.patches[body];
  const double dynamic_pressure = 0.5 * mach * mach;  // rho = 1
  for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
    const Vec3 x = mesh.face_centroid[f];
    const double theta = std::acos(-x.x() / x.norm());
    const double cp = (solver.wall_pressure(f) - stream[4]) / dynamic_pressure;
    highest_cp = std::max(highest_cp, cp);
    const int band = static_cast<int>(theta / (std::numbers::pi / 10.0));
    if (band >= bands) continue;
    const double a = mesh.face_area_vector[f].norm();
    computed[band] += a * cp;
    analytic[band] += a * (1.0 - 2.25 * std::sin(theta) * std::sin(theta));
    area[band] += a;
  }
  // Tolerance: Roe's dissipation at low Mach number and this coarse body mesh (h/R = 0.2)
  // raise the front pressure (measured at most 0.15, at 45 degrees; 0.11 with h/R = 0.14, so
  // it falls with h; Mach 0.3 compressibility adds about 3%). 0.2 is 9% of the Cp range 2.25;
  // a wrong wall condition, free stream or flux misses by far more. Behind the equator the
  // coarse Euler solution separates numerically, so the back half is not compared.
  for (int band = 0; band < bands; ++band) {
    const double cp = computed[band] / area[band], potential = analytic[band] / area[band];
    std::printf("theta %4.0f-%3.0f deg: Cp %.3f, potential flow %.3f\n", band * 18.0, band * 18.0 + 18.0, cp, potential);
    EXPECT_NEAR(cp, potential, 0.2) << "band " << band;
  }
  // Stagnation: the isentropic compressible value ((1 + 0.2 M^2)^3.5 - 1) / (0.7 M^2) = 1.023.
  const double stagnation = (std::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0) / (0.7 * mach * mach);
  EXPECT_NEAR(highest_cp, stagnation, 0.1);
}

TEST(EulerSolver, LowMachSphereKeepsTheIncompressibleStagnationPressureOnlyWithTheLowMachFix) {
  // M 0.05, the airframe's Mach number at 60 km/h, on the small mesh (10,174 cells), the fix
  // on and off with the same pseudo-time march (CFL 1: at 2.5 it diverged with the fix) and
  // the same 3000 iterations (residual down by 3.5 orders). Roe's dissipation makes the
  // discrete pressure vary at O(M) instead of O(M^2) (roe.hpp): at the stagnation point it
  // shows as a Cp above the isentropic 1.0006, measured 1.111 without the fix and 0.996 with
  // it. Bounds: within 0.03 with the fix, above by more than 0.08 without. The front-half Cp
  // (rms against potential flow) improves less on this coarse mesh (measured 0.175 against
  // 0.196), and the pressure drag (0.20 with the fix, 0.19 without) is the numerical wake's
  // and the limiter's, not the low-Mach error's: bounded, not compared.
  const Mesh mesh = test::sphere_mesh(0.1);
  const double mach = 0.05;
  const double stagnation = (std::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0) / (0.7 * mach * mach);
  SolverConfig config;
  config.cfl = 1.0;
  const int iterations = 3000;
  config.low_mach_fix = true;
  const test::SphereResult fixed = test::run_sphere(mesh, mach, config, iterations, 1e-8);
  config.low_mach_fix = false;
  const test::SphereResult roe = test::run_sphere(mesh, mach, config, iterations, 1e-8);
  std::printf("M 0.05, %lld cells, %d iterations: with the fix Cp rms %.3f, C_D %+.3f, side %.3f, Cp max %.3f, "
              "residual %.1e; without: Cp rms %.3f, C_D %+.3f, side %.3f, Cp max %.3f, residual %.1e\n",
              static_cast<long long>(mesh.cell_count()), iterations, fixed.front_cp_rms_error, fixed.drag_coefficient,
              fixed.side_force_coefficient, fixed.highest_cp, fixed.residual_drop, roe.front_cp_rms_error,
              roe.drag_coefficient, roe.side_force_coefficient, roe.highest_cp, roe.residual_drop);
  EXPECT_NEAR(fixed.highest_cp, stagnation, 0.03);
  EXPECT_GT(roe.highest_cp - stagnation, 0.08);
  EXPECT_LT(fixed.front_cp_rms_error, 0.19);
  EXPECT_LT(fixed.front_cp_rms_error, roe.front_cp_rms_error);
  EXPECT_LT(std::abs(fixed.drag_coefficient), 0.3);
  EXPECT_LT(fixed.side_force_coefficient, 0.1);
}

TEST(EulerSolver, LowMachFixConvergesTheSteadySphereWithLuSgs) {
  // The fix with the implicit pseudo-time solver on the small sphere (10,174 cells), LU-SGS at
  // CFL 100, 1500 iterations, M 0.3 and 0.05. Before slip walls kept the free stream's Mach
  // number as their least z (roe.hpp) the M 0.3 run diverged and the M 0.05 one stalled at a
  // residual drop of 1.8e-2 with a side force of 0.37 (2026-12-22); measured since: drops
  // 1.4e-4 and 1.1e-4, Cp max 1.025 and 1.005, front-half Cp rms 0.163 and 0.177 (Roe's own:
  // 0.158 and 0.196, Cp max 1.091 and 1.101). Bounds: three orders of residual, the stagnation
  // Cp within 0.03 of the isentropic value, a side force under 0.05.
  const Mesh mesh = test::sphere_mesh(0.1);
  SolverConfig config;
  config.pseudo_time_solver = PseudoTimeSolver::lusgs;
  config.cfl = 100.0;
  config.low_mach_fix = true;
  for (const double mach : {0.3, 0.05}) {
    const double stagnation = (std::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0) / (0.7 * mach * mach);
    const test::SphereResult r = test::run_sphere(mesh, mach, config, 1500, 1e-8);
    std::printf("M %.2f, LU-SGS with the fix: Cp rms %.3f, C_D %+.3f, side %.3f, Cp max %.3f, residual drop %.1e\n", mach,
                r.front_cp_rms_error, r.drag_coefficient, r.side_force_coefficient, r.highest_cp, r.residual_drop);
    EXPECT_LT(r.residual_drop, 1e-3) << "M " << mach;
    EXPECT_NEAR(r.highest_cp, stagnation, 0.03) << "M " << mach;
    EXPECT_LT(r.side_force_coefficient, 0.05) << "M " << mach;
    EXPECT_LT(r.front_cp_rms_error, 0.19) << "M " << mach;
  }
}

}  // namespace
}  // namespace cfd
