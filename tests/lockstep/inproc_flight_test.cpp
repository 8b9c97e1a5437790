// A whole flight through the three services and the monitor, each on its own thread and
// in-process bus participant: the lock-step runs end to end and the vehicle hovers.
#include "autopilot_service.hpp"
#include "bemt/bemt_model.hpp"
#include "dynamics_service.hpp"
#include "monitor/monitor.hpp"
#include "fluid_service.hpp"
#include "flight/rotor_plant.hpp"
#include "flight/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>

namespace {

using namespace flight;

service::ServiceOptions options(int domain, const std::string& scenario, double end_time_s) {
  service::ServiceOptions o;
  o.bus.vendor = "inproc";
  o.bus.domain_id = domain;
  o.scenario_path = std::string(FLIGHT_SOURCE_DIR) + "/scenarios/" + scenario;
  o.vehicle_path = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";
  o.autopilot_path = std::string(FLIGHT_SOURCE_DIR) + "/deploy/autopilot.json";
  o.end_time_s = end_time_s;
  o.observers = 1;
  // The autopilot's gain design reads the bemt model's plant from a file, as deploy/flight.sh
  // writes it with bemt_plant.
  const Vehicle vehicle = load_vehicle(o.vehicle_path);
  const Scenario flown = load_scenario(o.scenario_path);
  const double weight_N = vehicle.mass_kg * flown.gravity_m_s2;
  o.rotor_plant_path = (std::filesystem::temp_directory_path() / ("inproc_bemt_plant_" + scenario)).string();
  write_model_plant(o.rotor_plant_path, bemt::hover_plant(vehicle, flown.air_density_kg_m3, weight_N), weight_N,
                    flown.air_density_kg_m3, "bemt model, inproc flight test");
  return o;
}

TEST(InprocFlight, HoverFlightRunsEveryStepAndHoldsAltitude) {
  const auto o = options(21, "hover.json", 2.0);
  monitor::MonitorOptions m;
  m.service = o;
  m.out_dir = (std::filesystem::temp_directory_path() / "inproc_hover").string();
  m.progress = false;
  auto run_role = [](auto body) {
    return std::async(std::launch::async, body);
  };
  auto dynamics = run_role([&] { auto p = bus::make_participant(o.bus); return dynamics_service::run(o, *p); });
  auto autopilot = run_role([&] { auto p = bus::make_participant(o.bus); return autopilot_service::run(o, *p); });
  auto fluid = run_role([&] { auto p = bus::make_participant(o.bus); return fluid_service::run(o, *p); });
  auto observer = run_role([&] { auto p = bus::make_participant(o.bus); return monitor::run(m, *p); });
  EXPECT_EQ(dynamics.get(), 2000u);
  EXPECT_EQ(autopilot.get(), 2000u);
  EXPECT_EQ(fluid.get(), 2000u);
  const analysis::FlightSummary s = observer.get();
  // Hover at 50 m: the autopilot trims from the rotor model's hover speed, so the altitude
  // stays within centimetres.
  EXPECT_NEAR(s.altitude_min_m, 50.0, 0.05);
  EXPECT_NEAR(s.altitude_max_m, 50.0, 0.05);
  std::ifstream history(m.out_dir + "/history.csv");
  std::size_t lines = 0;
  for (std::string line; std::getline(history, line);) ++lines;
  EXPECT_EQ(lines, 2002u) << "header + steps 0..2000";
}

TEST(InprocFlight, RotorSpeedOutsideTheVehicleLimitsIsRefusedNamingTheRotor) {
  const Vehicle vehicle = load_vehicle(std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json");
  msg::RotorCommand command;
  command.step = 7;
  command.rotor_speed.fill(200.0);
  EXPECT_NO_THROW(fluid_service::check_rotor_speeds(vehicle, command));
  command.rotor_speed[5] = vehicle.propeller_of(vehicle.rotors[5]).max_speed_rad_s + 1.0;
  try {
    fluid_service::check_rotor_speeds(vehicle, command);
    FAIL() << "a speed above the limit was accepted";
  } catch (const bus::LockstepError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step 7: rotor 5 (RR_lower)"), std::string::npos) << what;
    EXPECT_NE(what.find("outside the vehicle's limits"), std::string::npos) << what;
  }
}

}  // namespace
