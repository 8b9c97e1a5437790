#include "service/service.hpp"

#include "flight/json_config.hpp"

#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace flight::service {
namespace {
std::atomic<bool> stop_flag{false};
extern "C" void on_stop_signal(int) { stop_flag.store(true); }
}  // namespace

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
  app.add_option("--scenario", o.scenario_path, "scenario JSON file")->capture_default_str();
  app.add_option("--vehicle", o.vehicle_path, "vehicle JSON file")->capture_default_str();
  app.add_option("--autopilot-config", o.autopilot_path, "autopilot gains JSON file")->capture_default_str();
  app.add_option("--rotor-plant", o.rotor_plant_path,
                 "rig result (fluid_rig --out) whose K_T, K_A and hover speed replace the bemt model's in the "
                 "autopilot's gain design and the fluid's spin-up speed (default: the bemt linearisation)");
  app.add_option("--fidelity", o.fidelity, "fluid fidelity: bemt or resolved")
      ->check(CLI::IsMember({"bemt", "resolved"}))
      ->capture_default_str();
  app.add_option("--end-time", o.end_time_s, "end time [s], overriding the scenario's");
  app.add_option("--observers", o.observers,
                 "extra subscribers (recorder, monitor) that must be matched before the first step")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  app.add_option_function<double>(
         "--match-timeout",
         [&o](double s) { o.timeouts.match = std::chrono::milliseconds(static_cast<long>(s * 1000)); },
         "seconds to wait for every role at start (default 30)")
      ->check(CLI::PositiveNumber);
  app.add_option_function<double>(
         "--step-timeout",
         [&o](double s) { o.timeouts.step = std::chrono::milliseconds(static_cast<long>(s * 1000)); },
         "seconds a role may take for one step before the flight stops (default 10)")
      ->check(CLI::PositiveNumber);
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
                 bool stop_handlers, const std::function<void(CLI::App&)>& add_flags) {
  CLI::App app{description};
  ServiceOptions options;
  add_service_flags(app, options);
  if (add_flags) add_flags(app);
  CLI11_PARSE(app, argc, argv);
  if (stop_handlers) install_stop_handlers();
  return run(role, [&] {
    auto participant = bus::make_participant(options.bus);
    body(options, *participant);
  });
}

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() { return stop_flag.load(); }

void Stats::write(const std::string& path, const std::string& role) const {
  if (path.empty()) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  write_json_atomically(path, {{"role", role},
                               {"steps", steps_},
                               {"compute_s", compute_seconds()},
                               {"wall_s", wall}});
}

void write_json_atomically(const std::string& path, const nlohmann::json& document) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp);
    out << document.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + temp);
  }
  std::filesystem::rename(temp, path);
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
