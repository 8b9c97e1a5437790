#include "autopilot/pid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autopilot {

Pid::Pid(const PidSettings& settings, double dt_s) : settings_(settings), dt_s_(dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("Pid: the time step must be > 0 s");
  if (!(settings.output_min < settings.output_max))
    throw std::invalid_argument("Pid: output_min must be below output_max");
  if (settings.derivative_filter_time_s < 0.0)
    throw std::invalid_argument("Pid: the derivative filter time must be >= 0 s");
  // Exact discretisation of d' = (raw - d) / tau with raw held over the step.
  derivative_filter_pole_ = settings.derivative_filter_time_s > 0.0
                                ? std::exp(-dt_s / settings.derivative_filter_time_s)
                                : 0.0;
}

double Pid::update(PidState& state, double setpoint, double measurement) const {
  const PidGains& g = settings_.gains;
  const double error = setpoint - measurement;

  const double raw_derivative =
      state.has_previous ? (measurement - state.previous_measurement) / dt_s_ : 0.0;
  state.filtered_derivative = derivative_filter_pole_ * state.filtered_derivative +
                              (1.0 - derivative_filter_pole_) * raw_derivative;
  state.previous_measurement = measurement;
  state.has_previous = true;

  const double proportional = g.kp * (settings_.setpoint_weight * setpoint - measurement);
  const double derivative = -g.kd * state.filtered_derivative;
  const double integral_step = g.ki * error * dt_s_;
  const double before = state.integral_term;
  const double candidate = before + integral_step;
  const double others = proportional + derivative;

  // Conditional integration: integrate, but never past the point where the output reaches
  // the limit it is moving towards, and not at all towards a limit a later stage reported.
  if (integral_step > 0.0) {
    const double room = settings_.output_max - others;  // integral that just saturates
    state.integral_term = state.external_limit > 0 ? before : std::clamp(room, before, candidate);
  } else if (integral_step < 0.0) {
    const double room = settings_.output_min - others;
    state.integral_term = state.external_limit < 0 ? before : std::clamp(room, candidate, before);
  }
  state.external_limit = 0;

  const double output = others + state.integral_term;
  return std::clamp(output, settings_.output_min, settings_.output_max);
}

void Pid::note_applied(PidState& state, double commanded, double applied) {
  state.external_limit = applied < commanded ? 1 : (applied > commanded ? -1 : 0);
}

}  // namespace autopilot
