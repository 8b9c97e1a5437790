#include "bemt/airfoil.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bemt {

namespace {

constexpr double pi = std::numbers::pi;

// Antiderivative over theta of (p - x(theta)) (cos(theta) - 1) with x = (1 - cos(theta)) / 2,
// the chordwise station of Glauert's substitution; it equals
// cos^2/2 + (p - 1) cos - (p - 1/2) integrated term by term.
double camber_integral_antiderivative(double theta, double max_camber_position) {
  const double p = max_camber_position;
  return 0.5 * (0.5 * theta + 0.25 * std::sin(2.0 * theta)) + (p - 1.0) * std::sin(theta) -
         (p - 0.5) * theta;
}

constexpr double deep_stall_start = 0.25 * pi;  // [rad] incidence where the cl_max plateau ends

// Wraps an angle into [-pi/2, pi/2): beyond attached flow a blade section behaves like a
// flat plate, whose coefficients repeat every pi (flow from the trailing edge).
double wrap_half_turn(double angle_rad) {
  if (std::abs(angle_rad) < 0.5 * pi) return angle_rad;  // attached flow: nothing to wrap
  return angle_rad - pi * std::round(angle_rad / pi);
}

}  // namespace

double naca_four_digit_zero_lift_angle(const std::string& designation) {
  const bool four_digits =
      designation.size() == 4 && std::all_of(designation.begin(), designation.end(),
                                             [](unsigned char c) { return std::isdigit(c) != 0; });
  if (!four_digits) {
    throw std::invalid_argument("NACA section '" + designation +
                                "': expected four digits, e.g. 4412");
  }
  const double max_camber = (designation[0] - '0') / 100.0;          // m [chord]
  const double max_camber_position = (designation[1] - '0') / 10.0;  // p [chord]
  if (max_camber == 0.0) return 0.0;                                 // symmetric section
  if (max_camber_position <= 0.0 || max_camber_position >= 1.0) {
    throw std::invalid_argument("NACA section '" + designation +
                                "': cambered section needs a camber position digit 1..9");
  }
  // Camber-line slope dz/dx = 2m/p^2 (p - x) ahead of p and 2m/(1-p)^2 (p - x) behind it.
  const double p = max_camber_position;
  const double theta_p = std::acos(1.0 - 2.0 * p);
  auto integral = [p](double from, double to) {
    return camber_integral_antiderivative(to, p) - camber_integral_antiderivative(from, p);
  };
  const double fore = 2.0 * max_camber / (p * p) * integral(0.0, theta_p);
  const double aft = 2.0 * max_camber / ((1.0 - p) * (1.0 - p)) * integral(theta_p, pi);
  return -(fore + aft) / pi;
}

SectionPolar naca_four_digit_polar(const std::string& designation,
                                   const SectionConstants& constants) {
  return SectionPolar(naca_four_digit_zero_lift_angle(designation), constants);
}

SectionPolar::SectionPolar(double zero_lift_angle_rad, const SectionConstants& constants)
    : zero_lift_angle_rad_(zero_lift_angle_rad),
      constants_(constants),
      stall_incidence_rad_(constants.max_lift_coefficient / constants.lift_slope_per_rad),
      stall_sin_squared_(std::sin(stall_incidence_rad_) * std::sin(stall_incidence_rad_)),
      deep_stall_drag_scale_(constants.normal_plate_drag / (1.0 - stall_sin_squared_)),
      deep_stall_lift_slope_(-constants.max_lift_coefficient / (0.5 * pi - deep_stall_start)) {}

SectionCoefficients SectionPolar::at(double angle_of_attack_rad) const {
  return at_incidence(wrap_half_turn(angle_of_attack_rad - zero_lift_angle_rad_));
}

SectionCoefficients SectionPolar::at_incidence(double incidence) const {
  const SectionConstants& k = constants_;
  const double magnitude = std::abs(incidence);
  const double sign = incidence < 0.0 ? -1.0 : 1.0;

  SectionCoefficients c;
  if (magnitude <= stall_incidence_rad_) {
    // Attached: thin-airfoil lift.
    c.lift = k.lift_slope_per_rad * incidence;
    c.lift_per_angle = k.lift_slope_per_rad;
  } else if (magnitude <= deep_stall_start) {
    // Stalled: lift held at cl_max.
    c.lift = sign * k.max_lift_coefficient;
  } else {
    // Deep stall: lift falls linearly to zero when the flow is normal to the chord.
    c.lift = sign * k.max_lift_coefficient +
             deep_stall_lift_slope_ * (incidence - sign * deep_stall_start);
    c.lift_per_angle = deep_stall_lift_slope_;
  }
  // Parabolic polar, plus beyond stall a rise like sin^2 from zero at stall to cd_normal
  // (plus cd0) broadside.
  c.drag = k.drag_at_zero_lift + k.drag_due_to_lift * c.lift * c.lift;
  c.drag_per_angle = 2.0 * k.drag_due_to_lift * c.lift * c.lift_per_angle;
  if (magnitude > stall_incidence_rad_) {
    const double sine = std::sin(incidence);
    c.drag += deep_stall_drag_scale_ * (sine * sine - stall_sin_squared_);
    c.drag_per_angle += deep_stall_drag_scale_ * 2.0 * sine * std::cos(incidence);
  }
  return c;
}

}  // namespace bemt
