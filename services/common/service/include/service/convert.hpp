#pragma once
// Between message arrays and Eigen types (messages carry plain arrays, numerics use Eigen).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace flight::service {

inline Eigen::Vector3d to_vector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
inline std::array<double, 3> to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
// Quaternions travel as (w, x, y, z).
inline Eigen::Quaterniond to_quaternion(const std::array<double, 4>& a) {
  return Eigen::Quaterniond(a[0], a[1], a[2], a[3]);
}
inline std::array<double, 4> to_array(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace flight::service
