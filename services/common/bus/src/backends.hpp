#pragma once
// The backends' factories; only the bus library sees this header.
#include "bus/bus.hpp"

namespace flight::bus {
std::unique_ptr<Participant> make_fastdds_participant(const BusOptions& options);
std::unique_ptr<Participant> make_cyclone_participant(const BusOptions& options);
std::unique_ptr<Participant> make_inproc_participant(const BusOptions& options);
std::int64_t wall_clock_ns();
// What a refused participant or endpoint most likely means with DDS Security on, for the
// error message: " (DDS Security is on with identity ...: do its permissions allow WHAT?)",
// or "" when security is off.
std::string security_hint(const BusOptions& options, const std::string& what);
}  // namespace flight::bus
