#pragma once
// The autopilot's design parameters (deploy/autopilot.json). Tunables are data (STYLE.md 4):
// every parameter has a default, a range, a unit and a description, kept in one table in
// config.cpp; the JSON file repeats them beside each value so that it documents itself, and
// the loader refuses a file whose documented default/min/max/unit disagree with the table,
// an unknown key, a wrong type or a value out of range, naming the file and the key.
//
// File shape:
//   { "description": "...",
//     "parameters": { "<name>": {"value": v, "default": d, "min": lo, "max": hi,
//                                "unit": "rad/s", "description": "..."}, ... },
//     "overrides": { "<loop>": {"kp": ..., "ki": ..., "kd": ...}, ... } }   (optional)
// A parameter left out takes its default; inside an entry only "value" is required.
// Loops that can be overridden: roll_rate, pitch_rate, yaw_rate, vertical_speed,
// forward_speed, lateral_speed (kp, ki, kd) and roll_angle, pitch_angle, yaw_angle,
// altitude, position (kp only).

#include <flight/json_config.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace autopilot {

// Closed-loop design of a loop whose plant is b/s under PI control:
// s^2 + 2 zeta wn s + wn^2.
struct LoopDesign {
  double bandwidth_rad_s = 0.0;  // [rad/s] natural frequency wn
  double damping = 0.0;          // [-] zeta
};

struct GainOverride {
  std::optional<double> kp, ki, kd;
};

// Values come from default_autopilot_config() or a file; the zero initialisers are not
// defaults (the parameter table in config.cpp is the one place defaults live).
struct AutopilotConfig {
  LoopDesign roll_rate;
  LoopDesign pitch_rate;
  LoopDesign yaw_rate;
  LoopDesign vertical_speed;
  double speed_damping = 0.0;                  // [-] forward and lateral speed loops
  double bandwidth_separation = 0.0;           // [-] inner / outer bandwidth of each cascade
  double rate_setpoint_weight = 0.0;           // [-] beta of the rate PIDs
  double speed_setpoint_weight = 0.0;          // [-] beta of the speed PIDs (vertical, forward, lateral)
  double derivative_filter_time_s = 0.0;       // [s] used only where kd != 0
  double max_body_rate_rad_s = 0.0;            // [rad/s] |target body rate|
  double max_vertical_speed_m_s = 0.0;         // [m/s] |target v_y|
  double max_hold_speed_m_s = 0.0;             // [m/s] horizontal speed limit of position hold
  double max_attitude_handling_rad_s = 0.0;    // [rad/s] |aileron|, |elevator|, |rudder|
  double min_turn_speed_m_s = 0.0;             // [m/s] floor of v in the coordinated rate g tan(roll) / v
  std::map<std::string, GainOverride> overrides;  // loop name -> explicit gains
};

// Every parameter at its default, no overrides.
AutopilotConfig default_autopilot_config();

// Reads deploy/autopilot.json (or any file of that shape); throws flight::ConfigError.
AutopilotConfig load_autopilot_config(const std::string& path);
AutopilotConfig parse_autopilot_config(flight::ConfigNode root);

// The whole documented file with every default (what deploy/autopilot.json holds).
nlohmann::ordered_json default_autopilot_config_document();

}  // namespace autopilot
