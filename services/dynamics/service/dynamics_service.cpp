#include "dynamics_service.hpp"

#include "dynamics/rigid_body.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "service/convert.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace flight::dynamics_service {
namespace {

using service::to_array;
using service::to_vector;

msg::VehicleState to_message(std::uint64_t step, double time_s, const dynamics::RigidBodyState& s,
                             const dynamics::Accelerations& a, bool last) {
  msg::VehicleState m;
  m.step = step;
  m.time = time_s;
  m.position = to_array(s.position_m);
  m.orientation = to_array(s.orientation);
  m.velocity = to_array(s.velocity_m_s);
  m.angular_velocity = to_array(s.angular_velocity_rad_s);
  m.acceleration = to_array(a.linear_m_s2);
  m.angular_acceleration = to_array(a.angular_rad_s2);
  m.last = last;
  return m;
}

msg::RunInfo run_info(const service::ServiceOptions& o, const Scenario& scenario,
                      const Vehicle& vehicle, std::uint64_t steps) {
  msg::RunInfo info;
  info.config_hash = service::hash_files({o.scenario_path, o.vehicle_path, o.autopilot_path});
  info.run_id = scenario.name.substr(0, 40) + "-" + info.config_hash.substr(0, 16);
  info.scenario = scenario.name;
  info.vehicle = vehicle.name.substr(0, 64);
  info.fidelity = o.fidelity;
  info.time_step = scenario.time_step_s;
  info.end_time = static_cast<double>(steps) * scenario.time_step_s;
  info.step_count = steps;
  return info;
}

}  // namespace

std::uint64_t run(const service::ServiceOptions& o, bus::Participant& participant) {
  const Scenario scenario = load_scenario(o.scenario_path);
  const Vehicle vehicle = load_vehicle(o.vehicle_path);
  const double dt = scenario.time_step_s;
  const std::uint64_t steps =
      o.end_time_s >= 0.0 ? static_cast<std::uint64_t>(std::llround(o.end_time_s / dt))
                          : scenario.step_count();
  const dynamics::RigidBody body(vehicle.mass_properties.mass_kg,
                                 vehicle.mass_properties.inertia_kg_m2,
                                 Eigen::Vector3d(0.0, -scenario.gravity_m_s2, 0.0));

  bus::StepWriter<msg::VehicleState> state_out(participant, "dynamics", o.timeouts);
  bus::Writer<msg::RunInfo> info_out(participant, bus::QosProfile::latched);
  bus::StepReader<msg::BodyLoads> loads_in(participant, "fluid", o.timeouts);
  bus::Reader<msg::FlightControl> control_in(participant, bus::QosProfile::step_stream);

  info_out.write(run_info(o, scenario, vehicle, steps));
  bus::wait_for_matches(
      {{[&] { return state_out.matched_readers(); }, 2 + o.observers,
        "VehicleState readers (autopilot, fluid" + std::string(o.observers ? ", observers)" : ")")},
       {[&] { return loads_in.matched_writers(); }, 1, "BodyLoads writer (fluid)"}},
      o.timeouts.match, "dynamics");

  service::Stats stats;
  const service::Checkpoints checkpoints(o.checkpoint, "dynamics");
  dynamics::RigidBodyState state;
  std::uint64_t k = checkpoints.first_step();
  msg::VehicleState message;
  if (const auto saved = checkpoints.resume()) {
    // Checkpoint k: state k as it was about to be published (service/checkpoint.hpp).
    const auto bytes = service::hex_to_bytes(saved->at("state_cdr").get<std::string>(), checkpoints.path(k));
    message = cdr::decode<msg::VehicleState>(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    state.position_m = to_vector(message.position);
    state.velocity_m_s = to_vector(message.velocity);
    state.orientation = service::to_quaternion(message.orientation);
    state.angular_velocity_rad_s = to_vector(message.angular_velocity);
  } else {
    state.position_m = scenario.initial_position_m;
    const Eigen::Vector3d no_load = Eigen::Vector3d::Zero();
    message = to_message(0, 0.0, state, body.accelerations(state, no_load, no_load), steps == 0);
  }
  state_out.write(message);

  bool last = message.last;
  while (!last) {
    const msg::BodyLoads loads = loads_in.wait_for(k);
    bool stop = service::stop_requested();
    if (stop)
      std::fprintf(stderr, "dynamics: stopped by %s: ending the flight at step %llu\n",
                   service::signal_name(service::stop_signal()).c_str(), static_cast<unsigned long long>(k + 1));
    if (auto request = control_in.take()) {
      std::fprintf(stderr, "dynamics: stop requested by %s (%s): ending the flight at step %llu\n",
                   request->requester.c_str(), request->reason.c_str(),
                   static_cast<unsigned long long>(k + 1));
      stop = true;
    }
    stats.begin_compute();
    const Eigen::Vector3d force = to_vector(loads.force);
    const Eigen::Vector3d torque = to_vector(loads.torque);
    state = body.step(state, force, torque, dt);
    const dynamics::Accelerations acceleration = body.accelerations(state, force, torque);
    stats.end_compute();
    ++k;
    last = k == steps || stop;
    message = to_message(k, static_cast<double>(k) * dt, state, acceleration, last);
    if (checkpoints.due(k)) {
      const std::vector<std::uint8_t> bytes = cdr::encode(message);
      checkpoints.save(k, {{"state_cdr", service::bytes_to_hex(bytes.data(), bytes.size())}});
    }
    state_out.write(message);
  }
  // Final handshake: the fluid answers the last state too, so everything has been delivered.
  (void)loads_in.wait_for(k);
  state_out.wait_for_acknowledgments(std::chrono::seconds(5));
  stats.write(o.stats_path, "dynamics");
  return k;
}

}  // namespace flight::dynamics_service
