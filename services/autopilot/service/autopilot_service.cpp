#include "autopilot_service.hpp"

#include "autopilot/autopilot.hpp"
#include "flight/rotor_plant.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "service/convert.hpp"

#include <cstdio>
#include <iostream>

namespace flight::autopilot_service {

namespace {

// The autopilot of the flight's files, its gains designed on the rotor plant of --rotor-plant.
autopilot::Autopilot make_autopilot(const service::ServiceOptions& o, bool quiet) {
  const Scenario scenario = load_scenario(o.scenario_path);
  const Vehicle vehicle = load_vehicle(o.vehicle_path);
  const autopilot::AutopilotConfig config = autopilot::load_autopilot_config(o.autopilot_path);
  if (vehicle.rotors.size() != autopilot::rotor_count)
    throw ConfigError(o.vehicle_path + ": rotors: the autopilot flies an X8 and needs " +
                      std::to_string(autopilot::rotor_count) + " rotors, found " +
                      std::to_string(vehicle.rotors.size()));
  // K_T, K_A and the hover speed of the paper's SISO models (eqs. 9-12).
  const RotorPlant plant = rotor_plant(o.rotor_plant_path, vehicle, scenario.air_density_kg_m3,
                                       vehicle.mass_kg * scenario.gravity_m_s2);
  if (!quiet)
    std::fprintf(stderr, "autopilot: plant from %s: K_T %.3f N s/rad, K_A %.3f N m s/rad, hover %.1f rad/s\n",
                 o.rotor_plant_path.c_str(), plant.thrust_per_speed_N_per_rad_s, plant.torque_per_speed_Nm_per_rad_s,
                 plant.hover_speed_rad_s);
  return autopilot::Autopilot(config, vehicle, scenario.plan, plant, scenario.time_step_s, scenario.gravity_m_s2);
}

}  // namespace

void check(const service::ServiceOptions& o) { (void)make_autopilot(o, true); }

std::uint64_t run(const service::ServiceOptions& o, bus::Participant& participant) {
  autopilot::Autopilot pilot = make_autopilot(o, false);

  bus::StepReader<msg::VehicleState> state_in(participant, "dynamics", o.timeouts);
  bus::StepWriter<msg::RotorCommand> command_out(participant, "autopilot", o.timeouts);
  bus::StepWriter<msg::AutopilotStatus> status_out(participant, "autopilot", o.timeouts);
  bus::wait_for_matches(
      {{[&] { return command_out.matched_readers(); }, 1 + o.observers, "RotorCommand readers (fluid)"},
       {[&] { return status_out.matched_readers(); }, o.status_observer_count(), "AutopilotStatus readers (observers)"},
       {[&] { return state_in.matched_writers(); }, 1, "VehicleState writer (dynamics)"}},
      o.timeouts.match, "autopilot");

  service::Stats stats;
  const service::Checkpoints checkpoints(o.checkpoint, "autopilot");
  if (const auto saved = checkpoints.resume())
    pilot.restore(service::from_hex<autopilot::AutopilotState>(saved->at("autopilot_state").get<std::string>(),
                                                               checkpoints.path(checkpoints.first_step())));
  for (std::uint64_t k = checkpoints.first_step();; ++k) {
    // Checkpoint k: plan phase, targets and integrators before state k.
    if (checkpoints.due(k)) checkpoints.save(k, {{"autopilot_state", service::to_hex(pilot.state())}});
    const msg::VehicleState state = state_in.wait_for(k);
    stats.begin_compute();
    autopilot::StateSample sample;
    sample.step = state.step;
    sample.time_s = state.time;
    sample.position_m = service::to_vector(state.position);
    sample.velocity_m_s = service::to_vector(state.velocity);
    sample.orientation = service::to_quaternion(state.orientation);
    sample.angular_velocity_rad_s = service::to_vector(state.angular_velocity);
    const autopilot::Output output = pilot.update(sample);
    stats.end_compute();
    msg::RotorCommand command;
    command.step = state.step;
    command.time = state.time;
    command.rotor_speed = output.rotor_speed_rad_s;
    command_out.write(command);
    status_out.write(output.status);
    if (state.last) {
      command_out.wait_for_acknowledgments(std::chrono::seconds(5));
      status_out.wait_for_acknowledgments(std::chrono::seconds(5));
      stats.write(o.stats_path, "autopilot");
      return k;
    }
  }
}

}  // namespace flight::autopilot_service
