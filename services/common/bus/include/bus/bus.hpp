#pragma once
// The bus: the few calls every service needs from DDS (STYLE.md 5), behind which sit the
// Fast DDS backend (default), the Cyclone DDS backend and an in-process backend for unit
// tests. Messages cross it as their CDR bytes (flight/cdr.hpp), so the backends need no
// per-type code and the recorder keeps exactly what was received.
//
// Failure modes: every call that cannot do its job throws BusError with what failed
// (vendor, topic, call). take() and wait_for_data() never throw for an empty queue.

#include "flight/cdr.hpp"
#include "flight/messages.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace flight::bus {

class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The two QoS profiles of the system (deploy/dds/ holds them for each vendor; the backends
// set the history, resource limits and blocking time below themselves, for both vendors alike).
//   step_stream: reliable, transient-local, keep-all within step_stream_depth samples, on the
//                writer and the reader: the per-step topics. Nothing is ever overwritten: a
//                reader whose cache holds step_stream_depth untaken samples refuses the next
//                (it is not acknowledged and is sent again), and a writer whose history holds
//                step_stream_depth samples that a matched reader has not acknowledged blocks
//                in write() until it does. So a slow observer (monitor, recorder) slows the
//                flight to its pace once it is that far behind, and never loses a step
//                (DESIGN.md section 3); one that takes nothing for step_stream_max_blocking
//                makes write() fail (BusError), which stops the flight naming the topic. A
//                reader whose discovery finishes after the first samples still gets them.
//   latched:     reliable, transient-local, keep-last 1: configuration that late joiners
//                (recorder, external autopilot) must still see.
enum class QosProfile { step_stream, latched };
const char* profile_name(QosProfile profile);
inline constexpr int step_stream_depth = 1000;  // [samples]
inline constexpr std::chrono::seconds step_stream_max_blocking{5};

struct Sample {
  std::vector<std::uint8_t> bytes;   // CDR with encapsulation header, exactly as received
  std::int64_t source_time_ns = 0;   // [ns] writer's timestamp (wall clock of the publisher)
  std::int64_t receive_time_ns = 0;  // [ns] reader's wall clock when taken
};

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  virtual void write(std::span<const std::uint8_t> cdr_bytes) = 0;
  virtual int matched_readers() const = 0;
  // Blocks until every matched reader acknowledged everything written (or the timeout
  // passes; false then). Called before a service exits, so its last messages arrive.
  virtual bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) = 0;
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  // Takes the oldest unread sample; false when there is none.
  virtual bool take(Sample& sample) = 0;
  // Blocks until an unread sample is there or the timeout passes; true if there is one.
  virtual bool wait_for_data(std::chrono::nanoseconds timeout) = 0;
  virtual int matched_writers() const = 0;
};

class Participant {
 public:
  virtual ~Participant() = default;
  virtual std::unique_ptr<RawWriter> create_writer(const TopicDescription& topic,
                                                   QosProfile profile) = 0;
  virtual std::unique_ptr<RawReader> create_reader(const TopicDescription& topic,
                                                   QosProfile profile) = 0;
  virtual std::string vendor() const = 0;
};

struct BusOptions {
  std::string vendor = "fastdds";   // fastdds | cyclone | inproc
  int domain_id = 0;                // DDS domain id
  std::string fastdds_profiles;     // Fast DDS XML profiles file ("" = built-in default path)
  std::string cyclone_config;       // Cyclone XML config file ("" = built-in default path)
  std::string participant_name = "flight";
  // DDS Security (the built-in PKI-DH, Access-Permissions and AES-GCM-GMAC plugins): the
  // folder made by deploy/make_security.sh ("" = security off) and the identity (role) whose
  // certificate, key and permissions in it this participant uses.
  std::string security_dir;
  std::string security_identity;

  // Defaults from FLIGHT_DDS_VENDOR, FLIGHT_DDS_DOMAIN, FLIGHT_FASTDDS_PROFILES,
  // FLIGHT_CYCLONE_CONFIG, FLIGHT_DDS_SECURITY_DIR and FLIGHT_DDS_SECURITY_IDENTITY;
  // command-line flags override them (add_bus_flags).
  static BusOptions from_environment();
};

// The files of one secured participant, as absolute paths (all exist when returned).
struct SecurityFiles {
  std::string identity_ca;        // CA that signed every identity certificate
  std::string permissions_ca;     // CA that signed the governance and permissions documents
  std::string governance;         // signed governance (S/MIME)
  std::string identity_certificate;
  std::string private_key;
  std::string permissions;        // this identity's signed permissions (S/MIME)
};
// The security files of options.security_identity in options.security_dir; throws BusError
// naming the first missing file (or the missing identity). Only meaningful when
// options.security_dir is not empty.
SecurityFiles security_files(const BusOptions& options);

std::unique_ptr<Participant> make_participant(const BusOptions& options);

// Typed wrappers: the services' view of the bus.
template <class T>
class Writer {
 public:
  Writer(Participant& participant, QosProfile profile)
      : raw_(participant.create_writer(description(), profile)) {}
  void write(const T& message) {
    bytes_.clear();
    cdr::Writer out(bytes_);
    cdr_write(out, message);
    raw_->write(bytes_);
  }
  int matched_readers() const { return raw_->matched_readers(); }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) {
    return raw_->wait_for_acknowledgments(timeout);
  }
  static TopicDescription description() {
    return {TopicTraits<T>::topic_name, TopicTraits<T>::type_name,
            TopicTraits<T>::max_serialized_size};
  }

 private:
  std::unique_ptr<RawWriter> raw_;
  std::vector<std::uint8_t> bytes_;  // reused: no allocation per step
};

template <class T>
class Reader {
 public:
  Reader(Participant& participant, QosProfile profile)
      : raw_(participant.create_reader(Writer<T>::description(), profile)) {}
  // Takes and decodes the oldest sample; throws cdr::DecodeError on a malformed one.
  std::optional<T> take() {
    if (!raw_->take(sample_)) return std::nullopt;
    return cdr::decode<T>(sample_.bytes);
  }
  bool wait_for_data(std::chrono::nanoseconds timeout) { return raw_->wait_for_data(timeout); }
  int matched_writers() const { return raw_->matched_writers(); }

 private:
  std::unique_ptr<RawReader> raw_;
  Sample sample_;
};

}  // namespace flight::bus
