#include "rig.hpp"

#include "flight/json_config.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace flight::rig {
namespace {

RigRun run_at(const Vehicle& vehicle, const Scenario& scenario, const RigOptions& o, double speed) {
  resolved::ResolvedFlow flow(vehicle, scenario, o.resolved);
  const std::size_t rotors = vehicle.rotors.size();
  const std::vector<double> speeds(rotors, speed);
  const double dt = scenario.time_step_s;
  const int steps_per_revolution = std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi / speed / dt)));
  const long max_steps = o.fixed_revolutions > 0 ? static_cast<long>(o.fixed_revolutions) * steps_per_revolution
                                                : std::lround(o.max_time_s / dt);
  // Held: at rest in the air, or moving against the free stream (the same flow, seen from the vehicle).
  fluid::BodyMotion held;
  held.velocity_world = -o.free_stream_m_s;

  RigRun run;
  run.speed_rad_s = speed;
  int calm_revolutions = 0;
  std::vector<double> thrust_sum(rotors, 0.0), torque_sum(rotors, 0.0);
  const auto start = std::chrono::steady_clock::now();
  for (long n = 1; n <= max_steps; ++n) {
    const fluid::AeroLoads loads = flow.step(held, speeds, dt);
    for (std::size_t i = 0; i < rotors; ++i) {
      thrust_sum[i] += loads.rotor_thrust_N[i];
      torque_sum[i] += loads.rotor_shaft_torque_Nm[i];
    }
    if (n % steps_per_revolution != 0) continue;
    ++run.revolutions;
    run.rotors.assign(rotors, {});
    for (std::size_t i = 0; i < rotors; ++i) {
      run.rotors[i].thrust_N = thrust_sum[i] / steps_per_revolution;
      run.rotors[i].shaft_torque_Nm = torque_sum[i] / steps_per_revolution;
      thrust_sum[i] = torque_sum[i] = 0.0;
    }
    const double mean = run.rotors[0].thrust_N;
    if (!run.revolution_mean_thrust_N.empty())
      run.last_change = std::abs(mean - run.revolution_mean_thrust_N.back()) / std::max(std::abs(mean), 1e-9);
    run.revolution_mean_thrust_N.push_back(mean);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "rig: %.1f rad/s revolution %d (t = %.3f s): thrust %.1f N, torque %.1f N m, change %.2f%%, "
                 "%.1f s wall, ~%.0f s left at most; %s\n", speed, run.revolutions, n * dt, mean, run.rotors[0].shaft_torque_Nm,
                 100.0 * run.last_change, wall, wall * static_cast<double>(max_steps - n) / static_cast<double>(n),
                 flow.summary().text().c_str());
    run.simulated_s = static_cast<double>(n) * dt;
    // Periodic once the mean thrust has changed by less than the tolerance for three revolutions
    // in a row: a single quiet revolution is no proof (the wake of a started rotor has
    // plateaus, and one stopped a medium-mesh run at revolution 6 of about 25).
    calm_revolutions = run.revolutions > 1 && run.last_change < o.periodic_tolerance ? calm_revolutions + 1 : 0;
    run.periodic = run.revolutions >= o.min_revolutions && calm_revolutions >= 3;
    if (o.fixed_revolutions > 0) {
      if (run.revolutions == o.fixed_revolutions) break;
      continue;
    }
    if (run.periodic) break;
  }
  run.inner = flow.summary();
  run.sub_steps_per_step = flow.last_step().sub_steps;
  if (run.rotors.empty())
    throw ConfigError("--max-time " + std::to_string(o.max_time_s) + " s is shorter than one revolution at " +
                      std::to_string(speed) + " rad/s");
  const double n_rev_s = speed / (2.0 * std::numbers::pi);
  for (std::size_t i = 0; i < rotors; ++i) {
    const double diameter = 2.0 * vehicle.propeller_of(vehicle.rotors[i]).radius_m;
    const double q = scenario.air_density_kg_m3 * n_rev_s * n_rev_s * std::pow(diameter, 4);
    run.rotors[i].thrust_coefficient = run.rotors[i].thrust_N / q;
    run.rotors[i].torque_coefficient = run.rotors[i].shaft_torque_Nm / (q * diameter);
  }
  return run;
}

}  // namespace

RigResult run_rig(const RigOptions& o) {
  const Vehicle vehicle = load_vehicle(o.vehicle_path, RotorCountRule::one_to_eight);
  const Scenario scenario = load_scenario(o.scenario_path);
  if (o.speeds_rad_s.empty()) throw ConfigError("--speed: at least one rotor speed");
  RigResult result;
  for (double speed : o.speeds_rad_s) {
    if (!(speed > 0.0)) throw ConfigError("--speed: expected rotor speeds > 0 rad/s, found " + std::to_string(speed));
    result.runs.push_back(run_at(vehicle, scenario, o, speed));
  }
  if (result.runs.size() >= 2) {
    const RigRun& a = result.runs.front();
    const RigRun& b = result.runs.back();
    const double d_speed = b.speed_rad_s - a.speed_rad_s;
    for (std::size_t i = 0; i < a.rotors.size(); ++i) {
      result.thrust_per_speed_N_per_rad_s += (b.rotors[i].thrust_N - a.rotors[i].thrust_N) / d_speed;
      result.torque_per_speed_Nm_per_rad_s += (b.rotors[i].shaft_torque_Nm - a.rotors[i].shaft_torque_Nm) / d_speed;
    }
    result.thrust_per_speed_N_per_rad_s /= static_cast<double>(a.rotors.size());
    result.torque_per_speed_Nm_per_rad_s /= static_cast<double>(a.rotors.size());
  }
  return result;
}

}  // namespace flight::rig
