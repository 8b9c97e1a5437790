#pragma once
// What every service main shares: the command line (bus, scenario, vehicle, timeouts), the
// run wrapper that turns errors into one clear line and a distinct exit code, stop signals,
// and the per-service statistics file that the benchmarks read.

#include "flight/file_sync.hpp"
#include "bus/bus.hpp"
#include "bus/lockstep.hpp"
#include "service/checkpoint.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace flight::service {

struct ServiceOptions {
  bus::BusOptions bus = bus::BusOptions::from_environment();
  std::string scenario_path;
  std::string vehicle_path;
  std::string autopilot_path;
  std::string rotor_plant_path;    // rig K_T, K_A, hover speed (flight/rotor_plant.hpp); "" = bemt's
  std::string fidelity = "bemt";
  double end_time_s = -1.0;        // [s] overrides the scenario's end time when >= 0
  int observers = 0;               // extra subscribers of the step topics every writer waits for
  int status_observers = -1;       // subscribers of the status topics; -1: as many as observers
  int status_observer_count() const { return status_observers < 0 ? observers : status_observers; }
  bus::RoleTimeouts timeouts;
  std::string stats_path;          // where to write this service's statistics JSON ("" = none)
  CheckpointOptions checkpoint;    // service/checkpoint.hpp
};

// Adds the shared flags; defaults come from the environment and the project's files.
void add_service_flags(CLI::App& app, ServiceOptions& options);

// Exit codes: 0 clean end, 2 bad configuration (a file or a flag), 3 lock-step failure (a
// role died, fell silent, or sent a gap), 4 DDS failure, 1 anything else (a file that cannot
// be written, say); 128 + the signal (130 SIGINT, 143 SIGTERM) after a stop signal, once the
// flight has ended cleanly at its last step.
enum ExitCode : int { exit_ok = 0, exit_other = 1, exit_config = 2, exit_lockstep = 3, exit_bus = 4 };

// Runs body, printing "<role>: error: <what>" on failure and returning the exit code; after a
// stop signal (stop_signal()), a clean end returns 128 + the signal and says so.
int run(const std::string& role, const std::function<void()>& body);

// The whole main() of a lock-step service: parses the shared flags (a bad flag or scenario is
// exit_config), installs the stop handlers (install_stop_handlers), creates the participant
// and runs body(options, participant) through run(). add_flags adds a service's own flags (the
// fluid's CFD options). --check reads the files and flags (scenario, vehicle, and what check
// reads: the autopilot's gains, say) and exits without joining a flight, so that flight.sh
// refuses a bad flight before it starts anyone.
// instead_of_joining, when given, runs once the flags are parsed and the stop handlers are
// installed, before the participant is made: a code it returns is the program's, and the
// program never joins the bus (the fluid's relaunch under mpirun, and its compute-only ranks);
// nullopt goes on as usual. Its errors end the program as body's do.
int service_main(int argc, char** argv, const std::string& role, const std::string& description,
                 const std::function<void(const ServiceOptions&, bus::Participant&)>& body,
                 const std::function<void(CLI::App&)>& add_flags = {},
                 const std::function<void(const ServiceOptions&)>& check = {},
                 const std::function<std::optional<int>(const ServiceOptions&)>& instead_of_joining = {});

// Stop signals. SIGINT and SIGTERM (Ctrl-C sends SIGINT to every process of the terminal's
// process group) only set stop_signal(): the dynamics role ends the flight at its next step
// (the state marked last), every other role flies that step to its end and exits, so history,
// recording and summary are complete. Should the flight not end within stop_grace (it never
// began: a role is missing or still spinning up), the role exits with 128 + the signal.
struct StopOptions {
  std::string role;
  std::chrono::milliseconds grace{std::chrono::seconds(25)};
};
// The grace for these timeouts: two steps and a margin (the flight ends one step after the
// signal, and the producers answer that step).
std::chrono::milliseconds stop_grace(const bus::RoleTimeouts& timeouts);
// Without a role, no grace watchdog (the recorder and replay end by themselves).
void install_stop_handlers(const StopOptions& options = {});
bool stop_requested();
int stop_signal();                  // the first stop signal received (SIGINT, SIGTERM), or 0
std::string signal_name(int signal);  // "SIGINT"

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

// Writes a JSON document to path through a temporary file (path.tmp) that is written, checked,
// fsynced and closed before it is renamed into place, so a reader never sees half a file and a
// full disk never replaces a good file with an empty one; throws std::runtime_error naming the
// file and the system's reason ("No space left on device") when it cannot be written, and
// leaves no temporary file behind.
void write_json_atomically(const std::string& path, const nlohmann::json& document);
using flight::sync_file;             // flight/file_sync.hpp
using flight::write_file_atomically;  // flight/file_sync.hpp

// Flag checks shared by the services (CLI11 validators): a finite number of seconds in
// (0, max_s]; the message names what was expected.
CLI::Validator seconds_at_most(double max_s);
// The longest flight a scenario may fly (flight/scenario.hpp: end_time_s).
constexpr double longest_flight_s = 3600.0;

// The default location of a project file (scenarios/turn.json, vehicles/sd03.json, ...).
std::string project_file(const std::string& relative);

// A short hash of files' contents (FNV-1a, hex), for RunInfo.config_hash.
std::string hash_files(const std::vector<std::string>& paths);

}  // namespace flight::service
