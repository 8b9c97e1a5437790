// dynamics: integrates the vehicle's rigid-body motion under the fluid's loads, one lock-step
// step at a time, and publishes the state. See dynamics_service.hpp for its topics.
#include "dynamics_service.hpp"

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"dynamics service: 6-DOF rigid body of the Digital Flight lock-step"};
  service::ServiceOptions options;
  service::add_service_flags(app, options);
  CLI11_PARSE(app, argc, argv);
  service::install_stop_handlers();
  return service::run("dynamics", [&] {
    auto participant = bus::make_participant(options.bus);
    dynamics_service::run(options, *participant);
  });
}
