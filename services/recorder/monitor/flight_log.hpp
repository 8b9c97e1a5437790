#pragma once
// The flight monitor: an observer of the lock-step that writes the flight's time history
// (history.csv), shows progress with an estimate of the time left, and at the end writes
// summary.json with the paper's numbers. It never publishes, so it cannot change a flight.
//   in: RunInfo (latched), VehicleState, RotorCommand, AutopilotStatus, BodyLoads, FluidStatus
#include "service/service.hpp"

#include "analysis/flight_summary.hpp"

#include <fstream>
#include <string>

namespace flight::monitor {

struct MonitorOptions {
  service::ServiceOptions service;
  std::string out_dir = "flights/latest";
  bool progress = true;
  // An external autopilot need not publish AutopilotStatus; the monitor then derives the
  // attitude and speed from VehicleState and takes the banked section as the turn.
  bool autopilot_status = true;
};

// One row per step; wall-clock figures are kept out so that two runs compare byte for byte.
class HistoryWriter {
 public:
  explicit HistoryWriter(const std::string& path);
  // Continues the unfinished history of a flight resumed from a checkpoint: keeps the first
  // `bytes` of PATH.partial (the header and the rows before the checkpoint's step).
  HistoryWriter(const std::string& path, std::uint64_t bytes);
  // Bytes written so far, all of them handed to the operating system (kill -9 keeps them).
  std::uint64_t flush();
  void write(const msg::VehicleState& state, const msg::RotorCommand& command,
             const msg::AutopilotStatus& status, const msg::BodyLoads& loads);
  void close();

 private:
  std::string path_, temp_path_;
  std::ofstream out_;
};

analysis::TrajectorySample trajectory_sample(const msg::VehicleState& state,
                                             const msg::AutopilotStatus& status);

// What the monitor can tell of the autopilot from the state alone (no AutopilotStatus):
// attitude, forward speed, and phase 1 (turn) while |roll| exceeds half the plan's bank.
msg::AutopilotStatus status_from_state(const msg::VehicleState& state, double bank_rad);

// Runs the monitor to the flight's last step; returns the summary it wrote.
analysis::FlightSummary run(const MonitorOptions& options, bus::Participant& participant);

}  // namespace flight::monitor
