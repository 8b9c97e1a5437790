#pragma once
// Blade section aerodynamics for the blade-element model: thin-airfoil lift with a stall
// limit and a parabolic drag polar, defined for every angle of attack (the reversed-flow and
// deep-stall parts keep the loads finite and continuous, they are not meant to be accurate).

#include <string>

namespace bemt {

// Section constants that thin-airfoil theory does not give; defaults documented in README.md.
struct SectionConstants {
  double lift_slope_per_rad = 5.73;   // [1/rad] 0.1 per degree, measured NACA 4-digit value (2 pi
                                      // thin airfoil, ~0.91 for thickness and viscosity)
  double max_lift_coefficient = 1.4;  // [-] stall limit |cl| <= cl_max (NACA 4412 near Re 1e6)
  double drag_at_zero_lift = 0.010;   // [-] cd0 of cd = cd0 + k cl^2
  double drag_due_to_lift = 0.008;    // [-] k of cd = cd0 + k cl^2
  double normal_plate_drag = 2.0;     // [-] flat plate broadside drag, approached in deep stall
};

// Lift and drag coefficients and their derivatives with respect to the angle of attack.
struct SectionCoefficients {
  double lift = 0.0;            // [-] cl
  double drag = 0.0;            // [-] cd
  double lift_per_angle = 0.0;  // [1/rad] d cl / d alpha
  double drag_per_angle = 0.0;  // [1/rad] d cd / d alpha
};

class SectionPolar {
 public:
  SectionPolar() : SectionPolar(0.0, SectionConstants{}) {}
  // zero_lift_angle_rad: alpha_L0 [rad] from the camber line.
  SectionPolar(double zero_lift_angle_rad, const SectionConstants& constants);

  double zero_lift_angle_rad() const { return zero_lift_angle_rad_; }
  const SectionConstants& constants() const { return constants_; }

  // Coefficients at angle of attack alpha [rad] (any value; pi-periodic beyond attached flow).
  SectionCoefficients at(double angle_of_attack_rad) const;
  // The same in terms of the incidence from zero lift, alpha - alpha_L0, within [-pi/2, pi/2].
  SectionCoefficients at_incidence(double incidence_rad) const;

 private:
  double zero_lift_angle_rad_;
  SectionConstants constants_;
  double stall_incidence_rad_;    // [rad] cl_max / lift slope
  double stall_sin_squared_;      // [-] sin^2 of it
  double deep_stall_drag_scale_;  // [-] cd_normal / cos^2(stall incidence)
  double deep_stall_lift_slope_;  // [1/rad] d cl / d alpha from 45 to 90 deg incidence
};

// Zero-lift angle of a NACA four-digit section (for example "4412") from thin-airfoil theory:
// alpha_L0 = -(1/pi) * integral_0^pi dz/dx (cos(theta) - 1) d theta over its camber line.
// Throws std::invalid_argument for anything that is not four digits.
double naca_four_digit_zero_lift_angle(const std::string& designation);

SectionPolar naca_four_digit_polar(const std::string& designation,
                                   const SectionConstants& constants);

}  // namespace bemt
