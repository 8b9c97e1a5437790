// The 6-DOF rigid body against exact solutions of Newton's and Euler's equations and the
// conservation laws of torque-free motion, at the flight's step (dt = 1 ms).

#include "dynamics/rigid_body.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>
#include <vector>

namespace {

using dynamics::RigidBody;
using dynamics::RigidBodyState;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double flight_step_s = 1e-3;  // [s] the lock-step's dt in our flights
const Vector3d no_force = Vector3d::Zero();
const Vector3d no_torque = Vector3d::Zero();
const Vector3d no_gravity = Vector3d::Zero();
const Vector3d earth_gravity(0.0, -9.80665, 0.0);  // [m/s^2] world -y

// A fixed right-handed orthonormal frame, far from the coordinate axes, used to turn
// principal inertias into a full tensor (every product of inertia non-zero).
Matrix3d tilted_axes() {
  Matrix3d axes;
  axes.col(0) = Vector3d(1.0, 1.0, 1.0).normalized();
  axes.col(1) = Vector3d(1.0, -1.0, 0.0).normalized();
  axes.col(2) = axes.col(0).cross(axes.col(1));
  return axes;
}

Matrix3d full_tensor(const Vector3d& principal_kg_m2, const Matrix3d& axes) {
  return axes * principal_kg_m2.asDiagonal() * axes.transpose();
}

// Angle [rad] of the rotation that takes attitude a to attitude b.
double angle_between(const Quaterniond& a, const Quaterniond& b) { return a.angularDistance(b); }

// Runs `steps` steps with constant loads; calls `observe(time, state)` after each step.
RigidBodyState simulate(const RigidBody& body, RigidBodyState state, const Vector3d& force_N,
                        const Vector3d& torque_Nm, int steps,
                        const std::function<void(double, const RigidBodyState&)>& observe = {}) {
  for (int k = 1; k <= steps; ++k) {
    state = body.step(state, force_N, torque_Nm, flight_step_s);
    if (observe) observe(k * flight_step_s, state);
  }
  return state;
}

TEST(RigidBody, FreeFallFollowsHalfGTSquaredToRoundOff) {
  const RigidBody body(400.0, Vector3d(300.0, 500.0, 350.0).asDiagonal(), earth_gravity);
  RigidBodyState start;
  start.position_m = Vector3d(1.0, 2000.0, -3.0);
  start.velocity_m_s = Vector3d(16.0, 2.0, -1.0);
  const int steps = 10000;
  const RigidBodyState end = simulate(body, start, no_force, no_torque, steps);
  const double t = steps * flight_step_s;
  const Vector3d exact = start.position_m + start.velocity_m_s * t + 0.5 * earth_gravity * t * t;
  const Vector3d displacement_exact = exact - start.position_m;
  EXPECT_LT((end.position_m - exact).norm() / displacement_exact.norm(), 1e-12);
  const Vector3d velocity_exact = start.velocity_m_s + earth_gravity * t;
  EXPECT_LT((end.velocity_m_s - velocity_exact).norm() / velocity_exact.norm(), 1e-12);
  EXPECT_LT(angle_between(end.orientation, Quaterniond::Identity()), 1e-15);
}

TEST(RigidBody, ConstantWorldForceAddsToGravityAsForceOverMass) {
  const double mass_kg = 400.0;
  const RigidBody body(mass_kg, Vector3d(300.0, 500.0, 350.0).asDiagonal(), earth_gravity);
  // A thrust that holds the weight and pushes forward: the body accelerates along +x only.
  const Vector3d force_N(800.0, mass_kg * 9.80665, 0.0);
  RigidBodyState start;
  const int steps = 5000;
  const RigidBodyState end = simulate(body, start, force_N, no_torque, steps);
  const double t = steps * flight_step_s;
  const Vector3d exact(0.5 * (800.0 / mass_kg) * t * t, 0.0, 0.0);
  EXPECT_LT((end.position_m - exact).norm() / exact.norm(), 1e-12);
  const auto a = body.accelerations(start, force_N, no_torque);
  EXPECT_NEAR(a.linear_m_s2.x(), 2.0, 1e-15);
  EXPECT_NEAR(a.linear_m_s2.y(), 0.0, 1e-12);
}

TEST(RigidBody, SpinUpUnderConstantTorqueAboutPrincipalAxisIsLinearInTime) {
  const Vector3d principal(2.0, 3.0, 4.0);  // [kg m^2]
  const RigidBody body(10.0, principal.asDiagonal(), no_gravity);
  const double torque_Nm = 0.6;
  const int steps = 10000;
  const RigidBodyState end =
      simulate(body, RigidBodyState{}, no_force, Vector3d(0.0, torque_Nm, 0.0), steps);
  const double t = steps * flight_step_s;
  const double rate_exact = torque_Nm * t / principal.y();               // w = T t / I
  const double angle_exact = torque_Nm * t * t / (2.0 * principal.y());  // theta = T t^2 / (2 I)
  EXPECT_NEAR(end.angular_velocity_rad_s.y(), rate_exact, 1e-12 * rate_exact);
  EXPECT_NEAR(end.angular_velocity_rad_s.x(), 0.0, 1e-15);
  EXPECT_NEAR(end.angular_velocity_rad_s.z(), 0.0, 1e-15);
  const Quaterniond exact(Eigen::AngleAxisd(angle_exact, Vector3d::UnitY()));
  EXPECT_LT(angle_between(end.orientation, exact), 1e-9);
}

TEST(RigidBody, TorqueAlongPrincipalAxisOfFullTensorSpinsUpAboutThatAxis) {
  const Matrix3d axes = tilted_axes();
  const Vector3d principal(1.0, 2.0, 3.0);
  const Matrix3d inertia = full_tensor(principal, axes);
  // The tensor really is full: every product of inertia is large.
  ASSERT_GT(std::min({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))}),
            0.1);
  const RigidBody body(5.0, inertia, no_gravity);
  const double torque_Nm = 0.4;
  const Vector3d axis = axes.col(1);  // the intermediate principal axis, in body coordinates
  const int steps = 10000;
  const RigidBodyState end = simulate(body, RigidBodyState{}, no_force, torque_Nm * axis, steps);
  const double t = steps * flight_step_s;
  const Vector3d rate_exact = torque_Nm * t / principal.y() * axis;  // I^-1 T t, parallel to T
  EXPECT_LT((end.angular_velocity_rad_s - rate_exact).norm(), 1e-12 * rate_exact.norm());
  const Quaterniond exact(Eigen::AngleAxisd(torque_Nm * t * t / (2.0 * principal.y()), axis));
  EXPECT_LT(angle_between(end.orientation, exact), 1e-9);
}

// Starting from rest under a constant body torque T, Euler's equation w' = I^-1 (T - w x I w)
// has an odd power series w = sum_k c_k t^(2k+1) with c_0 = I^-1 T and
// (2k+1) c_k = -I^-1 sum_{i+j=k-1} c_i x (I c_j). Only for T along a principal axis is the
// gyroscopic sum zero; otherwise w leaves the direction of I^-1 T at order t^3.
Vector3d series_rate_from_rest(const Matrix3d& inertia, const Vector3d& torque_Nm, double t) {
  const Matrix3d inverse = inertia.inverse();
  std::vector<Vector3d> c{inverse * torque_Nm};
  Vector3d rate = c[0] * t;
  double power = t;
  for (int k = 1; k < 30; ++k) {
    Vector3d gyroscopic = Vector3d::Zero();
    for (int i = 0; i <= k - 1; ++i) gyroscopic += c[i].cross(inertia * c[k - 1 - i]);
    c.push_back(-inverse * gyroscopic / (2.0 * k + 1.0));
    power *= t * t;
    rate += c[k] * power;
  }
  const double last_term = (c.back() * power).norm();
  if (last_term > 1e-16 * rate.norm()) throw std::runtime_error("series not converged");
  return rate;
}

TEST(RigidBody, ConstantOffPrincipalTorqueFromRestFollowsTheEulerPowerSeries) {
  const Matrix3d inertia = full_tensor(Vector3d(1.0, 2.0, 3.0), tilted_axes());
  const RigidBody body(5.0, inertia, no_gravity);
  const Vector3d torque_Nm(0.5, -0.3, 0.8);
  const int steps = 1500;  // 1.5 s, inside the series' radius of convergence
  const double t = steps * flight_step_s;
  const RigidBodyState end = simulate(body, RigidBodyState{}, no_force, torque_Nm, steps);
  const Vector3d exact = series_rate_from_rest(inertia, torque_Nm, t);
  const Vector3d without_gyroscopic = inertia.inverse() * torque_Nm * t;
  EXPECT_LT((end.angular_velocity_rad_s - exact).norm(), 1e-11 * exact.norm());
  // The gyroscopic term matters here: w is not I^-1 T t, it has turned away from it.
  EXPECT_GT((exact - without_gyroscopic).norm(), 1e-3 * exact.norm());
  EXPECT_GT((end.angular_velocity_rad_s - without_gyroscopic).norm(), 1e-3 * exact.norm());
}

TEST(RigidBody, TorqueFreeAsymmetricBodyConservesEnergyAndWorldAngularMomentum) {
  const RigidBody body(400.0, full_tensor(Vector3d(250.0, 420.0, 330.0), tilted_axes()),
                       no_gravity);
  RigidBodyState state;
  state.orientation = Quaterniond(Eigen::AngleAxisd(0.3, Vector3d(1, 1, 0).normalized()));
  state.angular_velocity_rad_s = Vector3d(0.6, -0.5, 0.7);  // ~1 rad/s, off every principal axis
  const double energy_start = body.kinetic_energy_J(state);
  const Vector3d momentum_start = body.angular_momentum_world_kg_m2_s(state);
  double worst_energy = 0.0, worst_momentum = 0.0;
  const RigidBodyState end =
      simulate(body, state, no_force, no_torque, 10000, [&](double, const RigidBodyState& s) {
        worst_energy =
            std::max(worst_energy, std::abs(body.kinetic_energy_J(s) / energy_start - 1.0));
        worst_momentum = std::max(worst_momentum,
                                  (body.angular_momentum_world_kg_m2_s(s) - momentum_start).norm() /
                                      momentum_start.norm());
      });
  EXPECT_LT(worst_energy, 1e-9);
  EXPECT_LT(worst_momentum, 1e-9);
  // The motion is not trivial: the body rates have changed a lot.
  EXPECT_GT((end.angular_velocity_rad_s - state.angular_velocity_rad_s).norm(), 0.1);
}

// Torque-free spin about principal axis `spin_axis` of I = diag(1, 2, 3) at 1 rad/s, with a
// perturbation of `perturbation_rad_s` on the other two rates.
struct SpinRun {
  std::vector<double> time_s;
  std::vector<Vector3d> rate_rad_s;
};

SpinRun spin_about(int spin_axis, const Vector3d& perturbation_rad_s, double duration_s) {
  const RigidBody body(1.0, Vector3d(1.0, 2.0, 3.0).asDiagonal(), no_gravity);
  RigidBodyState state;
  state.angular_velocity_rad_s = perturbation_rad_s;
  state.angular_velocity_rad_s[spin_axis] = 1.0;
  SpinRun run;
  simulate(body, state, no_force, no_torque,
           static_cast<int>(std::lround(duration_s / flight_step_s)),
           [&](double t, const RigidBodyState& s) {
             run.time_s.push_back(t);
             run.rate_rad_s.push_back(s.angular_velocity_rad_s);
           });
  return run;
}

double largest_cone_angle(const SpinRun& run, int spin_axis) {
  double worst = 0.0;
  for (const Vector3d& w : run.rate_rad_s)
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(w[spin_axis]) / w.norm())));
  return worst;
}

TEST(RigidBody, IntermediateAxisSpinFlipsAtTheLinearisedGrowthTime) {
  const double i1 = 1.0, i2 = 2.0, i3 = 3.0, spin = 1.0, epsilon = 1e-6;      // [kg m^2], [rad/s]
  const double growth = spin * std::sqrt((i2 - i1) * (i3 - i2) / (i1 * i3));  // [1/s]
  // Perturb along the unstable eigenvector of the linearisation, (1, 0, -k) epsilon.
  const double k = std::sqrt(i1 * (i2 - i1) / (i3 * (i3 - i2)));
  // On the separatrix, w1 = A sech(growth (t0 - t)): the flip (w2 = 0) comes at
  // t0 = acosh(A / epsilon) / growth, about ln(2 A / epsilon) / growth.
  const double amplitude = spin * std::sqrt(i2 * (i3 - i2) / (i1 * (i3 - i1)));
  const double predicted_flip_s = std::acosh(amplitude / epsilon) / growth;
  const SpinRun run = spin_about(1, Vector3d(epsilon, 0.0, -k * epsilon), 1.4 * predicted_flip_s);
  double flip_s = -1.0, lowest_rate = spin;
  for (std::size_t n = 0; n < run.time_s.size(); ++n) {
    if (flip_s < 0.0 && run.rate_rad_s[n].y() < 0.0) flip_s = run.time_s[n];
    lowest_rate = std::min(lowest_rate, run.rate_rad_s[n].y());
  }
  ASSERT_GT(flip_s, 0.0) << "the intermediate-axis rate never changed sign";
  // The separatrix time is exact up to O(epsilon) and the 1 ms sampling; 0.1 % is 25 steps.
  EXPECT_NEAR(flip_s, predicted_flip_s, 1e-3 * predicted_flip_s);
  EXPECT_LT(lowest_rate, -0.99 * spin);  // a full flip, to the opposite spin
}

TEST(RigidBody, SpinsAboutLargestAndSmallestAxesStayInsideASmallCone) {
  const double epsilon = 1e-6;     // [rad/s] the same size of perturbation as the flip test
  const double duration_s = 40.0;  // longer than the intermediate axis needs to flip
  const SpinRun smallest = spin_about(0, Vector3d(0.0, epsilon, -epsilon), duration_s);
  const SpinRun largest = spin_about(2, Vector3d(epsilon, -epsilon, 0.0), duration_s);
  // Linearised, the perturbation oscillates with an amplitude of a few epsilon.
  EXPECT_LT(largest_cone_angle(smallest, 0), 10.0 * epsilon);
  EXPECT_LT(largest_cone_angle(largest, 2), 10.0 * epsilon);
  EXPECT_GT(smallest.rate_rad_s.back().x(), 0.999);
  EXPECT_GT(largest.rate_rad_s.back().z(), 0.999);
}

TEST(RigidBody, TorqueFreeSymmetricTopPrecessesAsTheExactSolution) {
  const double i1 = 2.0, i3 = 3.0;  // [kg m^2] I1 = I2 (symmetric about body z)
  const RigidBody body(1.0, Vector3d(i1, i1, i3).asDiagonal(), no_gravity);
  RigidBodyState start;
  start.orientation = Quaterniond(Eigen::AngleAxisd(0.9, Vector3d(0.2, 1.0, -0.4).normalized()));
  start.angular_velocity_rad_s = Vector3d(0.3, -0.2, 1.0);
  const double w3 = start.angular_velocity_rad_s.z();
  const double body_precession = (i3 - i1) / i1 * w3;  // [rad/s] Omega
  const std::complex<double> transverse_start(0.3, -0.2);
  // Exact attitude: R(t) = exp(t [L/I1]x) R0 exp(-Omega t [e3]x), L the world momentum.
  const Vector3d momentum_world = body.angular_momentum_world_kg_m2_s(start);
  double worst_rate = 0.0, worst_angle = 0.0;
  simulate(body, start, no_force, no_torque, 10000, [&](double t, const RigidBodyState& s) {
    const std::complex<double> transverse =
        transverse_start * std::exp(std::complex<double>(0.0, body_precession * t));
    const Vector3d rate_exact(transverse.real(), transverse.imag(), w3);
    worst_rate = std::max(worst_rate, (s.angular_velocity_rad_s - rate_exact).norm());
    const Quaterniond exact =
        Quaterniond(
            Eigen::AngleAxisd(t * momentum_world.norm() / i1, momentum_world.normalized())) *
        start.orientation * Quaterniond(Eigen::AngleAxisd(-body_precession * t, Vector3d::UnitZ()));
    worst_angle = std::max(worst_angle, angle_between(s.orientation, exact));
  });
  EXPECT_LT(worst_rate, 1e-9);
  EXPECT_LT(worst_angle, 1e-9);
}

// Attitude error [rad] of the symmetric top after `duration_s` in steps of dt_s.
double symmetric_top_attitude_error(double dt_s, double duration_s) {
  const double i1 = 2.0, i3 = 3.0;
  const RigidBody body(1.0, Vector3d(i1, i1, i3).asDiagonal(), no_gravity);
  RigidBodyState state;
  state.angular_velocity_rad_s = Vector3d(0.6, -0.4, 1.5);
  const Vector3d momentum_world = body.angular_momentum_world_kg_m2_s(state);
  const double body_precession = (i3 - i1) / i1 * state.angular_velocity_rad_s.z();
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int k = 0; k < steps; ++k) state = body.step(state, no_force, no_torque, dt_s);
  const Quaterniond exact =
      Quaterniond(
          Eigen::AngleAxisd(duration_s * momentum_world.norm() / i1, momentum_world.normalized())) *
      Quaterniond(Eigen::AngleAxisd(-body_precession * duration_s, Vector3d::UnitZ()));
  return angle_between(state.orientation, exact);
}

TEST(RigidBody, IntegratorErrorFallsAtItsDeclaredOrder) {
  // Large steps (|w| dt ~ 0.1 to 0.2) so that truncation, not round-off, is measured.
  const double coarse = symmetric_top_attitude_error(0.1, 4.0);
  const double fine = symmetric_top_attitude_error(0.05, 4.0);
  const double observed_order = std::log2(coarse / fine);
  EXPECT_NEAR(observed_order, RigidBody::integrator_order, 0.3);
  EXPECT_GT(coarse, 1e-9);  // truncation dominates round-off here
}

TEST(RigidBody, RefusesANonPositiveStep) {
  const RigidBody body(1.0, Vector3d(1.0, 2.0, 3.0).asDiagonal(), no_gravity);
  EXPECT_THROW(body.step(RigidBodyState{}, no_force, no_torque, 0.0), std::invalid_argument);
  EXPECT_THROW(body.step(RigidBodyState{}, no_force, no_torque, -1e-3), std::invalid_argument);
}

TEST(RigidBody, RefusesNonPhysicalMassOrInertia) {
  const Matrix3d good = Vector3d(1.0, 2.0, 3.0).asDiagonal();
  EXPECT_THROW(RigidBody(0.0, good, no_gravity), std::invalid_argument);
  EXPECT_THROW(RigidBody(-1.0, good, no_gravity), std::invalid_argument);
  Matrix3d not_definite = good;
  not_definite(0, 1) = not_definite(1, 0) = 5.0;
  EXPECT_THROW(RigidBody(1.0, not_definite, no_gravity), std::invalid_argument);
  Matrix3d not_symmetric = good;
  not_symmetric(0, 2) = 0.1;
  EXPECT_THROW(RigidBody(1.0, not_symmetric, no_gravity), std::invalid_argument);
  EXPECT_NO_THROW(RigidBody(1.0, good, no_gravity));
}

}  // namespace
