#pragma once
// Deterministic, non-trivial messages for the bus tests.
#include "flight/messages.hpp"

namespace flight::test {

inline msg::VehicleState sample_state(std::uint64_t step) {
  msg::VehicleState m;
  m.step = step;
  m.time = 1e-3 * static_cast<double>(step);
  for (int i = 0; i < 3; ++i) {
    m.position[i] = 0.1 * i + static_cast<double>(step);
    m.velocity[i] = -1.5 * i + 1e-7 * static_cast<double>(step);
    m.angular_velocity[i] = 0.25 * i;
    m.acceleration[i] = 9.81 / (i + 1);
    m.angular_acceleration[i] = -0.5 * i;
  }
  m.orientation = {0.9, 0.1, -0.3, 0.2};
  m.last = step % 2 == 1;
  return m;
}

inline msg::BodyLoads sample_loads(std::uint64_t step) {
  msg::BodyLoads m;
  m.step = step;
  m.time = 2e-3 * static_cast<double>(step);
  for (int r = 0; r < 8; ++r) {
    for (int i = 0; i < 3; ++i) {
      m.rotor_force[r][i] = 100.0 * r + i + 0.5;
      m.rotor_torque[r][i] = -10.0 * r + i;
    }
    m.rotor_thrust[r] = 490.0 + r;
    m.rotor_shaft_torque[r] = 30.0 - r;
  }
  m.force = {1.0, 3924.0, -2.0};
  m.torque = {0.1, 0.2, 0.3};
  return m;
}

inline msg::RunInfo sample_run_info() {
  msg::RunInfo m;
  m.run_id = "run-1234";
  m.scenario = "turn";
  m.vehicle = "sd03_like";
  m.fidelity = "bemt";
  m.config_hash = "abc";  // odd lengths exercise the string padding
  m.time_step = 1e-3;
  m.end_time = 20.0;
  m.step_count = 20000;
  return m;
}

}  // namespace flight::test
