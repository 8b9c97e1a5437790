// The release spin-up's settling hold (resolved/resolved_flow.hpp, issue 10 item 5) on a tiny
// isolated-rotor mesh: without spin_up_settle_s the vehicle is released after the planned
// spin-up; with it the hold goes on until the lift's limit is known or the cap, and the last
// line says which (a few steps cannot settle: a revolution at 190 rad/s is 33 of them).

#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "resolved/resolved_flow.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

const std::string source_dir = FLIGHT_SOURCE_DIR;

// flight_mesh's isolated rotor, as coarse as the rig test's (about 10 thousand cells), made once
// per test process and removed at its end.
struct TinyMesh {
  TinyMesh() : dir((std::filesystem::temp_directory_path() / ("spin_up_mesh_" + std::to_string(::getpid()))).string()) {
    const std::string command = std::string(FLIGHT_MESH_TOOL) + " --vehicle " + source_dir +
                                "/vehicles/isolated_rotor.json --no-mass-properties --preset coarse --blade-size 0.06"
                                " --hub-size 0.06 --interface-size 0.15 --farfield-size 10 --output " + dir + " > " +
                                dir + ".log 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
  ~TinyMesh() {
    std::filesystem::remove_all(dir);
    std::filesystem::remove(dir + ".log");
  }
  std::string dir;
};

std::string tiny_mesh() {
  static const TinyMesh mesh;
  return mesh.dir;
}

// Spins up for duration_s with the given settling hold and returns the physical time flown [s]
// and stderr.
std::pair<double, std::string> spin_up(double settle_s, double duration_s = 0.004) {
  const flight::Vehicle vehicle =
      flight::load_vehicle(source_dir + "/vehicles/isolated_rotor.json", flight::RotorCountRule::one_to_eight);
  const flight::Scenario scenario = flight::load_scenario(source_dir + "/scenarios/hover.json");
  flight::resolved::ResolvedOptions options;
  options.mesh_dir = tiny_mesh();
  options.inner_iterations = 1;
  options.spin_up_settle_s = settle_s;
  flight::resolved::ResolvedFlow flow(vehicle, scenario, options);
  testing::internal::CaptureStderr();
  flow.spin_up(190.0, duration_s, 0.001);
  return {flow.time_s(), testing::internal::GetCapturedStderr()};
}

TEST(SpinUp, ReleasedAsPlannedWithoutASettlingHold) {
  const auto [time_s, said] = spin_up(0.0);
  EXPECT_NEAR(time_s, 0.004, 1e-9);
  EXPECT_NE(said.find("released after 0.004 s (0.000 s of hold beyond the planned 0.004 s), as planned"),
            std::string::npos) << said;
}

TEST(SpinUp, SettlingHoldEndsAtItsCapWhenTheLiftHasNotSettled) {
  const auto [time_s, said] = spin_up(0.003);
  EXPECT_NEAR(time_s, 0.007, 1e-9);
  EXPECT_NE(said.find("released after 0.007 s (0.003 s of hold beyond the planned 0.004 s), at the cap of the "
                      "settling hold, the lift NOT settled"),
            std::string::npos) << said;
}

// 0.1 s at 1 ms: the ramp's 50 steps reach 190 rad/s at the 50th, and the 51 steps at it hold
// one revolution of 33 steps (2 pi / (190 rad/s * 1 ms) = 33.07), not two.
TEST(SpinUp, LogsTheLiftOfEveryWholeRevolutionAtTheHoverSpeed) {
  const auto [time_s, said] = spin_up(0.0, 0.1);
  EXPECT_NEAR(time_s, 0.1, 1e-9);
  EXPECT_NE(said.find("fluid: spin-up revolution 1 at 190 rad/s: lift "), std::string::npos) << said;
  EXPECT_EQ(said.find("spin-up revolution 2 "), std::string::npos) << said;
}

}  // namespace
