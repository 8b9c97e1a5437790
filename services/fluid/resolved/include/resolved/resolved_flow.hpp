#pragma once
// The resolved flow of a vehicle (issue 4, the paper's method, DESIGN.md section 5): the
// compressible Euler solver on the vehicle's zone meshes (flight_mesh's folder, read with its
// manifest: resolved/vehicle_zones.hpp), the whole domain moving with the vehicle (MCD) and
// every rotor zone turning at its commanded speed (multi-axis sliding mesh). The loads are the
// pressure integrals over the walls (resolved/load_split.hpp): nothing else carries the
// vehicle. No DDS: the fluid service, fluid_rig and bench_resolved drive it.
//   in:  per step the vehicle's motion and the rotor speeds [rad/s]
//   out: fluid::AeroLoads [N, N m] (and each rotor's blades and hub apart); inner iterations and residuals; snapshots; flow checkpoints
//
// Units: the solver is non-dimensional (resolved/reference_scales.hpp).
//
// Release: before the first step of the flight, the vehicle is held fixed while the rotors spin
// up from rest to the hover speed over the first half of spin_up_s and turn at it for the second
// half, so that the flight starts in a developed hover flow rather than an impulsive start. The
// lift of every revolution at the hover speed and the limit it approaches (resolved/settling.hpp)
// go to stderr; with spin_up_settle_s the hold goes on until that limit is known to 1 % or for at
// most that much longer, and the last line says which.
//
// Rotor angle per fluid step (issue 10 item 4): step() splits the bus step into n equal fluid
// sub-steps, n the least that keeps every rotor's turn per sub-step within max_rotor_angle_deg
// (fluid_sub_steps below); the bus step stays the scenario's. BDF2 takes its variable-step
// coefficients (cfd/dual_time.hpp) from the solver's previous step, so a change of n between
// bus steps, a checkpoint and its restore all keep the history consistent. The loads returned
// are those of the last sub-step: the wall pressure at the end of the bus step, the same
// instant the dynamics receives them for and the flow a checkpoint saves (loads() of the
// current flow), and with n = 1 exactly what the flow gave before.
//
// On MPI ranks (issue 11): given a communicator of more than one rank, the flow runs on a
// cfd::DecomposedSolver over them (cfd/decomposed_solver.hpp: every rank reads the whole mesh and
// solves its part), else on the plain cfd::Solver. Every call below is then collective: every
// rank makes the same calls with the same inputs, and the loads, inner iterations and residuals
// come out the same bits on every rank, and the same as on one rank. Rank 0 alone speaks
// (stderr, progress), writes checkpoints (the whole flow gathered to it, the same file as on one
// rank) and reads them (restore: it hands the flow to the others), so a flow saved on any number
// of ranks restores on any other. Snapshots: every rank writes the piece of the cells it owns,
// rank 0 the .pvtu that joins them (ParaView: the one-rank fields) and the walls, gathered.

#include "cfd/solver.hpp"
#include "fluid/loads.hpp"
#include "resolved/convergence.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "resolved/airframe_components.hpp"
#include "resolved/load_split.hpp"
#include "resolved/reference_scales.hpp"

#include <mpi.h>

#include <memory>
#include <span>
#include <string>

namespace flight::resolved {

struct ResolvedOptions {
  std::string mesh_dir;              // flight_mesh --output folder: <zone>.msh and zones.json
  double spin_up_s = 0.1;            // [s] hold and spin-up before release (0: none)
  double spin_up_settle_s = 0.0;     // [s] > 0: the hold goes on, at most this much longer, until
                                     //   the lift's limit is known (resolved/settling.hpp); 0: release as planned
  // The inner iterations' defaults are the settings of the rig's settled studies (README, "Blades
  // without slivers"): LU-SGS at CFL 100, at most 20 iterations per fluid step towards two
  // orders. The rotor's fluid steps still end at the cap there (a drop of about 0.13; the
  // residual stalls near 1.5e-2 at any cap, while the loads are within 1 % of 160 iterations':
  // README, bench/cfd/inner_convergence_study.sh).
  int inner_iterations = 20;         // [-] pseudo-time iterations per physical step (at most)
  double cfl = 100.0;                // [-] pseudo-time CFL number (the 2-stage march diverged at 5)
  double residual_drop = 1e-2;       // [-] inner iterations stop when the residual fell by this
  bool implicit = true;              // LU-SGS pseudo-time iterations (cfd/lusgs.hpp); false: 2-stage RK
  // [deg] the most any rotor turns in one fluid step; 0: one fluid step per bus step (as before
  // issue 10: 12.7 degrees at 222 rad/s and 1 ms).
  double max_rotor_angle_deg = 3.0;
  // The spatial scheme and the initial guess, the solver's own defaults unless a study sets
  // them (fluid_rig --limiter, --venkatakrishnan-k, --wall-ghost, --low-mach-fix, --extrapolate).
  cfd::LimiterKind limiter = cfd::SolverConfig{}.limiter;
  cfd::WallGradientGhost wall_gradient_ghost = cfd::SolverConfig{}.wall_gradient_ghost;
  double venkatakrishnan_k = cfd::SolverConfig{}.venkatakrishnan_k;
  bool low_mach_fix = cfd::SolverConfig{}.low_mach_fix;
  bool extrapolate_initial_guess = cfd::SolverConfig{}.extrapolate_initial_guess;
  // Steady problems (study tools, one rank): the solver without the physical time term, driven
  // by iterate_steady instead of step (cfd::TimeMode::steady, local pseudo-time steps).
  bool steady = false;
  bool first_order = false;          // studies: no reconstruction (cfd::SolverConfig::second_order off)
  bool log_steps = false;            // a line per bus step on stderr (sub-steps, iterations, drop, loads)
  std::string snapshot_dir;          // "" = no field snapshots
  int snapshot_every = 0;            // [steps] 0 = none
  int threads = 0;                   // OpenMP threads, 0 = the default
  int progress_fd = -1;              // the spin-up's progress also on this open file descriptor (-1: log only)
};

// The pseudo-time solver named on a command line ("lusgs" or "rk"; --pseudo-time of fluid and
// fluid_rig): sets options.implicit and, unless a CFL was given, that solver's CFL (100 for
// LU-SGS, 1 for the two-stage march, which diverges above 5). Throws std::invalid_argument naming
// the choices.
void choose_pseudo_time_solver(ResolvedOptions& options, const std::string& solver, bool cfl_given);

// Fluid sub-steps of a bus step of dt: the least n >= 1 with max_i |omega_i| dt / n <= max_angle
// (0: no limit), and, after a previous fluid step of previous_dt (0: none), at least
// dt / (2 previous_dt), so that the BDF2 step ratio never exceeds 2 when the speeds drop (the
// variable-step BDF2 is zero-stable only below 1 + sqrt(2)). Any consistent time unit, omega in
// rad per that unit. Ratios within 1e-9 of a whole number round down, so round-off in the speeds
// does not add a sub-step. Throws std::invalid_argument beyond 100000 sub-steps.
int fluid_sub_steps(std::span<const double> rotor_speed, double dt, double max_angle_deg, double previous_dt = 0.0);

// The most ranks a mesh of `cells` feeds: two blocks of the decomposition's unit
// (cfd::decomposition_block_size of the flow's solver settings, 2048 cells) a rank, and at least 1.
int most_ranks_for(std::size_t cells, const ResolvedOptions& options);
// Refuses (ConfigError naming the mesh folder, its cell count and most_ranks_for) a rank count
// below 1 or above what the mesh feeds.
void check_rank_count(std::size_t cells, int ranks, const ResolvedOptions& options);

// One physical step at a time; what the fluid service's Fidelity interface calls.
class ResolvedFlow {
 public:
  // Collective over `ranks` (above); MPI_COMM_NULL or a one-rank communicator: the plain solver.
  ResolvedFlow(const Vehicle& vehicle, const Scenario& scenario, const ResolvedOptions& options,
               MPI_Comm ranks = MPI_COMM_NULL);
  ~ResolvedFlow();

  // Holds the vehicle still and spins the rotors up to speed_rad_s (release, above).
  void spin_up(double speed_rad_s, double duration_s, double dt_s);
  // Advances the flow by the bus step dt (in fluid sub-steps: above) with the vehicle's motion
  // and the rotor speeds [rad/s] held over it, and returns the wall pressure loads at its end:
  // the total, and each rotor's blades and hub apart (resolved/load_split.hpp), from one pass.
  WallLoads step(const fluid::BodyMotion& motion, std::span<const double> rotor_speed_rad_s, double dt_s);
  // Loads of the current flow (motion only rotates the forces into world axes).
  WallLoads loads(const Eigen::Quaterniond& orientation) const;

  // The flow to a binary file and back, for checkpoints (resolved/flow_checkpoint.hpp);
  // restore refuses a file of another mesh. Over ranks, rank 0 writes and reads the file (the
  // path is ignored on the others).
  void save(const std::string& path) const;
  void restore(const std::string& path);

  // The last bus step's inner iterations (over its sub-steps), and the flight steps' summary
  // since construction or restore (not the spin-up's).
  const StepConvergence& last_step() const { return last_; }
  const ConvergenceSummary& summary() const { return summary_; }
  int last_inner_iterations() const { return last_.inner_iterations; }
  double last_residual_initial() const { return last_.residual_initial; }
  double last_residual_final() const { return last_.residual_final; }
  double last_interface_update_s() const { return last_.interface_update_s; }  // [s] wall
  std::size_t cell_count() const;
  double time_s() const;

  // Study tools, one rank only (std::logic_error on more): every face of the walls that the
  // loads give to the fuselage (the airframe: resolved/load_split.hpp), its centroid [m] and the
  // force of its gauge pressure (p - p_inf) [N], body frame, in the walls' face order; their sum
  // is the fuselage force of loads(). The solver and its mesh (in L, body axes), for a study's
  // own look at the field.
  std::vector<WallFaceForce> airframe_face_forces() const;
  // With ResolvedOptions::steady, one rank: `iterations` pseudo-time iterations of the steady
  // flow about the vehicle moving with `motion` (body frame at rest, rotors stopped), exactly
  // that many (no early stop); the report's residuals are the density residual's RMS.
  cfd::IterationReport iterate_steady(const fluid::BodyMotion& motion, int iterations);
  // One rank: the flow's perturbation from the fluid at rest rescaled to a free stream `ratio`
  // times as fast (velocity by ratio, pressure and density perturbations by ratio^2: the
  // low-Mach scaling), e.g. a converged flow at one speed as the initial guess at another.
  void rescale_speed(double ratio);
  const cfd::Solver& solver_on_one_rank() const;
  const cfd::Mesh& mesh_on_one_rank() const;
  const ReferenceScales& scales() const { return scales_; }

 private:
  struct Parts;  // the manifest, the sliding mesh, the solver, the walls (resolved_flow.cpp)
  void write_snapshot_if_due();
  // What a spin-up progress line says beside the step count.
  std::string spin_up_detail(double speed_rad_s, double lift_N) const;
  void log_step(const fluid::AeroLoads& loads) const;
  std::string residual_shares_text() const;

  std::unique_ptr<Parts> parts_;
  ResolvedOptions options_;
  ReferenceScales scales_;
  long steps_ = 0;            // flight steps computed (not the spin-up's)
  bool spinning_up_ = false;
  StepConvergence last_;
  ConvergenceSummary summary_;
  double last_sub_step_ = 0.0;  // [L/c] the solver's last step (its BDF2 previous_dt), 0 before the first
};

}  // namespace flight::resolved
