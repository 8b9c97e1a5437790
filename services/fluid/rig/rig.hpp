#pragma once
// Rig mode (issue 4 item 7): the vehicle held fixed, its rotors spinning at prescribed speeds
// (optionally in a prescribed free stream), the resolved CFD run until the loads are periodic;
// then each rotor's mean thrust and shaft torque over the last revolution and their
// coefficients. Two speeds give the propeller's K_T = dT/dOmega and K_A = dQ/dOmega (paper
// ref. [27]), the slopes that the autopilot's gain design and the bemt fidelity use.
#include "resolved/resolved_flow.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace flight::rig {

struct RigOptions {
  std::string vehicle_path;
  std::string scenario_path;                               // air density and time step
  resolved::ResolvedOptions resolved;                 // mesh, inner iterations, CFL
  std::vector<double> speeds_rad_s{209.7};                 // one run per speed, every rotor at it
  Eigen::Vector3d free_stream_m_s = Eigen::Vector3d::Zero();  // [m/s] body axes, air past the held vehicle
  double max_time_s = 1.0;                                 // [s] per speed, if the loads are not periodic before
  double periodic_tolerance = 0.01;                        // [-] change of a revolution's mean thrust, 3 in a row
  int min_revolutions = 3;                                 // [-] before periodicity is judged
  int fixed_revolutions = 0;                               // [-] > 0: exactly this many, periodic or not
};

struct RotorMeans {
  double thrust_N = 0.0;         // [N] mean over the last revolution, along the rotor axis
  double shaft_torque_Nm = 0.0;  // [N m] resisting the spin
  double thrust_coefficient = 0.0;  // C_T = T / (rho n^2 D^4), n in rev/s
  double torque_coefficient = 0.0;  // C_Q = Q / (rho n^2 D^5)
};

struct RigRun {
  double speed_rad_s = 0.0;
  double simulated_s = 0.0;        // [s] of physical time
  int revolutions = 0;
  bool periodic = false;           // the mean thrust changed by less than the tolerance for 3 revolutions
  double last_change = 0.0;        // [-] that change
  std::vector<RotorMeans> rotors;
  std::vector<double> revolution_mean_thrust_N;  // [N] rotor 0, per revolution (convergence history)
  resolved::ConvergenceSummary inner;            // the inner iterations of every bus step of the run
  int sub_steps_per_step = 1;                    // [-] fluid steps per bus step at this speed
};

struct RigResult {
  std::vector<RigRun> runs;
  // From the first and last speed (when two or more): mean over rotors of dT/dOmega, dQ/dOmega.
  double thrust_per_speed_N_per_rad_s = 0.0;   // K_T
  double torque_per_speed_Nm_per_rad_s = 0.0;  // K_A
};

RigResult run_rig(const RigOptions& options);

}  // namespace flight::rig
