#pragma once
// The turn's force balance (issue 12, item 3): the centripetal force, the radius it predicts,
// and why it falls short of the coordinated turn's m g tan(bank). Pure numerics on plain
// samples, world frame of frames.hpp (x forward, y up, z to starboard); no messages.
//
// Equations of motion (services/dynamics: m a = F + m g, g = (0, -g, 0)). Horizontally gravity
// does nothing, so the aerodynamic force towards the centre of the path is m a_c: the
// centripetal force. With c the unit horizontal vector from the vehicle to the centre of the
// fitted circle,
//     F_c = F . c,             r_pred = m <v^2> / <F_c>     (v horizontal speed, <> the section mean)
// against the fitted radius; r = v^2 / (g tan(bank)) is the same with F_c = W tan(bank), W = m g.
//
// The total force splits as the bus gives it (BodyLoads): F = T b + H + A, where
//   T = sum of the rotors' thrusts along their axes, b = the body y axis in the world (every
//       rotor's axis on this vehicle), H = sum of the rotors' forces - T b (their in-plane,
//       H-force part), A = the airframe's (fuselage's) force.
// The turn's side s = sign(bank); phi_s = s roll (roll towards the turn), theta = pitch;
// n_h, n_v = the unit horizontal normals of the body heading (body x) and of the velocity on
// the turn's side. With the Euler angles of frames.hpp, b . n_h = sin(phi_s) and
// b . y = cos(theta) cos(phi_s), so rho = (b . n_h) / (b . y) = tan(phi_s) / cos(theta).
// The vertical balance T (b . y) = W + (F_y - W) - H_y - A_y then gives, exactly,
//   W tan(bank) - F_c =
//       W (tan(bank) - tan(phi_s))          roll:      the flown roll is not the plan's bank
//     + W (tan(phi_s) - rho)                pitch:     <= 0; at pitch the thrust that carries W
//                                                      is 1/cos(theta) larger, and its side part too
//     + T (b . n_h - b . n_v)               sideslip:  the heading is not the velocity's direction
//     + T (b . n_v - b . c)                 path:      the velocity is not normal to the radius to
//                                                      the fitted centre (the path is no circle)
//     + (H_y rho - H . c)                   rotor in-plane forces: their part towards the centre,
//                                                      and the weight they carry (thrust not needed)
//     + (A_y rho - A . c)                   airframe:  its side force and its lift
//     - (F_y - W) rho                       altitude change: the vertical force imbalance (= m a_y)
//     + residual                            what F - A - sum(rotor forces) leaves (the bus's split)
// Each term is a per-step value; the section's mean of each sums to the mean shortfall.

#include <array>
#include <cstddef>
#include <vector>

namespace analysis {

using Vec3 = std::array<double, 3>;

// One step's attitude, velocity and forces (world frame unless said).
struct ForceSample {
  double x_m = 0.0, z_m = 0.0;        // [m] horizontal position
  Vec3 velocity_m_s{};                // [m/s]
  Vec3 body_x{}, body_y{};            // [-] unit body axes (heading, rotor axis)
  double roll_rad = 0.0;              // [rad] Euler angles of frames.hpp
  double pitch_rad = 0.0;             // [rad]
  Vec3 force_n{};                     // [N] total aerodynamic force
  Vec3 airframe_force_n{};            // [N] the airframe's (fuselage's) share
  Vec3 rotor_force_n{};               // [N] the sum of the rotors' forces
  double thrust_n = 0.0;              // [N] the sum of the rotors' thrusts along their axes
};

// [N] the horizontal aerodynamic force towards (cx, cz), 0 at the centre itself.
double force_towards(const ForceSample& sample, double center_x_m, double center_z_m);

// The terms of W tan(bank) - F_c (the header's comment), [N].
struct ShortfallTerms {
  double roll = 0.0, pitch = 0.0, sideslip = 0.0, path = 0.0;
  double rotor_in_plane = 0.0, airframe = 0.0, altitude_change = 0.0, residual = 0.0;
  double sum() const;  // = the shortfall
};

struct BalanceInputs {
  double mass_kg = 0.0;
  double gravity_m_s2 = 9.80665;
  double bank_rad = 0.0;  // the plan's bank; its sign is the turn's side
};

// One step's shortfall and its terms, towards the centre (cx, cz).
ShortfallTerms shortfall_terms(const ForceSample& sample, double center_x_m, double center_z_m,
                               const BalanceInputs& inputs);

struct TurnForceBalance {
  std::size_t samples = 0;
  double centripetal_mean_n = 0.0;         // [N] <F_c>
  double centripetal_std_n = 0.0;          // [N] its standard deviation (the paper's fluctuation)
  double centripetal_min_n = 0.0, centripetal_max_n = 0.0;  // [N]
  double mv2_over_r_mean_n = 0.0;          // [N] m <v^2> / r_fit
  double coordinated_n = 0.0;              // [N] W tan(bank)
  double coordinated_flown_n = 0.0;        // [N] W <tan(phi_s)>
  double mean_square_speed_m2_s2 = 0.0;    // [m^2/s^2] <v^2>, horizontal
  double predicted_radius_m = 0.0;         // [m] m <v^2> / <F_c> (-1 if <F_c> <= 0)
  double shortfall_n = 0.0;                // [N] W tan(bank) - <F_c>
  ShortfallTerms terms;                    // [N] section means
};

// The balance over a section (the fitted one) about its fitted circle. Throws
// std::invalid_argument without samples or without a positive mass.
TurnForceBalance turn_force_balance(const std::vector<ForceSample>& section, double center_x_m,
                                    double center_z_m, double fitted_radius_m, const BalanceInputs& inputs);

}  // namespace analysis
