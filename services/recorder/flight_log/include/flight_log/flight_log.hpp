#pragma once
// The flight log: what one flown step is made of, and the flight's summary (summary.json) made
// from the steps. The monitor builds it live from the bus, the report from a recording; both
// feed the same StepRecords to the same rules here, so they give one flight one summary.
// No DDS and no files of its own: the callers write what summary_json() returns.
//   in:  StepRecord per step (VehicleState, RotorCommand, AutopilotStatus if published, BodyLoads)
//   out: the status the log uses (the autopilot's, or one derived from the state), the
//        trajectory samples of analysis::summarize, and the summary document
#include "analysis/flight_summary.hpp"
#include "flight/messages.hpp"
#include "flight/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>

namespace flight::flight_log {

// One lock-step step k as observed.
struct StepRecord {
  msg::VehicleState state;
  msg::RotorCommand command;
  std::optional<msg::AutopilotStatus> status;  // none: the autopilot publishes no AutopilotStatus
  msg::BodyLoads loads;
};

// What the log can tell of the autopilot from the state alone (an external autopilot that
// publishes no AutopilotStatus): attitude, forward speed, and phase 1 (turn) while |roll|
// exceeds half the plan's bank.
msg::AutopilotStatus status_from_state(const msg::VehicleState& state, double bank_rad);

// The status a step is logged and summarised with: the autopilot's if it published one,
// else status_from_state.
msg::AutopilotStatus status_of(const StepRecord& step, double bank_rad);

// The sample of a step: its trajectory from the state and the status, its attitude (the
// state's Euler angles) and forces from the state and the loads (turn_forces.hpp).
analysis::TrajectorySample trajectory_sample(const msg::VehicleState& state, const msg::AutopilotStatus& status,
                                             const msg::BodyLoads& loads);

// The summary's inputs from the scenario's flight plan and the vehicle's mass [kg].
analysis::SummaryInputs summary_inputs(const Scenario& scenario, double mass_kg);

// What the summary says of the flight besides the paper's numbers.
struct FlightIdentity {
  std::optional<msg::RunInfo> run_info;  // the flight's RunInfo, when observed
  std::uint64_t steps = 0;               // [-] the last step flown (steps 0 .. steps)
  double flight_time_s = 0.0;            // [s] time of the last step
  bool autopilot_status = false;         // the autopilot published AutopilotStatus and it was used
};

// The summary.json document: the flight's identity and the paper's numbers. Callers add what
// only they know (the monitor its wall time, the report the recording and the paper's values).
nlohmann::json summary_json(const FlightIdentity& flight, const analysis::FlightSummary& summary);

// summary.json's "force_balance": the balance's numbers, its shortfall's terms, and the fitted
// radius over the theory's as the product of a speed, a force and a path factor.
nlohmann::json force_balance_json(const analysis::TurnForceBalance& balance, double fitted_radius_m,
                                  double theory_radius_m);

// [%] value over reference, 0 when either is not positive (no fitted radius).
double percent_over(double value, double reference);

}  // namespace flight::flight_log
