#include "backends.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>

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
  options.security_dir = env_or("FLIGHT_DDS_SECURITY_DIR", "");
  options.security_identity = env_or("FLIGHT_DDS_SECURITY_IDENTITY", "");
  return options;
}

SecurityFiles security_files(const BusOptions& options) {
  namespace fs = std::filesystem;
  if (options.security_identity.empty())
    throw BusError("DDS Security: the security folder " + options.security_dir +
                   " is set but no identity (set FLIGHT_DDS_SECURITY_IDENTITY to a role)");
  const fs::path dir = fs::absolute(options.security_dir);
  const fs::path identity = dir / options.security_identity;
  auto existing = [&](const fs::path& path) {
    if (!fs::is_regular_file(path))
      throw BusError("DDS Security file not found: " + path.string() + " (identity \"" +
                     options.security_identity + "\"; make the folder with deploy/make_security.sh)");
    return path.string();
  };
  SecurityFiles files;
  files.identity_ca = existing(dir / "identity_ca.pem");
  files.permissions_ca = existing(dir / "permissions_ca.pem");
  files.governance = existing(dir / "governance.p7s");
  files.identity_certificate = existing(identity / "cert.pem");
  files.private_key = existing(identity / "key.pem");
  files.permissions = existing(identity / "permissions.p7s");
  return files;
}

std::string security_hint(const BusOptions& options, const std::string& what) {
  if (options.security_dir.empty()) return "";
  return " (DDS Security is on with identity \"" + options.security_identity + "\" from " +
         options.security_dir + ": do its permissions allow " + what + "?)";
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
