#pragma once
// A discrete PID controller at the lock-step dt (paper eq. 7-8), with
//  - output saturation to [output_min, output_max];
//  - anti-windup by CONDITIONAL INTEGRATION (clamping): the integrator moves at most until
//    the output reaches the limit it is moving towards, never further into saturation, and
//    not at all towards a limit that a later stage (the mixer) reported hitting the step
//    before;
//  - derivative ON THE MEASUREMENT (no derivative kick on set-point steps), low-pass
//    filtered with a first-order filter of time constant derivative_filter_time_s;
//  - a proportional set-point weight beta: P = kp * (beta * r - y). beta = 1 is the paper's
//    error form; beta = 0 removes the closed-loop zero (no overshoot beyond the poles').
// Plain double arithmetic, no clock: the same inputs give the same outputs bit for bit.
// The controller is const; everything that changes lives in PidState (saved with the
// autopilot's state).

namespace autopilot {

struct PidGains {
  double kp = 0.0;  // [output / input]
  double ki = 0.0;  // [output / (input s)]
  double kd = 0.0;  // [output s / input]
};

struct PidSettings {
  PidGains gains;
  double setpoint_weight = 1.0;            // [-] beta of the proportional term
  double output_min = -1e300;              // [output units]
  double output_max = 1e300;               // [output units]
  double derivative_filter_time_s = 0.0;   // [s] 0: unfiltered difference
};

// Everything a PID remembers between steps.
struct PidState {
  double integral_term = 0.0;         // [output units] ki * integral of the error
  double previous_measurement = 0.0;  // [input units]
  double filtered_derivative = 0.0;   // [input units / s] of the measurement
  bool has_previous = false;          // false until the first update
  int external_limit = 0;             // [-] +1/-1: a later stage cut the output from above/below
};

class Pid {
 public:
  Pid() = default;
  Pid(const PidSettings& settings, double dt_s);

  // One step: returns the saturated output for set-point r and measurement y, held over
  // the next dt. The integral uses the error of this step (backward rectangle).
  double update(PidState& state, double setpoint, double measurement) const;

  // Tells the PID that a later stage applied `applied` instead of its `commanded` output,
  // so that the next step does not integrate further in that direction.
  static void note_applied(PidState& state, double commanded, double applied);

  const PidSettings& settings() const { return settings_; }

 private:
  PidSettings settings_;
  double dt_s_ = 1e-3;                 // [s]
  double derivative_filter_pole_ = 0;  // [-] exp(-dt / tau): the filter's discrete pole
};

}  // namespace autopilot
