#pragma once
// The backends' factories; only the bus library sees this header.
#include "bus/bus.hpp"

namespace flight::bus {
std::unique_ptr<Participant> make_fastdds_participant(const BusOptions& options);
std::unique_ptr<Participant> make_cyclone_participant(const BusOptions& options);
std::unique_ptr<Participant> make_inproc_participant(const BusOptions& options);
std::int64_t wall_clock_ns();
}  // namespace flight::bus
