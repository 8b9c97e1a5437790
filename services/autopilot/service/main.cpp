// autopilot: the paper's PID cascade and flight plan; answers each VehicleState with the
// eight rotor speeds. See autopilot_service.hpp for its topics.
#include "autopilot_service.hpp"

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"autopilot service: PID cascade and X8 mixer of the Digital Flight lock-step"};
  service::ServiceOptions options;
  service::add_service_flags(app, options);
  CLI11_PARSE(app, argc, argv);
  return service::run("autopilot", [&] {
    auto participant = bus::make_participant(options.bus);
    autopilot_service::run(options, *participant);
  });
}
