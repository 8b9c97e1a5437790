#pragma once
// The vehicle description (DESIGN.md section 4), read from one JSON file in vehicles/.
// Geometry is given in the vehicle's geometry frame (axes as the body frame, origin where
// the file puts it); the centre of mass and the inertia tensor are computed from the
// airframe's solids with a uniform density scaled to the vehicle mass, never typed in.
// The body frame used everywhere else has its origin at that centre of mass.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace flight {

// A propeller design; rotors refer to it by name. Chord and twist vary linearly from the
// hub radius to the tip; the blade pitch at radius r is collective + twist(r).
struct Propeller {
  std::string name;
  double radius_m = 0.0;          // [m] tip radius
  double hub_radius_m = 0.0;      // [m] where the blade starts
  int blade_count = 0;            // [-]
  double root_chord_m = 0.0;      // [m] chord at the hub radius
  double tip_chord_m = 0.0;       // [m] chord at the tip
  double root_twist_deg = 0.0;    // [deg] twist at the hub radius (added to collective)
  double tip_twist_deg = 0.0;     // [deg] twist at the tip
  double collective_deg = 0.0;    // [deg] blade pitch offset
  std::string section;            // [-] NACA four-digit designation, for example "4412"
  double min_speed_rad_s = 0.0;   // [rad/s] lowest speed the motor may be commanded
  double max_speed_rad_s = 0.0;   // [rad/s] highest speed the motor may be commanded
};

// One rotor: where it sits, which way it pushes and spins, and which propeller it carries.
struct Rotor {
  std::string name;
  int unit = 0;                    // [-] coaxial unit index
  int level = 0;                   // [-] 0 upper, 1 lower
  Eigen::Vector3d position_m;      // [m] hub centre, geometry frame
  Eigen::Vector3d axis;            // [-] unit thrust direction, body axes
  int spin = 1;                    // [-] +1: angular velocity along +axis; -1: along -axis
  std::string propeller;           // [-] name of a Propeller
};

// A solid of the simple airframe description used for mass properties (issue 2; the CFD
// issue replaces it with the mesh volume).
struct Solid {
  enum class Kind { ellipsoid, box, cylinder };
  Kind kind = Kind::box;
  Eigen::Vector3d center_m;        // [m] geometry frame
  Eigen::Vector3d size_m;          // [m] ellipsoid: semi-axes; box: edge lengths; cylinder: (radius, length, unused)
  Eigen::Vector3d axis;            // [-] cylinder axis (unit); unused for the others (axes-aligned)
  std::string name;                // [-] what it stands for ("fuselage", "skid left"); may be empty
};

// Quasi-steady fuselage drag: F_i = -1/2 rho |V| V_i Cd_i A_i along each body axis.
struct FuselageDrag {
  Eigen::Vector3d area_m2;           // [m^2] projected area normal to body x, y, z
  Eigen::Vector3d drag_coefficient;  // [-] along body x, y, z
};

struct MassProperties {
  double mass_kg = 0.0;                // [kg]
  double volume_m3 = 0.0;              // [m^3] of the solids (union not resolved: overlaps count twice)
  Eigen::Vector3d center_of_mass_m;    // [m] geometry frame
  Eigen::Matrix3d inertia_kg_m2;       // [kg m^2] about the centre of mass, body axes
};

struct Vehicle {
  std::string name;
  std::string description;
  std::string source_file;               // where it was read from (for messages)
  double mass_kg = 0.0;                  // [kg]
  double reference_length_m = 0.0;       // [m] characteristic length L of the CFD
  std::vector<Solid> airframe;
  FuselageDrag fuselage_drag;
  std::vector<Propeller> propellers;
  std::vector<Rotor> rotors;             // in the RotorCommand order of idl/flight.idl
  MassProperties mass_properties;        // computed from airframe and mass_kg

  const Propeller& propeller_of(const Rotor& rotor) const;
  // Hub centre relative to the centre of mass [m], body axes.
  Eigen::Vector3d rotor_position_body(std::size_t rotor_index) const;
};

// Uniform density over the solids, scaled so that the total mass is mass_kg.
MassProperties compute_mass_properties(const std::vector<Solid>& solids, double mass_kg);

// Reads and validates a vehicle file; throws ConfigError naming file, key and expectation.
Vehicle load_vehicle(const std::string& path);

// How many rotors a vehicle file may have. A flight needs all eight (the RotorCommand order of
// idl/flight.idl); rig and mesh uses accept 1..8 (an isolated rotor is a valid vehicle there),
// still in that order (rotor i = 2 unit + level).
enum class RotorCountRule { exactly_eight, one_to_eight };
Vehicle load_vehicle(const std::string& path, RotorCountRule rotor_count_rule);

}  // namespace flight
