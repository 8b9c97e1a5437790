#include "service/checkpoint.hpp"

#include "flight/json_config.hpp"
#include "service/service.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace flight::service {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kept_checkpoints = 3;  // per role: a crash while saving leaves older ones

std::set<std::uint64_t> saved_steps(const fs::path& role_dir) {
  std::set<std::uint64_t> steps;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(role_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json" || name.size() <= 5 || name.find_first_not_of("0123456789") != name.size() - 5) continue;
    steps.insert(std::stoull(name.substr(0, name.size() - 5)));
  }
  return steps;
}

}  // namespace

Checkpoints::Checkpoints(CheckpointOptions options, std::string role)
    : options_(std::move(options)), role_(std::move(role)) {
  if (options_.every > 0 && options_.dir.empty())
    throw ConfigError("--checkpoint-every needs --checkpoint-dir");
  if (options_.resume_step && options_.dir.empty()) throw ConfigError("--resume-step needs --checkpoint-dir");
}

bool Checkpoints::due(std::uint64_t k) const {
  return options_.every > 0 && k > 0 && k % options_.every == 0 && k != first_step();
}

std::string Checkpoints::path(std::uint64_t k) const {
  return options_.dir + "/" + role_ + "/" + std::to_string(k) + ".json";
}

void Checkpoints::save(std::uint64_t k, const nlohmann::json& state) const {
  fs::create_directories(options_.dir + "/" + role_);
  nlohmann::json document = state;
  document["role"] = role_;
  document["step"] = k;
  write_json_atomically(path(k), document);
  const std::set<std::uint64_t> steps = saved_steps(options_.dir + "/" + role_);
  std::size_t newer = 0;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it)
    if (++newer > kept_checkpoints) {
      fs::remove(path(*it));
      fs::remove(path(*it) + ".flow");  // a fidelity's binary state beside it (resolved)
    }
}

std::optional<nlohmann::json> Checkpoints::resume() const {
  if (!options_.resume_step) return std::nullopt;
  const std::string file = path(*options_.resume_step);
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": no checkpoint of " + role_ + " for step " + std::to_string(*options_.resume_step));
  nlohmann::json document;
  try {
    in >> document;
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file + ": not a readable checkpoint: " + e.what());
  }
  if (document.value("role", "") != role_ || document.value("step", std::uint64_t{0}) != *options_.resume_step)
    throw ConfigError(file + ": holds another role's or step's checkpoint");
  return document;
}

std::string bytes_to_hex(const void* data, std::size_t size) {
  static constexpr char digits[] = "0123456789abcdef";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string text(2 * size, '0');
  for (std::size_t i = 0; i < size; ++i) {
    text[2 * i] = digits[bytes[i] >> 4];
    text[2 * i + 1] = digits[bytes[i] & 15];
  }
  return text;
}

std::vector<unsigned char> hex_to_bytes(const std::string& text, const std::string& what) {
  if (text.size() % 2 != 0) throw ConfigError(what + ": an odd number of hex digits");
  auto nibble = [&](char c) -> unsigned {
    if (c >= '0' && c <= '9') return static_cast<unsigned>(c - '0');
    if (c >= 'a' && c <= 'f') return static_cast<unsigned>(c - 'a' + 10);
    throw ConfigError(what + ": not a hex digit: '" + std::string(1, c) + "'");
  };
  std::vector<unsigned char> bytes(text.size() / 2);
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<unsigned char>(nibble(text[2 * i]) << 4 | nibble(text[2 * i + 1]));
  return bytes;
}

void throw_wrong_size(const std::string& what, std::size_t expected, std::size_t got) {
  throw ConfigError(what + ": " + std::to_string(got) + " bytes where the values of this build take " +
                    std::to_string(expected) + (got % expected ? "" : " each") + " (a checkpoint of another build?)");
}

}  // namespace flight::service
