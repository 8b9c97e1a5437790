#include "bemt/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bemt {

namespace {

// Edgewise term of V'^2 including the vortex-ring floor (see inflow.hpp).
double edgewise_squared(double in_plane_m_s, double axial_m_s, double induced_m_s) {
  const bool opposing = axial_m_s * induced_m_s < 0.0;
  const double edgewise = in_plane_m_s * in_plane_m_s;
  return opposing ? std::max(edgewise, axial_m_s * axial_m_s / 6.0) : edgewise;
}

}  // namespace

double mass_flow_velocity(double in_plane_m_s, double axial_m_s, double induced_m_s) {
  const double through = axial_m_s + induced_m_s;
  return std::sqrt(edgewise_squared(in_plane_m_s, axial_m_s, induced_m_s) + through * through);
}

double mass_flow_velocity_per_induced(double in_plane_m_s, double axial_m_s, double induced_m_s) {
  const double speed = mass_flow_velocity(in_plane_m_s, axial_m_s, induced_m_s);
  return speed > 0.0 ? (axial_m_s + induced_m_s) / speed : 1.0;
}

double circle_overlap_area(double radius1_m, double radius2_m, double distance_m) {
  const double r1 = radius1_m;
  const double r2 = radius2_m;
  const double d = std::abs(distance_m);
  if (d >= r1 + r2) return 0.0;
  if (d <= std::abs(r1 - r2)) {
    const double r = std::min(r1, r2);
    return std::numbers::pi * r * r;
  }
  // Two circular segments (lens area).
  const double half_angle1 =
      std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double half_angle2 =
      std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  const double kite =
      0.5 *
      std::sqrt(std::max(0.0, (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2)));
  return r1 * r1 * half_angle1 + r2 * r2 * half_angle2 - kite;
}

double wake_displacement(double spacing_m, double in_plane_m_s, double axial_m_s,
                         double upper_induced_m_s) {
  const double through =
      axial_m_s + upper_induced_m_s;  // [m/s] wake transport towards the lower plane
  if (through <= 0.0) return std::numeric_limits<double>::infinity();
  return spacing_m * in_plane_m_s / through;
}

double upper_wake_reach(double axial_m_s, double upper_induced_m_s) {
  if (upper_induced_m_s == 0.0) return 0.0;
  return std::clamp((axial_m_s + upper_induced_m_s) / std::abs(upper_induced_m_s), 0.0, 1.0);
}

double coaxial_overlap_fraction(double upper_radius_m, double lower_radius_m,
                                double displacement_m) {
  if (!std::isfinite(displacement_m)) return 0.0;
  const double wake_radius = upper_radius_m / std::numbers::sqrt2;
  const double lower_area = std::numbers::pi * lower_radius_m * lower_radius_m;
  return circle_overlap_area(wake_radius, lower_radius_m, displacement_m) / lower_area;
}

}  // namespace bemt
