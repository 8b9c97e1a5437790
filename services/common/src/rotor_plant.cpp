#include "flight/rotor_plant.hpp"

#include "flight/file_sync.hpp"

#include "flight/json_config.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <limits>

namespace flight {

namespace {

// The hover speed of a rig file: the line of slope K_T through the runs' mean.
double rig_hover_speed(ConfigNode& root, double thrust_per_speed, double weight_N, std::size_t rotor_count) {
  double speed_sum = 0.0, thrust_sum = 0.0;
  double slowest = std::numeric_limits<double>::infinity(), fastest = 0.0;
  std::vector<ConfigNode> runs = root.objects("runs", 2, 1000);
  for (ConfigNode& run : runs) {
    const double speed = run.number("speed_rad_s", 1e-3, 1e5, "rad/s");
    double thrust = 0.0;
    std::vector<ConfigNode> rotors = run.objects("rotors", 1, 1000);
    for (ConfigNode& rotor : rotors) thrust += rotor.number("thrust_N", -1e7, 1e7, "N");
    speed_sum += speed;
    thrust_sum += thrust / static_cast<double>(rotors.size());
    slowest = std::min(slowest, speed);
    fastest = std::max(fastest, speed);
  }
  const double n = static_cast<double>(runs.size());
  const double per_rotor_N = weight_N / static_cast<double>(rotor_count);
  const double hover = speed_sum / n + (per_rotor_N - thrust_sum / n) / thrust_per_speed;
  const double margin = 0.5 * (fastest - slowest);
  if (!(hover >= slowest - margin && hover <= fastest + margin))
    root.fail("runs", "the hover speed for " + std::to_string(per_rotor_N) + " N per rotor, " + std::to_string(hover) +
                          " rad/s, lies too far outside the measured " + std::to_string(slowest) + " .. " +
                          std::to_string(fastest) + " rad/s");
  return hover;
}

// The hover speed of a model file, for the weight and air it was trimmed for only.
double model_hover_speed(ConfigNode& root, double weight_N, double air_density_kg_m3) {
  ConfigNode hover = root.object("hover");
  const double speed = hover.number("speed_rad_s", 1e-3, 1e5, "rad/s");
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  const double trimmed_N = hover.number("weight_N", 1e-6, 1e9, "N");
  if (!same(trimmed_N, weight_N))
    hover.fail("weight_N", "trimmed for " + std::to_string(trimmed_N) + " N, but this flight's vehicle weighs " +
                               std::to_string(weight_N) + " N (make the file again with bemt_plant)");
  const double density = hover.number("air_density_kg_m3", 1e-6, 1e3, "kg/m^3");
  if (!same(density, air_density_kg_m3))
    hover.fail("air_density_kg_m3", "trimmed in air of " + std::to_string(density) + " kg/m^3, but this flight's is " +
                                        std::to_string(air_density_kg_m3) + " kg/m^3 (make the file again with bemt_plant)");
  hover.finish();
  return speed;
}

}  // namespace

RotorPlant load_rotor_plant(const std::string& path, double weight_N, std::size_t rotor_count,
                            double air_density_kg_m3) {
  ConfigNode root = ConfigNode::load_file(path);
  RotorPlant plant;
  plant.thrust_per_speed_N_per_rad_s = root.number("K_T_N_s_per_rad", 1e-6, 1e6, "N s/rad");
  plant.torque_per_speed_Nm_per_rad_s = root.number("K_A_N_m_s_per_rad", 1e-6, 1e6, "N m s/rad");
  plant.hover_speed_rad_s = root.has("hover")
                                ? model_hover_speed(root, weight_N, air_density_kg_m3)
                                : rig_hover_speed(root, plant.thrust_per_speed_N_per_rad_s, weight_N, rotor_count);
  return plant;
}

void write_model_plant(const std::string& path, const RotorPlant& plant, double weight_N, double air_density_kg_m3,
                       const std::string& made_from) {
  const nlohmann::json document{
      {"description", "rotor plant of a rotor model at its hover trim (flight/rotor_plant.hpp), " + made_from},
      {"K_T_N_s_per_rad", plant.thrust_per_speed_N_per_rad_s},
      {"K_A_N_m_s_per_rad", plant.torque_per_speed_Nm_per_rad_s},
      {"hover", {{"speed_rad_s", plant.hover_speed_rad_s}, {"weight_N", weight_N}, {"air_density_kg_m3", air_density_kg_m3}}}};
  write_file_atomically(path, document.dump(2) + "\n");
}

}  // namespace flight

namespace flight {

RotorPlant rotor_plant(const std::string& plant_file, const Vehicle& vehicle, double air_density_kg_m3,
                       double weight_N, const RotorPlantModel& model) {
  if (!plant_file.empty()) return load_rotor_plant(plant_file, weight_N, vehicle.rotors.size(), air_density_kg_m3);
  if (!model)
    throw ConfigError("--rotor-plant: no rotor-plant file given; make one with bemt_plant --out FILE (the bemt "
                      "model's, as deploy/flight.sh does) or fluid_rig --out FILE (the resolved CFD's)");
  return model(vehicle, air_density_kg_m3, weight_N);
}

}  // namespace flight
