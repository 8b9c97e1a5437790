#pragma once
// Rig mode (issue 4 item 7): the vehicle held fixed, its rotors spinning at prescribed speeds
// (optionally in a prescribed free stream, after an optional linear ramp from rest), the
// resolved CFD run until the loads have settled: until the limit that every rotor's
// revolution-mean thrust and torque approach is known to a tolerance (resolved/settling.hpp,
// issue 10 item 5), or a cap. Then each rotor's settled thrust and shaft torque (that limit),
// their uncertainty, the last revolution's means, the blades' part apart from the hub's, and
// the coefficients. Two speeds give the propeller's K_T = dT/dOmega and K_A = dQ/dOmega (paper
// ref. [27]), the slopes that the autopilot's gain design and the bemt fidelity use.
#include "resolved/resolved_flow.hpp"
#include "resolved/settling.hpp"

#include <Eigen/Core>
#include <mpi.h>

#include <string>
#include <vector>

namespace flight::rig {

struct RigOptions {
  std::string vehicle_path;
  std::string scenario_path;                               // air density and time step
  double time_step_s = 0.0;                                // [s] physical step; 0: the scenario's
  double ramp_s = 0.0;                                     // [s] speed ramped linearly from rest; 0: impulsive
  resolved::ResolvedOptions resolved;                 // mesh, inner iterations, CFL
  std::vector<double> speeds_rad_s{209.7};                 // one run per speed, every rotor at it
  Eigen::Vector3d free_stream_m_s = Eigen::Vector3d::Zero();  // [m/s] body axes, air past the held vehicle
  double max_time_s = 1.0;                                 // [s] per speed after the ramp, if not settled before
  int max_revolutions = 200;                               // [-] per speed after the ramp, if not settled before
  resolved::SettlingOptions settling;                      // tolerance of the limits (1 %) and the fit
  int min_revolutions = 3;                                 // [-] before settling is judged
  int fixed_revolutions = 0;                               // [-] > 0: exactly this many, settled or not
  // Studies from a developed flow: each run starts from this flow file (ResolvedFlow::save of
  // the same mesh, e.g. a settled run's save_flow_path) instead of rest, and writes its final
  // flow to save_flow_path (one speed only). "" = neither.
  std::string start_flow_path;
  std::string save_flow_path;
  // Checkpoints (one speed only, one rank): after every revolution the flow goes to
  // checkpoint_path + ".flow0" or ".flow1" by turns, then checkpoint_path (JSON, written
  // atomically) names it with the run's step count and every revolution mean so far. A run that
  // finds checkpoint_path continues from it (no ramp, no start flow) as the uninterrupted run
  // would, revolution means and limits to the bit; a finished run's checkpoint just gives its
  // result again. The inner-iteration summary and the wall times are those since the resume.
  std::string checkpoint_path;
  MPI_Comm ranks = MPI_COMM_NULL;                          // the flow's MPI ranks (resolved/ranks.hpp); null: one
};

// A load's limit over the revolutions (resolved/settling.hpp) and its last revolution's mean.
struct SettledLoad {
  double value = 0.0;        // the fitted limit (the last revolution's mean when there is no fit)
  double uncertainty = 0.0;  // [same unit] of value; infinite when there is no fit
  double last = 0.0;         // mean over the last revolution
  bool settled = false;      // uncertainty within the tolerance
};

struct RotorMeans {
  double thrust_N = 0.0;         // [N] settled thrust along the rotor axis (thrust.value): blades and hub
  double shaft_torque_Nm = 0.0;  // [N m] settled torque resisting the spin (torque.value): blades and hub
  SettledLoad thrust, torque;            // [N], [N m] blades and hub, as the flight sees the rotor
  SettledLoad blade_thrust, blade_torque;  // [N], [N m] the blades alone (hub: the difference)
  double thrust_coefficient = 0.0;  // C_T = T / (rho n^2 D^4), n in rev/s, of thrust_N
  double torque_coefficient = 0.0;  // C_Q = Q / (rho n^2 D^5), of shaft_torque_Nm
};

struct RigRun {
  double speed_rad_s = 0.0;
  double simulated_s = 0.0;        // [s] of physical time
  double time_step_s = 0.0;        // [s]
  double ramp_s = 0.0;             // [s] of ramp before the revolutions counted
  int revolutions = 0;             // [-] after the ramp
  bool settled = false;            // every rotor's thrust and torque limits known to the tolerance
  std::string stop;                // why the run ended: settled, revolutions (fixed), revolution cap, time cap
  double last_change = 0.0;        // [-] change of rotor 0's mean thrust from the revolution before
  std::vector<RotorMeans> rotors;
  std::vector<double> revolution_mean_thrust_N;    // [N] rotor 0, per revolution (convergence history)
  std::vector<double> revolution_mean_torque_Nm;  // [N m] rotor 0, per revolution
  resolved::ConvergenceSummary inner;              // the inner iterations of every bus step of the run
  int sub_steps_per_step = 1;                      // [-] fluid steps per bus step at this speed
};

struct RigResult {
  std::vector<RigRun> runs;
  // From the first and last speed (when two or more): mean over rotors of dT/dOmega, dQ/dOmega
  // of the settled thrust and torque.
  double thrust_per_speed_N_per_rad_s = 0.0;   // K_T
  double torque_per_speed_Nm_per_rad_s = 0.0;  // K_A
};

// Collective over options.ranks (every rank the same options; the result the same on every
// rank); rank 0 alone logs.
RigResult run_rig(const RigOptions& options);

}  // namespace flight::rig
