#pragma once
// Checkpoints (issue 6): at a cadence of steps every role saves what it needs to go on, so a
// flight that lost a process continues from the newest step that every role has saved, and
// gives the same numbers, bit for bit, as the flight that was never interrupted.
//
// "Checkpoint k" of a role is its state once it has done all of steps 0 .. k-1 and none of
// step k: dynamics holds state k (which it has not yet published), the autopilot its plan and
// integrators before it sees state k, the monitor its history up to row k-1, the recorder
// every message of steps < k on disk. A flight resumed at k starts every stream at step k.
//
// Files: DIR/<role>/<k>.json, each written through a temporary file and a rename, so a crash
// while writing leaves the previous checkpoint intact. Doubles are written with 17 significant
// digits (nlohmann-json), which read back to the same bits. A role keeps its newest few.
// deploy/flight.sh --resume picks the newest step that every role has saved.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace flight::service {

struct CheckpointOptions {
  std::string dir;                   // "" = no checkpoints
  std::uint64_t every = 0;           // [steps] 0 = no checkpoints
  std::optional<std::uint64_t> resume_step;  // continue from this checkpoint
};

class Checkpoints {
 public:
  Checkpoints(CheckpointOptions options, std::string role);
  // True at the steps where this role saves (k > 0, a multiple of the cadence).
  bool due(std::uint64_t k) const;
  void save(std::uint64_t k, const nlohmann::json& state) const;
  // The checkpoint to resume from, if --resume-step was given; a missing or unreadable file
  // is a ConfigError naming it.
  std::optional<nlohmann::json> resume() const;
  std::uint64_t first_step() const { return options_.resume_step.value_or(0); }
  std::string path(std::uint64_t k) const;

 private:
  CheckpointOptions options_;
  std::string role_;
};

// Bytes as hex text, for values saved whole: encoded messages, plain (trivially copyable)
// structs and arrays of them. A checkpoint so written is for the build that wrote it.
std::string bytes_to_hex(const void* data, std::size_t size);
// Throws ConfigError(what: ...) on text that is not hex bytes.
std::vector<unsigned char> hex_to_bytes(const std::string& text, const std::string& what);
[[noreturn]] void throw_wrong_size(const std::string& what, std::size_t expected, std::size_t got);

template <class T>
std::string to_hex(const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  return bytes_to_hex(&value, sizeof(T));
}
template <class T>
T from_hex(const std::string& text, const std::string& what) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::vector<unsigned char> bytes = hex_to_bytes(text, what);
  if (bytes.size() != sizeof(T)) throw_wrong_size(what, sizeof(T), bytes.size());
  T value;
  std::memcpy(&value, bytes.data(), sizeof(T));
  return value;
}
template <class T>
std::string vector_to_hex(const std::vector<T>& values) {
  static_assert(std::is_trivially_copyable_v<T>);
  return bytes_to_hex(values.data(), values.size() * sizeof(T));
}
template <class T>
std::vector<T> vector_from_hex(const std::string& text, const std::string& what) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::vector<unsigned char> bytes = hex_to_bytes(text, what);
  if (bytes.size() % sizeof(T) != 0) throw_wrong_size(what, sizeof(T), bytes.size());
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}
}  // namespace flight::service
