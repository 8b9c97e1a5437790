#include "fluid_service.hpp"

#include "rank_orders.hpp"

#include "bemt/bemt_model.hpp"
#include "flight/json_config.hpp"
#include "flight/rotor_plant.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "service/convert.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace flight::fluid_service {
namespace {

class BemtFidelity final : public Fidelity {
 public:
  BemtFidelity(const Vehicle& vehicle, double air_density) : model_(vehicle, air_density) {}
  fluid::AeroLoads compute(const fluid::BodyMotion& motion, std::span<const double> speeds,
                           double) override {
    return model_.compute(motion, speeds);
  }
  const char* name() const override { return "bemt"; }

 private:
  bemt::BemtModel model_;
};

// The paper's method: Euler CFD with the moving domain and the sliding rotor zones. The
// vehicle is held while its rotors spin up to the hover speed before the first step.
class ResolvedFidelity : public Fidelity {
 public:
  // The spin-up ends at the hover speed the autopilot trims to: the rig's (rotor_plant_path)
  // or the bemt model's.
  // Collective over `ranks` (resolved/resolved_flow.hpp); rank 0 alone says what it flies.
  ResolvedFidelity(const Vehicle& vehicle, const Scenario& scenario, const resolved::ResolvedOptions& options,
                   const std::string& rotor_plant_path, MPI_Comm ranks)
      : flow_(vehicle, scenario, options, ranks) {
    const double hover_speed = flight::rotor_plant(rotor_plant_path, vehicle, scenario.air_density_kg_m3,
                                                   vehicle.mass_kg * scenario.gravity_m_s2, bemt::hover_plant)
                                   .hover_speed_rad_s;
    int rank = 0, size = 1;
    if (ranks != MPI_COMM_NULL) {
      MPI_Comm_rank(ranks, &rank);
      MPI_Comm_size(ranks, &size);
    }
    const std::vector<double> hover(vehicle.rotors.size(), hover_speed);
    if (rank == 0) say_what_it_flies(scenario, options, rotor_plant_path, hover, size);
    if (options.spin_up_s > 0.0) flow_.spin_up(hover_speed, options.spin_up_s, scenario.time_step_s);
    dt_s_ = scenario.time_step_s;
  }
  void say_what_it_flies(const Scenario& scenario, const resolved::ResolvedOptions& options,
                         const std::string& rotor_plant_path, const std::vector<double>& hover, int ranks) const {
    std::fprintf(stderr, "fluid: resolved CFD on %zu cells from %s; spin-up %.3f s to %.1f rad/s (%s hover trim)\n",
                 flow_.cell_count(), options.mesh_dir.c_str(), options.spin_up_s, hover[0],
                 rotor_plant_path.empty() ? "bemt" : rotor_plant_path.c_str());
    if (ranks > 1)
      std::fprintf(stderr, "fluid: on %d MPI ranks: rank 0 is the DDS participant, every rank computes its part of the mesh\n",
                   ranks);
    std::fprintf(stderr, "fluid: inner iterations %s, at most %d per fluid step to a residual drop of %.1e; %s "
                 "(%d fluid steps per bus step at the hover speed)\n", options.implicit ? "LU-SGS" : "two-stage RK",
                 options.inner_iterations, options.residual_drop,
                 options.max_rotor_angle_deg > 0.0 ? ("at most " + std::to_string(options.max_rotor_angle_deg) +
                                                      " degrees of rotor turn per fluid step").c_str()
                                                   : "one fluid step per bus step",
                 resolved::fluid_sub_steps(hover, scenario.time_step_s, options.max_rotor_angle_deg));
  }
  fluid::AeroLoads compute(const fluid::BodyMotion& motion, std::span<const double> speeds, double) override {
    return flow_.step(motion, speeds, dt_s_).total;
  }
  const char* name() const override { return "resolved"; }
  // The flow (field, BDF2 history, zone angles) goes into a binary file beside the checkpoint.
  nlohmann::json save(const std::string& blob_path) const override {
    flow_.save(blob_path);
    return {{"flow_file", std::filesystem::path(blob_path).filename().string()}};
  }
  void restore(const nlohmann::json&, const std::string& blob_path) override { flow_.restore(blob_path); }
  std::uint32_t inner_iterations() const override { return static_cast<std::uint32_t>(flow_.last_inner_iterations()); }
  double residual_initial() const override { return flow_.last_residual_initial(); }
  double residual_final() const override { return flow_.last_residual_final(); }
  std::string summary() const override { return "fluid: inner iterations of the flight: " + flow_.summary().text(); }

 private:
  resolved::ResolvedFlow flow_;
  double dt_s_ = 1e-3;  // [s]
};

}  // namespace

std::unique_ptr<Fidelity> make_fidelity(const service::ServiceOptions& o, const resolved::ResolvedOptions& cfd,
                                        MPI_Comm ranks) {
  const Scenario scenario = load_scenario(o.scenario_path);
  const Vehicle vehicle = load_vehicle(o.vehicle_path);
  if (o.fidelity == "bemt") return std::make_unique<BemtFidelity>(vehicle, scenario.air_density_kg_m3);
  if (o.fidelity == "resolved") {
    if (cfd.mesh_dir.empty())
      throw ConfigError("--fidelity resolved needs --mesh-dir (the output folder of flight_mesh)");
    return std::make_unique<ResolvedFidelity>(vehicle, scenario, cfd, o.rotor_plant_path, ranks);
  }
  throw ConfigError("--fidelity " + o.fidelity + ": expected bemt or resolved");
}

void add_resolved_flags(CLI::App& app, resolved::ResolvedOptions& r) {
  app.add_option("--mesh-dir", r.mesh_dir, "resolved: flight_mesh output folder (fuselage_zone.msh, rotor_<i>.msh)");
  app.add_option("--spin-up", r.spin_up_s, "resolved: seconds the vehicle is held while the rotors spin up")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--spin-up-settle", r.spin_up_settle_s,
                 "resolved: hold on after the spin-up, at most this many seconds, until the lift settles (0: no)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--inner-iterations", r.inner_iterations, "resolved: pseudo-time iterations per step (at most)")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--cfl", r.cfl, "resolved: pseudo-time CFL number")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--residual-drop", r.residual_drop, "resolved: inner iterations stop when the residual fell by this")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--max-rotor-angle", r.max_rotor_angle_deg,
                 "resolved: most degrees any rotor turns per fluid step; the bus step is split into equal fluid "
                 "steps to keep it (0 = one fluid step per bus step)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  // Runs after --cfl's own callback (CLI11 processes options in the order they were added).
  app.add_option_function<std::string>(
         "--pseudo-time",
         [&app, &r](const std::string& solver) {
           resolved::choose_pseudo_time_solver(r, solver, app.count("--cfl") > 0);
         },
         "resolved: pseudo-time solver, lusgs (implicit, CFL 100 unless --cfl) or rk (two-stage, CFL 1 unless --cfl)")
      ->check(CLI::IsMember({"lusgs", "rk"}))->default_str("lusgs");
  app.add_flag("--log-steps", r.log_steps, "resolved: a line per step on stderr (sub-steps, inner iterations, residual drop)");
  app.add_option("--snapshot-dir", r.snapshot_dir, "resolved: write field snapshots (VTU/PVD) here");
  app.add_option("--snapshot-every", r.snapshot_every, "resolved: a snapshot every this many steps (0 = none)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--threads", r.threads, "resolved: OpenMP threads (0 = default)")->check(CLI::NonNegativeNumber);
  app.add_option("--progress-fd", r.progress_fd,
                 "resolved: show the spin-up's progress on this open file descriptor too (flight.sh: 3, its "
                 "terminal); it is in the log (stderr) anyway")
      ->check(CLI::NonNegativeNumber);
}

void check_rotor_speeds(const Vehicle& vehicle, const msg::RotorCommand& command) {
  for (std::size_t i = 0; i < vehicle.rotors.size(); ++i) {
    const Propeller& p = vehicle.propeller_of(vehicle.rotors[i]);
    const double speed = command.rotor_speed[i];
    if (speed < p.min_speed_rad_s || speed > p.max_speed_rad_s)
      throw bus::LockstepError("RotorCommand from the autopilot role, step " + std::to_string(command.step) +
                               ": rotor " + std::to_string(i) + " (" + vehicle.rotors[i].name + ") speed " +
                               std::to_string(speed) + " rad/s is outside the vehicle's limits [" +
                               std::to_string(p.min_speed_rad_s) + ", " + std::to_string(p.max_speed_rad_s) +
                               "] rad/s; the command is refused");
  }
}

msg::BodyLoads to_message(std::uint64_t step, double time_s, const fluid::AeroLoads& loads) {
  msg::BodyLoads m;
  m.step = step;
  m.time = time_s;
  m.force = service::to_array(loads.force_world);
  m.torque = service::to_array(loads.torque_body);
  m.fuselage_force = service::to_array(loads.fuselage_force_world);
  m.fuselage_torque = service::to_array(loads.fuselage_torque_body);
  const std::size_t n = std::min<std::size_t>(loads.rotor_thrust_N.size(), m.rotor_thrust.size());
  for (std::size_t i = 0; i < n; ++i) {
    m.rotor_force[i] = service::to_array(loads.rotor_force_world[i]);
    m.rotor_torque[i] = service::to_array(loads.rotor_torque_body[i]);
    m.rotor_thrust[i] = loads.rotor_thrust_N[i];
    m.rotor_shaft_torque[i] = loads.rotor_shaft_torque_Nm[i];
  }
  return m;
}

namespace {

// Collective work of the resolved flow over the ranks (its making, steps, saves, restores): a
// failure within it ends every rank at once, with the error's exit code (resolved::abort_ranks),
// since the other ranks would wait in it for this one for ever. On one rank the error goes its
// usual way (service::run).
template <class Work>
auto collectively(MPI_Comm ranks, Work&& work) -> decltype(work()) {
  if (resolved::rank_count(ranks) <= 1) return work();
  try {
    return work();
  } catch (...) {
    const std::exception_ptr failure = std::current_exception();
    const std::string role = "fluid rank " + std::to_string(resolved::rank_in(ranks));
    const int code = service::run(role, [&] { std::rethrow_exception(failure); });  // says it, gives its exit code
    resolved::abort_ranks(ranks, code, role + ": ending every rank (the failure was in work they share)");
  }
}

// The flow's options for this run: a resumed flow comes from the checkpoint, not a spin-up.
resolved::ResolvedOptions run_options(const service::ServiceOptions& o, const resolved::ResolvedOptions& cfd) {
  resolved::ResolvedOptions r = cfd;
  if (o.checkpoint.resume_step) r.spin_up_s = 0.0;
  return r;
}

}  // namespace

void check_ranks(const service::ServiceOptions& o, const resolved::ResolvedOptions& cfd,
                 const resolved::RankOptions& ranks) {
  if (ranks.ranks == 1 && ranks.hostfile.empty()) return;
  if (o.fidelity != "resolved") throw ConfigError("--ranks and --hostfile are options of --fidelity resolved");
  if (cfd.mesh_dir.empty())  // flight.sh checks before it makes the meshes, and again after
    resolved::check_rank_options(ranks);
  else
    resolved::check_ranks_for_mesh(ranks, cfd, load_vehicle(o.vehicle_path));
}

std::optional<int> start_ranks(const service::ServiceOptions& o, const resolved::ResolvedOptions& cfd,
                               const resolved::RankOptions& ranks, int argc, char** argv,
                               std::optional<resolved::MpiSession>& mpi) {
  if (!resolved::under_mpirun()) {
    check_ranks(o, cfd, ranks);
    resolved::relaunch_under_mpirun(ranks, argc, argv);  // returns only for one rank
    return std::nullopt;
  }
  mpi.emplace(argc, argv);
  if (mpi->rank() == 0) return std::nullopt;
  const std::string role = "fluid rank " + std::to_string(mpi->rank());
  return service::run(role, [&] { follow(o, cfd, mpi->ranks()); });
}

void follow(const service::ServiceOptions& o, const resolved::ResolvedOptions& cfd, MPI_Comm ranks) {
  const std::unique_ptr<Fidelity> fidelity = collectively(ranks, [&] { return make_fidelity(o, run_options(o, cfd), ranks); });
  RankOrders orders(ranks, load_vehicle(o.vehicle_path).rotors.size());
  for (;;) {
    const RankOrder order = orders.receive();
    switch (order.kind) {
      case RankOrder::Kind::step:
        collectively(ranks, [&] { (void)fidelity->compute(order.motion, order.rotor_speed_rad_s, order.time_s); });
        break;
      case RankOrder::Kind::save:  // rank 0 writes the gathered flow
        collectively(ranks, [&] { (void)fidelity->save(""); });
        break;
      case RankOrder::Kind::restore:  // rank 0 reads it and hands it round
        collectively(ranks, [&] { fidelity->restore(nlohmann::json::object(), ""); });
        break;
      case RankOrder::Kind::stop:
        return;
    }
  }
}

std::uint64_t run(const service::ServiceOptions& o, bus::Participant& participant,
                  const resolved::ResolvedOptions& cfd, MPI_Comm ranks) {
  // First, before anything can fail on this rank alone: the other ranks make it too.
  const std::unique_ptr<Fidelity> fidelity = collectively(ranks, [&] { return make_fidelity(o, run_options(o, cfd), ranks); });
  const Vehicle vehicle = load_vehicle(o.vehicle_path);
  RankOrders orders(ranks, vehicle.rotors.size());
  const StopOrderAtExit stop_the_others(orders);

  bus::StepReader<msg::VehicleState> state_in(participant, "dynamics", o.timeouts);
  bus::StepReader<msg::RotorCommand> command_in(participant, "autopilot", o.timeouts);
  bus::StepWriter<msg::BodyLoads> loads_out(participant, "fluid", o.timeouts);
  bus::StepWriter<msg::FluidStatus> status_out(participant, "fluid", o.timeouts);
  bus::wait_for_matches(
      {{[&] { return loads_out.matched_readers(); }, 1 + o.observers, "BodyLoads readers (dynamics)"},
       {[&] { return status_out.matched_readers(); }, o.status_observer_count(), "FluidStatus readers (observers)"},
       {[&] { return state_in.matched_writers(); }, 1, "VehicleState writer (dynamics)"},
       {[&] { return command_in.matched_writers(); }, 1, "RotorCommand writer (autopilot)"}},
      o.timeouts.match, "fluid");

  service::Stats stats;
  std::vector<double> speeds(vehicle.rotors.size());
  // Checkpoint k: the fidelity's state before step k (none for bemt, which keeps no state; the
  // resolved flow in a binary file beside the checkpoint).
  const service::Checkpoints checkpoints(o.checkpoint, "fluid");
  const auto flow_file = [&](std::uint64_t k) { return checkpoints.path(k) + ".flow"; };
  if (const auto saved = checkpoints.resume()) {
    const nlohmann::json& fidelity_saved = saved->at("fidelity");
    orders.send(RankOrder::of(RankOrder::Kind::restore));
    collectively(ranks, [&] { fidelity->restore(fidelity_saved, flow_file(checkpoints.first_step())); });
  }
  for (std::uint64_t k = checkpoints.first_step();; ++k) {
    if (checkpoints.due(k)) {
      orders.send(RankOrder::of(RankOrder::Kind::save));
      const nlohmann::json fidelity_saved = collectively(ranks, [&] { return fidelity->save(flow_file(k)); });
      checkpoints.save(k, {{"fidelity", fidelity_saved}});
    }
    // The command first: it comes last (the autopilot answers the state that the dynamics
    // wrote to both of us at once), so the state is already here and the fluid wakes once a
    // step, not twice (bench/lockstep/trace_report.py).
    const msg::RotorCommand command = command_in.wait_for(k);
    const msg::VehicleState state = state_in.wait_for(k);
    check_rotor_speeds(vehicle, command);
    const auto start = std::chrono::steady_clock::now();
    stats.begin_compute();
    fluid::BodyMotion motion;
    motion.position_world = service::to_vector(state.position);
    motion.orientation = service::to_quaternion(state.orientation);
    motion.velocity_world = service::to_vector(state.velocity);
    motion.angular_velocity_body = service::to_vector(state.angular_velocity);
    for (std::size_t i = 0; i < speeds.size(); ++i) speeds[i] = command.rotor_speed[i];
    orders.send({.kind = RankOrder::Kind::step, .motion = motion, .rotor_speed_rad_s = speeds, .time_s = state.time});
    const fluid::AeroLoads loads = collectively(ranks, [&] { return fidelity->compute(motion, speeds, state.time); });
    stats.end_compute();
    loads_out.write(to_message(state.step, state.time, loads));
    msg::FluidStatus status;
    status.step = state.step;
    status.time = state.time;
    status.fidelity = fidelity->name();
    status.inner_iterations = fidelity->inner_iterations();
    status.residual_initial = fidelity->residual_initial();
    status.residual_final = fidelity->residual_final();
    status.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    status_out.write(status);
    if (state.last) {
      if (const std::string summary = fidelity->summary(); !summary.empty()) std::fprintf(stderr, "%s\n", summary.c_str());
      loads_out.wait_for_acknowledgments(std::chrono::seconds(5));
      status_out.wait_for_acknowledgments(std::chrono::seconds(5));
      stats.write(o.stats_path, "fluid");
      return k;
    }
  }
}

}  // namespace flight::fluid_service
