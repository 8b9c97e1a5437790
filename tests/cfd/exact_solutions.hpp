#pragma once
// Exact solutions for the Euler solver's verification, written independently of the solver
// (no solver header is used here).
//
// ExactRiemann: the exact solution of the 1D Riemann problem for an ideal gas (Toro, Riemann
// Solvers and Numerical Methods for Fluid Dynamics, 3rd ed., chapter 4): Newton iteration on
// the star pressure, then sampling of the self-similar solution at x/t.
//
// SimpleWave: a right-running isentropic simple wave (Courant and Friedrichs): the Riemann
// invariant u - 2c/(gamma-1) is uniform, so u + c = 1 + (gamma+1)/2 u is carried unchanged
// along straight characteristics x = xi + (1 + (gamma+1)/2 u0(xi)) t, exact until they cross.

#include <functional>

namespace cfd_test {

struct State1D {
  double rho, u, p;
};

class ExactRiemann {
 public:
  ExactRiemann(State1D left, State1D right, double gamma);
  // The solution at similarity coordinate s = (x - x0) / t.
  State1D sample(double s) const;
  double star_pressure() const { return p_star_; }
  double star_velocity() const { return u_star_; }

 private:
  double pressure_function(double p, const State1D& side, double c, double& derivative) const;
  State1D left_, right_;
  double gamma_, c_left_, c_right_;
  double p_star_ = 0.0, u_star_ = 0.0;
};

class SimpleWave {
 public:
  // Background at rest with rho = 1, c = 1 (p = 1/gamma); initial velocity u0(x).
  SimpleWave(std::function<double(double)> initial_velocity, double gamma);
  // (rho, u, p) at (x, t), before the characteristics cross.
  State1D at(double x, double t) const;

 private:
  std::function<double(double)> u0_;
  double gamma_;
};

}  // namespace cfd_test
