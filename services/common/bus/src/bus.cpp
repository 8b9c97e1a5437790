#include "backends.hpp"

#include <chrono>
#include <cstdlib>

namespace flight::bus {

const char* profile_name(QosProfile profile) {
  switch (profile) {
    case QosProfile::step_stream: return "step_stream";
    case QosProfile::latched: return "latched";
  }
  return "unknown";
}

std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace {
std::string env_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : fallback;
}
}  // namespace

BusOptions BusOptions::from_environment() {
  BusOptions options;
  options.vendor = env_or("FLIGHT_DDS_VENDOR", options.vendor);
  const std::string domain = env_or("FLIGHT_DDS_DOMAIN", "0");
  try {
    options.domain_id = std::stoi(domain);
  } catch (const std::exception&) {
    throw BusError("FLIGHT_DDS_DOMAIN: expected a domain id in [0, 232], found \"" + domain + "\"");
  }
  options.fastdds_profiles = env_or("FLIGHT_FASTDDS_PROFILES", "");
  options.cyclone_config = env_or("FLIGHT_CYCLONE_CONFIG", "");
  return options;
}

std::unique_ptr<Participant> make_participant(const BusOptions& options) {
  if (options.domain_id < 0 || options.domain_id > 232)
    throw BusError("DDS domain id must be in [0, 232], found " + std::to_string(options.domain_id));
  if (options.vendor == "fastdds") return make_fastdds_participant(options);
  if (options.vendor == "cyclone") return make_cyclone_participant(options);
  if (options.vendor == "inproc") return make_inproc_participant(options);
  throw BusError("unknown DDS vendor \"" + options.vendor +
                 "\": expected fastdds, cyclone or inproc");
}

}  // namespace flight::bus
