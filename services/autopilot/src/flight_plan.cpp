#include "autopilot/flight_plan.hpp"

#include <cmath>

namespace autopilot {

Phase initial_phase(const flight::FlightPlan& plan) {
  return plan.kind == flight::FlightPlan::Kind::hover ? Phase::hold : Phase::accelerate;
}

Phase next_phase(const flight::FlightPlan& plan, Phase current, double forward_speed_m_s,
                 double heading_change_rad) {
  switch (current) {
    case Phase::accelerate:
      return std::abs(forward_speed_m_s - plan.target_speed_m_s) < plan.speed_tolerance_m_s
                 ? Phase::turn
                 : Phase::accelerate;
    case Phase::turn:
      return std::abs(heading_change_rad) >= plan.turn_heading_rad ? Phase::straight : Phase::turn;
    case Phase::straight:
    case Phase::hold:
      return current;
  }
  return current;
}

double phase_roll_target(const flight::FlightPlan& plan, Phase phase) {
  return phase == Phase::turn ? plan.bank_rad : 0.0;
}

}  // namespace autopilot
