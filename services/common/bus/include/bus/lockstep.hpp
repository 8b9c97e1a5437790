#pragma once
// The lock-step of DESIGN.md section 3, seen from one service: wait for every role to be
// matched, then take each step's input strictly in order. A gap, a reordering or a silent
// or vanished producer stops the flight with a LockstepError that names the role; an exact
// duplicate of the previous message is ignored. Nothing here looks at wall-clock time except
// the timeouts, so a flight gives the same numbers whatever the speed of its steps.

#include "bus/bus.hpp"
#include "bus/trace.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace flight::bus {

class LockstepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RoleTimeouts {
  std::chrono::milliseconds match{std::chrono::seconds(30)};  // all roles present at start
  std::chrono::milliseconds step{std::chrono::seconds(10)};   // one step's input from a role
  // Poll for the next step this long before blocking. Off by default: with two processes a
  // short poll saves the wake-up of a blocked reader, but a flight runs three services and
  // two observers on two cores, where a polling reader takes the core from the one that
  // computes (bench/lockstep: 227 us overhead per step without, 282 us with 200 us polls).
  std::chrono::microseconds spin{0};
  // Observers (monitor, recorder) need not wake for every message: with a poll period they
  // sleep that long between looks and take what came in a batch (the history holds 1000).
  std::chrono::microseconds observer_poll{0};
};

// What a service waits for before the first step: each entry is a reader or writer and the
// number of peers it must be matched with, and the role(s) those peers are.
struct MatchRequirement {
  std::function<int()> matched;  // current match count
  int required = 1;
  std::string description;       // e.g. "VehicleState readers (autopilot, fluid)"
};

// The first field of a message that is NaN or infinite ("rotor_speed[3]"), if any: such a
// message is refused, never integrated.
template <class T>
std::optional<std::string> first_non_finite_field(const T& message) {
  bool finite = true;  // fast path: no field names built unless something is wrong
  msg::visit_values(message, [&finite](const auto& value) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(value)>>) finite = finite && std::isfinite(value);
  });
  if (finite) return std::nullopt;
  std::optional<std::string> bad;
  msg::visit_fields(message, [&bad](const std::string& name, const auto& value) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(value)>>)
      if (!bad && !std::isfinite(value)) bad = name;
  });
  return bad;
}

// Blocks until every requirement holds; throws LockstepError listing what is missing.
void wait_for_matches(const std::vector<MatchRequirement>& requirements,
                      std::chrono::milliseconds timeout, const std::string& who);

// Reads one per-step topic in lock-step order. T must have `step` (uint64).
template <class T>
class StepReader {
 public:
  StepReader(Participant& participant, std::string producer_role, RoleTimeouts timeouts)
      : reader_(participant, QosProfile::step_stream),
        role_(std::move(producer_role)),
        timeouts_(timeouts) {}

  // Returns the message of step `expected`, waiting for it.
  T wait_for(std::uint64_t expected) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    // The first step may wait for the slowest role to join as well.
    const auto limit = previous_ ? timeouts_.step : timeouts_.match + timeouts_.step;
    const auto deadline = start + limit;
    const auto spin_end = start + timeouts_.spin;
    trace::record(trace::Event::wait_begin, topic(), expected);
    for (;;) {
      while (auto message = reader_.take()) {
        if (previous_ && *message == *previous_) continue;  // exact duplicate: ignore
        if (message->step != expected) {
          throw LockstepError(
              std::string(topic()) + " from the " + role_ + " role: expected step " +
              std::to_string(expected) + ", received step " + std::to_string(message->step) +
              (message->step > expected ? " (a gap: messages were lost)"
                                        : " (out of order or repeated with other content)"));
        }
        if (auto field = first_non_finite_field(*message))
          throw LockstepError(std::string(topic()) + " from the " + role_ + " role, step " +
                              std::to_string(expected) + ": " + *field +
                              " is not a finite number; the message is refused");
        previous_ = *message;
        producer_seen_ = true;
        trace::record(trace::Event::taken, topic(), expected);
        return *message;
      }
      const auto now = clock::now();
      if (now < spin_end) {
        std::this_thread::yield();
        continue;
      }
      if (reader_.matched_writers() > 0)
        producer_seen_ = true;
      else if (producer_seen_)
        throw LockstepError("the " + role_ + " role left: no " + std::string(topic()) +
                            " writer is matched any more (waiting for step " +
                            std::to_string(expected) + ")");
      if (now >= deadline)
        throw LockstepError("the " + role_ + " role fell silent: no " + std::string(topic()) +
                            " for step " + std::to_string(expected) + " within " +
                            std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(limit).count()) +
                            " ms");
      if (timeouts_.observer_poll.count() > 0) {
        std::this_thread::sleep_for(timeouts_.observer_poll);
        continue;
      }
      // Short slices so that a vanished producer is noticed without waiting the full timeout.
      if (reader_.wait_for_data(std::min<clock::duration>(deadline - now, std::chrono::milliseconds(100))))
        trace::record(trace::Event::wake, topic(), expected);
    }
  }

  int matched_writers() const { return reader_.matched_writers(); }
  static constexpr std::string_view topic() { return TopicTraits<T>::topic_name; }

 private:
  Reader<T> reader_;
  std::string role_;
  RoleTimeouts timeouts_;
  std::optional<T> previous_;
  bool producer_seen_ = false;  // a producer that was never matched has not "left"
};

// Writes one per-step topic. The first message is not left behind until every matched reader
// has acknowledged it: a writer counts a reader as matched when it has discovered it, but that
// reader may not have discovered the writer yet, and a producer that ran on could push the
// first steps out of its keep-last history before the reader can receive them (an observer of
// a fast flight on a loaded machine lost its first 158 states so). One round trip, once.
template <class T>
class StepWriter {
 public:
  StepWriter(Participant& participant, std::string own_role, RoleTimeouts timeouts)
      : writer_(participant, QosProfile::step_stream),
        role_(std::move(own_role)),
        timeouts_(timeouts) {}

  void write(const T& message) {
    trace::record(trace::Event::write_begin, topic(), message.step);
    writer_.write(message);
    trace::record(trace::Event::write_end, topic(), message.step);
    if (!first_written_) {
      first_written_ = true;
      if (!writer_.wait_for_acknowledgments(timeouts_.match))
        throw LockstepError(role_ + ": the first " + std::string(topic()) + " (step " +
                            std::to_string(message.step) + ") was not acknowledged by its " +
                            std::to_string(writer_.matched_readers()) + " matched readers within " +
                            std::to_string(timeouts_.match.count()) + " ms");
    }
  }
  int matched_readers() const { return writer_.matched_readers(); }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    return writer_.wait_for_acknowledgments(timeout);
  }
  static constexpr std::string_view topic() { return TopicTraits<T>::topic_name; }

 private:
  Writer<T> writer_;
  std::string role_;
  RoleTimeouts timeouts_;
  bool first_written_ = false;
};

}  // namespace flight::bus
