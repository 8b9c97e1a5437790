#pragma once
// The autopilot role. Driven by VehicleState (STYLE.md 3).
//   in:  VehicleState (dynamics)
//   out: RotorCommand (every step), AutopilotStatus (every step)
#include "flight/rotor_plant.hpp"
#include "service/service.hpp"

namespace flight::autopilot_service {

// Flies until the last state. The gains are designed on the rotor plant of the --rotor-plant
// file (flight/rotor_plant.hpp): the rig's (fluid_rig --out) or the bemt model's (bemt_plant
// --out, which deploy/flight.sh writes at set-up), so that the autopilot links no fidelity.
// Without the file it refuses, saying how to make one.
std::uint64_t run(const service::ServiceOptions& options, bus::Participant& participant);
// What --check reads before a flight: the autopilot file (gains within their ranges), the
// plant and the gain design (sampling limits), as run() does before it joins.
void check(const service::ServiceOptions& options);

}  // namespace flight::autopilot_service
