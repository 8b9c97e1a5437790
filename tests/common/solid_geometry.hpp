#pragma once
// Geometry of the airframe solids written independently of services/common/src/vehicle.cpp,
// for the tests' own integration and extent checks.

#include <cmath>

#include "flight/vehicle.hpp"

namespace flight_test {

inline bool solid_contains(const flight::Solid& s, const Eigen::Vector3d& point) {
  const Eigen::Vector3d r = point - s.center_m;
  switch (s.kind) {
    case flight::Solid::Kind::ellipsoid:
      return r.cwiseQuotient(s.size_m).squaredNorm() <= 1.0;
    case flight::Solid::Kind::box:
      return (r.cwiseAbs() - 0.5 * s.size_m).maxCoeff() <= 0.0;
    case flight::Solid::Kind::cylinder: {
      const double along = r.dot(s.axis);
      return std::abs(along) <= 0.5 * s.size_m.y() &&
             (r - along * s.axis).squaredNorm() <= s.size_m.x() * s.size_m.x();
    }
  }
  return false;
}

// Half-widths [m] of the smallest axis-aligned box enclosing the solid (for a cylinder of
// radius R, length h and unit axis n: h/2 |n_i| + R sqrt(1 - n_i^2)).
inline Eigen::Vector3d enclosing_half_width(const flight::Solid& s) {
  switch (s.kind) {
    case flight::Solid::Kind::ellipsoid:
      return s.size_m;
    case flight::Solid::Kind::box:
      return 0.5 * s.size_m;
    case flight::Solid::Kind::cylinder: {
      const Eigen::Vector3d n = s.axis.cwiseAbs();
      const Eigen::Vector3d sine =
          (Eigen::Vector3d::Ones() - n.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      return 0.5 * s.size_m.y() * n + s.size_m.x() * sine;
    }
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace flight_test
