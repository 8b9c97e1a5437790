// The loads split of the resolved flow (resolved/load_split.hpp) in its one pass over the walls,
// on flight_mesh's zone files of the isolated rotor after a few steps of its flow: the total is
// the walls' gauge loads summed in wall order into their components, bit for bit (what
// split_loads summed before it also split the blades from the hub, and what blade_loads summed
// over the blades alone in a second pass), and each rotor's blades and hub together are its
// total to round-off.
#include "cfd/sliding_interface.hpp"
#include "cfd/solver.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "resolved/load_split.hpp"
#include "resolved/vehicle_zones.hpp"
#include "tiny_rotor_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace flight::resolved;

// A force and a torque about the origin [N, N m] (body frame), summed over walls.
struct Sum {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();
};

TEST(LoadSplit, TotalIsEveryWallSummedInWallOrderBitForBitAndBladesPlusHubIsTheRotorsTotal) {
  const std::string dir = tiny_rotor_mesh("load_split");
  const flight::Vehicle vehicle = flight::load_vehicle(tiny_rotor_vehicle_file, flight::RotorCountRule::one_to_eight);
  const flight::Scenario scenario = flight::load_scenario(FLIGHT_SCENARIOS_DIR "/hover.json");
  const ReferenceScales scales = reference_scales(vehicle, scenario);
  const cfd::ZoneManifest manifest = read_mesh_manifest(dir, vehicle);
  cfd::SlidingMesh sliding(read_vehicle_mesh(dir, manifest, scales.length_m),
                           rotating_zones(vehicle, manifest, scales.length_m), manifest.interface_pairs());
  cfd::SolverConfig config;
  config.max_inner_iterations = 2;
  cfd::Solver solver(sliding, config);
  const std::vector<WallPatch> walls = wall_patches(sliding.mesh(), manifest);
  const std::vector<RotorAxis> rotors{{vehicle.rotors[0].axis, static_cast<double>(vehicle.rotors[0].spin),
                                       sliding.rotating_zones()[0].axis_point * scales.length_m}};
  // Four steps of 3 degrees at 222 rad/s from rest: pressure on every wall, blades and hub apart.
  const std::vector<double> speed{222.0 * scales.time_s()};  // [rad per L/c]
  solver.set_zone_angular_speeds(speed);
  for (int n = 0; n < 4; ++n) solver.step(3.0 * std::numbers::pi / 180.0 / speed[0]);
  const Eigen::Quaterniond orientation(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));

  const WallLoads split = split_loads(solver, walls, rotors, scales, orientation);

  Sum fuselage, rotor, blades, hub;
  int blade_walls = 0, hub_walls = 0;
  for (const WallPatch& wall : walls) {
    const cfd::PatchLoads l = gauge_loads(solver, wall.patch);
    const Eigen::Vector3d force = l.force * scales.force_N();
    const Eigen::Vector3d torque = l.torque * scales.torque_Nm();
    Sum& component = wall.component < 0 ? fuselage : rotor;
    component.force_N += force;
    component.torque_Nm += torque;
    if (wall.component < 0) continue;
    Sum& part = wall.role == cfd::PatchRole::blades ? (++blade_walls, blades) : (++hub_walls, hub);
    part.force_N += force;
    part.torque_Nm += torque;
  }
  ASSERT_GT(blade_walls, 0);
  ASSERT_GT(hub_walls, 0);
  const fluid::AeroLoads& total = split.total;
  const RotorThrustTorque whole = thrust_and_shaft_torque(rotors[0], rotor.force_N, rotor.torque_Nm);
  EXPECT_EQ(total.rotor_thrust_N[0], whole.thrust_N);
  EXPECT_EQ(total.rotor_shaft_torque_Nm[0], whole.shaft_torque_Nm);
  EXPECT_TRUE(total.rotor_force_world[0] == orientation * rotor.force_N);
  EXPECT_TRUE(total.rotor_torque_body[0] == rotor.torque_Nm);
  EXPECT_TRUE(total.fuselage_force_world == orientation * fuselage.force_N);
  EXPECT_TRUE(total.fuselage_torque_body == fuselage.torque_Nm);
  EXPECT_TRUE(total.force_world == orientation * (fuselage.force_N + rotor.force_N));
  EXPECT_TRUE(total.torque_body == fuselage.torque_Nm + rotor.torque_Nm);

  ASSERT_EQ(split.rotor_parts.size(), 1u);
  const RotorPartLoads& parts = split.rotor_parts[0];
  const RotorThrustTorque blades_alone = thrust_and_shaft_torque(rotors[0], blades.force_N, blades.torque_Nm);
  EXPECT_EQ(parts.blades.thrust_N, blades_alone.thrust_N);
  EXPECT_EQ(parts.blades.shaft_torque_Nm, blades_alone.shaft_torque_Nm);
  EXPECT_GT(parts.blades.thrust_N, 0.0);
  EXPECT_NE(parts.hub.thrust_N, 0.0);
  EXPECT_NEAR(parts.blades.thrust_N + parts.hub.thrust_N, total.rotor_thrust_N[0], 1e-12 * std::abs(whole.thrust_N));
  EXPECT_NEAR(parts.blades.shaft_torque_Nm + parts.hub.shaft_torque_Nm, total.rotor_shaft_torque_Nm[0],
              1e-12 * std::abs(whole.shaft_torque_Nm));
}

}  // namespace
