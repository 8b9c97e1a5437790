// The plant files (flight/rotor_plant.hpp): the rig's, K_T and K_A as measured, the hover speed
// on the line of slope K_T through the runs' mean point; a model's, read back to the bit; and
// clear refusals.
#include "flight/rotor_plant.hpp"

#include "config_error_expectation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

// Two runs of two rotors: mean thrusts 100 N at 100 rad/s and 140 N at 120 rad/s (so the
// slope is 2 N s/rad, stated as K_T), plus keys of the rig's output that are not read.
const char* two_runs = R"({"K_T_N_s_per_rad": 2.0, "K_A_N_m_s_per_rad": 0.5, "mesh_dir": "m",
  "runs": [{"speed_rad_s": 100, "periodic": true, "rotors": [{"thrust_N": 90}, {"thrust_N": 110}]},
           {"speed_rad_s": 120, "rotors": [{"thrust_N": 140, "shaft_torque_Nm": 9}, {"thrust_N": 140}]}]})";

TEST(RotorPlant, HoverSpeedLiesOnTheMeasuredSlopeThroughTheRunsMeanPoint) {
  const std::string path = write_file("rotor_plant_two_runs.json", two_runs);
  // 4 rotors carrying 520 N need 130 N each: mean point (110 rad/s, 120 N), +10 N / 2 N s/rad.
  const flight::RotorPlant plant = flight::load_rotor_plant(path, 520.0, 4, 1.225);
  EXPECT_DOUBLE_EQ(plant.thrust_per_speed_N_per_rad_s, 2.0);
  EXPECT_DOUBLE_EQ(plant.torque_per_speed_Nm_per_rad_s, 0.5);
  EXPECT_DOUBLE_EQ(plant.hover_speed_rad_s, 115.0);
}

TEST(RotorPlant, TheShippedCoarseRigGivesTheSd03HoverSpeed) {
  // vehicles/sd03_propeller_rig_coarse.json (settled LU-SGS runs with the low-Mach fix,
  // 2026-12-22): 376.18 N at 190 rad/s, 562.74 N at 230 rad/s, K_T 4.664 N s/rad; 400 kg at
  // 9.80665 m/s^2 on eight rotors is 490.33 N each.
  const flight::RotorPlant plant =
      flight::load_rotor_plant(std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03_propeller_rig_coarse.json",
                               400.0 * 9.80665, 8, 1.225);
  const double expected = 210.0 + (400.0 * 9.80665 / 8.0 - 0.5 * (376.1830067 + 562.7416171)) / 4.6639653;
  EXPECT_NEAR(plant.hover_speed_rad_s, expected, 1e-5);
  EXPECT_NEAR(plant.hover_speed_rad_s, 214.47, 0.05);
}

TEST(RotorPlant, RefusesMissingCoefficientsAndAHoverFarOutsideTheRunsNamingFileAndKey) {
  const std::string missing = write_file("rotor_plant_missing.json", R"({"K_A_N_m_s_per_rad": 0.5, "runs": []})");
  flight_test::expect_config_error([&] { flight::load_rotor_plant(missing, 520.0, 4, 1.225); },
                                   {"rotor_plant_missing.json", "K_T_N_s_per_rad"});
  const std::string path = write_file("rotor_plant_far.json", two_runs);
  // 400 N per rotor would need 250 rad/s, far beyond the runs at 100 and 120 rad/s.
  flight_test::expect_config_error([&] { flight::load_rotor_plant(path, 1600.0, 4, 1.225); },
                                   {"rotor_plant_far.json", "runs", "250", "100", "120"});
}

// A model file (bemt_plant's) gives back the plant written, to the bit, for the weight and air
// it was trimmed for, and refuses another weight or air density naming the key.
TEST(RotorPlant, ModelFileReadsBackTheWrittenPlantBitForBitAndRefusesAnotherWeightOrAir) {
  const std::string path = (std::filesystem::temp_directory_path() / "rotor_plant_model.json").string();
  const flight::RotorPlant written{3.0 + 1.0 / 3.0, 0.1 + 1e-17, 221.987654321987654};
  const double weight_N = 400.0 * 9.80665, density = 1.225;
  flight::write_model_plant(path, written, weight_N, density, "from a test");
  const flight::RotorPlant read = flight::load_rotor_plant(path, weight_N, 8, density);
  EXPECT_EQ(read.thrust_per_speed_N_per_rad_s, written.thrust_per_speed_N_per_rad_s);
  EXPECT_EQ(read.torque_per_speed_Nm_per_rad_s, written.torque_per_speed_Nm_per_rad_s);
  EXPECT_EQ(read.hover_speed_rad_s, written.hover_speed_rad_s);
  flight_test::expect_config_error([&] { flight::load_rotor_plant(path, 1.01 * weight_N, 8, density); },
                                   {"rotor_plant_model.json", "hover.weight_N", "bemt_plant"});
  flight_test::expect_config_error([&] { flight::load_rotor_plant(path, weight_N, 8, 1.0); },
                                   {"rotor_plant_model.json", "hover.air_density_kg_m3"});
}

}  // namespace
