#pragma once
// The rotor plant: a contract between roles. The autopilot's gain design (paper eqs. 9-12)
// and the resolved fluid's spin-up take a RotorPlant, each rotor linearised at hover,
//   T = T_h + K_T (Omega - Omega_h),   Q = Q_h + K_A (Omega - Omega_h),
// with the hover speed Omega_h at which the rotors together carry the weight. It has two
// sources, chosen by rotor_plant() below:
//   - a rig file (fluid_rig --out): K_T and K_A measured on the resolved CFD's held rotor
//     (paper ref. [27]), read by load_rotor_plant;
//   - a rotor model: the bemt fidelity's (bemt::hover_plant in services/fluid/bemt), which the
//     program that needs the plant passes in, so that no library of another role links it.

#include "flight/vehicle.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace flight {

struct RotorPlant {
  double thrust_per_speed_N_per_rad_s = 0.0;   // K_T [N/(rad/s)]
  double torque_per_speed_Nm_per_rad_s = 0.0;  // K_A [N m/(rad/s)]
  double hover_speed_rad_s = 0.0;              // [rad/s] speed at which the rotors carry weight_N
};

// A rotor model's plant of a vehicle in air of a density, carrying a weight [N].
using RotorPlantModel = std::function<RotorPlant(const Vehicle& vehicle, double air_density_kg_m3, double weight_N)>;

// Reads K_T_N_s_per_rad, K_A_N_m_s_per_rad and runs[].{speed_rad_s, rotors[].thrust_N}: the
// rig's settled thrust, the limit its revolution means approach (resolved/settling.hpp; K_T and
// K_A from those limits; files written before issue 10 item 5: the last revolution's mean); the
// hover speed is the line of slope K_T through the runs' mean (speed, mean rotor thrust)
// evaluated at weight_N / rotor_count. Other keys of the rig's output are left alone. Throws
// ConfigError naming the file and key for a missing or out-of-range value, and when the hover
// speed falls outside the measured speeds by more than half their span (an extrapolation the
// linearisation does not cover).
RotorPlant load_rotor_plant(const std::string& path, double weight_N, std::size_t rotor_count);

// The plant a flight uses: the rig file's when rig_file names one, else the model's.
RotorPlant rotor_plant(const std::string& rig_file, const Vehicle& vehicle, double air_density_kg_m3,
                       double weight_N, const RotorPlantModel& model);

}  // namespace flight
