#pragma once
// The flight plan's phases (DESIGN.md section 6, the paper's section 3.3), numbered as the
// AutopilotStatus.phase of idl/flight.idl.
//   turn plan:  accelerate --(|v - v_target| < tolerance)--> turn
//               turn --(|heading change| >= turn_heading)--> straight
//   hover plan: hold (position, altitude and heading of the first sample)

#include <flight/scenario.hpp>

#include <cstdint>

namespace autopilot {

enum class Phase : std::uint32_t { accelerate = 0, turn = 1, straight = 2, hold = 3 };

Phase initial_phase(const flight::FlightPlan& plan);

// The phase after this step's measurements: forward speed [m/s] (horizontal, along the
// heading) and heading change [rad] since the turn began (signed, yaw convention).
Phase next_phase(const flight::FlightPlan& plan, Phase current, double forward_speed_m_s,
                 double heading_change_rad);

// Target roll [rad] of a phase (the hold phase's roll comes from its lateral speed loop).
double phase_roll_target(const flight::FlightPlan& plan, Phase phase);

}  // namespace autopilot
