// The flow file of a checkpoint; see resolved/flow_checkpoint.hpp. Layout (native byte order):
// magic "FLOWv1\0\0", cells u64, zones u64, time f64, previous_dt f64, completed_steps i64,
// flight_steps i64, zone angles f64[zones], q f64[cells][5], q_n f64[cells][5].

#include "resolved/flow_checkpoint.hpp"

#include "flight/file_sync.hpp"
#include "flight/json_config.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>

namespace flight::resolved {
namespace {

constexpr char flow_file_magic[8] = {'F', 'L', 'O', 'W', 'v', '1', '\0', '\0'};

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <class T>
void put_all(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}
template <class T>
T get(std::ifstream& in, const std::string& path) {
  T value;
  if (!in.read(reinterpret_cast<char*>(&value), sizeof(T))) throw ConfigError(path + ": the flow file is cut short");
  return value;
}
template <class T>
void get_all(std::ifstream& in, std::vector<T>& values, const std::string& path) {
  if (!in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T))))
    throw ConfigError(path + ": the flow file is cut short");
}

}  // namespace

void save_flow_checkpoint(const std::string& path, const FlowCheckpoint& c) {
  const cfd::Solver::FlowState& state = c.state;
  if (const auto parent = std::filesystem::path(path).parent_path(); !parent.empty())
    std::filesystem::create_directories(parent);
  // Assembled in memory (22 MB on the coarse mesh) so that one write-check-sync-rename
  // (flight::write_file_atomically) publishes it whole or not at all.
  std::string bytes;
  bytes.reserve(sizeof flow_file_magic + 6 * sizeof(std::uint64_t) + state.zone_angles.size() * sizeof(double) +
                (state.q.size() + state.q_n.size()) * sizeof(cfd::Conserved));
  bytes.append(flow_file_magic, sizeof flow_file_magic);
  put(bytes, static_cast<std::uint64_t>(state.q.size()));
  put(bytes, static_cast<std::uint64_t>(state.zone_angles.size()));
  put(bytes, state.time);
  put(bytes, state.previous_dt);
  put(bytes, static_cast<std::int64_t>(state.completed_steps));
  put(bytes, c.flight_steps);
  put_all(bytes, state.zone_angles);
  put_all(bytes, state.q);
  put_all(bytes, state.q_n);
  flight::write_file_atomically(path, bytes);
}

FlowCheckpoint load_flow_checkpoint(const std::string& path, std::uint64_t expected_cells,
                                    std::uint64_t expected_zones) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": no flow file to resume from");
  char magic[sizeof flow_file_magic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, flow_file_magic, sizeof magic) != 0)
    throw ConfigError(path + ": not a flow file of this version");
  const auto cells = get<std::uint64_t>(in, path);
  const auto zones = get<std::uint64_t>(in, path);
  if (cells != expected_cells || zones != expected_zones)
    throw ConfigError(path + ": a flow of " + std::to_string(cells) + " cells and " + std::to_string(zones) +
                      " rotor zones, but this mesh has " + std::to_string(expected_cells) + " and " +
                      std::to_string(expected_zones));
  FlowCheckpoint c;
  cfd::Solver::FlowState& state = c.state;
  state.time = get<double>(in, path);
  state.previous_dt = get<double>(in, path);
  state.completed_steps = static_cast<int>(get<std::int64_t>(in, path));
  c.flight_steps = get<std::int64_t>(in, path);
  state.zone_angles.resize(zones);
  get_all(in, state.zone_angles, path);
  state.q.resize(cells);
  state.q_n.resize(cells);
  get_all(in, state.q, path);
  get_all(in, state.q_n, path);
  return c;
}

}  // namespace flight::resolved
