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
  // At the end: how long the writers wait for every matched reader to acknowledge every step
  // (StepWriter::finish). A reader that is gone ends the wait sooner (its lease, 3 s); a slow
  // one may be a full history or two behind at the end, and gets this long to catch up.
  std::chrono::milliseconds delivery{std::chrono::seconds(30)};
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

// How the end of a flight tells a delivered step from a lost one (StepWriter::finish and
// write): a wait for acknowledgments ends when every matched reader has acknowledged, or when
// the last reader that had not leaves. A reader that leaves so, after the writer had waited
// for it at least lost_reader_wait, was lost (its process stopped or died and its lease
// expired, 3 s here), not done: no reader takes that long to acknowledge a step it has. The
// matched status may count the departure a little after the wait ends: reader_left_settle.
inline constexpr std::chrono::milliseconds lost_reader_wait{1000};
inline constexpr std::chrono::milliseconds reader_left_settle{100};
inline constexpr std::chrono::milliseconds final_delivery_slice{50};

// Writes one per-step topic. The first message is not left behind until every matched reader
// has acknowledged it: a writer counts a reader as matched when it has discovered it, but that
// reader may not have discovered the writer yet, and a producer that ran on could push the
// first steps out of its keep-last history before the reader can receive them (an observer of
// a fast flight on a loaded machine lost its first 158 states so). One round trip, once.
// A write that waited lost_reader_wait or more for a reader that then left throws: that
// reader lost steps, and the flight must not go on as if it had them.
template <class T>
class StepWriter {
 public:
  using clock = std::chrono::steady_clock;

  StepWriter(Participant& participant, std::string own_role, RoleTimeouts timeouts)
      : writer_(participant, QosProfile::step_stream),
        role_(std::move(own_role)),
        timeouts_(timeouts) {}

  void write(const T& message) {
    trace::record(trace::Event::write_begin, topic(), message.step);
    const auto start = clock::now();
    if (start - left_read_at_ >= reader_left_settle) {  // not every step: it costs a vendor call
      left_ = writer_.readers_left();
      left_read_at_ = start;
    }
    writer_.write(message);
    if (const auto waited = clock::now() - start; waited >= lost_reader_wait) {
      std::this_thread::sleep_for(reader_left_settle);
      if (const int lost = writer_.readers_left() - left_; lost > 0)
        throw LockstepError(lost_readers_sentence(lost, message.step, waited));
    }
    trace::record(trace::Event::write_end, topic(), message.step);
    last_step_ = message.step;
    if (!first_written_) {
      first_written_ = true;
      if (!writer_.wait_for_acknowledgments(timeouts_.match))
        throw LockstepError(role_ + ": the first " + std::string(topic()) + " (step " +
                            std::to_string(message.step) + ") was not acknowledged by its " +
                            std::to_string(writer_.matched_readers()) + " matched readers within " +
                            std::to_string(timeouts_.match.count()) + " ms");
    }
  }

  // The end of the flight: waits until every matched reader acknowledged every step written,
  // up to the deadline. Returns nothing when they did, else the sentence that says which
  // steps were not delivered: some reader had not acknowledged them by the deadline, or the
  // wait ended only because a reader it waited for was lost (see lost_reader_wait).
  std::optional<std::string> finish(clock::time_point deadline) {
    const auto start = clock::now();
    int left_before = writer_.readers_left(), left_now = left_before;
    for (;;) {
      const auto now = clock::now();
      const auto slice = std::min<clock::duration>(final_delivery_slice, std::max<clock::duration>(deadline - now, {}));
      if (writer_.wait_for_acknowledgments(slice)) {
        const auto waited = clock::now() - start;
        if (waited < lost_reader_wait) return std::nullopt;
        // The departure that ended the wait may be counted after it: compare with the count
        // of the slice before this one.
        std::this_thread::sleep_for(reader_left_settle);
        if (const int lost = writer_.readers_left() - left_before; lost > 0)
          return lost_readers_sentence(lost, last_step_, waited);
        return std::nullopt;
      }
      if (clock::now() >= deadline) {
        const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(clock::now() - start);
        return role_ + ": " + std::string(topic()) + ": steps were not delivered: the " +
               std::to_string(writer_.matched_readers()) + " matched readers had not all acknowledged every step up to " +
               std::to_string(last_step_) + " within " + std::to_string(waited.count()) +
               " ms (a stopped or stalled reader)";
      }
      left_before = left_now;
      left_now = writer_.readers_left();
    }
  }

  int matched_readers() const { return writer_.matched_readers(); }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    return writer_.wait_for_acknowledgments(timeout);
  }
  static constexpr std::string_view topic() { return TopicTraits<T>::topic_name; }

 private:
  std::string lost_readers_sentence(int lost, std::uint64_t step, clock::duration waited) const {
    return role_ + ": " + std::string(topic()) + ": steps were not delivered: a matched reader it waited for left "
           "(lease expired: stopped or dead) when step " + std::to_string(step) + " had waited " +
           std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(waited).count()) +
           " ms for its acknowledgment (" + std::to_string(lost) + " reader" + (lost == 1 ? "" : "s") +
           " left meanwhile); it did not receive every step";
  }

  Writer<T> writer_;
  std::string role_;
  RoleTimeouts timeouts_;
  bool first_written_ = false;
  std::uint64_t last_step_ = 0;
  int left_ = 0;                  // readers_left() at left_read_at_
  clock::time_point left_read_at_{};
};

// What a service does at its end with the sentences of StepWriter::finish: each is printed on
// stderr, and a DeliveryError makes the service exit with exit_undelivered, so that the flight
// does not end as a clean success.
class DeliveryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Finishes every writer to one deadline, `timeout` from now, and returns the sentences of the
// steps they did not deliver (none: every matched reader has every step).
template <class... Writers>
std::vector<std::string> finish_delivery(std::chrono::milliseconds timeout, Writers&... writers) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<std::string> undelivered;
  auto finish = [&](auto& writer) {
    if (auto sentence = writer.finish(deadline)) undelivered.push_back(std::move(*sentence));
  };
  (finish(writers), ...);
  return undelivered;
}

// Prints each sentence on stderr and throws DeliveryError when there is one.
void require_delivered(const std::vector<std::string>& undelivered);

}  // namespace flight::bus
