#include "dynamics/rigid_body.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dynamics {
namespace {

// The time derivative of a RigidBodyState; the quaternion rate is stored as the four
// coefficients of q' (not a rotation, so not an Eigen::Quaterniond).
struct StateRate {
  Eigen::Vector3d velocity_m_s;
  Eigen::Vector3d acceleration_m_s2;
  Eigen::Vector4d orientation_rate;  // [1/s] d/dt of (x, y, z, w), Eigen's coeffs() order
  Eigen::Vector3d angular_acceleration_rad_s2;
};

// q' = 1/2 q (x) (0, w), with w in the body frame (q maps body to world).
Eigen::Vector4d quaternion_rate(const Eigen::Quaterniond& q, const Eigen::Vector3d& w_body) {
  const Eigen::Quaterniond pure(0.0, w_body.x(), w_body.y(), w_body.z());
  return 0.5 * (q * pure).coeffs();
}

// state + h * rate, the Runge-Kutta stage argument (the quaternion is not renormalised
// inside a step: the stages approximate the exact flow of q' = 1/2 q (x) (0, w), whose
// norm is constant, so the stages stay within O(h^5) of the unit sphere anyway).
RigidBodyState advanced(const RigidBodyState& state, const StateRate& rate, double h) {
  RigidBodyState result;
  result.position_m = state.position_m + h * rate.velocity_m_s;
  result.velocity_m_s = state.velocity_m_s + h * rate.acceleration_m_s2;
  result.orientation.coeffs() = state.orientation.coeffs() + h * rate.orientation_rate;
  result.angular_velocity_rad_s =
      state.angular_velocity_rad_s + h * rate.angular_acceleration_rad_s2;
  return result;
}

// (k1 + 2 k2 + 2 k3 + k4) / 6, member by member.
StateRate rk4_weighted_mean(const StateRate& k1, const StateRate& k2, const StateRate& k3,
                            const StateRate& k4) {
  const auto mean = [](const auto& a, const auto& b, const auto& c, const auto& d) {
    return ((a + 2.0 * b + 2.0 * c + d) / 6.0).eval();
  };
  return StateRate{
      mean(k1.velocity_m_s, k2.velocity_m_s, k3.velocity_m_s, k4.velocity_m_s),
      mean(k1.acceleration_m_s2, k2.acceleration_m_s2, k3.acceleration_m_s2, k4.acceleration_m_s2),
      mean(k1.orientation_rate, k2.orientation_rate, k3.orientation_rate, k4.orientation_rate),
      mean(k1.angular_acceleration_rad_s2, k2.angular_acceleration_rad_s2,
           k3.angular_acceleration_rad_s2, k4.angular_acceleration_rad_s2)};
}

void require_valid_body(double mass_kg, const Eigen::Matrix3d& inertia) {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg))
    throw std::invalid_argument("RigidBody: mass must be positive and finite, got " +
                                std::to_string(mass_kg) + " kg");
  const double scale = inertia.cwiseAbs().maxCoeff();
  if (!inertia.allFinite() || !(scale > 0.0) ||
      (inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw std::invalid_argument("RigidBody: inertia tensor must be finite and symmetric");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
  if (!(eigen.eigenvalues().minCoeff() > 0.0))
    throw std::invalid_argument("RigidBody: inertia tensor must be positive definite");
}

}  // namespace

RigidBody::RigidBody(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2,
                     const Eigen::Vector3d& gravity_world_m_s2)
    : mass_kg_(mass_kg),
      inertia_kg_m2_(inertia_kg_m2),
      inverse_inertia_(Eigen::Matrix3d::Zero()),
      gravity_world_m_s2_(gravity_world_m_s2) {
  require_valid_body(mass_kg, inertia_kg_m2);
  inverse_inertia_ = inertia_kg_m2_.inverse();
}

Accelerations RigidBody::accelerations(const RigidBodyState& state,
                                       const Eigen::Vector3d& force_world_N,
                                       const Eigen::Vector3d& torque_body_Nm) const {
  const Eigen::Vector3d& w = state.angular_velocity_rad_s;
  Accelerations result;
  result.linear_m_s2 = force_world_N / mass_kg_ + gravity_world_m_s2_;  // Newton
  result.angular_rad_s2 =
      inverse_inertia_ * (torque_body_Nm - w.cross(inertia_kg_m2_ * w));  // Euler
  return result;
}

RigidBodyState RigidBody::step(const RigidBodyState& state, const Eigen::Vector3d& force_world_N,
                               const Eigen::Vector3d& torque_body_Nm, double dt_s) const {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("RigidBody::step: dt must be positive and finite, got " +
                                std::to_string(dt_s) + " s");
  const auto rate_at = [&](const RigidBodyState& s) {
    const Accelerations a = accelerations(s, force_world_N, torque_body_Nm);
    return StateRate{s.velocity_m_s, a.linear_m_s2,
                     quaternion_rate(s.orientation, s.angular_velocity_rad_s), a.angular_rad_s2};
  };
  // Classical RK4: k1 = f(y), k2 = f(y + h/2 k1), k3 = f(y + h/2 k2), k4 = f(y + h k3),
  // y(t + h) = y + h/6 (k1 + 2 k2 + 2 k3 + k4).
  const StateRate k1 = rate_at(state);
  const StateRate k2 = rate_at(advanced(state, k1, 0.5 * dt_s));
  const StateRate k3 = rate_at(advanced(state, k2, 0.5 * dt_s));
  const StateRate k4 = rate_at(advanced(state, k3, dt_s));
  const StateRate mean = rk4_weighted_mean(k1, k2, k3, k4);
  RigidBodyState next = advanced(state, mean, dt_s);
  next.orientation.normalize();  // project the O(dt^5) norm drift back onto |q| = 1
  return next;
}

double RigidBody::kinetic_energy_J(const RigidBodyState& state) const {
  const Eigen::Vector3d& w = state.angular_velocity_rad_s;
  return 0.5 * mass_kg_ * state.velocity_m_s.squaredNorm() + 0.5 * w.dot(inertia_kg_m2_ * w);
}

Eigen::Vector3d RigidBody::angular_momentum_world_kg_m2_s(const RigidBodyState& state) const {
  return state.orientation * (inertia_kg_m2_ * state.angular_velocity_rad_s);
}

}  // namespace dynamics
