#include "flight/json_config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace flight {
namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string range_text(double min, double max, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  const bool low_open = min == -std::numeric_limits<double>::max() || std::isinf(min);
  const bool high_open = max == std::numeric_limits<double>::max() || std::isinf(max);
  if (low_open && high_open) return "a number" + (u.empty() ? "" : " in" + u);
  if (low_open) return "a number <= " + format_number(max) + u;
  if (high_open) return "a number >= " + format_number(min) + u;
  return "a number in [" + format_number(min) + ", " + format_number(max) + "]" + u;
}

std::string type_name(const nlohmann::json& value) { return value.type_name(); }

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<const nlohmann::json> root, const nlohmann::json* node,
                       std::string source, std::string path)
    : root_(std::move(root)), node_(node), source_(std::move(source)), path_(std::move(path)) {}

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file for reading");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/false);
  } catch (const nlohmann::json::exception& error) {
    // Not only parse_error: a number beyond double ("1e999") is an out_of_range (406) from the
    // parser (found writing fuzz/json_fuzz.cpp, which aborts on it); it must name the file too.
    throw ConfigError(path + ": not valid JSON: " + error.what());
  }
  return from_json(std::move(document), path);
}

ConfigNode ConfigNode::from_json(nlohmann::json document, std::string source_name) {
  auto root = std::make_shared<const nlohmann::json>(std::move(document));
  if (!root->is_object())
    throw ConfigError(source_name + ": the top level must be a JSON object, found " +
                      type_name(*root));
  const nlohmann::json* node = root.get();
  return ConfigNode(std::move(root), node, std::move(source_name), "");
}

std::string ConfigNode::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigNode::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(source_ + ": " + (key.empty() ? (path_.empty() ? "(top level)" : path_)
                                                   : key_path(key)) +
                    ": " + problem);
}

bool ConfigNode::has(const std::string& key) const { return node_->contains(key); }

const nlohmann::json& ConfigNode::require(const std::string& key) {
  if (!node_->contains(key)) fail(key, "missing (required key)");
  taken_.insert(key);
  return node_->at(key);
}

double ConfigNode::as_number(const nlohmann::json& value, const std::string& key, double min,
                             double max, const std::string& unit) const {
  if (!value.is_number())
    fail(key, "expected " + range_text(min, max, unit) + ", found " + type_name(value));
  const double number = value.get<double>();
  if (!std::isfinite(number) || number < min || number > max)
    fail(key, "expected " + range_text(min, max, unit) + ", found " + format_number(number));
  return number;
}

double ConfigNode::number(const std::string& key, double min, double max, const std::string& unit) {
  return as_number(require(key), key, min, max, unit);
}

double ConfigNode::number_or(const std::string& key, double fallback, double min, double max,
                             const std::string& unit) {
  return has(key) ? number(key, min, max, unit) : fallback;
}

long long ConfigNode::integer(const std::string& key, long long min, long long max) {
  const nlohmann::json& value = require(key);
  if (!value.is_number_integer())
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "], found " + (value.is_number() ? value.dump() : type_name(value)));
  // nlohmann keeps an integer above LLONG_MAX as unsigned, and get<long long>() wraps it: 2^64 - 1
  // would be read as -1 and pass a range such as [-1, 1] (found reviewing the fuzzed loaders).
  if (value.is_number_unsigned() &&
      value.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "], found " + value.dump());
  const long long number = value.get<long long>();
  if (number < min || number > max)
    fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "], found " + std::to_string(number));
  return number;
}

long long ConfigNode::integer_or(const std::string& key, long long fallback, long long min,
                                 long long max) {
  return has(key) ? integer(key, min, max) : fallback;
}

bool ConfigNode::boolean(const std::string& key) {
  const nlohmann::json& value = require(key);
  if (!value.is_boolean()) fail(key, "expected true or false, found " + type_name(value));
  return value.get<bool>();
}

bool ConfigNode::boolean_or(const std::string& key, bool fallback) {
  return has(key) ? boolean(key) : fallback;
}

std::string ConfigNode::string(const std::string& key) {
  const nlohmann::json& value = require(key);
  if (!value.is_string()) fail(key, "expected a string, found " + type_name(value));
  return value.get<std::string>();
}

std::string ConfigNode::string_or(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

std::string ConfigNode::choice(const std::string& key, const std::vector<std::string>& choices) {
  const std::string value = string(key);
  for (const auto& c : choices)
    if (c == value) return value;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  fail(key, "expected one of " + list + ", found \"" + value + "\"");
}

std::string ConfigNode::choice_or(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& choices) {
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> ConfigNode::numbers(const std::string& key, std::size_t min_count,
                                        std::size_t max_count, double min, double max,
                                        const std::string& unit) {
  const nlohmann::json& value = require(key);
  const std::string count_text =
      min_count == max_count ? std::to_string(min_count)
                             : std::to_string(min_count) + " to " + std::to_string(max_count);
  if (!value.is_array() || value.size() < min_count || value.size() > max_count)
    fail(key, "expected an array of " + count_text + " numbers, found " +
                  (value.is_array() ? "an array of " + std::to_string(value.size())
                                    : type_name(value)));
  std::vector<double> result;
  for (std::size_t i = 0; i < value.size(); ++i)
    result.push_back(as_number(value[i], key + "[" + std::to_string(i) + "]", min, max, unit));
  return result;
}

std::array<double, 3> ConfigNode::vector3(const std::string& key, double min, double max,
                                          const std::string& unit) {
  const auto v = numbers(key, 3, 3, min, max, unit);
  return {v[0], v[1], v[2]};
}

ConfigNode ConfigNode::object(const std::string& key) {
  const nlohmann::json& value = require(key);
  if (!value.is_object()) fail(key, "expected an object, found " + type_name(value));
  return ConfigNode(root_, &value, source_, key_path(key));
}

std::vector<ConfigNode> ConfigNode::objects(const std::string& key, std::size_t min_count,
                                            std::size_t max_count) {
  const nlohmann::json& value = require(key);
  if (!value.is_array() || value.size() < min_count || value.size() > max_count)
    fail(key, "expected an array of " + std::to_string(min_count) + " to " +
                  std::to_string(max_count) + " objects, found " +
                  (value.is_array() ? "an array of " + std::to_string(value.size())
                                    : type_name(value)));
  std::vector<ConfigNode> result;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!value[i].is_object()) fail(item, "expected an object, found " + type_name(value[i]));
    result.push_back(ConfigNode(root_, &value[i], source_, key_path(item)));
  }
  return result;
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> result;
  for (const auto& item : node_->items()) result.push_back(item.key());
  return result;
}

void ConfigNode::finish() {
  std::string unknown;
  for (const auto& item : node_->items())
    if (!taken_.count(item.key())) unknown += (unknown.empty() ? "" : ", ") + item.key();
  if (!unknown.empty()) fail("", "unknown key(s): " + unknown);
}

}  // namespace flight
