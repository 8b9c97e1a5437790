// bemt_plant: the bemt rotor model's plant (K_T, K_A, hover speed) of a vehicle in a scenario's
// air, written as a rotor-plant file (flight/rotor_plant.hpp) for the programs that take one.
//   in:  --vehicle FILE, --scenario FILE (air density, gravity)
//   out: --out FILE, a model plant file; the plant on stdout
//
// Why a file and not a library the autopilot links: the autopilot's gain design takes a rotor
// plant from one of two sources, the rig (resolved CFD, fluid_rig --out) and the bemt model.
// Written at set-up (deploy/flight.sh), both are files of one format that flight::rotor_plant
// reads, so the autopilot links no fidelity; moving the blade-element model into a neutral
// library instead would only have renamed the fidelity the autopilot links.
#include "bemt/bemt_model.hpp"
#include "flight/json_config.hpp"
#include "flight/rotor_plant.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"bemt_plant: the bemt rotor model's plant (K_T, K_A, hover speed) as a rotor-plant file"};
  std::string vehicle_path, scenario_path, out_path;
  app.add_option("--vehicle", vehicle_path, "vehicle JSON file")->required();
  app.add_option("--scenario", scenario_path, "scenario JSON file: air density and gravity")->required();
  app.add_option("--out", out_path, "write the rotor-plant file here")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const Vehicle vehicle = load_vehicle(vehicle_path);
    const Scenario scenario = load_scenario(scenario_path);
    const double weight_N = vehicle.mass_kg * scenario.gravity_m_s2;
    const RotorPlant plant = bemt::hover_plant(vehicle, scenario.air_density_kg_m3, weight_N);
    write_model_plant(out_path, plant, weight_N, scenario.air_density_kg_m3,
                      "made by bemt_plant from " + vehicle_path + " in the air of " + scenario_path);
    std::printf("bemt_plant: K_T %.6f N s/rad, K_A %.6f N m s/rad, hover %.4f rad/s for %.2f N -> %s\n",
                plant.thrust_per_speed_N_per_rad_s, plant.torque_per_speed_Nm_per_rad_s, plant.hover_speed_rad_s,
                weight_N, out_path.c_str());
    return 0;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "bemt_plant: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bemt_plant: %s\n", e.what());
    return 1;
  }
}
