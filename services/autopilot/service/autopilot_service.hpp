#pragma once
// The autopilot role. Driven by VehicleState (STYLE.md 3).
//   in:  VehicleState (dynamics)
//   out: RotorCommand (every step), AutopilotStatus (every step)
#include "service/service.hpp"

namespace flight::autopilot_service {

std::uint64_t run(const service::ServiceOptions& options, bus::Participant& participant);

}  // namespace flight::autopilot_service
