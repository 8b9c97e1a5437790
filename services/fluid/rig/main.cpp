// fluid_rig: the vehicle held fixed, its rotors spinning, the resolved CFD until the loads are
// periodic; prints and writes (--out, JSON) each rotor's mean thrust and torque, C_T, C_Q and,
// with two speeds, K_T and K_A. See rig.hpp. No DDS: it links the resolved flow, not the
// service. Exit status 0, 2 for a bad input (naming the file and key), 1 for anything else.
// --ranks N [--hostfile FILE]: the flow on N MPI ranks (resolved/ranks.hpp: the rig runs itself
// under mpirun, and rank 0 prints and writes the results, the same as one rank's).
#include "rig.hpp"

#include "resolved/ranks.hpp"
#include "cfd/scheme_options.hpp"

#include "flight/json_config.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

namespace {

std::string project_file(const std::string& relative) { return std::string(FLIGHT_SOURCE_DIR) + "/" + relative; }

// The result (written once the rig has finished; nothing reads it meanwhile).
void write_json(const std::string& path, const nlohmann::json& document) {
  std::ofstream out(path);
  out << document.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

// A settled load as JSON: the limit, its uncertainty (null when there is no fit) and the last
// revolution's mean.
nlohmann::json settled_json(const flight::rig::SettledLoad& l) {
  return {{"value", l.value}, {"uncertainty", std::isfinite(l.uncertainty) ? nlohmann::json(l.uncertainty) : nlohmann::json()},
          {"last_revolution", l.last}, {"settled", l.settled}};
}

void print_load(const char* what, const char* unit, const flight::rig::SettledLoad& l) {
  std::printf("    %s: %.2f +- %.2f %s (last revolution %.2f, %s)\n", what, l.value, l.uncertainty, unit, l.last,
              l.settled ? "settled" : "NOT settled");
}

// Prints each run and returns them as JSON (the plant file's "runs", flight/rotor_plant.hpp):
// thrust_N and shaft_torque_Nm are the settled limits; "thrust", "torque", "blade_thrust",
// "blade_torque" each give the limit, its uncertainty and the last revolution's mean.
nlohmann::json print_runs(const flight::rig::RigResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& run : r.runs) {
    nlohmann::json rotors = nlohmann::json::array();
    std::printf("%.1f rad/s: %s after %d revolutions (stop: %s; %.3f s with %.3f s of ramp, dt %.4f s, last change "
                "%.2f%%)\n", run.speed_rad_s, run.settled ? "settled" : "NOT settled", run.revolutions, run.stop.c_str(),
                run.simulated_s, run.ramp_s, run.time_step_s, 100.0 * run.last_change);
    std::printf("  inner iterations: %s; %d fluid steps per bus step\n", run.inner.text().c_str(), run.sub_steps_per_step);
    for (std::size_t i = 0; i < run.rotors.size(); ++i) {
      const auto& m = run.rotors[i];
      std::printf("  rotor %zu: thrust %.1f N, shaft torque %.2f N m, C_T %.5f, C_Q %.6f (limits)\n", i, m.thrust_N,
                  m.shaft_torque_Nm, m.thrust_coefficient, m.torque_coefficient);
      print_load("thrust, blades and hub", "N", m.thrust);
      print_load("torque, blades and hub", "N m", m.torque);
      print_load("thrust, blades", "N", m.blade_thrust);
      print_load("torque, blades", "N m", m.blade_torque);
      std::printf("    hub (the difference): %.2f N, %.3f N m\n", m.thrust.value - m.blade_thrust.value,
                  m.torque.value - m.blade_torque.value);
      rotors.push_back({{"thrust_N", m.thrust_N}, {"shaft_torque_Nm", m.shaft_torque_Nm},
                        {"thrust_coefficient", m.thrust_coefficient}, {"torque_coefficient", m.torque_coefficient},
                        {"thrust", settled_json(m.thrust)}, {"torque", settled_json(m.torque)},
                        {"blade_thrust", settled_json(m.blade_thrust)}, {"blade_torque", settled_json(m.blade_torque)},
                        {"hub_thrust_N", m.thrust.value - m.blade_thrust.value},
                        {"hub_shaft_torque_Nm", m.torque.value - m.blade_torque.value}});
    }
    runs.push_back({{"speed_rad_s", run.speed_rad_s}, {"settled", run.settled}, {"stop", run.stop},
                    {"revolutions", run.revolutions}, {"simulated_s", run.simulated_s}, {"ramp_s", run.ramp_s},
                    {"time_step_s", run.time_step_s}, {"last_change", run.last_change}, {"rotors", rotors},
                    {"revolution_mean_thrust_N", run.revolution_mean_thrust_N},
                    {"revolution_mean_torque_Nm", run.revolution_mean_torque_Nm},
                    {"inner_iterations", {{"steps", run.inner.steps()},
                                          {"total", run.inner.total_iterations()},
                                          {"mean_per_step", run.inner.mean_iterations()},
                                          {"sub_steps_per_step", run.sub_steps_per_step},
                                          {"steps_at_cap", run.inner.capped_steps()},
                                          {"median_residual_drop", run.inner.median_drop()},
                                          {"worst_residual_drop", run.inner.worst_drop()}}}});
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"fluid_rig: rotor loads of the held vehicle from the resolved CFD (rig mode)"};
  rig::RigOptions o;
  o.vehicle_path = project_file("vehicles/isolated_rotor.json");
  o.scenario_path = project_file("scenarios/hover.json");
  std::string out_path;
  std::vector<double> free_stream;
  app.add_option("--vehicle", o.vehicle_path, "vehicle JSON file (1 to 8 rotors)")->capture_default_str();
  app.add_option("--scenario", o.scenario_path, "scenario JSON file: air density and time step")->capture_default_str();
  app.add_option("--mesh-dir", o.resolved.mesh_dir, "flight_mesh output folder for this vehicle")->required();
  app.add_option("--speed", o.speeds_rad_s, "rotor speed(s) [rad/s]; two or more give K_T and K_A")->capture_default_str();
  app.add_option("--free-stream", free_stream, "air speed past the held vehicle [m/s], body axes x y z")->expected(3);
  app.add_option("--max-time", o.max_time_s, "physical time per speed after the ramp if not settled before [s]")
      ->capture_default_str();
  app.add_option("--max-revolutions", o.max_revolutions, "revolutions per speed after the ramp if not settled before")
      ->capture_default_str();
  app.add_option("--revolutions", o.fixed_revolutions, "run exactly this many revolutions per speed (0: until settled)")
      ->capture_default_str();
  app.add_option("--tolerance", o.settling.tolerance,
                 "settled: every rotor's thrust and torque limits known to this fraction (resolved/settling.hpp)")
      ->capture_default_str();
  app.add_option("--settling-window", o.settling.window, "revolution means in the limit's fit (>= 4)")
      ->capture_default_str();
  app.add_option("--dt", o.time_step_s, "physical time step [s] (0: the scenario's)")->capture_default_str();
  app.add_option("--ramp", o.ramp_s, "spin-up: speed ramped linearly from rest over this [s] (0: impulsive start)")
      ->capture_default_str();
  app.add_option("--inner-iterations", o.resolved.inner_iterations, "pseudo-time iterations per step")->capture_default_str();
  app.add_option("--cfl", o.resolved.cfl, "pseudo-time CFL number")->capture_default_str();
  app.add_option("--residual-drop", o.resolved.residual_drop, "inner iterations stop when the residual fell by this")
      ->capture_default_str();
  std::string pseudo_time = "lusgs";
  app.add_option("--pseudo-time", pseudo_time,
                 "pseudo-time solver: lusgs (implicit, CFL 100 unless --cfl) or rk (two-stage, CFL 1 unless --cfl)")
      ->check(CLI::IsMember({"lusgs", "rk"}))->capture_default_str();
  app.add_option("--max-rotor-angle", o.resolved.max_rotor_angle_deg,
                 "most degrees the rotor turns per fluid step; the scenario's step is split into equal fluid steps "
                 "to keep it (0 = one fluid step per scenario step)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cfd::add_limiter_option(app, o.resolved.limiter);
  app.add_option("--venkatakrishnan-k", o.resolved.venkatakrishnan_k, "K of Venkatakrishnan's threshold (K h)^3")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cfd::add_wall_ghost_option(app, o.resolved.wall_gradient_ghost);
  app.add_flag("--low-mach-fix,!--no-low-mach-fix", o.resolved.low_mach_fix,
               "Rieper's low-Mach correction of Roe's dissipation (cfd/roe.hpp), on or off")
      ->capture_default_str();
  app.add_flag("--extrapolate", o.resolved.extrapolate_initial_guess,
               "start each step's inner iterations from the previous two steps extrapolated");
  app.add_option("--start-flow", o.start_flow_path,
                 "start every run from this flow file (a --save-flow of the same mesh) instead of rest")
      ->check(CLI::ExistingFile);
  app.add_option("--save-flow", o.save_flow_path, "write the run's final flow here (one --speed)");
  app.add_option("--checkpoint", o.checkpoint_path,
                 "after every revolution save the run here (FILE, FILE.flow0, FILE.flow1; one --speed); if FILE "
                 "exists, continue from it as the uninterrupted run would");
  app.add_flag("--log-steps", o.resolved.log_steps, "print every step's sub-steps, inner iterations, residuals and loads");
  app.add_option("--out", out_path, "write the results as JSON here");
  resolved::RankOptions rank_options;
  resolved::add_rank_flags(app, rank_options);
  CLI11_PARSE(app, argc, argv);
  resolved::choose_pseudo_time_solver(o.resolved, pseudo_time, app.count("--cfl") > 0);
  if (!free_stream.empty()) o.free_stream_m_s = {free_stream[0], free_stream[1], free_stream[2]};

  std::optional<resolved::MpiSession> mpi;
  try {
    resolved::check_ranks_for_mesh(rank_options, o.resolved, load_vehicle(o.vehicle_path, RotorCountRule::one_to_eight));
    resolved::relaunch_under_mpirun(rank_options, argc, argv);
    mpi.emplace(argc, argv);
    o.ranks = mpi->ranks();
    const rig::RigResult r = rig::run_rig(o);
    if (mpi->rank() != 0) return 0;
    const nlohmann::json runs = print_runs(r);
    if (r.runs.size() >= 2)
      std::printf("K_T = %.3f N s/rad, K_A = %.4f N m s/rad (mean dT/dOmega, dQ/dOmega over the rotors)\n",
                  r.thrust_per_speed_N_per_rad_s, r.torque_per_speed_Nm_per_rad_s);
    if (!out_path.empty())
      write_json(out_path, {{"mesh_dir", o.resolved.mesh_dir}, {"vehicle", o.vehicle_path},
                            {"max_rotor_angle_deg", o.resolved.max_rotor_angle_deg},
                            {"inner_iterations_cap", o.resolved.inner_iterations}, {"residual_drop", o.resolved.residual_drop},
                            {"implicit", o.resolved.implicit}, {"cfl", o.resolved.cfl},
                            {"limiter", cfd::limiter_name(o.resolved.limiter)},
                            {"wall_ghost", cfd::wall_gradient_ghost_name(o.resolved.wall_gradient_ghost)},
                            {"low_mach_fix", o.resolved.low_mach_fix},
                            {"extrapolate_initial_guess", o.resolved.extrapolate_initial_guess}, {"runs", runs},
                            {"K_T_N_s_per_rad", r.thrust_per_speed_N_per_rad_s},
                            {"K_A_N_m_s_per_rad", r.torque_per_speed_Nm_per_rad_s}});
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "fluid_rig: error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fluid_rig: error: " << e.what() << std::endl;
    return 1;
  }
}
