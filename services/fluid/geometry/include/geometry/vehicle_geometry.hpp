#pragma once
// The CFD geometry of a vehicle file on Gmsh's OpenCASCADE kernel (issue 4, items 1 and 2).
//
// Geometry (body frame: the vehicle file's axes, origin at the centre of mass of the file's
// airframe solids, flight::Vehicle::mass_properties):
// - fuselage: the union of the airframe solids, except the propeller stand-ins (cylinders
//   coaxial with a rotor hub whose radius is within 10 % of the propeller's: they model the
//   blades' mass for the simple estimate, the CFD has the real blades);
// - blades: each blade a solid lofted (smooth, addThruSections) through NACA four-digit
//   sections at span stations, each section two interpolating splines (suction and pressure
//   side) through the cosine-spaced section points with a closed, sharp trailing edge; chord and
//   pitch (collective + twist) linear from the hub radius to the tip, leading edge towards the
//   direction of rotation, suction side towards +axis. The loft meshes in about a second per
//   rotor zone. A ruled loft through the section polygon (until 2026-12-21) made each polygon
//   segment a face whose short edges forced sliver tetrahedra of 1e-12 m^3 (vehicle_geometry.cpp,
//   add_section_wire); a single B-spline through the whole section did not mesh in 100 s;
// - hub: a cylinder of the hub radius along the rotor axis through the whole rotor zone, so
//   that whatever the airframe has inside a rotor zone (a nacelle, an arm) is replaced there
//   by this axisymmetric column, which spinning with the zone does not change an inviscid flow;
// - rotor zone i: a cylinder of radius zone_radius_factor * propeller radius, axial extent
//   hub +- zone_height_m / 2, except that the two zones of a coaxial unit (same unit, coaxial)
//   end at the common plane halfway between their hubs, where they touch; minus hub and blades;
// - fuselage zone: the far-field sphere (diameter farfield_diameter_per_length * L, centred
//   at the centre of mass) minus the fuselage and the rotor zone cylinders.
//
// Meshes: every zone is meshed on its own (its own Gmsh session, see mesh_zone), so the
// meshes on the two sides of an interface are NON-conforming; the sliding-interface code
// matches them by face overlap. One MSH 4.1 file per zone, its cells in the physical volume
// named after the zone, its boundary faces in physical surfaces (the names made from their typed
// role in geometry/zone_manifest.hpp, which also writes the folder's zones.json):
//   fuselage_zone: "farfield", "fuselage", "interface_rotor_<i>" (the part of the zone
//                  boundary of rotor i that this zone touches), "hub_<i>" (an end of hub
//                  column i that no airframe covers: an isolated rotor's hub, or sd03's
//                  where its nacelle ends inside the zones);
//   rotor_<i>:     "blades_<i>", "hub_<i>", "interface_rotor_<i>" (towards the fuselage
//                  zone) and "interface_rotor_<i>_rotor_<j>" (the common plane with rotor j
//                  of the same coaxial unit).
// Where the airframe crosses a rotor zone boundary (sd03's arms) the fuselage zone has no
// interface face there but the rotor zone does: those rotor-side faces overlap nothing and
// act as walls.
//
// Gmsh keeps global state: every function here opens and closes its own session
// (cfd/gmsh_session.hpp), and sessions must not overlap in time. Gmsh 4.8 may assert when one process
// meshes several different geometries in sequence, so mesh one zone per process (the tool
// flight_mesh forks one child per zone).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cfd/gmsh_reader.hpp"
#include "flight/vehicle.hpp"
#include "geometry/mesh_presets.hpp"

namespace cfd {

// --- NACA four-digit section -------------------------------------------------------------

struct NacaFourDigit {
  double max_camber = 0.0;       // [chord] m: first digit / 100
  double camber_position = 0.0;  // [chord] p: second digit / 10
  double thickness = 0.0;        // [chord] t: last two digits / 100
};

// "4412" -> {0.04, 0.4, 0.12}; throws std::invalid_argument on anything else.
NacaFourDigit parse_naca_four_digit(const std::string& designation);

// A closed polygon of the section for unit chord, leading edge at (0, 0), trailing edge at
// (1, 0) (closed trailing edge, coefficient -0.1036), x along the chord, y towards the
// suction side. Cosine spacing with points_per_side intervals per side; points run from the
// trailing edge over the upper side to the leading edge and back, the trailing edge once.
std::vector<Eigen::Vector2d> naca_section_polygon(const NacaFourDigit& section,
                                                  int points_per_side);
// Area of that polygon [chord^2] (shoelace), for checks.
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);

// --- Airframe ---------------------------------------------------------------------------

// The airframe solids that the fuselage wall is the union of (geometry frame, as in the file):
// every airframe solid except the propeller stand-ins (above).
std::vector<flight::Solid> fuselage_solids(const flight::Vehicle& vehicle);

// --- Zones ------------------------------------------------------------------------------

// Zone names in file order: "fuselage_zone", then "rotor_<i>" for every rotor.
std::vector<std::string> zone_names(const flight::Vehicle& vehicle);

// The rotor zones' placement, body frame; checked: zones may touch only at the common plane
// of a coaxial pair, and must lie inside the far field.
struct RotorZone {
  Eigen::Vector3d hub_m;   // [m] hub centre, body frame
  Eigen::Vector3d axis;    // [-] unit thrust direction
  double radius_m = 0.0;   // [m]
  double lower_m = 0.0;    // [m] axial coordinate of the -axis end, from the hub
  double upper_m = 0.0;    // [m] axial coordinate of the +axis end, from the hub
  int partner_below = -1;  // rotor index of the coaxial zone touching at lower_m
  int partner_above = -1;  // rotor index of the coaxial zone touching at upper_m
};
// Throws std::invalid_argument (naming the vehicle file and rotors) on overlapping zones.
std::vector<RotorZone> rotor_zones(const flight::Vehicle& vehicle, const GeometryOptions& options);

// Boundary kinds of every patch name this geometry uses, for read_gmsh.
PatchKinds vehicle_patch_kinds(const flight::Vehicle& vehicle);

struct ZoneMeshReport {
  std::string zone;
  std::string msh_path;
  long long tetrahedra = 0;  // [-] cells
  long long boundary_triangles = 0;
  double geometry_seconds = 0.0;  // [s] wall time of the OCC construction
  double mesh_seconds = 0.0;      // [s] wall time of gmsh::model::mesh::generate(3)
};

// Builds and meshes one zone in its own Gmsh session and writes it as MSH 4.1.
ZoneMeshReport mesh_zone(const flight::Vehicle& vehicle, const MeshPreset& preset,
                         const std::string& zone, const std::string& msh_path);

// --- Mass properties from the geometry (issue 4, item 2) ---------------------------------

// Uniform density over the closed volume of the airframe as the CFD sees it: the union of
// the fuselage (airframe solids without the propeller stand-ins), every hub column and
// every blade; scaled to vehicle.mass_kg. Centre of mass in the vehicle file's geometry
// frame (like flight::Vehicle::mass_properties), inertia about it, body axes. OCC integrals
// (getMass, getCenterOfMass, getMatrixOfInertia); its own Gmsh session.
flight::MassProperties geometry_mass_properties(const flight::Vehicle& vehicle,
                                                const GeometryOptions& options = {});

// The same integrals for the union of the given simple solids (geometry frame), for checks
// against flight::compute_mass_properties (which does not resolve overlaps).
flight::MassProperties occ_mass_properties(const std::vector<flight::Solid>& solids,
                                           double mass_kg);

// Exact integrals over the tetrahedra of a mesh (uniform density, scaled to mass_kg): the
// second implementation the OCC integrals are checked against. Only tetrahedral cells.
flight::MassProperties tetrahedra_mass_properties(const MeshElements& elements, double mass_kg);

// Tetrahedral mesh of the union of the given solids (own Gmsh session), size [m].
MeshElements mesh_solids(const std::vector<flight::Solid>& solids, double size_m);
// Tetrahedral mesh of the airframe solid of geometry_mass_properties (own Gmsh session).
MeshElements mesh_airframe_solid(const flight::Vehicle& vehicle, const GeometryOptions& options,
                                 double size_m);

}  // namespace cfd
