#include "flight/vehicle.hpp"

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "flight/frames.hpp"
#include "flight/json_config.hpp"

namespace flight {

// ---------------------------------------------------------------------------------------
// Mass properties: uniform density over the solids (the paper integrates a uniform density
// over the vehicle's volume). Each solid contributes its exact volume, centroid and
// second moment about its own centroid (per unit density); the parallel-axis theorem
// moves them to the common centre of mass, and the density is fixed by the total mass.
// ---------------------------------------------------------------------------------------
namespace {

// Volume [m^3], centroid [m] and inertia per unit density [m^5] about the centroid.
struct SolidMoments {
  double volume_m3 = 0.0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_per_density_m5 = Eigen::Matrix3d::Zero();
};

// Solid ellipsoid with semi-axes (a, b, c): V = 4/3 pi a b c, I_xx = V (b^2 + c^2) / 5.
SolidMoments ellipsoid_moments(const Solid& solid) {
  const Eigen::Vector3d s2 = solid.size_m.cwiseAbs2();
  SolidMoments m;
  m.volume_m3 = 4.0 / 3.0 * pi * solid.size_m.prod();
  m.centroid_m = solid.center_m;
  m.inertia_per_density_m5.diagonal() =
      m.volume_m3 / 5.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  return m;
}

// Box with edges (a, b, c): V = a b c, I_xx = V (b^2 + c^2) / 12.
SolidMoments box_moments(const Solid& solid) {
  const Eigen::Vector3d s2 = solid.size_m.cwiseAbs2();
  SolidMoments m;
  m.volume_m3 = solid.size_m.prod();
  m.centroid_m = solid.center_m;
  m.inertia_per_density_m5.diagonal() =
      m.volume_m3 / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  return m;
}

// Solid circular cylinder of radius R and length h about unit axis n: V = pi R^2 h,
// I_axial = V R^2 / 2, I_transverse = V (3 R^2 + h^2) / 12; in body axes
// I = I_transverse (E - n n^T) + I_axial n n^T.
SolidMoments cylinder_moments(const Solid& solid) {
  const double radius_m = solid.size_m.x();
  const double length_m = solid.size_m.y();
  const Eigen::Vector3d n = solid.axis.normalized();
  SolidMoments m;
  m.volume_m3 = pi * radius_m * radius_m * length_m;
  m.centroid_m = solid.center_m;
  const double axial = m.volume_m3 * radius_m * radius_m / 2.0;
  const double transverse = m.volume_m3 * (3.0 * radius_m * radius_m + length_m * length_m) / 12.0;
  const Eigen::Matrix3d along = n * n.transpose();
  m.inertia_per_density_m5 = transverse * (Eigen::Matrix3d::Identity() - along) + axial * along;
  return m;
}

SolidMoments moments_of(const Solid& solid) {
  switch (solid.kind) {
    case Solid::Kind::ellipsoid:
      return ellipsoid_moments(solid);
    case Solid::Kind::box:
      return box_moments(solid);
    case Solid::Kind::cylinder:
      return cylinder_moments(solid);
  }
  throw std::invalid_argument("compute_mass_properties: unknown solid kind");
}

// Parallel-axis theorem: the inertia of volume V about a point displaced by d from its
// centroid adds V (|d|^2 E - d d^T).
Eigen::Matrix3d parallel_axis_shift(double volume_m3, const Eigen::Vector3d& d) {
  return volume_m3 * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

MassProperties compute_mass_properties(const std::vector<Solid>& solids, double mass_kg) {
  if (solids.empty()) throw std::invalid_argument("compute_mass_properties: no solids");
  if (!(mass_kg > 0.0)) throw std::invalid_argument("compute_mass_properties: mass must be > 0");
  std::vector<SolidMoments> parts;
  MassProperties result;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // [m^4] sum of V c
  for (const Solid& solid : solids) {
    parts.push_back(moments_of(solid));
    result.volume_m3 += parts.back().volume_m3;
    first_moment += parts.back().volume_m3 * parts.back().centroid_m;
  }
  if (!(result.volume_m3 > 0.0))
    throw std::invalid_argument("compute_mass_properties: the solids have no volume");
  result.center_of_mass_m = first_moment / result.volume_m3;
  Eigen::Matrix3d inertia_per_density = Eigen::Matrix3d::Zero();  // [m^5]
  for (const SolidMoments& part : parts)
    inertia_per_density +=
        part.inertia_per_density_m5 +
        parallel_axis_shift(part.volume_m3, part.centroid_m - result.center_of_mass_m);
  const double density_kg_m3 = mass_kg / result.volume_m3;
  result.mass_kg = mass_kg;
  result.inertia_kg_m2 = density_kg_m3 * inertia_per_density;
  // Exactly symmetric (the sum above is symmetric up to round-off only).
  result.inertia_kg_m2 = 0.5 * (result.inertia_kg_m2 + result.inertia_kg_m2.transpose()).eval();
  return result;
}

// ---------------------------------------------------------------------------------------
// The vehicle file. Every key is read through ConfigNode, so every error names the file,
// the key path and what was expected; every object is finished, so unknown keys fail.
// ---------------------------------------------------------------------------------------
namespace {

constexpr double max_extent_m = 1000.0;       // [m] bound on any position or size
constexpr double min_size_m = 1e-6;           // [m] a solid dimension must be positive
constexpr double unit_axis_tolerance = 1e-6;  // [-] allowed | |axis| - 1 |
constexpr int rotor_count = 8;                // RotorCommand.rotor_speed[8] in idl/flight.idl
constexpr int unit_count = 4;                 // coaxial units
constexpr int levels_per_unit = 2;            // 0 upper, 1 lower

std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Eigen::Vector3d to_vector(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

std::string non_empty_string(ConfigNode& node, const std::string& key) {
  const std::string value = node.string(key);
  if (value.empty()) node.fail(key, "expected a non-empty string");
  return value;
}

// A direction that must be of unit length (within unit_axis_tolerance); returned exactly
// normalised so that round-off in the file does not leak into the physics.
Eigen::Vector3d unit_axis(ConfigNode& node, const std::string& key) {
  const double bound = 1.0 + unit_axis_tolerance;
  const Eigen::Vector3d axis = to_vector(node.vector3(key, -bound, bound));
  if (std::abs(axis.norm() - 1.0) > unit_axis_tolerance)
    node.fail(key, "expected a unit vector (|axis| = 1 within " + format(unit_axis_tolerance) +
                       "), found |axis| = " + format(axis.norm()));
  return axis.normalized();
}

// size_m: ellipsoid semi-axes or box edges (all three > 0); cylinder (radius, length, 0).
Eigen::Vector3d solid_size(ConfigNode& node, Solid::Kind kind) {
  const auto size = node.numbers("size_m", 3, 3, 0.0, max_extent_m, "m");
  // What each entry means; an empty meaning is an unused entry, which must be 0.
  const std::array<std::string, 3> meaning =
      kind == Solid::Kind::ellipsoid
          ? std::array<std::string, 3>{"semi-axis", "semi-axis", "semi-axis"}
      : kind == Solid::Kind::box
          ? std::array<std::string, 3>{"edge length", "edge length", "edge length"}
          : std::array<std::string, 3>{"radius", "length", ""};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string item = "size_m[" + std::to_string(i) + "]";
    if (meaning[i].empty() && size[i] != 0.0)
      node.fail(item, "expected 0 (unused for a cylinder: size_m is [radius, length, 0]), found " +
                          format(size[i]));
    if (!meaning[i].empty() && size[i] < min_size_m)
      node.fail(item, "expected a positive " + meaning[i] + " (at least " + format(min_size_m) +
                          " m), found " + format(size[i]));
  }
  return {size[0], size[1], size[2]};
}

Solid read_solid(ConfigNode node) {
  Solid solid;
  solid.name = node.string_or("name", "");
  const std::string kind = node.choice("kind", {"ellipsoid", "box", "cylinder"});
  solid.kind = kind == "ellipsoid" ? Solid::Kind::ellipsoid
               : kind == "box"     ? Solid::Kind::box
                                   : Solid::Kind::cylinder;
  solid.center_m = to_vector(node.vector3("center_m", -max_extent_m, max_extent_m, "m"));
  solid.size_m = solid_size(node, solid.kind);
  // Only a cylinder has an axis; ellipsoids and boxes are aligned with the geometry axes,
  // so an "axis" on them is refused by finish() rather than silently ignored.
  solid.axis =
      solid.kind == Solid::Kind::cylinder ? unit_axis(node, "axis") : Eigen::Vector3d::Zero();
  node.finish();
  return solid;
}

FuselageDrag read_fuselage_drag(ConfigNode node) {
  FuselageDrag drag;
  drag.area_m2 = to_vector(node.vector3("area_m2", 0.0, 1000.0, "m^2"));
  drag.drag_coefficient = to_vector(node.vector3("drag_coefficient", 0.0, 10.0));
  node.finish();
  return drag;
}

// NACA four-digit designation "MPTT": M camber [% chord], P its position [tenths of chord],
// TT thickness [% chord]. A cambered section needs a camber position, and every section
// needs a thickness.
void require_naca_four_digit(const ConfigNode& node, const std::string& key,
                             const std::string& section) {
  bool digits = section.size() == 4;
  for (const char c : section) digits = digits && c >= '0' && c <= '9';
  if (!digits)
    node.fail(key,
              "expected a NACA four-digit designation such as \"4412\", found \"" + section + "\"");
  if (section.substr(2) == "00")
    node.fail(key, "expected a NACA section with a thickness (last two digits > 0), found \"" +
                       section + "\"");
  if (section[0] != '0' && section[1] == '0')
    node.fail(
        key, "expected a camber position (second digit 1-9) for a cambered NACA section, found \"" +
                 section + "\"");
}

Propeller read_propeller(ConfigNode node, const std::string& name) {
  Propeller p;
  p.name = name;
  p.radius_m = node.number("radius_m", 0.01, 50.0, "m");
  p.hub_radius_m = node.number("hub_radius_m", 0.0, 50.0, "m");
  if (p.hub_radius_m >= p.radius_m)
    node.fail("hub_radius_m", "expected less than radius_m = " + format(p.radius_m) + " m, found " +
                                  format(p.hub_radius_m));
  p.blade_count = static_cast<int>(node.integer("blade_count", 1, 16));
  p.root_chord_m = node.number("root_chord_m", 1e-4, p.radius_m, "m");
  p.tip_chord_m = node.number("tip_chord_m", 1e-4, p.radius_m, "m");
  p.root_twist_deg = node.number("root_twist_deg", -60.0, 60.0, "deg");
  p.tip_twist_deg = node.number("tip_twist_deg", -60.0, 60.0, "deg");
  p.collective_deg = node.number("collective_deg", -45.0, 60.0, "deg");
  p.section = node.string("section");
  require_naca_four_digit(node, "section", p.section);
  p.min_speed_rad_s = node.number("min_speed_rad_s", 0.0, 1e4, "rad/s");
  p.max_speed_rad_s = node.number("max_speed_rad_s", 0.0, 1e4, "rad/s");
  if (p.max_speed_rad_s <= p.min_speed_rad_s)
    node.fail("max_speed_rad_s",
              "expected more than min_speed_rad_s = " + format(p.min_speed_rad_s) +
                  " rad/s, found " + format(p.max_speed_rad_s));
  node.finish();
  return p;
}

std::vector<Propeller> read_propellers(ConfigNode node) {
  std::vector<Propeller> propellers;
  for (const std::string& name : node.keys()) {
    if (name.empty()) node.fail(name, "a propeller needs a non-empty name");
    propellers.push_back(read_propeller(node.object(name), name));
  }
  if (propellers.empty()) node.fail("", "expected at least one propeller, found none");
  node.finish();
  return propellers;
}

std::string propeller_reference(ConfigNode& node, const std::vector<Propeller>& propellers) {
  const std::string name = node.string("propeller");
  std::string known;
  for (const Propeller& p : propellers) {
    if (p.name == name) return name;
    known += (known.empty() ? "\"" : ", \"") + p.name + "\"";
  }
  node.fail("propeller", "expected the name of a propeller in \"propellers\" (" + known +
                             "), found \"" + name + "\"");
}

Rotor read_rotor(ConfigNode node, const std::vector<Propeller>& propellers) {
  Rotor r;
  r.name = non_empty_string(node, "name");
  r.unit = static_cast<int>(node.integer("unit", 0, unit_count - 1));
  r.level = static_cast<int>(node.integer("level", 0, levels_per_unit - 1));
  r.position_m = to_vector(node.vector3("position_m", -max_extent_m, max_extent_m, "m"));
  r.axis = unit_axis(node, "axis");
  r.spin = static_cast<int>(node.integer("spin", -1, 1));
  if (r.spin == 0) node.fail("spin", "expected +1 or -1 (spin sense about the axis), found 0");
  r.propeller = propeller_reference(node, propellers);
  node.finish();
  return r;
}

// Names and (unit, level) pairs are unique, and the list is in the RotorCommand order of
// idl/flight.idl: rotor i = 2 unit + level.
void require_rotor_order(const ConfigNode& file, const std::vector<Rotor>& rotors) {
  std::map<std::pair<int, int>, std::size_t> by_slot;
  std::map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    const Rotor& r = rotors[i];
    const std::string here = "rotors[" + std::to_string(i) + "]";
    if (const auto seen = by_name.find(r.name); seen != by_name.end())
      file.fail(here + ".name", "expected a unique rotor name, \"" + r.name + "\" is also rotors[" +
                                    std::to_string(seen->second) + "]");
    if (const auto seen = by_slot.find({r.unit, r.level}); seen != by_slot.end())
      file.fail(here, "expected a unique (unit, level) pair, (" + std::to_string(r.unit) + ", " +
                          std::to_string(r.level) + ") is also rotors[" +
                          std::to_string(seen->second) + "]");
    by_name[r.name] = i;
    by_slot[{r.unit, r.level}] = i;
    const int expected = static_cast<int>(i);
    if (levels_per_unit * r.unit + r.level != expected)
      file.fail(here,
                "expected unit " + std::to_string(expected / levels_per_unit) + ", level " +
                    std::to_string(expected % levels_per_unit) +
                    " here (rotor order of idl/flight.idl: index = 2 unit + level), found unit " +
                    std::to_string(r.unit) + ", level " + std::to_string(r.level));
  }
}

}  // namespace

Vehicle load_vehicle(const std::string& path) {
  return load_vehicle(path, RotorCountRule::exactly_eight);
}

Vehicle load_vehicle(const std::string& path, RotorCountRule rotor_count_rule) {
  const std::size_t min_rotor_count =
      rotor_count_rule == RotorCountRule::exactly_eight ? std::size_t{rotor_count} : 1;
  ConfigNode file = ConfigNode::load_file(path);
  Vehicle v;
  v.source_file = path;
  v.name = non_empty_string(file, "name");
  v.description = file.string_or("description", "");
  v.mass_kg = file.number("mass_kg", 0.01, 1e5, "kg");
  v.reference_length_m = file.number("reference_length_m", 0.01, max_extent_m, "m");
  for (ConfigNode& solid : file.objects("airframe", 1, 1000))
    v.airframe.push_back(read_solid(solid));
  v.fuselage_drag = read_fuselage_drag(file.object("fuselage_drag"));
  v.propellers = read_propellers(file.object("propellers"));
  for (ConfigNode& rotor : file.objects("rotors", min_rotor_count, rotor_count))
    v.rotors.push_back(read_rotor(rotor, v.propellers));
  require_rotor_order(file, v.rotors);
  file.finish();
  v.mass_properties = compute_mass_properties(v.airframe, v.mass_kg);
  return v;
}

const Propeller& Vehicle::propeller_of(const Rotor& rotor) const {
  for (const Propeller& p : propellers)
    if (p.name == rotor.propeller) return p;
  throw std::out_of_range(source_file + ": rotor \"" + rotor.name +
                          "\" names unknown propeller \"" + rotor.propeller + "\"");
}

Eigen::Vector3d Vehicle::rotor_position_body(std::size_t rotor_index) const {
  return rotors.at(rotor_index).position_m - mass_properties.center_of_mass_m;
}

}  // namespace flight
