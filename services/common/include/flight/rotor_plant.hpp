#pragma once
// A propeller's measured linearisation at hover, read from a rig result (fluid_rig --out):
// K_T = dT/dOmega and K_A = dQ/dOmega from two or more held-rotor runs, and the speed at which
// `rotor_count` such rotors carry the weight. With it the autopilot designs its gains on the
// loads the resolved CFD actually gives (paper ref. [27]) instead of the bemt model's.

#include <cstddef>
#include <string>

namespace flight {

struct RotorPlant {
  double thrust_per_speed_N_per_rad_s = 0.0;   // K_T [N/(rad/s)]
  double torque_per_speed_Nm_per_rad_s = 0.0;  // K_A [N m/(rad/s)]
  double hover_speed_rad_s = 0.0;              // [rad/s] speed at which the rotors carry weight_N
};

// Reads K_T_N_s_per_rad, K_A_N_m_s_per_rad and runs[].{speed_rad_s, rotors[].thrust_N}; the
// hover speed is the line of slope K_T through the runs' mean (speed, mean rotor thrust)
// evaluated at weight_N / rotor_count. Other keys of the rig's output are left alone. Throws
// ConfigError naming the file and key for a missing or out-of-range value, and when the hover
// speed falls outside the measured speeds by more than half their span (an extrapolation the
// linearisation does not cover).
RotorPlant load_rotor_plant(const std::string& path, double weight_N, std::size_t rotor_count);

}  // namespace flight
