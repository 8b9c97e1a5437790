#pragma once
// The isolated rotor meshed as fluid_rig's test meshes it (tests/rig/rig_test.sh: a few thousand
// cells), for the tests of the resolved flow on flight_mesh's zone files.
#include "flight/vehicle.hpp"
#include "geometry/mesh_presets.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "geometry/zone_manifest.hpp"

#include <filesystem>
#include <string>

inline const char* const tiny_rotor_vehicle_file = FLIGHT_VEHICLES_DIR "/isolated_rotor.json";

// Its zone files and manifest in a folder of its own per test (each test is its own process:
// Gmsh keeps global state).
inline std::string tiny_rotor_mesh(const std::string& name) {
  const flight::Vehicle vehicle = flight::load_vehicle(tiny_rotor_vehicle_file, flight::RotorCountRule::one_to_eight);
  cfd::MeshPreset preset = cfd::mesh_preset("coarse");
  preset.sizes.blade_m = 0.06;
  preset.sizes.hub_m = 0.06;
  preset.sizes.rotor_zone_m = 0.15;
  preset.sizes.farfield_m = 10.0;
  const std::string dir = CFD_SLIDING_WORK_DIR "/" + name;
  std::filesystem::create_directories(dir);
  for (const std::string& zone : cfd::zone_names(vehicle)) cfd::mesh_zone(vehicle, preset, zone, dir + "/" + zone + ".msh");
  cfd::write_zone_manifest(dir + "/" + cfd::zone_manifest_file, cfd::make_zone_manifest(vehicle, tiny_rotor_vehicle_file, preset));
  return dir;
}
