// The resolved flow of a vehicle; see resolved/resolved_flow.hpp.

#include "resolved/resolved_flow.hpp"

#include "cfd/decomposed_solver.hpp"
#include "cfd/gradients.hpp"
#include "cfd/halo_exchange.hpp"
#include "cfd/sliding_interface.hpp"
#include "cfd/snapshot.hpp"
#include "cfd/solver.hpp"
#include "flight/json_config.hpp"
#include "flight/progress.hpp"
#include "resolved/flow_checkpoint.hpp"
#include "resolved/load_split.hpp"
#include "resolved/ranks.hpp"
#include "resolved/settling.hpp"
#include "resolved/vehicle_zones.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace flight::resolved {
namespace {

cfd::SolverConfig solver_config(const ResolvedOptions& options) {
  cfd::SolverConfig c;
  c.cfl = options.cfl;
  c.max_inner_iterations = options.inner_iterations;
  c.min_inner_iterations = 1;
  c.inner_residual_drop = options.residual_drop;
  c.limiter = options.limiter;
  c.venkatakrishnan_k = options.venkatakrishnan_k;
  c.wall_gradient_ghost = options.wall_gradient_ghost;
  c.low_mach_fix = options.low_mach_fix;
  // Off by default: with unconverged steps at 12.7 degrees per step the extrapolated guess
  // amplified a step-to-step sawtooth of the rotor loads.
  c.extrapolate_initial_guess = options.extrapolate_initial_guess;
  if (options.implicit) c.pseudo_time_solver = cfd::PseudoTimeSolver::lusgs;
  if (options.steady) c.time_mode = cfd::TimeMode::steady;
  if (options.first_order) c.second_order = false;
  return c;
}

}  // namespace

void choose_pseudo_time_solver(ResolvedOptions& options, const std::string& solver, bool cfl_given) {
  if (solver != "lusgs" && solver != "rk")
    throw std::invalid_argument("pseudo-time solver \"" + solver + "\": expected lusgs or rk");
  options.implicit = solver == "lusgs";
  if (!cfl_given) options.cfl = options.implicit ? 100.0 : 1.0;
}

namespace {

std::vector<RotorAxis> rotor_axes(const Vehicle& vehicle, const cfd::SlidingMesh& sliding, const ReferenceScales& scales) {
  std::vector<RotorAxis> axes;
  for (std::size_t i = 0; i < vehicle.rotors.size(); ++i)
    axes.push_back({vehicle.rotors[i].axis, static_cast<double>(vehicle.rotors[i].spin),
                    sliding.rotating_zones()[i].axis_point * scales.length_m});  // [L] -> [m]
  return axes;
}

// The spin-up's progress (flight/progress.hpp): in the log (stderr) always, and on
// options.progress_fd too when given. The fluid's stderr is its log file under flight.sh, and
// the spin-up runs before the fluid joins the lock-step (nothing is published yet, so neither
// FluidStatus nor the monitor can show it); flight.sh therefore hands the fluid its own
// terminal as a file descriptor (--progress-fd 3), where the spin-up's line shows until the
// flight, and with it the monitor's line, begins.
std::vector<ProgressOutput> spin_up_progress_outputs(const ResolvedOptions& options) {
  std::vector<ProgressOutput> outputs{progress_output(2)};
  if (options.progress_fd >= 0) outputs.push_back(progress_output(options.progress_fd));
  return outputs;
}

// The whole number just at or above x, but x itself when within 1e-9 above a whole number
// (round-off in a speed or a step must not add a sub-step).
double whole_steps(double x) { return std::ceil(x - 1e-9 * std::max(1.0, x)); }

}  // namespace

int fluid_sub_steps(std::span<const double> rotor_speed, double dt, double max_angle_deg, double previous_dt) {
  double n = 1.0;
  if (max_angle_deg > 0.0) {
    double fastest = 0.0;
    for (const double omega : rotor_speed) fastest = std::max(fastest, std::abs(omega));
    n = std::max(n, whole_steps(fastest * dt / (max_angle_deg * std::numbers::pi / 180.0)));
  }
  if (previous_dt > 0.0) n = std::max(n, whole_steps(dt / (2.0 * previous_dt)));
  if (!(n <= 100000.0))
    throw std::invalid_argument("fluid_sub_steps: " + std::to_string(n) + " fluid steps for one bus step of " +
                                std::to_string(dt) + " at a rotor angle of at most " + std::to_string(max_angle_deg) +
                                " degrees; expected at most 100000");
  return static_cast<int>(n);
}

namespace {

// The solver over the ranks of `ranks` (more than one), after the rank count is checked against
// the mesh; null on one rank.
std::unique_ptr<cfd::DecomposedSolver> decompose(MPI_Comm ranks, cfd::SlidingMesh& sliding, const ResolvedOptions& options) {
  const int n = rank_count(ranks);
  if (n <= 1) return nullptr;
  check_rank_count(static_cast<std::size_t>(sliding.mesh().cell_count()), n, options);
  return std::make_unique<cfd::DecomposedSolver>(ranks, sliding, solver_config(options));
}

// Every rank's copy of what rank 0 holds (the other ranks' vectors are resized to it).
void broadcast(std::vector<double>& values, MPI_Comm ranks) {
  std::uint64_t count = values.size();
  MPI_Bcast(&count, 1, MPI_UINT64_T, 0, ranks);
  values.resize(count);
  MPI_Bcast(values.data(), static_cast<int>(count), MPI_DOUBLE, 0, ranks);
}
void broadcast(std::vector<cfd::Conserved>& states, MPI_Comm ranks) {
  std::uint64_t count = states.size();
  MPI_Bcast(&count, 1, MPI_UINT64_T, 0, ranks);
  states.resize(count);
  MPI_Bcast(states.data(), static_cast<int>(count * cfd::variable_count), MPI_DOUBLE, 0, ranks);
}
void broadcast(FlowCheckpoint& c, MPI_Comm ranks) {
  cfd::Solver::FlowState& s = c.state;
  broadcast(s.q, ranks);
  broadcast(s.q_n, ranks);
  broadcast(s.zone_angles, ranks);
  double times[2] = {s.time, s.previous_dt};
  MPI_Bcast(times, 2, MPI_DOUBLE, 0, ranks);
  s.time = times[0];
  s.previous_dt = times[1];
  std::int64_t steps[2] = {s.completed_steps, c.flight_steps};
  MPI_Bcast(steps, 2, MPI_INT64_T, 0, ranks);
  s.completed_steps = static_cast<int>(steps[0]);
  c.flight_steps = steps[1];
}

}  // namespace

int most_ranks_for(std::size_t cells, const ResolvedOptions& options) {
  const auto block = static_cast<std::size_t>(cfd::decomposition_block_size(solver_config(options)));
  return static_cast<int>(std::max<std::size_t>(1, cells / (2 * block)));
}

void check_rank_count(std::size_t cells, int ranks, const ResolvedOptions& options) {
  if (ranks < 1) throw ConfigError("--ranks " + std::to_string(ranks) + ": expected 1 or more");
  const int most = most_ranks_for(cells, options);
  if (ranks > most)
    throw ConfigError("--ranks " + std::to_string(ranks) + ": the mesh in " + options.mesh_dir + " has " +
                      std::to_string(cells) + " cells, which feed at most " + std::to_string(most) +
                      " ranks (two blocks of " + std::to_string(cfd::decomposition_block_size(solver_config(options))) +
                      " cells a rank: the decomposition's unit, cfd/decomposed_solver.hpp)");
}

// The multi-zone mesh in units of L, its rotating zones, the solver over it (on one rank, or
// this rank's part of it over the ranks) and its walls.
struct ResolvedFlow::Parts {
  Parts(const Vehicle& v, const ResolvedOptions& options, const ReferenceScales& scales, MPI_Comm communicator)
      : vehicle(v),
        ranks(rank_count(communicator) > 1 ? communicator : MPI_COMM_NULL),
        root(rank_in(communicator) == 0),
        manifest(read_mesh_manifest(options.mesh_dir, v)),
        sliding(read_vehicle_mesh(options.mesh_dir, manifest, scales.length_m),
                rotating_zones(v, manifest, scales.length_m), manifest.interface_pairs()),
        decomposed(decompose(communicator, sliding, options)),
        whole(decomposed ? nullptr : std::make_unique<cfd::Solver>(sliding, solver_config(options))),
        solver(decomposed ? decomposed->solver() : *whole),
        walls(wall_patches(sliding.mesh(), manifest)),
        rotors(rotor_axes(v, sliding, scales)) {}

  // Collective. The gauge loads of every wall (resolved/load_split.hpp), the same bits on every
  // rank: a decomposed solver's are summed in the global face order, as one rank sums them.
  std::vector<cfd::PatchLoads> wall_gauge_loads() const {
    std::vector<cfd::PatchLoads> loads;
    for (const WallPatch& wall : walls)
      loads.push_back(decomposed ? decomposed->patch_loads(wall.patch, cfd::Vec3::Zero(), solver.free_stream()[4])
                                 : gauge_loads(solver, wall.patch));
    return loads;
  }

  // Collective. The whole mesh's flow state on rank 0 (the cell states empty on the others).
  cfd::Solver::FlowState flow_state() const { return decomposed ? decomposed->flow_state(0) : solver.flow_state(); }
  // Collective. A whole mesh's flow state, the same on every rank.
  void restore_flow_state(const cfd::Solver::FlowState& state) {
    if (decomposed)
      decomposed->restore_flow_state(state);
    else
      solver.restore_flow_state(state);
  }

  // Collective. On one rank the whole mesh's cells and walls (cfd/snapshot.hpp). On ranks, each
  // rank's piece of the cells it owns (with its halo's values from their owners, so that the
  // gradients and Q-criterion of its cells are the whole mesh's), and on rank 0 the .pvtu that
  // joins them and the walls of the whole mesh, their pressures gathered to it (every rank turns
  // the whole sliding mesh, so rank 0's is the current geometry).
  void write_snapshot(double time_s) {
    const cfd::Mesh& mesh = sliding.mesh();
    const double p_ref = 1.0 / cfd::heat_capacity_ratio;
    std::vector<double> face_pressure(root ? static_cast<std::size_t>(mesh.face_count()) : 0, p_ref);
    if (!decomposed) {
      std::vector<cfd::Primitive> w(static_cast<std::size_t>(mesh.cell_count()));
      for (cfd::Index c = 0; c < mesh.cell_count(); ++c) w[c] = solver.primitive(c);
      for (const WallPatch& wall : walls) {
        const cfd::Patch& patch = mesh.patches[wall.patch];
        for (cfd::Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f)
          face_pressure[f] = solver.wall_pressure(f);
      }
      snapshots->write(time_s, mesh, cfd::build_cell_stencil(mesh), w, face_pressure, p_ref, 1.0, 1.0);
      return;
    }
    const cfd::MeshPart& part = decomposed->part();
    const std::size_t held = part.global_cell.size();
    std::vector<double> w_flat(held * cfd::variable_count);  // the solver's halo primitives are a stage old
    std::vector<cfd::Index> owned;
    for (std::size_t c = 0; c < held; ++c) {
      if (!part.owned[c]) continue;
      owned.push_back(static_cast<cfd::Index>(c));
      const cfd::Primitive w = solver.primitive(static_cast<cfd::Index>(c));
      std::copy(w.begin(), w.end(), w_flat.begin() + static_cast<std::ptrdiff_t>(c * cfd::variable_count));
    }
    cfd::HaloExchange halo(ranks, part, cfd::variable_count);
    halo.start(w_flat);
    halo.finish();
    std::vector<cfd::Primitive> w(held);
    for (std::size_t c = 0; c < held; ++c)
      std::copy_n(w_flat.begin() + static_cast<std::ptrdiff_t>(c * cfd::variable_count), cfd::variable_count, w[c].begin());
    decomposed->gather_wall_pressure(face_pressure, 0);
    const cfd::SnapshotWriter::Walls whole_walls{mesh, face_pressure, p_ref, 1.0, 1.0};
    // The halo's own gradients are never written (nor computable: the second layer lacks faces).
    std::vector<char> halo_cell(held);
    for (std::size_t c = 0; c < held; ++c) halo_cell[c] = part.owned[c] ? 0 : 1;
    snapshots->write_piece(time_s, rank_in(ranks), rank_count(ranks), part.mesh,
                           cfd::build_cell_stencil(part.mesh, halo_cell), w, owned, root ? &whole_walls : nullptr);
  }

  std::vector<std::string> wall_names() const {
    std::vector<std::string> names;
    for (const WallPatch& wall : walls) names.push_back(sliding.mesh().patches[wall.patch].name);
    return names;
  }

  const Vehicle vehicle;  // a copy: the service's vehicle is gone after make_fidelity
  const MPI_Comm ranks;   // MPI_COMM_NULL on one rank
  const bool root;        // rank 0 (or the only one): the one that writes and speaks
  cfd::ZoneManifest manifest;
  cfd::SlidingMesh sliding;  // the whole mesh, on every rank
  std::unique_ptr<cfd::DecomposedSolver> decomposed;  // over more than one rank, else null
  std::unique_ptr<cfd::Solver> whole;                 // on one rank, else null
  cfd::Solver& solver;                                // whole, or this rank's part of decomposed
  std::vector<WallPatch> walls;
  std::vector<RotorAxis> rotors;
  std::unique_ptr<cfd::SnapshotWriter> snapshots;  // on every rank (rank 0's writes the series)
};

ResolvedFlow::ResolvedFlow(const Vehicle& vehicle, const Scenario& scenario, const ResolvedOptions& options,
                           MPI_Comm ranks)
    : options_(options), scales_(reference_scales(vehicle, scenario)) {
  if (!(options.max_rotor_angle_deg >= 0.0 && std::isfinite(options.max_rotor_angle_deg)))
    throw ConfigError("resolved flow: max_rotor_angle_deg (--max-rotor-angle) must be 0 (one fluid step per bus step) "
                      "or a positive number of degrees, got " + std::to_string(options.max_rotor_angle_deg));
  if (options.threads > 0) omp_set_num_threads(options.threads);
  parts_ = std::make_unique<Parts>(vehicle, options, scales_, ranks);
  if (!options.snapshot_dir.empty() && options.snapshot_every > 0)
    parts_->snapshots =
        std::make_unique<cfd::SnapshotWriter>(options.snapshot_dir, "flow", parts_->wall_names(), parts_->root);
}

ResolvedFlow::~ResolvedFlow() = default;

std::size_t ResolvedFlow::cell_count() const { return static_cast<std::size_t>(parts_->sliding.mesh().cell_count()); }
double ResolvedFlow::time_s() const { return parts_->solver.time() * scales_.time_s(); }

namespace {

// The spin-up's lift [N] (vertical force of the held vehicle) averaged over each revolution at
// the hover speed (RevolutionMeans), and the limit those means approach (resolved/settling.hpp),
// on stderr (when `speaks`: rank 0 of the ranks).
class RevolutionLift {
 public:
  RevolutionLift(double speed_rad_s, double dt_s, bool speaks)
      : speed_rad_s_(speed_rad_s), speaks_(speaks), means_(1, steps_per_revolution(speed_rad_s, dt_s)) {}

  // One step at the hover speed.
  void add(double lift_N) {
    if (!means_.add(std::span<const double>(&lift_N, 1))) return;
    limit_ = estimate_asymptote(means_.means(0));
    if (speaks_)
      std::fprintf(stderr, "fluid: spin-up revolution %ld at %.0f rad/s: lift %.0f N, its limit %.0f +- %.0f N (%s)\n",
                 means_.revolutions(), speed_rad_s_, limit_.last, limit_.value, limit_.uncertainty,
                 limit_.settled ? "settled" : "not settled");
  }
  bool settled() const { return limit_.settled; }
  const Asymptote& limit() const { return limit_; }

 private:
  double speed_rad_s_;
  bool speaks_;
  RevolutionMeans means_;  // [N]
  Asymptote limit_{.uncertainty = std::numeric_limits<double>::infinity()};
};

}  // namespace

void ResolvedFlow::spin_up(double speed_rad_s, double duration_s, double dt_s) {
  const long steps = std::lround(duration_s / dt_s);
  const long longest = steps + std::lround(options_.spin_up_settle_s / dt_s);  // the hold's cap
  std::vector<double> speeds(parts_->vehicle.rotors.size());
  const fluid::BodyMotion still;  // held at the origin, at rest
  RevolutionLift lift(speed_rad_s, dt_s, parts_->root);
  spinning_up_ = true;
  long done = 0;  // steps taken
  // Counted against the longest spin-up (the settling hold's cap; the plan when there is no hold).
  // Rank 0 shows it for every rank.
  Progress progress({"spin-up", "step", static_cast<double>(longest)},
                    parts_->root ? spin_up_progress_outputs(options_) : std::vector<ProgressOutput>{});
  for (long n = 0; n < longest; ++n) {
    // Linear ramp over the first half, then the hover speed.
    const double fraction = std::min(1.0, 2.0 * static_cast<double>(n + 1) / static_cast<double>(steps));
    std::fill(speeds.begin(), speeds.end(), fraction * speed_rad_s);
    const fluid::AeroLoads l = step(still, speeds, dt_s).total;
    progress.update(static_cast<double>(n + 1), spin_up_detail(fraction * speed_rad_s, l.force_world.y()));
    if (fraction == 1.0) lift.add(l.force_world.y());
    done = n + 1;
    // Past the planned spin-up the hold goes on (spin_up_settle_s > 0) until a revolution ends settled.
    if (done >= steps && (options_.spin_up_settle_s <= 0.0 || lift.settled())) break;
  }
  progress.finish();
  spinning_up_ = false;
  const Asymptote& a = lift.limit();
  const char* why = options_.spin_up_settle_s <= 0.0 ? "as planned (no settling hold asked)"
                    : a.settled                       ? "the lift settled"
                                                      : "at the cap of the settling hold, the lift NOT settled";
  if (!parts_->root) return;
  std::fprintf(stderr, "fluid: spin-up released after %.3f s (%.3f s of hold beyond the planned %.3f s), %s: lift %.0f N "
               "over the last revolution, its limit %.0f +- %.0f N\n", static_cast<double>(done) * dt_s,
               static_cast<double>(done - steps) * dt_s, static_cast<double>(steps) * dt_s, why, a.last, a.value,
               a.uncertainty);
}

std::string ResolvedFlow::spin_up_detail(double speed_rad_s, double lift_N) const {
  char text[160];
  std::snprintf(text, sizeof text, "%.0f rad/s, lift %.0f N, %d inner iterations, residual %.2e -> %.2e", speed_rad_s,
                lift_N, last_.inner_iterations, last_.residual_initial, last_.residual_final);
  return text;
}

WallLoads ResolvedFlow::step(const fluid::BodyMotion& motion, std::span<const double> rotor_speed_rad_s,
                             double dt_s) {
  const double t = scales_.time_s();
  std::vector<double> zone_speed(rotor_speed_rad_s.size());
  for (std::size_t i = 0; i < rotor_speed_rad_s.size(); ++i)
    zone_speed[i] = rotor_speed_rad_s[i] * t;  // [rad/s] -> [rad per L/c]
  parts_->solver.set_zone_angular_speeds(zone_speed);
  const Eigen::Vector3d velocity_body = motion.orientation.conjugate() * motion.velocity_world / scales_.sound_speed_m_s;
  parts_->solver.set_rigid_motion(velocity_body, motion.angular_velocity_body * t);
  // In the solver's units throughout, so that a restored flow (whose previous step comes from
  // the checkpoint in those units) chooses the same n as the uninterrupted one.
  const int n = fluid_sub_steps(zone_speed, dt_s / t, options_.max_rotor_angle_deg, last_sub_step_);
  // dt_s / n first, then into L/c: the same bits as n separate bus steps of dt_s / n.
  const double sub_step = dt_s / n / t;
  last_ = StepConvergence{};
  for (int i = 0; i < n; ++i) last_.add(parts_->solver.step(sub_step));
  last_sub_step_ = sub_step;
  const WallLoads l = loads(motion.orientation);
  if (!spinning_up_) {
    ++steps_;  // flight steps: the snapshot cadence counts from the release
    summary_.add(last_);
    if (options_.log_steps && parts_->root) log_step(l.total);
    write_snapshot_if_due();
  }
  return l;
}

void ResolvedFlow::log_step(const fluid::AeroLoads& l) const {
  double thrust = 0.0;
  for (const double x : l.rotor_thrust_N) thrust += x;
  std::fprintf(stderr, "fluid: step %ld t %.4f s: %d sub-steps, %d inner iterations%s, residual %.3e -> %.3e (drop %.2e), "
               "lift %.1f N, rotor thrust %.1f N%s\n", steps_, time_s(), last_.sub_steps, last_.inner_iterations,
               last_.hit_cap ? " (cap)" : "", last_.residual_initial, last_.residual_final, last_.drop(), l.force_world.y(),
               thrust, residual_shares_text().c_str());
}

// Where the last sub-step's residual lives, for the step's log line (LU-SGS on one rank):
// "; residual in rotor_0 99.6 %, fuselage_zone 0.4 %; wall cells 68.1 %, interface 0.9 %, ...".
std::string ResolvedFlow::residual_shares_text() const {
  const auto shares = parts_->solver.residual_shares();
  if (!shares) return "";
  const cfd::Mesh& mesh = parts_->sliding.mesh();
  std::string text = "; residual in";
  char buffer[96];
  for (std::size_t z = 0; z < shares->zone.size(); ++z) {
    std::snprintf(buffer, sizeof buffer, "%s %s %.1f %%", z ? "," : "", mesh.zones[z].name.c_str(), 100.0 * shares->zone[z]);
    text += buffer;
  }
  std::snprintf(buffer, sizeof buffer, "; wall cells %.1f %%, interface %.1f %%, far field %.1f %%, interior %.1f %%",
                100.0 * shares->wall, 100.0 * shares->interface, 100.0 * shares->far_field, 100.0 * shares->interior);
  return text + buffer;
}

WallLoads ResolvedFlow::loads(const Eigen::Quaterniond& orientation) const {
  return split_loads(parts_->wall_gauge_loads(), parts_->walls, parts_->rotors, scales_, orientation);
}

const cfd::Solver& ResolvedFlow::solver_on_one_rank() const {
  if (parts_->decomposed)
    throw std::logic_error("ResolvedFlow: the whole solver and mesh are there on one rank only, not over " +
                           std::to_string(rank_count(parts_->ranks)) + " ranks");
  return parts_->solver;
}

const cfd::Mesh& ResolvedFlow::mesh_on_one_rank() const {
  solver_on_one_rank();  // refuses ranks
  return parts_->sliding.mesh();
}

cfd::IterationReport ResolvedFlow::iterate_steady(const fluid::BodyMotion& motion, int iterations) {
  if (!options_.steady) throw std::logic_error("ResolvedFlow::iterate_steady needs ResolvedOptions::steady");
  solver_on_one_rank();  // refuses ranks
  cfd::Solver& solver = parts_->solver;
  const std::vector<double> stopped(parts_->sliding.rotating_zones().size(), 0.0);
  solver.set_zone_angular_speeds(stopped);
  const double t = scales_.time_s();
  solver.set_rigid_motion(motion.orientation.conjugate() * motion.velocity_world / scales_.sound_speed_m_s,
                          motion.angular_velocity_body * t);
  return solver.iterate_steady(iterations, 0.0);  // a drop of 0 is never reached: exactly `iterations`
}

void ResolvedFlow::rescale_speed(double ratio) {
  if (!(ratio > 0.0)) throw std::invalid_argument("ResolvedFlow::rescale_speed: expected a ratio > 0");
  solver_on_one_rank();  // refuses ranks
  cfd::Solver& solver = parts_->solver;
  const double p_rest = 1.0 / cfd::heat_capacity_ratio, rho_rest = 1.0;  // the paper's fluid at rest
  std::vector<cfd::Conserved> q(solver.conserved().size());
  for (std::size_t c = 0; c < q.size(); ++c) {
    cfd::Primitive w = solver.primitive(static_cast<cfd::Index>(c));
    w[0] = rho_rest + (w[0] - rho_rest) * ratio * ratio;
    for (int k = 1; k <= 3; ++k) w[k] *= ratio;
    w[4] = p_rest + (w[4] - p_rest) * ratio * ratio;
    q[c] = cfd::to_conserved(w);
  }
  solver.set_conserved(q);
}

std::vector<WallFaceForce> ResolvedFlow::airframe_face_forces() const {
  const cfd::Solver& solver = solver_on_one_rank();
  const cfd::Mesh& mesh = parts_->sliding.mesh();
  const double p_inf = solver.free_stream()[4];
  std::vector<WallFaceForce> faces;
  for (const WallPatch& wall : parts_->walls) {
    if (wall.component >= 0) continue;  // a rotor's (blades, hub)
    const cfd::Patch& patch = mesh.patches[wall.patch];
    for (cfd::Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f)
      faces.push_back({mesh.face_centroid[f] * scales_.length_m,
                       solver.face_loads(f, cfd::Vec3::Zero(), p_inf).force * scales_.force_N()});
  }
  return faces;
}

void ResolvedFlow::save(const std::string& path) const {
  cfd::Solver::FlowState state = parts_->flow_state();  // gathered to rank 0
  // A steady solver keeps no previous time level: the saved flow is its own (a flow at rest in
  // time), so that the file is whole and a dual-time run may start from it.
  if (options_.steady && state.q_n.empty()) state.q_n = state.q;
  if (parts_->root) save_flow_checkpoint(path, {state, static_cast<std::int64_t>(steps_)});
}

void ResolvedFlow::restore(const std::string& path) {
  FlowCheckpoint c;
  // Rank 0 reads the file and hands it to the others; should it fail, every rank stops (rank 0
  // with the reason) rather than the others wait for a flow that never comes.
  std::exception_ptr failure;
  if (parts_->root) {
    try {
      c = load_flow_checkpoint(path, cell_count(), parts_->sliding.rotating_zones().size());
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (parts_->ranks != MPI_COMM_NULL) {
    int failed = failure ? 1 : 0;
    MPI_Bcast(&failed, 1, MPI_INT, 0, parts_->ranks);
    if (failed && !parts_->root)
      throw ConfigError("the flow checkpoint " + path + " could not be read on rank 0 (its error is rank 0's)");
    if (!failed) broadcast(c, parts_->ranks);
  }
  if (failure) std::rethrow_exception(failure);
  steps_ = static_cast<long>(c.flight_steps);
  last_sub_step_ = c.state.completed_steps > 0 ? c.state.previous_dt : 0.0;
  parts_->restore_flow_state(c.state);
}

void ResolvedFlow::write_snapshot_if_due() {
  if (!parts_->snapshots || steps_ % options_.snapshot_every != 0) return;
  parts_->write_snapshot(time_s());
}

}  // namespace flight::resolved
