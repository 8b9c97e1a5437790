#pragma once
// The rotor model linearised at hover, as the lead computes it from the fluid's rotor
// model: a rotor's thrust T and shaft torque Q near the hover speed Omega_h are
//   T = T_h + K_T (Omega - Omega_h),   Q = Q_h + K_A (Omega - Omega_h).
// The hover speed is the speed at which the eight rotors together carry the weight.

#include "flight/rotor_plant.hpp"

#include <cstddef>
#include <functional>

namespace autopilot {

// K_T = dT/dOmega [N/(rad/s)], K_A = dQ/dOmega [N m/(rad/s)] and Omega_h [rad/s]: the same
// three numbers a rig result gives, so one type for both.
using PlantCoefficients = flight::RotorPlant;

// What a rotor model gives with every rotor at the same speed, in still air.
struct UniformRotorLoads {
  double total_thrust_N = 0.0;   // [N] sum over the rotors, along their axes
  double mean_torque_Nm = 0.0;   // [N m] mean shaft-torque magnitude per rotor
};

// Optional helper: finds the hover speed in [min_speed, max_speed] where total thrust equals
// weight_N (bisection; total thrust must grow with speed), then K_T and K_A per rotor by
// central differences of +-relative_step * Omega_h. Throws std::invalid_argument when the
// weight cannot be carried within the range.
PlantCoefficients linearise_at_hover(const std::function<UniformRotorLoads(double speed_rad_s)>& loads,
                                     double weight_N, std::size_t rotor_count, double min_speed_rad_s,
                                     double max_speed_rad_s, double relative_step = 1e-4);

}  // namespace autopilot
