// The stopped-rotor steady flow and the airframe's faces (resolved/resolved_flow.hpp,
// resolved/airframe_components.hpp) on a tiny mesh of a test vehicle: one rotor with a small
// ellipsoid body and a box skid below its zone, in a free stream. The airframe faces' forces add
// up to the fuselage load and split between the two solids; a steady flow saves whole and
// restores to the same loads, also into a dual-time flow; rescaled to its own speed it is the
// same flow.

#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "resolved/airframe_components.hpp"
#include "resolved/resolved_flow.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

using namespace flight;

const std::string source_dir = FLIGHT_SOURCE_DIR;

// The isolated rotor's file with an ellipsoid body and a skid below the rotor zone.
struct TestVehicle {
  TestVehicle() : dir((std::filesystem::temp_directory_path() / ("steady_airframe_" + std::to_string(::getpid()))).string()) {
    std::filesystem::create_directories(dir);
    nlohmann::json v = nlohmann::json::parse(std::ifstream(source_dir + "/vehicles/isolated_rotor.json"));
    v["airframe"].push_back({{"name", "body"}, {"kind", "ellipsoid"}, {"center_m", {0.0, -0.6, 0.0}},
                             {"size_m", {0.4, 0.2, 0.2}}});
    v["airframe"].push_back({{"name", "skid"}, {"kind", "box"}, {"center_m", {0.0, -0.95, 0.0}},
                             {"size_m", {0.6, 0.08, 0.08}}});
    vehicle_path = dir + "/vehicle.json";
    std::ofstream(vehicle_path) << v.dump(2);
    mesh_dir = dir + "/mesh";
    const std::string command = std::string(FLIGHT_MESH_TOOL) + " --vehicle " + vehicle_path +
                                " --no-mass-properties --preset coarse --blade-size 0.06 --hub-size 0.06"
                                " --interface-size 0.15 --fuselage-size 0.05 --farfield-size 10 --output " + mesh_dir +
                                " > " + dir + "/mesh.log 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
  ~TestVehicle() { std::filesystem::remove_all(dir); }
  std::string dir, vehicle_path, mesh_dir;
};

const TestVehicle& test_vehicle() {
  static const TestVehicle v;
  return v;
}

resolved::ResolvedOptions options(bool steady) {
  resolved::ResolvedOptions o;
  o.mesh_dir = test_vehicle().mesh_dir;
  o.steady = steady;
  return o;
}

fluid::BodyMotion forward(double speed_m_s) {
  fluid::BodyMotion m;
  m.velocity_world = {speed_m_s, 0.0, 0.0};
  return m;
}

TEST(SteadyAirframe, FacesAddUpToTheFuselageLoadAndSplitBetweenTheSolids) {
  const Vehicle vehicle = load_vehicle(test_vehicle().vehicle_path, RotorCountRule::one_to_eight);
  const Scenario scenario = load_scenario(source_dir + "/scenarios/hover.json");
  resolved::ResolvedFlow flow(vehicle, scenario, options(true));
  const cfd::IterationReport r = flow.iterate_steady(forward(16.7), 30);
  EXPECT_EQ(r.iterations, 30);
  const fluid::AeroLoads loads = flow.loads(Eigen::Quaterniond::Identity()).total;
  const std::vector<resolved::WallFaceForce> faces = flow.airframe_face_forces();
  ASSERT_FALSE(faces.empty());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& f : faces) sum += f.force_N;
  EXPECT_GT(loads.fuselage_force_world.norm(), 1e-3);
  EXPECT_LT((sum - loads.fuselage_force_world).norm(), 1e-9 * loads.fuselage_force_world.norm());

  const std::vector<Solid> solids = resolved::solids_in_body_frame(cfd::fuselage_solids(vehicle),
                                                                  vehicle.mass_properties.center_of_mass_m);
  const resolved::AirframeSplit split = resolved::split_airframe(solids, faces, 0.05);
  std::size_t body = 0, skid = 0;
  for (const auto& s : split.solids) {
    if (s.name == "body") body = s.faces;
    if (s.name == "skid") skid = s.faces;
  }
  EXPECT_GT(body, 50u);
  EXPECT_GT(skid, 12u);
  EXPECT_EQ(body + skid, faces.size());  // the hub column is a rotor's wall, not the airframe's
  EXPECT_LT((split.total_N - sum).norm(), 1e-12 * sum.norm());
}

TEST(SteadyAirframe, ASteadyFlowSavesWholeAndRestoresToTheSameLoads) {
  const Vehicle vehicle = load_vehicle(test_vehicle().vehicle_path, RotorCountRule::one_to_eight);
  const Scenario scenario = load_scenario(source_dir + "/scenarios/hover.json");
  const std::string path = test_vehicle().dir + "/steady.flow";
  resolved::ResolvedFlow flow(vehicle, scenario, options(true));
  flow.iterate_steady(forward(7.7), 20);
  flow.save(path);
  resolved::ResolvedFlow again(vehicle, scenario, options(true));
  again.restore(path);
  // The loads come from the fluxes of the last evaluation: one more iteration on each.
  flow.iterate_steady(forward(7.7), 1);
  again.iterate_steady(forward(7.7), 1);
  const Eigen::Vector3d force = flow.loads(Eigen::Quaterniond::Identity()).total.force_world;
  EXPECT_GT(force.norm(), 0.0);
  EXPECT_EQ(force, again.loads(Eigen::Quaterniond::Identity()).total.force_world);

  // Rescaled to its own speed the flow is the same (to round-off of the conversions).
  resolved::ResolvedFlow same(vehicle, scenario, options(true));
  same.restore(path);
  same.rescale_speed(1.0);
  same.iterate_steady(forward(7.7), 1);
  EXPECT_LT((same.loads(Eigen::Quaterniond::Identity()).total.force_world - force).norm(), 1e-9 * force.norm());

  resolved::ResolvedFlow dual_time(vehicle, scenario, options(false));
  EXPECT_NO_THROW(dual_time.restore(path));  // whole: its previous time level is the flow itself
  EXPECT_THROW(dual_time.iterate_steady(forward(7.7), 1), std::logic_error);
  EXPECT_THROW(flow.rescale_speed(0.0), std::invalid_argument);
}

}  // namespace
