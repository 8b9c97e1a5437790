#pragma once
// A trace of the lock-step's hops (issue 14), off unless FLIGHT_BUS_TRACE names a folder:
// then every process that records an event writes <folder>/<program>-<pid>.csv when it
// exits, one line per event: steady_clock time [ns], event, topic, step. steady_clock is
// CLOCK_MONOTONIC, one clock for every process of a host, so bench/lockstep/trace_report.py
// can follow a step from the writer in one process to the reader's wake in the next.
// Off, an event costs one test of a flag read once; on, a store into memory reserved at the
// first event (no allocation per event, nothing written until exit). The first
// trace::capacity events are kept, the rest counted and dropped.

#include <cstdint>
#include <string_view>

namespace flight::bus::trace {

enum class Event : std::uint8_t {
  wait_begin,   // StepReader::wait_for entered: the reader wants step k of a topic
  wake,         // its wait for data returned with data (the vendor's wake-up)
  taken,        // the message of step k taken and decoded (the lock-step's checks done)
  write_begin,  // StepWriter::write entered (encode + the vendor's write follow)
  write_end,    // the vendor's write returned
};

inline constexpr std::uint32_t capacity = 1u << 20;  // [events] 32 MiB of address space when on

bool enabled_from_environment();
inline bool enabled() {
  static const bool on = enabled_from_environment();
  return on;
}

// topic must outlive the process (the TopicTraits names are string literals).
void record_event(Event event, const char* topic, std::uint64_t step);
inline void record(Event event, std::string_view topic, std::uint64_t step) {
  if (enabled()) record_event(event, topic.data(), step);
}

}  // namespace flight::bus::trace
