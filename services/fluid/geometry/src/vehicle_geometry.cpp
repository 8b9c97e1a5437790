// The CFD geometry of a vehicle file on Gmsh's OpenCASCADE kernel; see geometry/vehicle_geometry.hpp.

#include "geometry/vehicle_geometry.hpp"

#include "cfd/gmsh_session.hpp"
#include "geometry/zone_manifest.hpp"

#include <gmsh.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace cfd {
namespace {

using flight::Propeller;
using flight::Rotor;
using flight::Solid;
using flight::Vehicle;

constexpr double pi = std::numbers::pi;
constexpr double geometry_tolerance_m = 1e-5;  // [m] classification of faces by position

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using DimTags = gmsh::vectorpair;

DimTags volumes(const std::vector<int>& tags) {
  DimTags result;
  for (const int tag : tags) result.emplace_back(3, tag);
  return result;
}

std::vector<int> volume_tags(const DimTags& dim_tags) {
  std::vector<int> tags;
  for (const auto& [dim, tag] : dim_tags)
    if (dim == 3) tags.push_back(tag);
  return tags;
}

// --- Simple solids ---------------------------------------------------------------------

int add_cylinder(const Eigen::Vector3d& base_m, const Eigen::Vector3d& along_m, double radius_m) {
  return gmsh::model::occ::addCylinder(base_m.x(), base_m.y(), base_m.z(), along_m.x(), along_m.y(),
                                       along_m.z(), radius_m);
}

// A file solid, shifted by -origin_m (to the body frame when origin_m is the centre of mass).
int add_solid(const Solid& solid, const Eigen::Vector3d& origin_m) {
  const Eigen::Vector3d c = solid.center_m - origin_m;
  switch (solid.kind) {
    case Solid::Kind::box: {
      const Eigen::Vector3d corner = c - 0.5 * solid.size_m;
      return gmsh::model::occ::addBox(corner.x(), corner.y(), corner.z(), solid.size_m.x(),
                                      solid.size_m.y(), solid.size_m.z());
    }
    case Solid::Kind::ellipsoid: {
      // A unit sphere stretched by the semi-axes (OCC turns it into a B-spline solid).
      const int tag = gmsh::model::occ::addSphere(c.x(), c.y(), c.z(), 1.0);
      gmsh::model::occ::dilate({{3, tag}}, c.x(), c.y(), c.z(), solid.size_m.x(), solid.size_m.y(),
                               solid.size_m.z());
      return tag;
    }
    case Solid::Kind::cylinder: {
      const double length_m = solid.size_m.y();
      const Eigen::Vector3d axis = solid.axis.normalized();
      return add_cylinder(c - 0.5 * length_m * axis, length_m * axis, solid.size_m.x());
    }
  }
  throw std::invalid_argument("unknown solid kind");
}

// The union of the given volumes; one or more volumes (disjoint pieces stay separate).
std::vector<int> fuse_all(const std::vector<int>& tags) {
  if (tags.size() < 2) return tags;
  DimTags out;
  std::vector<DimTags> map;
  gmsh::model::occ::fuse(volumes({tags.front()}), volumes({tags.begin() + 1, tags.end()}), out,
                         map);
  return volume_tags(out);
}

// A cylinder coaxial with a rotor hub whose radius is the propeller's (within 10 %): the
// mass stand-in of the blades in the simple airframe description, not a CFD surface.
bool is_propeller_stand_in(const Solid& solid, const Vehicle& vehicle) {
  if (solid.kind != Solid::Kind::cylinder) return false;
  for (const Rotor& rotor : vehicle.rotors) {
    const Propeller& propeller = vehicle.propeller_of(rotor);
    const bool coaxial = std::abs(std::abs(solid.axis.normalized().dot(rotor.axis)) - 1.0) < 1e-6;
    const Eigen::Vector3d offset = solid.center_m - rotor.position_m;
    const bool at_hub = (offset - offset.dot(rotor.axis) * rotor.axis).norm() < 1e-3 &&
                        std::abs(offset.dot(rotor.axis)) < 1e-3;
    const bool propeller_sized =
        std::abs(solid.size_m.x() - propeller.radius_m) < 0.1 * propeller.radius_m;
    if (coaxial && at_hub && propeller_sized) return true;
  }
  return false;
}

}  // namespace

std::vector<Solid> fuselage_solids(const Vehicle& vehicle) {
  std::vector<Solid> result;
  for (const Solid& solid : vehicle.airframe)
    if (!is_propeller_stand_in(solid, vehicle)) result.push_back(solid);
  return result;
}

namespace {

std::vector<int> add_solids(const std::vector<Solid>& solids, const Eigen::Vector3d& origin_m) {
  std::vector<int> tags;
  for (const Solid& solid : solids) tags.push_back(add_solid(solid, origin_m));
  return tags;
}

// --- Blades ----------------------------------------------------------------------------

// Unit vectors of one blade: span (radial), motion (direction of rotation) and axis.
struct BladeFrame {
  Eigen::Vector3d span, motion, axis;
};

BladeFrame blade_frame(const Rotor& rotor, int blade, int blade_count) {
  const Eigen::Vector3d axis = rotor.axis.normalized();
  // A reference direction in the rotor plane, the same for every rotor with this axis.
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX() - axis.x() * axis;
  if (reference.norm() < 0.5) reference = Eigen::Vector3d::UnitZ() - axis.z() * axis;
  reference.normalize();
  const double azimuth_rad = 2.0 * pi * blade / blade_count;
  const Eigen::Vector3d span = Eigen::AngleAxisd(azimuth_rad, axis) * reference;
  // Angular velocity spin * axis moves a point at span r along spin * axis x span.
  return {span, rotor.spin * axis.cross(span), axis};
}

// The first lofted station lies inside the hub column, so that the blade root is fused into
// the hub without a gap between the flat root section and the curved hub surface.
double blade_root_station_m(const Propeller& propeller, const std::vector<Eigen::Vector2d>& unit,
                            double pitch_rad) {
  double tangential_extent = 0.0;  // [m] largest offset from the pitch axis along the motion
  for (const Eigen::Vector2d& p : unit)
    tangential_extent =
        std::max(tangential_extent,
                 std::abs(((p.x() - 0.25) * std::cos(pitch_rad) - p.y() * std::sin(pitch_rad)) *
                          propeller.root_chord_m));
  const double inside = 0.9 * propeller.hub_radius_m;
  return std::sqrt(std::max(0.0, inside * inside - tangential_extent * tangential_extent));
}

// Section points of one station [m]: chord c, pitch theta about the quarter chord, nose up
// towards +axis; the chord runs from the leading edge against the motion.
std::vector<Eigen::Vector3d> station_points(const std::vector<Eigen::Vector2d>& unit,
                                            const BladeFrame& frame, const Eigen::Vector3d& hub_m,
                                            double radius_m, double chord_m, double pitch_rad) {
  const Eigen::Vector3d chordwise =
      -(std::cos(pitch_rad) * frame.motion + std::sin(pitch_rad) * frame.axis);
  const Eigen::Vector3d normal =
      std::cos(pitch_rad) * frame.axis - std::sin(pitch_rad) * frame.motion;
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& p : unit)
    points.push_back(hub_m + radius_m * frame.span + (p.x() - 0.25) * chord_m * chordwise +
                     p.y() * chord_m * normal);
  return points;
}

// One section as two interpolating splines through the section points: trailing edge over the
// suction side to the leading edge, and back over the pressure side. A polygon of straight
// lines (as before 2026-12-21) makes every segment its own curve and, lofted, every segment x
// span interval its own narrow face; Gmsh must put a mesh edge on each, so the cosine-clustered
// segments at the leading and trailing edges (1.4 mm at the coarse tip) forced tetrahedra of
// 1e-12 m^3 beside 25 mm ones, and those slivers kept the inner iterations from converging.
// Smooth sides leave one sharp edge (the trailing edge) and two faces per blade side.
int add_section_wire(const std::vector<Eigen::Vector3d>& points) {
  std::vector<int> point_tags;
  for (const Eigen::Vector3d& p : points)
    point_tags.push_back(gmsh::model::occ::addPoint(p.x(), p.y(), p.z()));
  // points: trailing edge, suction side, leading edge at the middle, pressure side.
  const std::size_t leading_edge = point_tags.size() / 2;
  std::vector<int> suction(point_tags.begin(), point_tags.begin() + leading_edge + 1);
  std::vector<int> pressure(point_tags.begin() + leading_edge, point_tags.end());
  pressure.push_back(point_tags.front());
  return gmsh::model::occ::addWire(
      {gmsh::model::occ::addSpline(suction), gmsh::model::occ::addSpline(pressure)});
}

struct BladeStation {
  double radius_m, chord_m, pitch_rad;
};

std::vector<BladeStation> blade_stations(const Propeller& propeller,
                                         const std::vector<Eigen::Vector2d>& unit,
                                         const GeometryOptions& options) {
  const auto pitch_at = [&](double fraction) {
    return (propeller.collective_deg + propeller.root_twist_deg +
            fraction * (propeller.tip_twist_deg - propeller.root_twist_deg)) *
           pi / 180.0;
  };
  std::vector<BladeStation> stations;
  const double root_pitch = pitch_at(0.0);
  stations.push_back(
      {blade_root_station_m(propeller, unit, root_pitch), propeller.root_chord_m, root_pitch});
  const int count = std::max(2, options.span_stations);
  for (int k = 0; k < count; ++k) {
    const double fraction = static_cast<double>(k) / (count - 1);
    stations.push_back(
        {propeller.hub_radius_m + fraction * (propeller.radius_m - propeller.hub_radius_m),
         propeller.root_chord_m + fraction * (propeller.tip_chord_m - propeller.root_chord_m),
         pitch_at(fraction)});
  }
  return stations;
}

int add_blade(const Vehicle& vehicle, const Rotor& rotor, const Eigen::Vector3d& hub_m, int blade,
              const GeometryOptions& options) {
  const Propeller& propeller = vehicle.propeller_of(rotor);
  const auto unit = naca_section_polygon(parse_naca_four_digit(propeller.section),
                                         options.section_points_per_side);
  const BladeFrame frame = blade_frame(rotor, blade, propeller.blade_count);
  std::vector<int> wires;
  for (const BladeStation& s : blade_stations(propeller, unit, options))
    wires.push_back(
        add_section_wire(station_points(unit, frame, hub_m, s.radius_m, s.chord_m, s.pitch_rad)));
  DimTags out;
  gmsh::model::occ::addThruSections(wires, out, -1, /*makeSolid=*/true, /*makeRuled=*/false);
  const auto tags = volume_tags(out);
  if (tags.size() != 1)
    throw std::runtime_error(vehicle.source_file + ": rotor \"" + rotor.name +
                             "\": lofting blade " + std::to_string(blade) + " gave " +
                             std::to_string(tags.size()) + " volumes instead of one");
  return tags.front();
}

// Hub column and blades of one rotor (body frame).
struct RotorSolids {
  int hub = -1;
  std::vector<int> blades;
};

RotorSolids add_rotor_solids(const Vehicle& vehicle, std::size_t rotor_index, const RotorZone& zone,
                             const GeometryOptions& options) {
  const Rotor& rotor = vehicle.rotors[rotor_index];
  const Propeller& propeller = vehicle.propeller_of(rotor);
  RotorSolids solids;
  solids.hub = add_cylinder(zone.hub_m + zone.lower_m * zone.axis,
                            (zone.upper_m - zone.lower_m) * zone.axis, propeller.hub_radius_m);
  for (int blade = 0; blade < propeller.blade_count; ++blade)
    solids.blades.push_back(add_blade(vehicle, rotor, zone.hub_m, blade, options));
  return solids;
}

int add_zone_cylinder(const RotorZone& zone) {
  return add_cylinder(zone.hub_m + zone.lower_m * zone.axis,
                      (zone.upper_m - zone.lower_m) * zone.axis, zone.radius_m);
}

// --- Rotor zone placement ---------------------------------------------------------------

bool coaxial(const Rotor& a, const Rotor& b) {
  const bool parallel = std::abs(std::abs(a.axis.dot(b.axis)) - 1.0) < 1e-9;
  const Eigen::Vector3d d = b.position_m - a.position_m;
  return parallel && (d - d.dot(a.axis) * a.axis).norm() < geometry_tolerance_m;
}

// Bounding sphere radius of a zone about its hub [m].
double bounding_radius_m(const RotorZone& z) {
  return std::hypot(z.radius_m, std::max(std::abs(z.lower_m), std::abs(z.upper_m)));
}

void require_separate_zones(const Vehicle& vehicle, const std::vector<RotorZone>& zones) {
  for (std::size_t i = 0; i < zones.size(); ++i)
    for (std::size_t j = i + 1; j < zones.size(); ++j) {
      if (zones[i].partner_above == static_cast<int>(j) ||
          zones[i].partner_below == static_cast<int>(j))
        continue;
      const double distance = (zones[i].hub_m - zones[j].hub_m).norm();
      if (distance < bounding_radius_m(zones[i]) + bounding_radius_m(zones[j]))
        throw std::invalid_argument(
            vehicle.source_file + ": the rotor zones of \"" + vehicle.rotors[i].name + "\" and \"" +
            vehicle.rotors[j].name + "\" may overlap (hubs " + format(distance) +
            " m apart, zones of bounding radius " + format(bounding_radius_m(zones[i])) +
            " m and " + format(bounding_radius_m(zones[j])) +
            " m); only the two zones of a coaxial unit may touch");
    }
}

// The blade must fit axially inside its zone (a steep root pitch on a thin zone would not).
void require_blades_inside(const Vehicle& vehicle, std::size_t rotor_index, const RotorZone& zone,
                           const GeometryOptions& options) {
  const Rotor& rotor = vehicle.rotors[rotor_index];
  const Propeller& propeller = vehicle.propeller_of(rotor);
  const auto unit = naca_section_polygon(parse_naca_four_digit(propeller.section),
                                         options.section_points_per_side);
  const BladeFrame frame = blade_frame(rotor, 0, propeller.blade_count);
  for (const BladeStation& s : blade_stations(propeller, unit, options))
    for (const Eigen::Vector3d& p :
         station_points(unit, frame, Eigen::Vector3d::Zero(), s.radius_m, s.chord_m, s.pitch_rad)) {
      const double axial = p.dot(zone.axis);
      if (axial <= zone.lower_m || axial >= zone.upper_m)
        throw std::invalid_argument(vehicle.source_file + ": the blades of rotor \"" + rotor.name +
                                    "\" reach " + format(axial) +
                                    " m along the axis, outside its zone [" + format(zone.lower_m) +
                                    ", " + format(zone.upper_m) + "] m");
    }
  if (propeller.radius_m >= zone.radius_m)
    throw std::invalid_argument(vehicle.source_file + ": rotor \"" + rotor.name +
                                "\": zone radius must exceed the propeller radius");
}

// --- Face classification ----------------------------------------------------------------

Eigen::Vector3d point_on_surface(int surface) {
  std::vector<double> lo, hi, xyz;
  gmsh::model::getParametrizationBounds(2, surface, lo, hi);
  gmsh::model::getValue(2, surface, {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])}, xyz);
  return {xyz[0], xyz[1], xyz[2]};
}

// Largest distance from the zone axis of the corners of a surface's bounding box [m].
double bounding_box_radial_extent_m(int surface, const RotorZone& zone) {
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(2, surface, x0, y0, z0, x1, y1, z1);
  double extent = 0.0;
  for (const double x : {x0, x1})
    for (const double y : {y0, y1})
      for (const double z : {z0, z1}) {
        const Eigen::Vector3d d = Eigen::Vector3d(x, y, z) - zone.hub_m;
        extent = std::max(extent, (d - d.dot(zone.axis) * zone.axis).norm());
      }
  return extent;
}

struct AxialRadial {
  double axial, radial;
};

AxialRadial in_zone_coordinates(const Eigen::Vector3d& p, const RotorZone& zone) {
  const Eigen::Vector3d d = p - zone.hub_m;
  const double axial = d.dot(zone.axis);
  return {axial, (d - axial * zone.axis).norm()};
}

enum class ZoneFace { none, lateral, lower_cap, upper_cap };

// Which part of the boundary of the zone's cylinder (if any) a surface lies on.
ZoneFace zone_face_of(const Eigen::Vector3d& p, const RotorZone& zone) {
  const auto [axial, radial] = in_zone_coordinates(p, zone);
  const double tol = geometry_tolerance_m;
  if (std::abs(radial - zone.radius_m) < tol && axial > zone.lower_m - tol &&
      axial < zone.upper_m + tol)
    return ZoneFace::lateral;
  if (radial < zone.radius_m + tol && std::abs(axial - zone.lower_m) < tol)
    return ZoneFace::lower_cap;
  if (radial < zone.radius_m + tol && std::abs(axial - zone.upper_m) < tol)
    return ZoneFace::upper_cap;
  return ZoneFace::none;
}

// What a boundary surface of rotor zone i is.
ZonePatch rotor_zone_patch(int surface, int rotor, const RotorZone& zone, double hub_radius_m) {
  const Eigen::Vector3d p = point_on_surface(surface);
  switch (zone_face_of(p, zone)) {
    case ZoneFace::lateral:
      return {PatchRole::interface, rotor};
    case ZoneFace::lower_cap:
      return {PatchRole::interface, rotor, zone.partner_below};
    case ZoneFace::upper_cap:
      return {PatchRole::interface, rotor, zone.partner_above};
    case ZoneFace::none:
      break;
  }
  if (std::abs(in_zone_coordinates(p, zone).radial - hub_radius_m) < geometry_tolerance_m)
    return {PatchRole::hub, rotor};
  return {PatchRole::blades, rotor};
}

// What a boundary surface of the fuselage zone is.
ZonePatch fuselage_zone_patch(int surface, const std::vector<RotorZone>& zones,
                                const std::vector<double>& hub_radii_m, double farfield_radius_m) {
  const Eigen::Vector3d p = point_on_surface(surface);
  if (std::abs(p.norm() - farfield_radius_m) < 1e-6 * farfield_radius_m) return {PatchRole::farfield};
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const ZoneFace face = zone_face_of(p, zones[i]);
    if (face == ZoneFace::none) continue;
    // An end of the hub column that no airframe continues is a wall, not an interface.
    const bool cap = face != ZoneFace::lateral;
    if (cap &&
        bounding_box_radial_extent_m(surface, zones[i]) <
            zones[i].radius_m - geometry_tolerance_m &&
        bounding_box_radial_extent_m(surface, zones[i]) <
            std::sqrt(3.0) * hub_radii_m[i] + geometry_tolerance_m)
      return {PatchRole::hub, static_cast<int>(i)};
    return {PatchRole::interface, static_cast<int>(i)};
  }
  return {PatchRole::fuselage};
}

// --- Meshing one model -------------------------------------------------------------------

std::vector<int> boundary_surfaces(int volume) {
  DimTags boundary;
  gmsh::model::getBoundary({{3, volume}}, boundary, /*combined=*/false, /*oriented=*/false);
  std::vector<int> surfaces;
  for (const auto& [dim, tag] : boundary) surfaces.push_back(std::abs(tag));
  return surfaces;
}

// The boundary surfaces of a zone by patch name (the order of the physical groups), each
// patch with what it is.
struct PatchSurfaces {
  ZonePatch patch;
  std::vector<int> surfaces;
};
using SurfacesByName = std::map<std::string, PatchSurfaces>;

void add_surface(SurfacesByName& by_name, const ZonePatch& patch, int surface) {
  PatchSurfaces& entry = by_name[patch_name(patch)];
  entry.patch = patch;
  entry.surfaces.push_back(surface);
}

// Physical surfaces from a name per surface; returns nothing, groups are named.
void add_physical_surfaces(const SurfacesByName& by_name) {
  for (const auto& [name, entry] : by_name) {
    const std::vector<int>& surfaces = entry.surfaces;
    const int group = gmsh::model::addPhysicalGroup(2, surfaces);
    gmsh::model::setPhysicalName(2, group, name);
  }
}

// Mesh sizes at the points of the named surfaces; the smallest size wins on shared points.
void set_sizes(const SurfacesByName& by_name, const std::function<double(const ZonePatch&)>& size_of) {
  std::vector<std::pair<double, DimTags>> by_size;
  for (const auto& [name, entry] : by_name) {
    DimTags faces, points;
    for (const int s : entry.surfaces) faces.emplace_back(2, s);
    gmsh::model::getBoundary(faces, points, false, false, /*recursive=*/true);
    by_size.emplace_back(size_of(entry.patch), points);
  }
  std::sort(by_size.begin(), by_size.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [size, points] : by_size) gmsh::model::mesh::setSize(points, size);
}

double patch_size(const ZonePatch& patch, const MeshSizes& sizes) {
  switch (patch.role) {
    case PatchRole::farfield: return sizes.farfield_m;
    case PatchRole::fuselage: return sizes.fuselage_m;
    case PatchRole::blades: return sizes.blade_m;
    case PatchRole::hub: return sizes.hub_m;
    case PatchRole::interface: break;
  }
  return sizes.rotor_zone_m;
}

// --- Refinement at the blades' edges (MeshSizes::blade_edge_m) ------------------------------

// The blades' surfaces, their boundary curves, and of those the leading and trailing edges: the
// curves that run along the span, from the hub to the tip (their ends' distances from the axis
// differ by more than half the blade's span; the root and tip section curves keep one radius).
struct BladeEdges {
  std::vector<int> edges, surfaces, curves;
};

BladeEdges blade_edges(const SurfacesByName& by_name, const RotorZone& zone, double span_m) {
  BladeEdges b;
  std::set<int> curves, edges;
  for (const auto& [name, entry] : by_name) {
    if (entry.patch.role != PatchRole::blades) continue;
    DimTags faces, boundary;
    for (const int s : entry.surfaces) faces.emplace_back(2, s);
    b.surfaces.insert(b.surfaces.end(), entry.surfaces.begin(), entry.surfaces.end());
    gmsh::model::getBoundary(faces, boundary, /*combined=*/false, /*oriented=*/false);
    for (const auto& [dim, signed_tag] : boundary) {
      const int curve = std::abs(signed_tag);
      curves.insert(curve);
      DimTags ends;
      gmsh::model::getBoundary({{1, curve}}, ends, false, false);
      if (ends.size() != 2) continue;  // a closed curve runs round, not along the span
      std::vector<double> radial;
      for (const auto& [end_dim, end_tag] : ends) {
        std::vector<double> xyz;
        gmsh::model::getValue(0, std::abs(end_tag), {}, xyz);
        radial.push_back(in_zone_coordinates({xyz[0], xyz[1], xyz[2]}, zone).radial);
      }
      if (std::abs(radial[0] - radial[1]) > 0.5 * span_m) edges.insert(curve);
    }
  }
  b.edges.assign(edges.begin(), edges.end());
  b.curves.assign(curves.begin(), curves.end());
  return b;
}

std::vector<double> as_numbers(const std::vector<int>& tags) { return {tags.begin(), tags.end()}; }

// Sizes on the blades' surfaces: edge_m within edge_m of a leading or trailing edge, growing
// linearly to blade_m at 2 (blade_m - edge_m) farther (a grading of 0.5), blade_m beyond. A Gmsh
// Distance field to the edge curves (measured to sample points a quarter of edge_m apart)
// through a Threshold, restricted to the blade surfaces and their curves, as the background
// field. Why a field: the loft's only model points are the sections' ends at root and tip, so
// sizes at points would spread over the whole blade by interpolation, and Gmsh's curvature
// sizing (MeshSizeFromCurvature) is global, it would refine the hub column and the interfaces
// too. Why restricted: unrestricted, the field also fills a tube of small cells round every edge
// in the volume (the coarse isolated rotor zone: 18,180 cells, 75,273 with 0.006 m edges).
void set_blade_edge_field(const BladeEdges& blades, double edge_m, double blade_m) {
  if (blades.edges.empty())
    throw GmshError("blade_edge_m: found no leading or trailing edge curves on the blades");
  double longest_m = 0.0;
  for (const int c : blades.edges) {
    double length_m = 0.0;
    gmsh::model::occ::getMass(1, c, length_m);
    longest_m = std::max(longest_m, length_m);
  }
  namespace field = gmsh::model::mesh::field;
  const int distance = field::add("Distance");
  field::setNumbers(distance, "CurvesList", as_numbers(blades.edges));
  field::setNumber(distance, "NumPointsPerCurve", std::ceil(longest_m / (0.25 * edge_m)) + 1);
  const int threshold = field::add("Threshold");
  field::setNumber(threshold, "InField", distance);
  field::setNumber(threshold, "SizeMin", edge_m);
  field::setNumber(threshold, "SizeMax", blade_m);
  field::setNumber(threshold, "DistMin", edge_m);
  field::setNumber(threshold, "DistMax", edge_m + 2.0 * (blade_m - edge_m));
  const int restrict = field::add("Restrict");
  field::setNumber(restrict, "InField", threshold);
  field::setNumbers(restrict, "SurfacesList", as_numbers(blades.surfaces));
  field::setNumbers(restrict, "CurvesList", as_numbers(blades.curves));
  field::setAsBackgroundMesh(restrict);
}

// The surface mesh with the blades sized by set_blade_edge_field. Gmsh sizes a surface's
// interior by the smaller of the field and its boundary nodes' sizes interpolated across it
// (Mesh.MeshSizeExtendFromBoundary); a blade side is bounded by both edges, so that
// interpolation would carry edge_m over the whole chord (in one pass the coarse isolated rotor
// zone's blades came out at 0.006 m all over: 62,846 cells). Hence two passes: every surface as
// without the option (the blades' curves already sized by the field), then the blades again
// from the field alone (34,808 cells). The volume then grows from the surface mesh as before.
void generate_surfaces_with_refined_blade_edges(const BladeEdges& blades) {
  gmsh::model::mesh::generate(2);
  DimTags blade_surfaces;
  for (const int s : blades.surfaces) blade_surfaces.emplace_back(2, s);
  gmsh::model::mesh::clear(blade_surfaces);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshOnlyEmpty", 1);
  gmsh::model::mesh::generate(2);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
  // Mesh.MeshOnlyEmpty stays on: after the clear, generate(3) would otherwise mesh every
  // surface again in one pass (and undo the blades' second one).
}

// Elements of one Gmsh type in the whole model (4: 4-node tetrahedron, 2: 3-node triangle).
long long element_count(int gmsh_element_type) {
  std::vector<std::size_t> tags, nodes;
  gmsh::model::mesh::getElementsByType(gmsh_element_type, tags, nodes, -1);
  return static_cast<long long>(tags.size());
}

// Names the volume and its faces, sizes, meshes and writes the current model.
// blades: where sizes.blade_edge_m refines (nothing in the fuselage zone).
void mesh_and_write(int volume, const std::string& zone,
                    const SurfacesByName& by_name, const MeshSizes& sizes,
                    const BladeEdges& blades, const std::string& msh_path,
                    ZoneMeshReport& report) {
  const int group = gmsh::model::addPhysicalGroup(3, {volume});
  gmsh::model::setPhysicalName(3, group, zone);
  add_physical_surfaces(by_name);
  double largest = 0.0;
  for (const auto& [name, entry] : by_name) largest = std::max(largest, patch_size(entry.patch, sizes));
  gmsh::option::setNumber("Mesh.MeshSizeMax", largest);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  set_sizes(by_name, [&](const ZonePatch& patch) { return patch_size(patch, sizes); });
  const bool refine_edges = sizes.blade_edge_m > 0.0 && !blades.surfaces.empty();
  if (refine_edges) set_blade_edge_field(blades, sizes.blade_edge_m, sizes.blade_m);
  const auto start = std::chrono::steady_clock::now();
  try {
    if (refine_edges) generate_surfaces_with_refined_blade_edges(blades);
    gmsh::model::mesh::generate(3);
  } catch (...) {
    throw GmshError(zone + ": Gmsh failed to generate the 3D mesh");
  }
  report.mesh_seconds = seconds_since(start);
  report.tetrahedra = element_count(4);
  report.boundary_triangles = element_count(2);
  if (report.tetrahedra == 0) throw GmshError(zone + ": Gmsh produced no tetrahedra");
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(msh_path);
}

int single_volume(const DimTags& out, const std::string& what) {
  const auto tags = volume_tags(out);
  if (tags.size() != 1)
    throw GmshError(what + ": the boolean operation gave " + std::to_string(tags.size()) +
                    " volumes instead of one");
  return tags.front();
}

int build_rotor_zone(const Vehicle& vehicle, std::size_t rotor, const std::vector<RotorZone>& zones,
                     const GeometryOptions& options) {
  const int cylinder = add_zone_cylinder(zones[rotor]);
  const RotorSolids solids = add_rotor_solids(vehicle, rotor, zones[rotor], options);
  std::vector<int> tools = solids.blades;
  tools.push_back(solids.hub);
  DimTags out;
  std::vector<DimTags> map;
  gmsh::model::occ::cut({{3, cylinder}}, volumes(tools), out, map);
  gmsh::model::occ::synchronize();
  return single_volume(out, rotor_zone_name(static_cast<int>(rotor)));
}

double farfield_radius_m(const Vehicle& vehicle, const GeometryOptions& options) {
  return 0.5 * options.farfield_diameter_per_length * vehicle.reference_length_m;
}

int build_fuselage_zone(const Vehicle& vehicle, const std::vector<RotorZone>& zones,
                        const GeometryOptions& options) {
  const int sphere = gmsh::model::occ::addSphere(0, 0, 0, farfield_radius_m(vehicle, options));
  std::vector<int> tools =
      add_solids(fuselage_solids(vehicle), vehicle.mass_properties.center_of_mass_m);
  for (const RotorZone& zone : zones) tools.push_back(add_zone_cylinder(zone));
  // Hub columns as tools too, so that the zone caps are split where a hub column ends.
  for (std::size_t i = 0; i < zones.size(); ++i)
    tools.push_back(add_cylinder(zones[i].hub_m + zones[i].lower_m * zones[i].axis,
                                 (zones[i].upper_m - zones[i].lower_m) * zones[i].axis,
                                 vehicle.propeller_of(vehicle.rotors[i]).hub_radius_m));
  DimTags out;
  std::vector<DimTags> map;
  gmsh::model::occ::cut({{3, sphere}}, volumes(tools), out, map);
  gmsh::model::occ::synchronize();
  return single_volume(out, fuselage_zone_name);
}

// --- Integrals ----------------------------------------------------------------------------

// Volume [m^3], centroid [m] and inertia per unit density about the centroid [m^5].
struct VolumeMoments {
  double volume_m3 = 0.0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_m5 = Eigen::Matrix3d::Zero();
};

Eigen::Matrix3d parallel_axis(double volume_m3, const Eigen::Vector3d& d) {
  return volume_m3 * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

// Sum of parts about their common centroid.
VolumeMoments combine(const std::vector<VolumeMoments>& parts) {
  VolumeMoments total;
  for (const auto& part : parts) {
    total.volume_m3 += part.volume_m3;
    total.centroid_m += part.volume_m3 * part.centroid_m;
  }
  if (!(total.volume_m3 > 0.0)) throw std::invalid_argument("mass properties: no volume");
  total.centroid_m /= total.volume_m3;
  for (const auto& part : parts)
    total.inertia_m5 +=
        part.inertia_m5 + parallel_axis(part.volume_m3, part.centroid_m - total.centroid_m);
  return total;
}

flight::MassProperties scaled(const VolumeMoments& moments, double mass_kg) {
  if (!(mass_kg > 0.0)) throw std::invalid_argument("mass properties: mass must be > 0");
  flight::MassProperties result;
  result.mass_kg = mass_kg;
  result.volume_m3 = moments.volume_m3;
  result.center_of_mass_m = moments.centroid_m;
  result.inertia_kg_m2 = mass_kg / moments.volume_m3 * moments.inertia_m5;
  result.inertia_kg_m2 = 0.5 * (result.inertia_kg_m2 + result.inertia_kg_m2.transpose()).eval();
  return result;
}

// OCC's integrals of one volume: GProp's matrix of inertia is about the centre of mass, in
// the global axes, with the products of inertia as -integral(x y) (checked in the tests).
VolumeMoments occ_moments(int volume) {
  VolumeMoments m;
  gmsh::model::occ::getMass(3, volume, m.volume_m3);
  gmsh::model::occ::getCenterOfMass(3, volume, m.centroid_m.x(), m.centroid_m.y(),
                                    m.centroid_m.z());
  std::vector<double> matrix;
  gmsh::model::occ::getMatrixOfInertia(3, volume, matrix);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.inertia_m5(r, c) = matrix[3 * r + c];
  return m;
}

VolumeMoments occ_moments(const std::vector<int>& volume_list) {
  std::vector<VolumeMoments> parts;
  for (const int v : volume_list) parts.push_back(occ_moments(v));
  return combine(parts);
}

// The airframe solid of geometry_mass_properties, geometry frame; the fused volumes.
std::vector<int> build_airframe_solid(const Vehicle& vehicle, const GeometryOptions& options) {
  std::vector<int> tags = add_solids(fuselage_solids(vehicle), Eigen::Vector3d::Zero());
  // Zones placed in the geometry frame (origin zero) for the hub columns and blades.
  Vehicle in_geometry_frame = vehicle;
  in_geometry_frame.mass_properties.center_of_mass_m.setZero();
  const auto zones = rotor_zones(in_geometry_frame, options);
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const RotorSolids solids = add_rotor_solids(vehicle, i, zones[i], options);
    tags.push_back(solids.hub);
    tags.insert(tags.end(), solids.blades.begin(), solids.blades.end());
  }
  tags = fuse_all(tags);
  gmsh::model::occ::synchronize();
  return tags;
}

// Meshes the given volumes of the current model as one zone "solid" with wall "wall" and
// writes MSH 4.1 to path.
void mesh_volumes_to_file(const std::vector<int>& volume_list, double size_m,
                          const std::string& path) {
  const int group = gmsh::model::addPhysicalGroup(3, volume_list);
  gmsh::model::setPhysicalName(3, group, "solid");
  std::vector<int> walls;
  for (const int v : volume_list)
    for (const int s : boundary_surfaces(v)) walls.push_back(s);
  std::sort(walls.begin(), walls.end());
  walls.erase(std::unique(walls.begin(), walls.end()), walls.end());
  const int wall_group = gmsh::model::addPhysicalGroup(2, walls);
  gmsh::model::setPhysicalName(2, wall_group, "wall");
  gmsh::option::setNumber("Mesh.MeshSizeMax", size_m);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  try {
    gmsh::model::mesh::generate(3);
  } catch (...) {
    throw GmshError("mesh of the solid: Gmsh failed to generate the 3D mesh");
  }
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(path);
}

std::string temporary_msh_path(const std::string& stem) {
  return (std::filesystem::temp_directory_path() /
          (stem + "_" + std::to_string(::getpid()) + ".msh"))
      .string();
}

// Reads back a mesh written by mesh_volumes_to_file (after its session closed) and removes it.
MeshElements read_solid_mesh(const std::string& path) {
  MeshElements elements = read_gmsh_elements(path, {{"wall", BoundaryKind::slip_wall}});
  std::filesystem::remove(path);
  return elements;
}

}  // namespace

// --- Public: sections ------------------------------------------------------------------

NacaFourDigit parse_naca_four_digit(const std::string& designation) {
  const bool digits =
      designation.size() == 4 && std::all_of(designation.begin(), designation.end(),
                                             [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || designation.substr(2) == "00" || (designation[0] != '0' && designation[1] == '0'))
    throw std::invalid_argument(
        "expected a NACA four-digit designation with a thickness (and a camber "
        "position when cambered) such as \"4412\", found \"" +
        designation + "\"");
  return {(designation[0] - '0') / 100.0, (designation[1] - '0') / 10.0,
          std::stoi(designation.substr(2)) / 100.0};
}

std::vector<Eigen::Vector2d> naca_section_polygon(const NacaFourDigit& s, int points_per_side) {
  if (points_per_side < 3)
    throw std::invalid_argument("naca_section_polygon: need at least 3 points per side");
  // Half thickness (closed trailing edge) and the camber line with its slope.
  const auto half_thickness = [&](double x) {
    return 5.0 * s.thickness *
           (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
            0.1036 * x * x * x * x);
  };
  const auto camber = [&](double x) -> std::pair<double, double> {
    if (s.max_camber == 0.0) return {0.0, 0.0};
    const double m = s.max_camber, p = s.camber_position;
    if (x < p) return {m / (p * p) * (2 * p * x - x * x), 2 * m / (p * p) * (p - x)};
    return {m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x),
            2 * m / ((1 - p) * (1 - p)) * (p - x)};
  };
  std::vector<Eigen::Vector2d> upper, lower;
  for (int i = 0; i <= points_per_side; ++i) {
    const double x = 0.5 * (1.0 - std::cos(pi * i / points_per_side));
    const auto [yc, slope] = camber(x);
    const double theta = std::atan(slope), yt = half_thickness(x);
    upper.emplace_back(x - yt * std::sin(theta), yc + yt * std::cos(theta));
    lower.emplace_back(x + yt * std::sin(theta), yc - yt * std::cos(theta));
  }
  // Trailing edge (upper[n] == lower[n] with the closed edge) over the upper side to the
  // leading edge (upper[0] == lower[0]) and back along the lower side.
  std::vector<Eigen::Vector2d> polygon(upper.rbegin(), upper.rend());
  polygon.insert(polygon.end(), lower.begin() + 1, lower.end() - 1);
  return polygon;
}

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % polygon.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice_area);
}

// --- Public: zones -------------------------------------------------------------------------

std::vector<std::string> zone_names(const Vehicle& vehicle) {
  std::vector<std::string> names{fuselage_zone_name};
  for (std::size_t i = 0; i < vehicle.rotors.size(); ++i)
    names.push_back(rotor_zone_name(static_cast<int>(i)));
  return names;
}

std::vector<RotorZone> rotor_zones(const Vehicle& vehicle, const GeometryOptions& options) {
  std::vector<RotorZone> zones;
  for (const Rotor& rotor : vehicle.rotors) {
    RotorZone z;
    z.hub_m = rotor.position_m - vehicle.mass_properties.center_of_mass_m;
    z.axis = rotor.axis.normalized();
    z.radius_m = options.zone_radius_factor * vehicle.propeller_of(rotor).radius_m;
    z.lower_m = -0.5 * options.zone_height_m;
    z.upper_m = 0.5 * options.zone_height_m;
    zones.push_back(z);
  }
  // The two zones of a coaxial unit end at the common plane halfway between their hubs.
  for (std::size_t i = 0; i < zones.size(); ++i)
    for (std::size_t j = 0; j < zones.size(); ++j) {
      const Rotor& a = vehicle.rotors[i];
      const Rotor& b = vehicle.rotors[j];
      if (i == j || a.unit != b.unit || !coaxial(a, b)) continue;
      const double separation_m = (b.position_m - a.position_m).dot(zones[i].axis);
      if (separation_m > 0.0) {
        zones[i].upper_m = 0.5 * separation_m;
        zones[i].partner_above = static_cast<int>(j);
      } else {
        zones[i].lower_m = 0.5 * separation_m;
        zones[i].partner_below = static_cast<int>(j);
      }
    }
  require_separate_zones(vehicle, zones);
  const double farfield_m = farfield_radius_m(vehicle, options);
  for (std::size_t i = 0; i < zones.size(); ++i) {
    require_blades_inside(vehicle, i, zones[i], options);
    if (zones[i].hub_m.norm() + bounding_radius_m(zones[i]) > 0.5 * farfield_m)
      throw std::invalid_argument(vehicle.source_file + ": rotor \"" + vehicle.rotors[i].name +
                                  "\" lies beyond half the far-field radius " + format(farfield_m) +
                                  " m");
  }
  return zones;
}

PatchKinds vehicle_patch_kinds(const Vehicle& vehicle) {
  PatchKinds kinds;
  for (const auto& [name, patch] : vehicle_patches(vehicle)) kinds[name] = boundary_kind(patch.role);
  return kinds;
}

ZoneMeshReport mesh_zone(const Vehicle& vehicle, const MeshPreset& preset, const std::string& zone,
                         const std::string& msh_path) {
  const auto names = zone_names(vehicle);
  const auto found = std::find(names.begin(), names.end(), zone);
  if (found == names.end())
    throw std::invalid_argument(vehicle.source_file + ": no zone \"" + zone +
                                "\" (the zones are fuselage_zone and rotor_0 .. rotor_" +
                                std::to_string(vehicle.rotors.size() - 1) + ")");
  if (const std::string problem = blade_edge_size_problem(preset.sizes); !problem.empty())
    throw std::invalid_argument("blade_edge_m: " + problem);
  const auto zones = rotor_zones(vehicle, preset.geometry);
  ZoneMeshReport report;
  report.zone = zone;
  report.msh_path = msh_path;
  const GmshSession session({}, "vehicle");
  const auto start = std::chrono::steady_clock::now();
  SurfacesByName by_name;
  BladeEdges blades;
  int volume = -1;
  if (found == names.begin()) {
    volume = build_fuselage_zone(vehicle, zones, preset.geometry);
    std::vector<double> hub_radii;
    for (const Rotor& r : vehicle.rotors) hub_radii.push_back(vehicle.propeller_of(r).hub_radius_m);
    const double far_m = farfield_radius_m(vehicle, preset.geometry);
    for (const int s : boundary_surfaces(volume))
      add_surface(by_name, fuselage_zone_patch(s, zones, hub_radii, far_m), s);
  } else {
    const int rotor = static_cast<int>(found - names.begin()) - 1;  // rotor_<i> follows fuselage_zone
    volume = build_rotor_zone(vehicle, static_cast<std::size_t>(rotor), zones, preset.geometry);
    const double hub_radius_m = vehicle.propeller_of(vehicle.rotors[rotor]).hub_radius_m;
    for (const int s : boundary_surfaces(volume))
      add_surface(by_name, rotor_zone_patch(s, rotor, zones[rotor], hub_radius_m), s);
    if (preset.sizes.blade_edge_m > 0.0) {
      const Propeller& propeller = vehicle.propeller_of(vehicle.rotors[rotor]);
      blades = blade_edges(by_name, zones[rotor], propeller.radius_m - hub_radius_m);
    }
  }
  report.geometry_seconds = seconds_since(start);
  mesh_and_write(volume, zone, by_name, preset.sizes, blades, msh_path, report);
  return report;
}

// --- Public: mass properties ------------------------------------------------------------------

flight::MassProperties geometry_mass_properties(const Vehicle& vehicle,
                                                const GeometryOptions& options) {
  const GmshSession session({}, "vehicle");
  return scaled(occ_moments(build_airframe_solid(vehicle, options)), vehicle.mass_kg);
}

flight::MassProperties occ_mass_properties(const std::vector<Solid>& solids, double mass_kg) {
  const GmshSession session({}, "vehicle");
  std::vector<int> tags = fuse_all(add_solids(solids, Eigen::Vector3d::Zero()));
  gmsh::model::occ::synchronize();
  return scaled(occ_moments(tags), mass_kg);
}

flight::MassProperties tetrahedra_mass_properties(const MeshElements& elements, double mass_kg) {
  // Exact moments of each tetrahedron about a reference point (the first node, to keep
  // round-off small): integral of x_i x_j = V / 20 (sum_k v_ki v_kj + s_i s_j), s = sum_k v_k.
  if (elements.node_position.empty())
    throw std::invalid_argument("tetrahedra_mass_properties: no nodes");
  const Eigen::Vector3d reference(elements.node_position[0].x(), elements.node_position[0].y(),
                                  elements.node_position[0].z());
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // [m^4]
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // [m^5] integral of x x^T
  for (Index c = 0; c < elements.cell_count(); ++c) {
    if (elements.cell_type[c] != CellType::tetrahedron)
      throw std::invalid_argument("tetrahedra_mass_properties: cell " + std::to_string(c) +
                                  " is not a tetrahedron");
    std::array<Eigen::Vector3d, 4> v;
    for (int k = 0; k < 4; ++k) {
      const Vec3& p = elements.node_position[elements.cell_node[elements.cell_node_offset[c] + k]];
      v[k] = Eigen::Vector3d(p.x(), p.y(), p.z()) - reference;
    }
    const double tet_volume = std::abs((v[1] - v[0]).cross(v[2] - v[0]).dot(v[3] - v[0])) / 6.0;
    const Eigen::Vector3d sum = v[0] + v[1] + v[2] + v[3];
    Eigen::Matrix3d products = sum * sum.transpose();
    for (const auto& vk : v) products += vk * vk.transpose();
    volume += tet_volume;
    first += tet_volume * sum / 4.0;
    second += tet_volume / 20.0 * products;
  }
  VolumeMoments m;
  m.volume_m3 = volume;
  const Eigen::Vector3d centroid = first / volume;
  const Eigen::Matrix3d central = second - volume * centroid * centroid.transpose();
  m.inertia_m5 = central.trace() * Eigen::Matrix3d::Identity() - central;
  m.centroid_m = centroid + reference;
  return scaled(m, mass_kg);
}

MeshElements mesh_solids(const std::vector<Solid>& solids, double size_m) {
  const std::string path = temporary_msh_path("cfd_solids");
  {
    const GmshSession session({}, "vehicle");
    const std::vector<int> tags = fuse_all(add_solids(solids, Eigen::Vector3d::Zero()));
    gmsh::model::occ::synchronize();
    mesh_volumes_to_file(tags, size_m, path);
  }
  return read_solid_mesh(path);
}

MeshElements mesh_airframe_solid(const Vehicle& vehicle, const GeometryOptions& options,
                                 double size_m) {
  const std::string path = temporary_msh_path("cfd_airframe");
  {
    const GmshSession session({}, "vehicle");
    mesh_volumes_to_file(build_airframe_solid(vehicle, options), size_m, path);
  }
  return read_solid_mesh(path);
}

}  // namespace cfd
