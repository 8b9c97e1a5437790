#pragma once
// A flight scenario (scenarios/*.json): the time step, the end, the air, the start, and the
// flight plan the autopilot follows (the paper's section 3.3, or a hover).

#include <Eigen/Core>

#include <string>

namespace flight {

struct FlightPlan {
  enum class Kind { turn, hover };
  Kind kind = Kind::turn;
  double target_speed_m_s = 0.0;     // [m/s] forward speed to reach (0 for hover)
  double speed_tolerance_m_s = 0.0;  // [m/s] the turn starts once |v - target| is below this
  double bank_rad = 0.0;             // [rad] target roll during the turn (> 0: right turn, towards +z)
  double turn_heading_rad = 0.0;     // [rad] heading change after which the vehicle levels out
  double pitch_limit_rad = 0.0;      // [rad] |target pitch| limit
};

struct Scenario {
  std::string name;
  std::string source_file;
  double time_step_s = 0.0;                 // [s] physical time step of the lock-step
  double end_time_s = 0.0;                  // [s]
  double air_density_kg_m3 = 1.2;           // [kg/m^3]
  double gravity_m_s2 = 9.80665;            // [m/s^2]
  Eigen::Vector3d initial_position_m = Eigen::Vector3d::Zero();  // [m] world
  FlightPlan plan;

  // Number of steps from t = 0 to end_time_s.
  unsigned long long step_count() const;
};

// Reads and validates a scenario file; throws ConfigError naming file, key and expectation.
Scenario load_scenario(const std::string& path);

}  // namespace flight
