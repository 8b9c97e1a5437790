#pragma once
// Hand-built vehicles for the bemt tests (independent of the vehicle-file loader).

#include <Eigen/Core>
#include <flight/vehicle.hpp>
#include <string>

namespace bemt_test {

// A plausible two-blade propeller, like the default of vehicles/sd03.json.
inline flight::Propeller test_propeller() {
  flight::Propeller p;
  p.name = "test_prop";
  p.radius_m = 0.7;
  p.hub_radius_m = 0.1;
  p.blade_count = 2;
  p.root_chord_m = 0.14;
  p.tip_chord_m = 0.08;
  p.root_twist_deg = 14.0;
  p.tip_twist_deg = 0.0;
  p.collective_deg = 6.0;
  p.section = "4412";
  p.min_speed_rad_s = 60.0;
  p.max_speed_rad_s = 320.0;
  return p;
}

inline flight::Vehicle empty_vehicle() {
  flight::Vehicle v;
  v.name = "test_vehicle";
  v.mass_kg = 400.0;
  v.reference_length_m = 4.0;
  v.fuselage_drag.area_m2 = Eigen::Vector3d::Zero();
  v.fuselage_drag.drag_coefficient = Eigen::Vector3d::Zero();
  v.mass_properties.mass_kg = 400.0;
  v.mass_properties.center_of_mass_m = Eigen::Vector3d::Zero();
  v.mass_properties.inertia_kg_m2 = Eigen::Matrix3d::Identity();
  return v;
}

inline flight::Rotor make_rotor(const std::string& name, int unit, int level,
                                const Eigen::Vector3d& position_m, const Eigen::Vector3d& axis,
                                int spin, const std::string& propeller) {
  flight::Rotor r;
  r.name = name;
  r.unit = unit;
  r.level = level;
  r.position_m = position_m;
  r.axis = axis;
  r.spin = spin;
  r.propeller = propeller;
  return r;
}

// One rotor at `position_m` (the centre of mass is the origin), thrust along +y.
inline flight::Vehicle single_rotor_vehicle(
    const flight::Propeller& propeller, const Eigen::Vector3d& position_m = Eigen::Vector3d::Zero(),
    int spin = 1) {
  flight::Vehicle v = empty_vehicle();
  v.propellers.push_back(propeller);
  v.rotors.push_back(
      make_rotor("solo", 0, 0, position_m, Eigen::Vector3d::UnitY(), spin, propeller.name));
  return v;
}

// One coaxial unit: upper rotor `spacing_m` above the lower one, contra-rotating.
inline flight::Vehicle coaxial_unit_vehicle(const flight::Propeller& propeller, double spacing_m) {
  flight::Vehicle v = empty_vehicle();
  v.propellers.push_back(propeller);
  v.rotors.push_back(make_rotor("upper", 0, 0, Eigen::Vector3d(0.0, spacing_m, 0.0),
                                Eigen::Vector3d::UnitY(), 1, propeller.name));
  v.rotors.push_back(make_rotor("lower", 0, 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(),
                                -1, propeller.name));
  return v;
}

// The SD-03-like layout of vehicles/sd03.json: four coaxial units on a 2.6 m square.
inline flight::Vehicle octorotor_vehicle(const flight::Propeller& propeller) {
  flight::Vehicle v = empty_vehicle();
  v.propellers.push_back(propeller);
  const double corners[4][2] = {{1.3, -1.3}, {1.3, 1.3}, {-1.3, 1.3}, {-1.3, -1.3}};
  const int upper_spin[4] = {1, -1, 1, -1};
  const char* const unit_names[4] = {"FL", "FR", "RR", "RL"};
  for (int unit = 0; unit < 4; ++unit) {
    const Eigen::Vector3d upper(corners[unit][0], 0.45, corners[unit][1]);
    const Eigen::Vector3d lower(corners[unit][0], 0.15, corners[unit][1]);
    v.rotors.push_back(make_rotor(std::string(unit_names[unit]) + "_upper", unit, 0, upper,
                                  Eigen::Vector3d::UnitY(), upper_spin[unit], propeller.name));
    v.rotors.push_back(make_rotor(std::string(unit_names[unit]) + "_lower", unit, 1, lower,
                                  Eigen::Vector3d::UnitY(), -upper_spin[unit], propeller.name));
  }
  v.fuselage_drag.area_m2 = Eigen::Vector3d(0.86, 2.2, 1.4);
  v.fuselage_drag.drag_coefficient = Eigen::Vector3d(0.5, 1.0, 0.8);
  return v;
}

}  // namespace bemt_test
