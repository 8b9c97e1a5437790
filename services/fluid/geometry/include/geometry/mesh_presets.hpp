#pragma once
// The mesh presets of flight_mesh as data (geometry/presets.json, STYLE.md 4): per preset the
// resolution of the geometry (blade sections, span stations, zone and far-field sizes) and the
// element sizes at the surfaces, which Gmsh interpolates into the volume.
//   in:  presets.json (or another presets file)
//   out: MeshPreset {name, GeometryOptions, MeshSizes}

#include <string>
#include <vector>

namespace cfd {

// Element sizes at the surfaces. The defaults are the coarse preset's (presets.json holds the
// same numbers; MeshPresets.TheCoarsePresetOfThePresetsFileIsTheDefaultGeometryAndSizes checks).
struct MeshSizes {
  double blade_m = 0.015;      // [m] element size on the blades
  double hub_m = 0.03;         // [m] on the hub columns
  double rotor_zone_m = 0.14;  // [m] on the rotor zone boundaries (the interfaces)
  double fuselage_m = 0.2;     // [m] on the fuselage
  double farfield_m = 6.0;     // [m] on the far-field sphere
  // [m] element size at the blades' leading and trailing edges, growing to blade_m within
  // about 2 (blade_m - blade_edge_m) of them (vehicle_geometry.cpp, blade_edge_field); 0: off,
  // blade_m everywhere on the blades (every preset's default). Else in [1e-4, blade_m].
  double blade_edge_m = 0.0;
};

// What is wrong with sizes.blade_edge_m (0, or in [1e-4, blade_m] m), or "" when nothing is.
std::string blade_edge_size_problem(const MeshSizes& sizes);

struct GeometryOptions {
  double zone_radius_factor = 75.0 / 70.0;   // [-] rotor zone radius / propeller radius
  double zone_height_m = 0.3;                // [m] axial extent of an isolated rotor zone
  double farfield_diameter_per_length = 30;  // [-] far-field diameter / reference length L
  int section_points_per_side = 12;          // [-] spline points per section side, less one
  int span_stations = 6;                     // [-] lofted sections from hub radius to tip
};

struct MeshPreset {
  std::string name;
  GeometryOptions geometry;
  MeshSizes sizes;
};

// Every preset of a presets file, in the file's order; refuses (flight::ConfigError naming the
// file and key) unknown keys and out-of-range values.
std::vector<MeshPreset> load_mesh_presets(const std::string& path);
// The presets of the project's presets.json: "coarse" (a 2-core machine: about 150-300
// thousand cells for sd03), "medium", "paper" (about 3 million cells). mesh_preset throws
// std::invalid_argument naming the known presets.
MeshPreset mesh_preset(const std::string& name);
std::vector<std::string> mesh_preset_names();
// The project's presets file (geometry/presets.json in the source tree).
std::string mesh_presets_file();

}  // namespace cfd
