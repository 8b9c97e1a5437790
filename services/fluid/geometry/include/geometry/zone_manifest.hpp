#pragma once
// The contract between the mesh tool and the resolved flow: what a zone mesh folder holds.
// Every patch name of the vehicle's zone meshes is made here, from a typed ZonePatch (its role
// and rotor), and the folder's zones.json (written by flight_mesh beside the .msh files) says
// which vehicle, preset and geometry made the meshes, where each rotor zone lies, and what
// every patch is, so that a reader splits the loads and places the rotating zones from the
// mesh it read, never from names or from a preset it assumes. It also says how the blades were
// lofted ("blade_sections": "splines"); a folder of an older geometry is refused, naming the
// flight_mesh command that makes it again.
//   in:  the vehicle and the preset (flight_mesh), or a zones.json (the resolved flow)
//   out: ZoneManifest; patch names and boundary kinds

#include "cfd/gmsh_reader.hpp"
#include "flight/vehicle.hpp"
#include "geometry/mesh_presets.hpp"
#include "geometry/vehicle_geometry.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cfd {

// What a boundary patch of the vehicle's zone meshes is.
enum class PatchRole : std::uint8_t {
  farfield,   // the far-field sphere (fuselage zone)
  fuselage,   // the airframe's wall
  blades,     // the blades of one rotor (its zone)
  hub,        // the hub column of one rotor (its zone; an uncovered end also in the fuselage zone)
  interface,  // a rotor zone's boundary: towards the fuselage zone, or (partner >= 0) the
              // common plane with the coaxial partner's zone
};

struct ZonePatch {
  PatchRole role = PatchRole::fuselage;
  int rotor = -1;    // blades, hub, interface: the rotor (RotorCommand order)
  int partner = -1;  // interface: the coaxial partner's rotor across the common plane, else -1

  bool operator==(const ZonePatch&) const = default;
};

// The one place patch and zone names are made: "farfield", "fuselage", "blades_<i>", "hub_<i>",
// "interface_rotor_<i>", "interface_rotor_<i>_rotor_<j>"; zones "fuselage_zone", "rotor_<i>".
std::string patch_name(const ZonePatch& patch);
std::string rotor_zone_name(int rotor);
inline constexpr const char* fuselage_zone_name = "fuselage_zone";
BoundaryKind boundary_kind(PatchRole role);
// The load component a wall patch belongs to: its rotor for blades and hub, -1 (the fuselage)
// for the fuselage wall; -1 for patches that carry no load (far field, interfaces).
int load_component(const ZonePatch& patch);

// Every patch the vehicle's zone meshes may hold, by name.
std::map<std::string, ZonePatch> vehicle_patches(const flight::Vehicle& vehicle);
// The two sides of every common plane of a coaxial pair among these patches: the interface
// patch of rotor i towards partner j with that of j towards i (i < j), from their roles, rotors
// and partners.
std::vector<InterfacePair> interface_pairs(const std::map<std::string, ZonePatch>& patches);

// A zone mesh folder: flight_mesh --output DIR writes DIR/<zone>.msh and DIR/zones.json.
struct ZoneManifest {
  std::string vehicle_file;             // the vehicle file flight_mesh read
  std::string vehicle_name;
  std::string preset;                   // the preset's name; geometry and sizes as meshed
  GeometryOptions geometry;             //   (the size flags of flight_mesh override the preset's)
  MeshSizes sizes;
  std::vector<std::string> zones;       // file order: fuselage_zone, rotor_0, ... (<zone>.msh)
  std::vector<RotorZone> rotor_zones;   // [m] body frame, one per rotor (rotor_<i>)
  std::map<std::string, ZonePatch> patches;

  PatchKinds patch_kinds() const;
  std::vector<InterfacePair> interface_pairs() const { return cfd::interface_pairs(patches); }
  // The patch of a mesh's patch name; throws std::invalid_argument naming it if unknown.
  const ZonePatch& patch(const std::string& name) const;
};

inline constexpr const char* zone_manifest_file = "zones.json";

ZoneManifest make_zone_manifest(const flight::Vehicle& vehicle, const std::string& vehicle_file,
                                const MeshPreset& preset);
// Written, fsynced and renamed into place (flight::write_file_atomically); throws
// std::runtime_error naming the file and the system's reason.
void write_zone_manifest(const std::string& path, const ZoneManifest& manifest);
// Refuses (flight::ConfigError naming the file and key) a missing file, unknown keys, roles or
// values out of range.
ZoneManifest read_zone_manifest(const std::string& path);

}  // namespace cfd
