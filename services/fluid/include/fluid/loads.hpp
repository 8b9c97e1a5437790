#pragma once
// What every fluid fidelity computes for one step (DESIGN.md section 2, BodyLoads): the
// total load and its breakdown into fuselage and rotors. Plain data; the service copies it
// into the BodyLoads message.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace fluid {

struct AeroLoads {
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();            // [N] total
  Eigen::Vector3d torque_body = Eigen::Vector3d::Zero();            // [N m] total, about the centre of mass
  Eigen::Vector3d fuselage_force_world = Eigen::Vector3d::Zero();   // [N]
  Eigen::Vector3d fuselage_torque_body = Eigen::Vector3d::Zero();   // [N m] about the centre of mass
  std::vector<Eigen::Vector3d> rotor_force_world;                   // [N] per rotor
  std::vector<Eigen::Vector3d> rotor_torque_body;                   // [N m] per rotor, about the centre of mass
  std::vector<double> rotor_thrust_N;                               // [N] along each rotor's axis
  std::vector<double> rotor_shaft_torque_Nm;                        // [N m] aerodynamic torque resisting each rotor's spin (>= 0 when driven)
};

// The rigid-body state the fluid needs to compute loads (a subset of VehicleState).
struct BodyMotion {
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();          // [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   // body to world
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();          // [m/s]
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();   // [rad/s]
};

}  // namespace fluid
