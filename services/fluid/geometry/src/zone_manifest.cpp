// Patch names and the zone manifest; see geometry/zone_manifest.hpp.

#include "geometry/zone_manifest.hpp"

#include "flight/file_sync.hpp"

#include "preset_json.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace cfd {
namespace {

// How the blades were lofted (vehicle_geometry.hpp): written to and required of every manifest,
// so that meshes of an older geometry are made again rather than flown.
constexpr const char* blade_sections = "splines";

constexpr const char* role_names[] = {"farfield", "fuselage", "blades", "hub", "interface"};

const char* role_name(PatchRole role) { return role_names[static_cast<int>(role)]; }

nlohmann::json to_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Vector3d vector_of(flight::ConfigNode& node, const std::string& key, const std::string& unit) {
  const std::array<double, 3> v = node.vector3(key, -1e6, 1e6, unit);
  return {v[0], v[1], v[2]};
}

nlohmann::json to_json(const RotorZone& z) {
  return {{"hub_m", to_json(z.hub_m)}, {"axis", to_json(z.axis)},  {"radius_m", z.radius_m},
          {"lower_m", z.lower_m},      {"upper_m", z.upper_m},     {"partner_below", z.partner_below},
          {"partner_above", z.partner_above}};
}

RotorZone read_rotor_zone(flight::ConfigNode node, long long rotors) {
  RotorZone z;
  z.hub_m = vector_of(node, "hub_m", "m");
  z.axis = vector_of(node, "axis", "");
  z.radius_m = node.number("radius_m", 0.0, 1e6, "m");
  z.lower_m = node.number("lower_m", -1e6, 0.0, "m");
  z.upper_m = node.number("upper_m", 0.0, 1e6, "m");
  z.partner_below = static_cast<int>(node.integer("partner_below", -1, rotors - 1));
  z.partner_above = static_cast<int>(node.integer("partner_above", -1, rotors - 1));
  node.finish();
  return z;
}

ZonePatch read_patch(flight::ConfigNode& node, long long rotors) {
  ZonePatch p;
  const std::string role = node.choice("role", {std::begin(role_names), std::end(role_names)});
  for (int r = 0; r < static_cast<int>(std::size(role_names)); ++r)
    if (role == role_names[r]) p.role = static_cast<PatchRole>(r);
  p.rotor = static_cast<int>(node.integer_or("rotor", -1, -1, rotors - 1));
  p.partner = static_cast<int>(node.integer_or("partner", -1, -1, rotors - 1));
  return p;
}

}  // namespace

std::string rotor_zone_name(int rotor) { return "rotor_" + std::to_string(rotor); }

std::string patch_name(const ZonePatch& p) {
  switch (p.role) {
    case PatchRole::farfield: return "farfield";
    case PatchRole::fuselage: return "fuselage";
    case PatchRole::blades: return "blades_" + std::to_string(p.rotor);
    case PatchRole::hub: return "hub_" + std::to_string(p.rotor);
    case PatchRole::interface:
      return "interface_" + rotor_zone_name(p.rotor) + (p.partner >= 0 ? "_" + rotor_zone_name(p.partner) : "");
  }
  return "unknown";
}

BoundaryKind boundary_kind(PatchRole role) {
  switch (role) {
    case PatchRole::farfield: return BoundaryKind::far_field;
    case PatchRole::interface: return BoundaryKind::interface;
    case PatchRole::fuselage:
    case PatchRole::blades:
    case PatchRole::hub: break;
  }
  return BoundaryKind::slip_wall;
}

int load_component(const ZonePatch& p) {
  return p.role == PatchRole::blades || p.role == PatchRole::hub ? p.rotor : -1;
}

std::map<std::string, ZonePatch> vehicle_patches(const flight::Vehicle& vehicle) {
  std::vector<ZonePatch> all{{PatchRole::farfield}, {PatchRole::fuselage}};
  const int n = static_cast<int>(vehicle.rotors.size());
  for (int i = 0; i < n; ++i) {
    all.push_back({PatchRole::blades, i});
    all.push_back({PatchRole::hub, i});
    all.push_back({PatchRole::interface, i});
    for (int j = 0; j < n; ++j)
      if (j != i) all.push_back({PatchRole::interface, i, j});
  }
  std::map<std::string, ZonePatch> by_name;
  for (const ZonePatch& p : all) by_name.emplace(patch_name(p), p);
  return by_name;
}

std::vector<InterfacePair> interface_pairs(const std::map<std::string, ZonePatch>& patches) {
  std::vector<InterfacePair> pairs;
  for (const auto& [name, p] : patches) {
    if (p.role != PatchRole::interface || p.partner < 0 || p.rotor > p.partner) continue;
    const ZonePatch other{PatchRole::interface, p.partner, p.rotor};
    const auto found = std::find_if(patches.begin(), patches.end(), [&](const auto& entry) { return entry.second == other; });
    if (found == patches.end())
      throw std::invalid_argument("interface patch '" + name + "': no patch of rotor " + std::to_string(p.partner) +
                                  " towards rotor " + std::to_string(p.rotor) + " (its other side)");
    pairs.push_back({name, found->first});
  }
  return pairs;
}

PatchKinds ZoneManifest::patch_kinds() const {
  PatchKinds kinds;
  for (const auto& [name, p] : patches) kinds[name] = boundary_kind(p.role);
  return kinds;
}

const ZonePatch& ZoneManifest::patch(const std::string& name) const {
  const auto found = patches.find(name);
  if (found == patches.end())
    throw std::invalid_argument("patch '" + name + "' is not in the zone manifest of " + vehicle_file +
                                " (preset " + preset + ")");
  return found->second;
}

ZoneManifest make_zone_manifest(const flight::Vehicle& vehicle, const std::string& vehicle_file,
                                const MeshPreset& preset) {
  ZoneManifest m;
  m.vehicle_file = vehicle_file;
  m.vehicle_name = vehicle.name;
  m.preset = preset.name;
  m.geometry = preset.geometry;
  m.sizes = preset.sizes;
  m.zones = zone_names(vehicle);
  m.rotor_zones = rotor_zones(vehicle, preset.geometry);
  m.patches = vehicle_patches(vehicle);
  return m;
}

void write_zone_manifest(const std::string& path, const ZoneManifest& m) {
  nlohmann::json zones = nlohmann::json::array(), patches = nlohmann::json::array();
  for (std::size_t z = 0; z < m.zones.size(); ++z) {
    nlohmann::json zone{{"name", m.zones[z]}, {"file", m.zones[z] + ".msh"}};
    if (z > 0) zone["rotor_zone"] = to_json(m.rotor_zones.at(z - 1));
    zones.push_back(zone);
  }
  for (const auto& [name, p] : m.patches) {
    nlohmann::json patch{{"name", name}, {"role", role_name(p.role)}};
    if (p.rotor >= 0) patch["rotor"] = p.rotor;
    if (p.partner >= 0) patch["partner"] = p.partner;
    patches.push_back(patch);
  }
  const nlohmann::json document{
      {"description", "zone meshes of flight_mesh: which vehicle, preset and geometry made them, where each "
                      "rotor zone lies (body frame, m), what every patch is (geometry/zone_manifest.hpp)"},
      {"vehicle_file", m.vehicle_file}, {"vehicle_name", m.vehicle_name}, {"preset", m.preset},
      {"blade_sections", blade_sections}, {"geometry", to_json(m.geometry)}, {"sizes", to_json(m.sizes)}, {"zones", zones}, {"patches", patches}};
  flight::write_file_atomically(path, document.dump(2) + "\n");
}

ZoneManifest read_zone_manifest(const std::string& path) {
  if (!std::filesystem::exists(path))
    throw flight::ConfigError(path + ": no zone manifest (meshes made by an older flight_mesh? make them again "
                              "with flight_mesh --output " + std::filesystem::path(path).parent_path().string() + ")");
  flight::ConfigNode root = flight::ConfigNode::load_file(path);
  ZoneManifest m;
  root.string_or("description", "");
  m.vehicle_file = root.string("vehicle_file");
  m.vehicle_name = root.string("vehicle_name");
  m.preset = root.string("preset");
  // Manifests before 2026-12-21 have no such key: their blades were ruled polygon lofts.
  if (root.string_or("blade_sections", "polygons") != blade_sections)
    root.fail("blade_sections", std::string("expected \"") + blade_sections +
                                    "\": these meshes were made by an older flight_mesh, whose polygon blade "
                                    "sections left sliver cells (vehicle_geometry.hpp); make them again with "
                                    "flight_mesh --output " + std::filesystem::path(path).parent_path().string());
  m.geometry = read_geometry_options(root.object("geometry"));
  m.sizes = read_mesh_sizes(root.object("sizes"));
  std::vector<flight::ConfigNode> zones = root.objects("zones", 2, 9);
  const long long rotors = static_cast<long long>(zones.size()) - 1;
  for (std::size_t z = 0; z < zones.size(); ++z) {
    m.zones.push_back(zones[z].string("name"));
    const std::string expected = z == 0 ? fuselage_zone_name : rotor_zone_name(static_cast<int>(z - 1));
    if (m.zones.back() != expected) zones[z].fail("name", "expected zone \"" + expected + "\" here");
    if (zones[z].string("file") != expected + ".msh") zones[z].fail("file", "expected " + expected + ".msh");
    if (z > 0) m.rotor_zones.push_back(read_rotor_zone(zones[z].object("rotor_zone"), rotors));
    zones[z].finish();
  }
  for (flight::ConfigNode& node : root.objects("patches", 1, 1000)) {
    const std::string name = node.string("name");
    const ZonePatch p = read_patch(node, rotors);
    if (patch_name(p) != name) node.fail("name", "expected \"" + patch_name(p) + "\" for this role and rotor");
    m.patches.emplace(name, p);
    node.finish();
  }
  try {
    interface_pairs(m.patches);  // every common plane has both sides
  } catch (const std::invalid_argument& e) {
    throw flight::ConfigError(path + ": patches: " + e.what());
  }
  root.finish();
  return m;
}

}  // namespace cfd
