// The mesh presets from their data file; see geometry/mesh_presets.hpp.

#include "geometry/mesh_presets.hpp"

#include "preset_json.hpp"

#include <sstream>
#include <stdexcept>

namespace cfd {

std::string blade_edge_size_problem(const MeshSizes& sizes) {
  const double edge_m = sizes.blade_edge_m;
  if (edge_m == 0.0 || (edge_m >= 1e-4 && edge_m <= sizes.blade_m)) return "";
  std::ostringstream problem;
  problem << "expected 0 (no refinement at the blade edges) or a size in [0.0001, " << sizes.blade_m
          << "] m (at most the blade size blade_m), found " << edge_m;
  return problem.str();
}

GeometryOptions read_geometry_options(flight::ConfigNode g) {
  GeometryOptions o;
  o.zone_radius_factor = g.number("zone_radius_factor", 1.0, 10.0);
  o.zone_height_m = g.number("zone_height_m", 1e-3, 100.0, "m");
  o.farfield_diameter_per_length = g.number("farfield_diameter_per_length", 2.0, 1000.0);
  o.section_points_per_side = static_cast<int>(g.integer("section_points_per_side", 3, 200));
  o.span_stations = static_cast<int>(g.integer("span_stations", 2, 200));
  g.finish();
  return o;
}

MeshSizes read_mesh_sizes(flight::ConfigNode s) {
  MeshSizes z;
  z.blade_m = s.number("blade_m", 1e-4, 10.0, "m");
  z.hub_m = s.number("hub_m", 1e-4, 10.0, "m");
  z.rotor_zone_m = s.number("rotor_zone_m", 1e-4, 10.0, "m");
  z.fuselage_m = s.number("fuselage_m", 1e-4, 10.0, "m");
  z.farfield_m = s.number("farfield_m", 1e-4, 1000.0, "m");
  z.blade_edge_m = s.number_or("blade_edge_m", 0.0, 0.0, 10.0, "m");
  if (const std::string problem = blade_edge_size_problem(z); !problem.empty())
    s.fail("blade_edge_m", problem);
  s.finish();
  return z;
}

nlohmann::json to_json(const GeometryOptions& o) {
  return {{"zone_radius_factor", o.zone_radius_factor}, {"zone_height_m", o.zone_height_m},
          {"farfield_diameter_per_length", o.farfield_diameter_per_length},
          {"section_points_per_side", o.section_points_per_side}, {"span_stations", o.span_stations}};
}

// blade_edge_m only when set, so that a manifest without edge refinement reads as before in
// programs built before the key.
nlohmann::json to_json(const MeshSizes& z) {
  nlohmann::json sizes = {{"blade_m", z.blade_m}, {"hub_m", z.hub_m}, {"rotor_zone_m", z.rotor_zone_m},
                          {"fuselage_m", z.fuselage_m}, {"farfield_m", z.farfield_m}};
  if (z.blade_edge_m > 0.0) sizes["blade_edge_m"] = z.blade_edge_m;
  return sizes;
}

std::string mesh_presets_file() { return FLUID_MESH_PRESETS_FILE; }

std::vector<MeshPreset> load_mesh_presets(const std::string& path) {
  flight::ConfigNode root = flight::ConfigNode::load_file(path);
  root.string_or("description", "");
  flight::ConfigNode all = root.object("presets");
  std::vector<MeshPreset> presets;
  for (const std::string& name : all.keys()) {
    flight::ConfigNode node = all.object(name);
    MeshPreset p;
    p.name = name;
    p.geometry = read_geometry_options(node.object("geometry"));
    p.sizes = read_mesh_sizes(node.object("sizes"));
    node.finish();
    presets.push_back(p);
  }
  all.finish();
  root.finish();
  return presets;
}

std::vector<std::string> mesh_preset_names() {
  std::vector<std::string> names;
  for (const MeshPreset& p : load_mesh_presets(mesh_presets_file())) names.push_back(p.name);
  return names;
}

MeshPreset mesh_preset(const std::string& name) {
  std::string known;
  for (const MeshPreset& p : load_mesh_presets(mesh_presets_file())) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown mesh preset \"" + name + "\"; known presets: " + known +
                              " (" + mesh_presets_file() + ")");
}

}  // namespace cfd
