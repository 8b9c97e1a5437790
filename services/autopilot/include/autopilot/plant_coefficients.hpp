#pragma once
// The rotor model linearised at hover, as the lead computes it from the fluid's rotor
// model: a rotor's thrust T and shaft torque Q near the hover speed Omega_h are
//   T = T_h + K_T (Omega - Omega_h),   Q = Q_h + K_A (Omega - Omega_h).
// The hover speed is the speed at which the eight rotors together carry the weight.

namespace autopilot {

struct PlantCoefficients {
  double thrust_per_speed_N_per_rad_s = 0.0;   // K_T = dT/dOmega at hover [N/(rad/s)]
  double torque_per_speed_Nm_per_rad_s = 0.0;  // K_A = dQ/dOmega at hover [N m/(rad/s)]
  double hover_speed_rad_s = 0.0;              // Omega_h [rad/s]
};

}  // namespace autopilot
