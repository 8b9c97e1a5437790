#pragma once
// Frames and attitude conventions shared by every service (DESIGN.md section 4).
// World: x forward (initial heading), y up, z = x cross y (to starboard).
// Body: origin at the centre of mass; roll about body x, yaw about body y, pitch about body z.
// Euler angles: R(body to world) = Ry(yaw) * Rz(pitch) * Rx(roll), so positive pitch is nose
// up, positive roll lowers the starboard (+z) side, positive yaw turns the nose to port (-z).

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace flight {

constexpr double standard_gravity = 9.80665;  // [m/s^2]
constexpr double pi = 3.14159265358979323846;

inline double deg_to_rad(double deg) { return deg * pi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / pi; }
inline double kmh_to_ms(double kmh) { return kmh / 3.6; }
inline double ms_to_kmh(double ms) { return ms * 3.6; }

struct EulerAngles {
  double roll = 0.0;   // [rad] about body x
  double pitch = 0.0;  // [rad] about body z, in [-pi/2, pi/2]
  double yaw = 0.0;    // [rad] about world y
};

inline Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(e.yaw, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(e.pitch, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(e.roll, Eigen::Vector3d::UnitX()));
}

// Inverse of quaternion_from_euler for |pitch| < pi/2.
inline EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  // R = Ry(psi) Rz(theta) Rx(phi):
  //   R(1,0) = sin(theta), R(1,1) = cos(theta) cos(phi), R(1,2) = -cos(theta) sin(phi),
  //   R(0,0) = cos(psi) cos(theta), R(2,0) = -sin(psi) cos(theta).
  EulerAngles e;
  e.pitch = std::asin(std::clamp(r(1, 0), -1.0, 1.0));
  e.roll = std::atan2(-r(1, 2), r(1, 1));
  e.yaw = std::atan2(-r(2, 0), r(0, 0));
  return e;
}

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + pi, 2.0 * pi);
  if (a <= 0.0) a += 2.0 * pi;
  return a - pi;
}

}  // namespace flight
