#include "rig.hpp"

#include "flight/json_config.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "flight/file_sync.hpp"
#include "resolved/ranks.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

namespace flight::rig {
namespace {

// What the rig averages over each revolution, per rotor.
enum Part : std::size_t { thrust, torque, blade_thrust, blade_torque, part_count };

// One step's values of what the rig averages, rotor i's parts at i * part_count + Part.
std::vector<double> rig_signals(const resolved::WallLoads& loads) {
  std::vector<double> values;
  for (std::size_t i = 0; i < loads.rotor_parts.size(); ++i)
    values.insert(values.end(), {loads.total.rotor_thrust_N[i], loads.total.rotor_shaft_torque_Nm[i],
                                 loads.rotor_parts[i].blades.thrust_N, loads.rotor_parts[i].blades.shaft_torque_Nm});
  return values;
}

const std::vector<double>& means_of(const resolved::RevolutionMeans& r, std::size_t rotor, Part p) {
  return r.means(rotor * part_count + p);
}

SettledLoad settle(const std::vector<double>& means, const resolved::SettlingOptions& o) {
  const resolved::Asymptote a = resolved::estimate_asymptote(means, o);
  return {a.value, a.uncertainty, a.last, a.settled};
}

// Every rotor's settled loads from the revolutions so far; settled when all thrusts and
// torques are (the blades' parts are reported, not judged).
void summarise(RigRun& run, const resolved::RevolutionMeans& r, std::size_t rotors, const RigOptions& o) {
  run.rotors.assign(rotors, {});
  run.settled = run.revolutions >= o.min_revolutions;
  for (std::size_t i = 0; i < rotors; ++i) {
    RotorMeans& m = run.rotors[i];
    m.thrust = settle(means_of(r, i, thrust), o.settling);
    m.torque = settle(means_of(r, i, torque), o.settling);
    m.blade_thrust = settle(means_of(r, i, blade_thrust), o.settling);
    m.blade_torque = settle(means_of(r, i, blade_torque), o.settling);
    m.thrust_N = m.thrust.value;
    m.shaft_torque_Nm = m.torque.value;
    run.settled = run.settled && m.thrust.settled && m.torque.settled;
  }
  run.revolution_mean_thrust_N = means_of(r, 0, thrust);
  run.revolution_mean_torque_Nm = means_of(r, 0, torque);
  const std::vector<double>& t = run.revolution_mean_thrust_N;
  if (t.size() >= 2) run.last_change = std::abs(t.back() - t[t.size() - 2]) / std::max(std::abs(t.back()), 1e-9);
}

// The linear ramp from rest to the speed over ramp_steps (none: an impulsive start).
// Rank 0 of the flow's ranks (or the only one): the one that logs.
bool speaks(MPI_Comm ranks) { return resolved::rank_in(ranks) == 0; }

void ramp_up(resolved::ResolvedFlow& flow, const fluid::BodyMotion& held, std::size_t rotors, double speed,
             long ramp_steps, double dt, bool log) {
  for (long n = 1; n <= ramp_steps; ++n) {
    const std::vector<double> speeds(rotors, speed * static_cast<double>(n) / static_cast<double>(ramp_steps));
    const fluid::AeroLoads loads = flow.step(held, speeds, dt).total;
    if (n == ramp_steps && log)
      std::fprintf(stderr, "rig: %.1f rad/s ramp of %ld steps (%.3f s) done: thrust %.1f N\n", speed, ramp_steps,
                   static_cast<double>(ramp_steps) * dt, loads.rotor_thrust_N[0]);
  }
}

// The checkpoint (RigOptions::checkpoint_path): which of the two flow files.
std::string checkpoint_flow(const std::string& path, int which) { return path + ".flow" + std::to_string(which); }

// After revolution run.revolutions, at step n: the flow into the file the checkpoint does not
// name now, then the checkpoint naming it (so it always names a whole flow).
void write_checkpoint(const resolved::ResolvedFlow& flow, const RigOptions& o, const RigRun& run, long n,
                      long ramp_steps, const resolved::RevolutionMeans& revolutions, std::size_t signals) {
  const int which = run.revolutions % 2;
  flow.save(checkpoint_flow(o.checkpoint_path, which));
  nlohmann::json means = nlohmann::json::array();
  for (std::size_t s = 0; s < signals; ++s) means.push_back(revolutions.means(s));
  const nlohmann::json document = {{"speed_rad_s", run.speed_rad_s}, {"time_step_s", run.time_step_s},
                                   {"ramp_steps", ramp_steps}, {"steps", n}, {"revolutions", run.revolutions},
                                   {"flow", which}, {"means", means}};
  write_file_atomically(o.checkpoint_path, document.dump() + "\n");
}

// Continues from the checkpoint if there is one: restores the flow and the revolution means and
// returns the steps already run after the ramp (0: none, start afresh).
long resume_checkpoint(resolved::ResolvedFlow& flow, const RigOptions& o, const RigRun& run, long ramp_steps,
                       resolved::RevolutionMeans& revolutions) {
  if (o.checkpoint_path.empty() || !std::filesystem::exists(o.checkpoint_path)) return 0;
  const std::string& path = o.checkpoint_path;
  nlohmann::json c;
  try {
    c = ConfigNode::load_file(path).json();  // a file that cannot be read or parsed: ConfigError naming it
    if (c.at("speed_rad_s").get<double>() != run.speed_rad_s || c.at("time_step_s").get<double>() != run.time_step_s ||
        c.at("ramp_steps").get<long>() != ramp_steps)
      throw ConfigError("--checkpoint " + path + ": a run at " + c.at("speed_rad_s").dump() + " rad/s, dt " +
                        c.at("time_step_s").dump() + " s, " + c.at("ramp_steps").dump() + " ramp steps, not this one (" +
                        std::to_string(run.speed_rad_s) + " rad/s, dt " + std::to_string(run.time_step_s) + " s, " +
                        std::to_string(ramp_steps) + ")");
    revolutions.restore(c.at("means").get<std::vector<std::vector<double>>>());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError("--checkpoint " + path + ": not a rig checkpoint (" + e.what() + ")");
  } catch (const std::invalid_argument& e) {
    throw ConfigError("--checkpoint " + path + ": " + e.what());
  }
  flow.restore(checkpoint_flow(path, c.at("flow").get<int>()));
  return c.at("steps").get<long>();
}

// n: the step; wall_s: the wall time of the steps_run since the start or resume.
void log_revolution(const RigRun& run, long n, long steps_run, long max_steps, double wall_s) {
  const RotorMeans& m = run.rotors[0];
  std::fprintf(stderr, "rig: %.1f rad/s revolution %d (t = %.3f s): thrust %.1f N (limit %.1f +- %.1f), torque %.1f N m "
               "(limit %.1f +- %.1f), blades %.1f N %.1f N m, change %.2f%%, %.1f s wall, ~%.0f s left at most\n",
               run.speed_rad_s, run.revolutions, run.ramp_s + static_cast<double>(n) * run.time_step_s, m.thrust.last,
               m.thrust.value, m.thrust.uncertainty, m.torque.last, m.torque.value, m.torque.uncertainty,
               m.blade_thrust.last, m.blade_torque.last, 100.0 * run.last_change, wall_s,
               wall_s * static_cast<double>(max_steps - n) / static_cast<double>(std::max(steps_run, 1L)));
}

RigRun run_at(const Vehicle& vehicle, const Scenario& scenario, const RigOptions& o, double speed) {
  resolved::ResolvedFlow flow(vehicle, scenario, o.resolved, o.ranks);
  const bool log = speaks(o.ranks);
  const std::size_t rotors = vehicle.rotors.size();
  const std::vector<double> speeds(rotors, speed);
  RigRun run;
  run.speed_rad_s = speed;
  run.time_step_s = o.time_step_s > 0.0 ? o.time_step_s : scenario.time_step_s;
  const double dt = run.time_step_s;
  const int steps_per_revolution = static_cast<int>(resolved::steps_per_revolution(speed, dt));
  const long time_cap_steps = std::lround(o.max_time_s / dt);
  const long revolution_cap_steps = static_cast<long>(o.max_revolutions) * steps_per_revolution;
  const long max_steps = o.fixed_revolutions > 0 ? static_cast<long>(o.fixed_revolutions) * steps_per_revolution
                                                : std::min(time_cap_steps, revolution_cap_steps);
  // Held: at rest in the air, or moving against the free stream (the same flow, seen from the vehicle).
  fluid::BodyMotion held;
  held.velocity_world = -o.free_stream_m_s;
  const long ramp_steps = std::lround(o.ramp_s / dt);
  run.ramp_s = static_cast<double>(ramp_steps) * dt;
  resolved::RevolutionMeans revolutions(rotors * part_count, steps_per_revolution);
  const long resumed_at = resume_checkpoint(flow, o, run, ramp_steps, revolutions);
  // After each closed revolution (at step n): the limits so far, and whether that ends the run.
  const auto close_revolution = [&](long n) {
    run.revolutions = static_cast<int>(revolutions.revolutions());
    summarise(run, revolutions, rotors, o);
    run.simulated_s = run.ramp_s + static_cast<double>(n) * dt;
    if (o.fixed_revolutions > 0) {
      if (run.revolutions >= o.fixed_revolutions) run.stop = "revolutions";
    } else if (run.settled) {
      run.stop = "settled";
    }
  };
  if (resumed_at > 0) {
    if (log)
      std::fprintf(stderr, "rig: %.1f rad/s continued from %s after %ld revolutions (t = %.3f s)\n", speed,
                   o.checkpoint_path.c_str(), revolutions.revolutions(),
                   run.ramp_s + static_cast<double>(resumed_at) * dt);
    close_revolution(resumed_at);
  } else {
    if (!o.start_flow_path.empty()) flow.restore(o.start_flow_path);
    ramp_up(flow, held, rotors, speed, ramp_steps, dt, log);
  }

  const auto start = std::chrono::steady_clock::now();
  for (long n = resumed_at + 1; n <= max_steps && run.stop.empty(); ++n) {
    // (a line per step, if asked, comes from the flow: ResolvedOptions::log_steps)
    if (!revolutions.add(rig_signals(flow.step(held, speeds, dt)))) continue;
    close_revolution(n);
    if (!o.checkpoint_path.empty())
      write_checkpoint(flow, o, run, n, ramp_steps, revolutions, rotors * part_count);
    if (log)
      log_revolution(run, n, n - resumed_at, max_steps,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  run.inner = flow.summary();
  run.sub_steps_per_step = flow.last_step().sub_steps;
  if (!o.save_flow_path.empty()) flow.save(o.save_flow_path);
  if (run.rotors.empty())
    throw ConfigError("--max-time " + std::to_string(o.max_time_s) + " s and --max-revolutions " +
                      std::to_string(o.max_revolutions) + " leave less than one revolution at " + std::to_string(speed) +
                      " rad/s");
  if (run.stop.empty()) run.stop = revolution_cap_steps <= time_cap_steps ? "revolution cap" : "time cap";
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
  if (o.time_step_s < 0.0) throw ConfigError("--dt: expected a time step > 0 s (0: the scenario's), found " +
                                             std::to_string(o.time_step_s));
  if (o.ramp_s < 0.0) throw ConfigError("--ramp: expected >= 0 s, found " + std::to_string(o.ramp_s));
  if (!o.save_flow_path.empty() && o.speeds_rad_s.size() != 1)
    throw ConfigError("--save-flow: expected one --speed (the file holds one run's flow), found " +
                      std::to_string(o.speeds_rad_s.size()));
  if (!o.checkpoint_path.empty() && o.speeds_rad_s.size() != 1)
    throw ConfigError("--checkpoint: expected one --speed (the file holds one run), found " +
                      std::to_string(o.speeds_rad_s.size()));
  if (!o.checkpoint_path.empty() && resolved::rank_count(o.ranks) > 1)
    throw ConfigError("--checkpoint: one rank only, found " + std::to_string(resolved::rank_count(o.ranks)));
  if (o.max_revolutions < 1)
    throw ConfigError("--max-revolutions: expected at least 1, found " + std::to_string(o.max_revolutions));
  try {
    resolved::estimate_asymptote({}, o.settling);  // refuses bad settling options before any step
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("--tolerance / --settling-window: ") + e.what());
  }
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
