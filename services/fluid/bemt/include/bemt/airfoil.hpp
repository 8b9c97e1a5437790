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

struct SectionPolar {
  double zero_lift_angle_rad = 0.0;  // [rad] alpha_L0 from the camber line
  SectionConstants constants;

  // Coefficients at angle of attack alpha [rad] (any value; pi-periodic beyond attached flow).
  SectionCoefficients at(double angle_of_attack_rad) const;
  // The same in terms of the incidence from zero lift, alpha - alpha_L0, within [-pi/2, pi/2].
  SectionCoefficients at_incidence(double incidence_rad) const;
};

// Zero-lift angle of a NACA four-digit section (for example "4412") from thin-airfoil theory:
// alpha_L0 = -(1/pi) * integral_0^pi dz/dx (cos(theta) - 1) d theta over its camber line.
// Throws std::invalid_argument for anything that is not four digits.
double naca_four_digit_zero_lift_angle(const std::string& designation);

SectionPolar naca_four_digit_polar(const std::string& designation,
                                   const SectionConstants& constants);

}  // namespace bemt
