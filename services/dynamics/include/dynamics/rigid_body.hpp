#pragma once
// Six-degree-of-freedom rigid body (DESIGN.md section 6): Newton's and Euler's equations
//
//   m r'' = F + m g                      (world frame; g points along world -y)
//   I w' + w x (I w) = T                 (body frame, full inertia tensor about the CoM)
//   q' = 1/2 q (x) (0, w)                (q: unit quaternion, body to world)
//
// Position and velocity are of the centre of mass in the world frame; the angular
// velocity is in the body frame. Force is given in the world frame, torque about the
// centre of mass in the body frame, both held constant over one step (weak coupling,
// DESIGN.md section 3: the body moves with the loads of the step before).
//
// Integrator: classical fourth-order Runge-Kutta on (r, v, q, w), with the quaternion
// renormalised once at the end of each step. Why this one:
//  - the loads are constant over a step, so nothing is gained by going beyond fourth
//    order, and with them constant RK4 integrates the translation exactly (a polynomial
//    of degree 2 in t);
//  - its local error is O((|w| dt)^5): at the flight's dt = 1 ms and |w| ~ 1 rad/s the
//    energy and angular momentum drift is ~1e-14 per step, far inside the 1e-9 over 1e4
//    steps we require, without the implicit solve of a variational (Lie-group) scheme;
//  - it is explicit, branch-free and single-threaded, so a step is bit-for-bit
//    deterministic, which the lock-step replay needs.
// The renormalisation only removes the O(dt^5) drift of |q| from 1; it is a projection
// onto the unit sphere that changes the attitude by less than the truncation error.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dynamics {

struct RigidBodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();              // [m] CoM, world
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();            // [m/s] CoM, world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   // [-] body to world
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  // [rad/s] body
};

struct Accelerations {
  Eigen::Vector3d linear_m_s2 = Eigen::Vector3d::Zero();     // [m/s^2] CoM, world
  Eigen::Vector3d angular_rad_s2 = Eigen::Vector3d::Zero();  // [rad/s^2] body
};

class RigidBody {
 public:
  // The integrator, as data: its name and its order of accuracy (global error O(dt^4)).
  static constexpr const char* integrator_name =
      "classical Runge-Kutta, quaternion renormalised per step";
  static constexpr int integrator_order = 4;

  // Throws std::invalid_argument unless mass > 0 and the inertia is symmetric positive
  // definite (a body that cannot be inverted cannot be integrated).
  RigidBody(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2,
            const Eigen::Vector3d& gravity_world_m_s2);

  // The state after dt_s (> 0) with the loads held constant over the step.
  RigidBodyState step(const RigidBodyState& state, const Eigen::Vector3d& force_world_N,
                      const Eigen::Vector3d& torque_body_Nm, double dt_s) const;

  // The right-hand side of Newton's and Euler's equations at `state`.
  Accelerations accelerations(const RigidBodyState& state, const Eigen::Vector3d& force_world_N,
                              const Eigen::Vector3d& torque_body_Nm) const;

  // Invariants of torque-free motion, for checks and for the recorder's diagnostics.
  // Kinetic energy [J] of translation and rotation; angular momentum about the CoM [kg m^2/s]
  // in world axes (constant in torque-free motion).
  double kinetic_energy_J(const RigidBodyState& state) const;
  Eigen::Vector3d angular_momentum_world_kg_m2_s(const RigidBodyState& state) const;

  double mass_kg() const { return mass_kg_; }
  const Eigen::Matrix3d& inertia_kg_m2() const { return inertia_kg_m2_; }
  const Eigen::Vector3d& gravity_world_m_s2() const { return gravity_world_m_s2_; }

 private:
  double mass_kg_;
  Eigen::Matrix3d inertia_kg_m2_;
  Eigen::Matrix3d inverse_inertia_;  // [1/(kg m^2)]
  Eigen::Vector3d gravity_world_m_s2_;
};

}  // namespace dynamics
