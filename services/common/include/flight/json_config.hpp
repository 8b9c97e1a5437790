#pragma once
// Reading JSON configuration files into typed structs with errors that name the file,
// the key path and what was expected (STYLE.md 4: tunables are data). Every loader in
// the project (vehicle, scenario, autopilot, solver) reads through this one class, so
// every file refuses unknown keys, wrong types and out-of-range values the same way.

#include <nlohmann/json.hpp>

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace flight {

// Thrown for any bad configuration; what() is one line: "file: key.path: problem".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A view of one JSON object inside a file. Keys are taken one by one; finish() refuses
// the keys nobody took, so a misspelt key is an error, not a silently ignored default.
class ConfigNode {
 public:
  // Parses a whole file; throws ConfigError when it cannot be read or is not JSON.
  static ConfigNode load_file(const std::string& path);
  // Wraps an already-parsed document (for tests and for embedded configs).
  static ConfigNode from_json(nlohmann::json document, std::string source_name);

  // A number in [min, max]; `unit` is only used in messages ("kg", "m", "rad/s").
  double number(const std::string& key, double min, double max, const std::string& unit = "");
  double number_or(const std::string& key, double fallback, double min, double max,
                   const std::string& unit = "");
  long long integer(const std::string& key, long long min, long long max);
  long long integer_or(const std::string& key, long long fallback, long long min, long long max);
  bool boolean(const std::string& key);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  // A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices);
  std::string choice_or(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices);
  // A fixed-length array of numbers, each in [min, max].
  std::array<double, 3> vector3(const std::string& key, double min, double max,
                                const std::string& unit = "");
  std::vector<double> numbers(const std::string& key, std::size_t min_count, std::size_t max_count,
                              double min, double max, const std::string& unit = "");

  bool has(const std::string& key) const;
  ConfigNode object(const std::string& key);
  std::vector<ConfigNode> objects(const std::string& key, std::size_t min_count,
                                  std::size_t max_count);
  // The keys of an object whose keys are names (for example "propellers": {"p1": {...}}).
  std::vector<std::string> keys() const;

  // Throws for every key of this object that was not taken (listing them all). Each child
  // node taken with object()/objects() must be finished by its reader too.
  void finish();

  // Builds the message "file: path.key: problem" for errors found by the caller.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  const nlohmann::json& json() const { return *node_; }

 private:
  ConfigNode(std::shared_ptr<const nlohmann::json> root, const nlohmann::json* node,
             std::string source, std::string path);
  const nlohmann::json& require(const std::string& key);
  std::string key_path(const std::string& key) const;
  double as_number(const nlohmann::json& value, const std::string& key, double min, double max,
                   const std::string& unit) const;

  std::shared_ptr<const nlohmann::json> root_;  // keeps the document alive for child views
  const nlohmann::json* node_;
  std::string source_;
  std::string path_;
  std::set<std::string> taken_;
};

}  // namespace flight
