// autopilot: the paper's PID cascade and flight plan; answers each VehicleState with the
// eight rotor speeds. See autopilot_service.hpp for its topics.
#include "autopilot_service.hpp"

int main(int argc, char** argv) {
  return flight::service::service_main(
      argc, argv, "autopilot", "autopilot service: PID cascade and X8 mixer of the Digital Flight lock-step",
      [](const auto& options, auto& participant) { flight::autopilot_service::run(options, participant); },
      {}, [](const auto& options) { flight::autopilot_service::check(options); });
}
