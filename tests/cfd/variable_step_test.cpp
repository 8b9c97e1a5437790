// Variable-step BDF2 (cfd/dual_time.hpp), which the resolved flow's fluid sub-steps rely on when
// the number of sub-steps per bus step changes (issue 10 item 4): the coefficients against the
// exact derivative of a quadratic, and the solver's time error on a smooth wave when every bus
// step is split into a changing number of sub-steps, which must still fall as dt^2.
#include "exact_solutions.hpp"

#include "test_support/box_mesh.hpp"
#include "cfd/dual_time.hpp"
#include "cfd/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cfd {
namespace {

// BDF2 with steps dt (the new one) and previous_dt differentiates any quadratic exactly at the
// new time: (a0 f(t) + a1 f(t - dt) + a2 f(t - dt - previous_dt)) / dt = f'(t).
TEST(VariableStepBdf2, DifferentiatesAQuadraticExactlyAtTheNewTimeForAnyStepRatio) {
  const auto f = [](double t) { return 1.0 + 2.0 * t - 3.0 * t * t; };
  const double t = 0.7, exact = 2.0 - 6.0 * t;
  for (const double ratio : {0.25, 0.5, 2.0 / 3.0, 1.0, 1.5, 2.0, 2.4}) {
    const double dt = 0.01, previous = dt / ratio;
    const BackwardDifference bdf = backward_difference(dt, previous, true);
    const double derivative = (bdf.a0 * f(t) + bdf.a1 * f(t - dt) + bdf.a2 * f(t - dt - previous)) * bdf.inverse_dt;
    EXPECT_NEAR(derivative, exact, 1e-10) << "dt / previous_dt = " << ratio;
    EXPECT_NEAR(bdf.a0 + bdf.a1 + bdf.a2, 0.0, 1e-14);  // constants have no derivative
  }
}

double simple_wave_velocity(double x) { return 0.1 * std::exp(-(x / 0.15) * (x / 0.15)); }

// The simple wave of the verification tests on a 50-cell tube to t = 0.4, bus step by bus
// step, bus step k split into sub_steps[k % size] equal solver steps; returns the density.
// First order in space: a semi-discrete system smooth in the state (Roe's flux with Harten's
// fix, no limiter), so that the time error alone is what changes with the steps. (With the
// limited MUSCL scheme uniform steps themselves converge at 1.39 then 1.89 here, and the
// changing sub-steps at 1.42 then 1.85: the limiter's, not the steps'.)
std::vector<double> simple_wave_density(int bus_steps, const std::vector<int>& sub_steps) {
  const double length = 2.5, h = length / 50;
  const Mesh mesh = build_mesh(box_tetrahedra(50, 1, 1, Vec3(-1.0, 0, 0), Vec3(-1.0 + length, h, h),
                                              box_sides(BoundaryKind::slip_wall)));
  SolverConfig config;  // inner iterations converged far below the time error
  config.pseudo_time_solver = PseudoTimeSolver::lusgs;
  config.cfl = 100.0;
  config.max_inner_iterations = 200;
  config.inner_residual_drop = 1e-10;
  config.second_order = false;
  Solver solver(mesh, config);
  const cfd_test::SimpleWave exact(simple_wave_velocity, heat_capacity_ratio);
  solver.set_state([&](const Vec3& x) {
    const cfd_test::State1D s = exact.at(x.x(), 0.0);
    return Primitive{s.rho, s.u, 0.0, 0.0, s.p};
  });
  const double bus_step = 0.4 / bus_steps;
  for (int k = 0; k < bus_steps; ++k) {
    const int n = sub_steps[static_cast<std::size_t>(k) % sub_steps.size()];
    for (int i = 0; i < n; ++i) solver.step(bus_step / n);
  }
  std::vector<double> rho;
  for (Index c = 0; c < mesh.cell_count(); ++c) rho.push_back(solver.primitive(c)[0]);
  return rho;
}

double mean_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) sum += std::abs(a[c] - b[c]);
  return sum / static_cast<double>(a.size());
}

// On one mesh the difference to a run of much smaller uniform steps is the time error. With
// the sub-step counts 2, 3, 4, 3 in turn (step ratios 2/3, 3/4, 4/3, 3/2: what a rotor speeding
// up and slowing down makes of the angle rule) it falls by about 4 per halving of the bus step,
// as with uniform steps (measured: orders 1.93 and 2.01; uniform steps 1.95 and 2.01).
// Constant-step coefficients on these steps would be first order.
TEST(VariableStepBdf2, TimeErrorOfChangingSubStepCountsFallsAtSecondOrder) {
  const std::vector<int> changing{2, 3, 4, 3};
  const std::vector<double> reference = simple_wave_density(640, {1});
  const double coarse = mean_abs_difference(simple_wave_density(8, changing), reference);
  const double medium = mean_abs_difference(simple_wave_density(16, changing), reference);
  const double fine = mean_abs_difference(simple_wave_density(32, changing), reference);
  const double uniform_coarse = mean_abs_difference(simple_wave_density(24, {1}), reference);
  std::printf("time error of rho: bus steps 0.05 %.3e, 0.025 %.3e, 0.0125 %.3e (orders %.2f %.2f); uniform steps of "
              "0.4/24 %.3e\n", coarse, medium, fine, std::log2(coarse / medium), std::log2(medium / fine), uniform_coarse);
  EXPECT_GT(std::log2(coarse / medium), 1.85);
  EXPECT_GT(std::log2(medium / fine), 1.85);
  // And of the size of uniform steps of the same mean length (8 bus steps of 3 sub-steps on
  // average): within a factor of 2.
  EXPECT_LT(coarse, 2.0 * uniform_coarse);
  EXPECT_GT(coarse, 0.5 * uniform_coarse);
}

}  // namespace
}  // namespace cfd
