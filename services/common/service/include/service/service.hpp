#pragma once
// What every service main shares: the command line (bus, scenario, vehicle, timeouts), the
// run wrapper that turns errors into one clear line and a distinct exit code, stop signals,
// and the per-service statistics file that the benchmarks read.

#include "bus/bus.hpp"
#include "bus/lockstep.hpp"
#include "service/checkpoint.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

namespace flight::service {

struct ServiceOptions {
  bus::BusOptions bus = bus::BusOptions::from_environment();
  std::string scenario_path;
  std::string vehicle_path;
  std::string autopilot_path;
  std::string rotor_plant_path;    // rig K_T, K_A, hover speed (flight/rotor_plant.hpp); "" = bemt's
  std::string fidelity = "bemt";
  double end_time_s = -1.0;        // [s] overrides the scenario's end time when >= 0
  int observers = 0;               // extra subscribers (the recorder) every writer waits for
  bus::RoleTimeouts timeouts;
  std::string stats_path;          // where to write this service's statistics JSON ("" = none)
  CheckpointOptions checkpoint;    // service/checkpoint.hpp
};

// Adds the shared flags; defaults come from the environment and the project's files.
void add_service_flags(CLI::App& app, ServiceOptions& options);

// Exit codes: 0 clean end, 2 bad configuration, 3 lock-step failure (a role died, fell
// silent, or sent a gap), 4 DDS failure, 1 anything else.
enum ExitCode : int { exit_ok = 0, exit_other = 1, exit_config = 2, exit_lockstep = 3, exit_bus = 4 };

// Runs body, printing "<role>: error: <what>" on failure and returning the exit code.
int run(const std::string& role, const std::function<void()>& body);

// The whole main() of a lock-step service: parses the shared flags, creates the participant
// and runs body(options, participant) through run(). SIGINT/SIGTERM set stop_requested()
// when install_stop_handlers is true (dynamics: it ends the flight at its next step);
// add_flags adds a service's own flags (the fluid's CFD options).
int service_main(int argc, char** argv, const std::string& role, const std::string& description,
                 const std::function<void(const ServiceOptions&, bus::Participant&)>& body,
                 bool stop_handlers = false, const std::function<void(CLI::App&)>& add_flags = {});

// Set by SIGINT/SIGTERM after install_stop_handlers().
void install_stop_handlers();
bool stop_requested();

// Wall-clock statistics of one service (never part of the flight's numbers).
class Stats {
 public:
  void begin_compute() { compute_start_ = std::chrono::steady_clock::now(); }
  void end_compute() { compute_ += std::chrono::steady_clock::now() - compute_start_; ++steps_; }
  void write(const std::string& path, const std::string& role) const;
  double compute_seconds() const { return std::chrono::duration<double>(compute_).count(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point compute_start_;
  std::chrono::steady_clock::duration compute_{};
  std::uint64_t steps_ = 0;
};

// Writes a JSON document to path through a temporary file and a rename, so a reader never
// sees half a file; throws std::runtime_error naming the file when it cannot be written.
void write_json_atomically(const std::string& path, const nlohmann::json& document);

// The default location of a project file (scenarios/turn.json, vehicles/sd03.json, ...).
std::string project_file(const std::string& relative);

// A short hash of files' contents (FNV-1a, hex), for RunInfo.config_hash.
std::string hash_files(const std::vector<std::string>& paths);

}  // namespace flight::service
