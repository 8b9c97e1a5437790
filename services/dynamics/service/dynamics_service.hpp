#pragma once
// The dynamics role: the lock-step's clock. Driven by BodyLoads (STYLE.md 3).
//   in:  BodyLoads (fluid), FlightControl (anyone: stop request)
//   out: VehicleState (every step), RunInfo (latched, once)
#include "service/service.hpp"

namespace flight::dynamics_service {

// Flies the scenario to its end (or a stop request) and returns the number of steps flown.
std::uint64_t run(const service::ServiceOptions& options, bus::Participant& participant);

}  // namespace flight::dynamics_service
