#pragma once
// The rotor plant: a contract between roles. The autopilot's gain design (paper eqs. 9-12)
// and the resolved fluid's spin-up take a RotorPlant, each rotor linearised at hover,
//   T = T_h + K_T (Omega - Omega_h),   Q = Q_h + K_A (Omega - Omega_h),
// with the hover speed Omega_h at which the rotors together carry the weight. It has two
// sources, both files that load_rotor_plant reads:
//   - a rig file (fluid_rig --out): K_T and K_A measured on the resolved CFD's held rotor
//     (paper ref. [27]), with the runs the hover speed is found from;
//   - a model file (bemt_plant --out, services/fluid/bemt): the bemt rotor model's linearisation
//     at its hover trim, written at set-up (deploy/flight.sh), with the weight and air density
//     it was trimmed for.
// The autopilot takes only the file, so it links no fidelity. A program of a fidelity (the
// fluid's spin-up, vehicle_info) may instead pass its model to rotor_plant() when no file is
// given.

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

// Reads K_T_N_s_per_rad, K_A_N_m_s_per_rad and either
//   runs[].{speed_rad_s, rotors[].thrust_N} (a rig file): the rig's settled thrust, the limit
//     its revolution means approach (resolved/settling.hpp; K_T and K_A from those limits; files
//     written before issue 10 item 5: the last revolution's mean); the hover speed is the line
//     of slope K_T through the runs' mean (speed, mean rotor thrust) evaluated at
//     weight_N / rotor_count; other keys of the rig's output are left alone;
//   hover.{speed_rad_s, weight_N, air_density_kg_m3} (a model file): the model's hover speed,
//     refused unless it was trimmed for this weight and air density (to 1e-9 relative).
// Throws ConfigError naming the file and key for a missing or out-of-range value, and when a
// rig's hover speed falls outside the measured speeds by more than half their span (an
// extrapolation the linearisation does not cover).
RotorPlant load_rotor_plant(const std::string& path, double weight_N, std::size_t rotor_count,
                            double air_density_kg_m3);

// Writes a model file of `plant`, trimmed for weight_N in air of air_density_kg_m3 (the
// vehicle and scenario files named for the reader); written, fsynced and renamed into place
// (flight::write_file_atomically). Throws std::runtime_error naming the file and the reason.
void write_model_plant(const std::string& path, const RotorPlant& plant, double weight_N, double air_density_kg_m3,
                       const std::string& made_from);

// The plant a flight uses: the file's when plant_file names one, else the model's (none: a
// ConfigError that says how to make the file).
RotorPlant rotor_plant(const std::string& plant_file, const Vehicle& vehicle, double air_density_kg_m3,
                       double weight_N, const RotorPlantModel& model = {});

}  // namespace flight
