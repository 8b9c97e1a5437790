#include "service/service.hpp"

#include "flight/json_config.hpp"
#include "flight/rotor_plant.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <semaphore.h>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace flight::service {
namespace {

// The first stop signal; the handler only stores it and wakes the grace watchdog (both
// async-signal-safe), so a second Ctrl-C changes nothing (flight.sh kills on the second).
std::atomic<int> first_stop_signal{0};
sem_t stop_semaphore;
static_assert(std::atomic<int>::is_always_lock_free);
extern "C" void on_stop_signal(int signal) {
  int none = 0;
  if (first_stop_signal.compare_exchange_strong(none, signal)) sem_post(&stop_semaphore);
}

// Once a stop signal came: the flight should end within the grace; if it has not (it never
// began, or a role is stuck), the role leaves with 128 + the signal rather than hang.
void watch_stop(StopOptions options) {
  while (sem_wait(&stop_semaphore) != 0 && errno == EINTR) {
  }
  std::this_thread::sleep_for(options.grace);
  const int signal = first_stop_signal.load();
  std::fprintf(stderr, "%s: stopped by %s: the flight did not end within %lld s of it (it had not begun, or a role is stuck): exiting\n",
               options.role.c_str(), signal_name(signal).c_str(),
               static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(options.grace).count()));
  std::fflush(stderr);
  std::_Exit(128 + signal);
}

// A scenario flag's check: the file must load (its own messages name file and key).
CLI::Validator loads_as(const char* what, void (*load)(const std::string&)) {
  return CLI::Validator(
      [load](std::string& path) -> std::string {
        try {
          load(path);
          return {};
        } catch (const std::exception& e) {
          return e.what();
        }
      },
      what);
}

}  // namespace

CLI::Validator seconds_at_most(double max_s) {
  return CLI::Validator(
      [max_s](std::string& text) -> std::string {
        double s = 0.0;
        std::size_t used = 0;
        try {
          s = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !std::isfinite(s) || s <= 0.0 || s > max_s) {
          std::ostringstream message;
          message << "expected a finite number of seconds above 0 and at most " << max_s << ", got '" << text << "'";
          return message.str();
        }
        return {};
      },
      "SECONDS in (0, " + std::to_string(static_cast<long long>(max_s)) + "]");
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal);
  }
}

std::string project_file(const std::string& relative) {
  return std::string(FLIGHT_SOURCE_DIR) + "/" + relative;
}

void add_service_flags(CLI::App& app, ServiceOptions& o) {
  o.scenario_path = project_file("scenarios/turn.json");
  o.vehicle_path = project_file("vehicles/sd03.json");
  o.autopilot_path = project_file("deploy/autopilot.json");
  app.add_option("--dds", o.bus.vendor, "DDS vendor: fastdds, cyclone or inproc (env FLIGHT_DDS_VENDOR)")
      ->check(CLI::IsMember({"fastdds", "cyclone", "inproc"}))
      ->capture_default_str();
  app.add_option("--domain", o.bus.domain_id, "DDS domain id (env FLIGHT_DDS_DOMAIN)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--fastdds-profiles", o.bus.fastdds_profiles,
                 "Fast DDS XML profiles (env FLIGHT_FASTDDS_PROFILES; default deploy/dds/fastdds_profiles.xml)");
  app.add_option("--cyclone-config", o.bus.cyclone_config,
                 "Cyclone DDS XML config (env FLIGHT_CYCLONE_CONFIG; default deploy/dds/cyclonedds.xml)");
  // Every role reads the scenario as it parses its flags, so a bad one is refused at once by
  // each (the recorder too, which flies nothing from it).
  app.add_option("--scenario", o.scenario_path, "scenario JSON file")
      ->check(loads_as("SCENARIO", [](const std::string& path) { (void)load_scenario(path); }))
      ->capture_default_str();
  app.add_option("--vehicle", o.vehicle_path, "vehicle JSON file")->capture_default_str();
  app.add_option("--autopilot-config", o.autopilot_path, "autopilot gains JSON file")->capture_default_str();
  app.add_option("--rotor-plant", o.rotor_plant_path,
                 "rig result (fluid_rig --out) whose K_T, K_A and hover speed replace the bemt model's in the "
                 "autopilot's gain design and the fluid's spin-up speed (default: the bemt linearisation)");
  app.add_option("--fidelity", o.fidelity, "fluid fidelity: bemt or resolved")
      ->check(CLI::IsMember({"bemt", "resolved"}))
      ->capture_default_str();
  app.add_option("--end-time", o.end_time_s, "end time [s], overriding the scenario's (at most 3600 s, as a scenario)")
      ->check(seconds_at_most(longest_flight_s));
  app.add_option("--observers", o.observers,
                 "extra subscribers of the per-step topics (monitor, recorder, a user's own) that must be matched "
                 "before the first step")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  app.add_option("--status-observers", o.status_observers,
                 "subscribers of the status topics (AutopilotStatus, FluidStatus) that must be matched before the "
                 "first step (default: --observers)")
      ->check(CLI::Range(0, 16));
  app.add_option_function<double>(
         "--match-timeout",
         [&o](double s) { o.timeouts.match = std::chrono::milliseconds(static_cast<long>(s * 1000)); },
         "seconds to wait for every role at start (default 30)")
      ->check(seconds_at_most(1e6));
  app.add_option_function<double>(
         "--step-timeout",
         [&o](double s) { o.timeouts.step = std::chrono::milliseconds(static_cast<long>(s * 1000)); },
         "seconds a role may take for one step before the flight stops (default 10)")
      ->check(seconds_at_most(1e6));
  app.add_option_function<int>(
         "--spin-us",
         [&o](int us) { o.timeouts.spin = std::chrono::microseconds(us); },
         "microseconds to poll for a step's input before blocking (default 0)")
      ->check(CLI::Range(0, 100000));
  app.add_option("--stats", o.stats_path, "write this service's wall-clock statistics (JSON) here");
  app.add_option("--checkpoint-dir", o.checkpoint.dir, "folder of the flight's checkpoints (one subfolder per role)");
  app.add_option("--checkpoint-every", o.checkpoint.every, "save a checkpoint every this many steps (0 = never)")
      ->capture_default_str();
  app.add_option_function<std::uint64_t>(
      "--resume-step", [&o](std::uint64_t k) { o.checkpoint.resume_step = k; },
      "continue the flight from this step's checkpoint (flight.sh --resume picks the newest complete one)");
}

int run(const std::string& role, const std::function<void()>& body) {
  try {
    body();
    if (const int signal = stop_signal()) {
      std::cerr << role << ": stopped by " << signal_name(signal) << " (the flight ended cleanly at its last step)"
                << std::endl;
      return 128 + signal;
    }
    return exit_ok;
  } catch (const ConfigError& e) {
    std::cerr << role << ": error: " << e.what() << std::endl;
    return exit_config;
  } catch (const bus::LockstepError& e) {
    std::cerr << role << ": error: " << e.what() << std::endl;
    return exit_lockstep;
  } catch (const bus::BusError& e) {
    std::cerr << role << ": error: DDS: " << e.what() << std::endl;
    return exit_bus;
  } catch (const std::exception& e) {
    std::cerr << role << ": error: " << e.what() << std::endl;
    return exit_other;
  }
}

int service_main(int argc, char** argv, const std::string& role, const std::string& description,
                 const std::function<void(const ServiceOptions&, bus::Participant&)>& body,
                 const std::function<void(CLI::App&)>& add_flags,
                 const std::function<void(const ServiceOptions&)>& check,
                 const std::function<std::optional<int>(const ServiceOptions&)>& instead_of_joining) {
  CLI::App app{description};
  ServiceOptions options;
  add_service_flags(app, options);
  if (add_flags) add_flags(app);
  bool check_only = false;
  app.add_flag("--check", check_only, "read the files and flags, report what is wrong, and exit without flying");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the help or "<flag>: <what is wrong>"
    return code == 0 ? exit_ok : exit_config;
  }
  if (check_only)
    return run(role, [&] {
      const Scenario scenario = load_scenario(options.scenario_path);
      const Vehicle vehicle = load_vehicle(options.vehicle_path);
      if (!options.rotor_plant_path.empty())
        (void)load_rotor_plant(options.rotor_plant_path, vehicle.mass_kg * scenario.gravity_m_s2, vehicle.rotors.size(),
                               scenario.air_density_kg_m3);
      Checkpoints(options.checkpoint, role);  // its flags' consistency
      if (check) check(options);
    });
  install_stop_handlers({role, stop_grace(options.timeouts)});
  if (instead_of_joining) {
    std::optional<int> own_code;
    const int code = run(role, [&] { own_code = instead_of_joining(options); });
    if (code != exit_ok) return code;
    if (own_code) return *own_code;
  }
  return run(role, [&] {
    auto participant = bus::make_participant(options.bus);
    body(options, *participant);
  });
}

std::chrono::milliseconds stop_grace(const bus::RoleTimeouts& timeouts) {
  return 2 * timeouts.step + std::chrono::milliseconds(5000);
}

void install_stop_handlers(const StopOptions& options) {
  static bool installed = false;
  if (installed) return;
  installed = true;
  sem_init(&stop_semaphore, 0, 0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  if (!options.role.empty()) std::thread(watch_stop, options).detach();
}

bool stop_requested() { return first_stop_signal.load() != 0; }
int stop_signal() { return first_stop_signal.load(); }

void Stats::write(const std::string& path, const std::string& role) const {
  if (path.empty()) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  write_json_atomically(path, {{"role", role},
                               {"steps", steps_},
                               {"compute_s", compute_seconds()},
                               {"wall_s", wall}});
}

void write_json_atomically(const std::string& path, const nlohmann::json& document) {
  write_file_atomically(path, document.dump(2) + "\n");
}

std::string hash_files(const std::vector<std::string>& paths) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& path : paths) {
    std::ifstream in(path, std::ios::binary);
    char c;
    while (in.get(c)) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

}  // namespace flight::service
