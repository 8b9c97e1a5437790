// The low-Mach study of issue 10 item 1: steady inviscid flow past the sphere of
// tests/cfd/sphere_far_field.geo at several Mach numbers and body mesh sizes, with Rieper's
// low-Mach fix of the Roe dissipation (the default) and without it. Prints one Markdown table:
// front-half Cp against potential flow (rms), pressure drag and side-force coefficients (zero
// in exact inviscid flow), stagnation Cp, iterations and residual drop. Not a CI test: the
// default set (two meshes, M 0.05 and 0.3, 8 runs) takes tens of minutes on one core.
//
//   build/bench/cfd/sphere_low_mach_study [--h0 0.05 0.035] [--mach 0.05 0.3]
//       [--iterations 4000] [--drop 1e-6] [--cfl 2.5] [--pseudo-time rk|lusgs]
//       [--limiter ...] [--wall-ghost mirror|tangential]
#include "sphere_flow.hpp"

#include "cfd/scheme_options.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"Inviscid sphere at low Mach number, with and without the low-Mach fix"};
  std::vector<double> h0s{0.05, 0.035}, machs{0.05, 0.3};
  int iterations = 4000;
  double drop = 1e-6, cfl = 2.5;
  app.add_option("--h0", h0s, "body mesh sizes [L] (sphere radius 0.5)")->check(CLI::PositiveNumber);
  app.add_option("--mach", machs, "free-stream Mach numbers")->check(CLI::Range(1e-4, 0.9));
  app.add_option("--iterations", iterations, "pseudo-time iterations at most")->check(CLI::PositiveNumber);
  app.add_option("--drop", drop, "stop when the density residual fell by this factor")->check(CLI::Range(0.0, 1.0));
  app.add_option("--cfl", cfl, "pseudo-time CFL number")->check(CLI::PositiveNumber);
  std::string fixes = "both", pseudo_time = "rk";
  cfd::SolverConfig base;  // the limiter and the wall ghosts, as the options set them
  cfd::add_limiter_option(app, base.limiter);
  app.add_option("--pseudo-time", pseudo_time, "pseudo-time march: rk (two-stage) or lusgs (cfd/lusgs.hpp)")
      ->check(CLI::IsMember({"rk", "lusgs"}));
  cfd::add_wall_ghost_option(app, base.wall_gradient_ghost);
  app.add_option("--fix", fixes, "runs with the low-Mach fix on, off or both")->check(CLI::IsMember({"on", "off", "both"}));
  bool first_order = false;
  app.add_flag("--first-order", first_order, "first-order fluxes (cell values on the faces)");
  CLI11_PARSE(app, argc, argv);
  std::vector<bool> fix_settings;
  if (fixes != "off") fix_settings.push_back(true);
  if (fixes != "on") fix_settings.push_back(false);

  std::printf("| h0 | cells | Mach | low-Mach fix | front Cp rms error | C_D | side force | Cp max | iterations | residual drop | wall [s] |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const double h0 : h0s) {
    const cfd::Mesh mesh = cfd::test::sphere_mesh(h0);
    for (const double mach : machs)
      for (const bool fix : fix_settings) {
        cfd::SolverConfig config = base;
        config.cfl = cfl;
        if (pseudo_time == "lusgs") config.pseudo_time_solver = cfd::PseudoTimeSolver::lusgs;
        config.low_mach_fix = fix;
        config.second_order = !first_order;
        const auto start = std::chrono::steady_clock::now();
        cfd::test::SphereResult r;
        try {
          r = cfd::test::run_sphere(mesh, mach, config, iterations, drop);
        } catch (const std::runtime_error& error) {
          std::printf("| %.3f | %lld | %.2f | %s | diverged: %s |\n", h0, static_cast<long long>(mesh.cell_count()), mach,
                      fix ? "on" : "off", error.what());
          std::fflush(stdout);
          continue;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("| %.3f | %lld | %.2f | %s | %.3f | %+.3f | %.3f | %.3f | %d | %.1e | %.0f |\n", h0,
                    static_cast<long long>(mesh.cell_count()), mach, fix ? "on" : "off", r.front_cp_rms_error,
                    r.drag_coefficient, r.side_force_coefficient, r.highest_cp, r.iterations, r.residual_drop, wall);
        std::fflush(stdout);
      }
  }
  return 0;
}
