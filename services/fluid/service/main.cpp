// fluid: computes the aerodynamic loads on the vehicle for each lock-step step, with the
// chosen fidelity. See fluid_service.hpp for its topics.
#include "fluid_service.hpp"

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"fluid service: aerodynamic loads of the Digital Flight lock-step"};
  service::ServiceOptions options;
  service::add_service_flags(app, options);
  CLI11_PARSE(app, argc, argv);
  return service::run("fluid", [&] {
    auto participant = bus::make_participant(options.bus);
    fluid_service::run(options, *participant);
  });
}
