// The vehicle file: vehicles/sd03.json loads into a plausible SD-03-like body, and bad files
// are refused with a message naming the file, the key path and what was expected.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "config_error_expectation.hpp"
#include "flight/json_config.hpp"
#include "flight/vehicle.hpp"
#include "solid_geometry.hpp"

namespace {

using flight_test::expect_config_error;
using nlohmann::json;

const std::string sd03_path = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";

json sd03_document() {
  std::ifstream in(sd03_path);
  return json::parse(in);
}

// A vehicle file written to a temporary folder for one test, removed afterwards.
class TemporaryVehicleFile {
 public:
  explicit TemporaryVehicleFile(const std::string& text) {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("vehicle_" + std::string(test->name()) + "_" + std::to_string(::getpid()) + ".json");
    std::ofstream(path_) << text;
  }
  ~TemporaryVehicleFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// Loads sd03.json with one edit applied; expects refusal with the file path and every part.
void expect_refused(const std::function<void(json&)>& edit, std::vector<std::string> parts) {
  json document = sd03_document();
  edit(document);
  const TemporaryVehicleFile file(document.dump(2));
  parts.insert(parts.begin(), file.path() + ": ");
  expect_config_error([&] { flight::load_vehicle(file.path()); }, parts);
}

TEST(VehicleFile, Sd03LoadsWithEightRotorsInTheIdlOrder) {
  const flight::Vehicle v = flight::load_vehicle(sd03_path);
  EXPECT_EQ(v.name, "sd03_like");
  EXPECT_EQ(v.mass_kg, 400.0);
  EXPECT_EQ(v.reference_length_m, 4.0);
  ASSERT_EQ(v.rotors.size(), 8u);
  for (std::size_t i = 0; i < v.rotors.size(); ++i) {
    EXPECT_EQ(2 * v.rotors[i].unit + v.rotors[i].level, static_cast<int>(i));
    EXPECT_NEAR(v.rotors[i].axis.norm(), 1.0, 1e-15);
    EXPECT_EQ(v.propeller_of(v.rotors[i]).name, "sd03_prop");
  }
  // Coaxial contra-rotation: the two rotors of a unit spin opposite ways.
  for (std::size_t u = 0; u < 4; ++u) EXPECT_EQ(v.rotors[2 * u].spin, -v.rotors[2 * u + 1].spin);
}

TEST(VehicleFile, Sd03HasAboutTheOverallSizeOfSd03) {
  const flight::Vehicle v = flight::load_vehicle(sd03_path);
  // Extent of the solids' enclosing boxes (propeller discs included) along each axis.
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(1e9), upper = -lower;
  for (const flight::Solid& s : v.airframe) {
    lower = lower.cwiseMin(s.center_m - flight_test::enclosing_half_width(s));
    upper = upper.cwiseMax(s.center_m + flight_test::enclosing_half_width(s));
  }
  const Eigen::Vector3d extent = upper - lower;
  EXPECT_NEAR(extent.x(), 4.0, 0.1);  // length, propeller tip to tip [m]
  EXPECT_NEAR(extent.z(), 4.0, 0.1);  // width [m]
  EXPECT_NEAR(extent.y(), 2.0, 0.1);  // height [m]
}

TEST(VehicleFile, Sd03InertiaIsSymmetricPositiveDefiniteAndPlausible) {
  const flight::Vehicle v = flight::load_vehicle(sd03_path);
  const flight::MassProperties& p = v.mass_properties;
  EXPECT_EQ(p.mass_kg, 400.0);
  EXPECT_TRUE(p.inertia_kg_m2.isApprox(p.inertia_kg_m2.transpose(), 0.0));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(p.inertia_kg_m2);
  const Eigen::Vector3d principal = eigen.eigenvalues();
  // Radii of gyration between 0.3 m and 2 m for a 4 m vehicle of 400 kg.
  EXPECT_GT(principal.minCoeff(), 400.0 * 0.3 * 0.3);
  EXPECT_LT(principal.maxCoeff(), 400.0 * 2.0 * 2.0);
  // Triangle inequality of a real mass distribution: each moment is at most the sum of the others.
  EXPECT_LE(principal(2), principal(0) + principal(1));
  // Longer than wide: rolling (about x) is easier than pitching (about z) or yawing (about y).
  EXPECT_LT(p.inertia_kg_m2(0, 0), p.inertia_kg_m2(2, 2));
  EXPECT_LT(p.inertia_kg_m2(0, 0), p.inertia_kg_m2(1, 1));
  // Left-right symmetric airframe: no products of inertia with z; the centre lies on z = 0.
  EXPECT_NEAR(p.inertia_kg_m2(0, 2), 0.0, 1e-9 * principal.maxCoeff());
  EXPECT_NEAR(p.inertia_kg_m2(1, 2), 0.0, 1e-9 * principal.maxCoeff());
  EXPECT_NEAR(p.center_of_mass_m.z(), 0.0, 1e-12);
  EXPECT_LT(p.center_of_mass_m.norm(), 0.2);  // near the fuselage centre
}

TEST(VehicleFile, RotorPositionsAreMeasuredFromTheCentreOfMass) {
  const flight::Vehicle v = flight::load_vehicle(sd03_path);
  for (std::size_t i = 0; i < v.rotors.size(); ++i)
    EXPECT_TRUE(v.rotor_position_body(i).isApprox(
        v.rotors[i].position_m - v.mass_properties.center_of_mass_m, 0.0));
  EXPECT_THROW(v.rotor_position_body(8), std::out_of_range);
}

TEST(VehicleFile, RefusesNegativeMass) {
  expect_refused([](json& d) { d["mass_kg"] = -400.0; },
                 {"mass_kg: expected a number in [0.01, 100000] kg, found -400"});
}

TEST(VehicleFile, RefusesMissingMass) {
  expect_refused([](json& d) { d.erase("mass_kg"); }, {"mass_kg: missing (required key)"});
}

TEST(VehicleFile, RefusesUnknownTopLevelKey) {
  expect_refused([](json& d) { d["colour"] = "white"; }, {"(top level): unknown key(s): colour"});
}

TEST(VehicleFile, RefusesZeroCylinderRadius) {
  expect_refused([](json& d) { d["airframe"][1]["size_m"][0] = 0.0; },
                 {"airframe[1].size_m[0]: expected a positive radius", "found 0"});
}

TEST(VehicleFile, RefusesNegativeEllipsoidSemiAxis) {
  expect_refused([](json& d) { d["airframe"][0]["size_m"][1] = -0.7; },
                 {"airframe[0].size_m[1]: expected a number in [0, 1000] m, found -0.7"});
}

TEST(VehicleFile, RefusesZeroBoxEdge) {
  expect_refused(
      [](json& d) { d["airframe"].back()["size_m"][2] = 0.0; },
      {"airframe[20].size_m[2]: expected a positive edge length (at least 1e-06 m), found 0"});
}

TEST(VehicleFile, RefusesAThirdSizeOnACylinder) {
  expect_refused([](json& d) { d["airframe"][1]["size_m"][2] = 0.5; },
                 {"airframe[1].size_m[2]: expected 0 (unused for a cylinder"});
}

TEST(VehicleFile, RefusesANonUnitCylinderAxis) {
  expect_refused(
      [](json& d) {
        d["airframe"][3]["axis"] = {0.0, 0.9, 0.0};
      },
      {"airframe[3].axis: expected a unit vector", "found |axis| = 0.9"});
}

TEST(VehicleFile, RefusesAnAxisOnAnEllipsoid) {
  expect_refused(
      [](json& d) {
        d["airframe"][0]["axis"] = {1.0, 0.0, 0.0};
      },
      {"airframe[0]: unknown key(s): axis"});
}

TEST(VehicleFile, RefusesAnUnknownSolidKind) {
  expect_refused(
      [](json& d) { d["airframe"][0]["kind"] = "sphere"; },
      {"airframe[0].kind: expected one of \"ellipsoid\", \"box\", \"cylinder\", found \"sphere\""});
}

TEST(VehicleFile, RefusesAnEmptyAirframe) {
  expect_refused([](json& d) { d["airframe"] = json::array(); },
                 {"airframe: expected an array of 1 to 1000 objects, found an array of 0"});
}

TEST(VehicleFile, RefusesANonUnitRotorAxis) {
  expect_refused(
      [](json& d) {
        d["rotors"][3]["axis"] = {0.0, 1.0, 0.1};
      },
      {"rotors[3].axis: expected a unit vector", "found |axis| = 1.00499"});
}

TEST(VehicleFile, RefusesZeroSpin) {
  expect_refused([](json& d) { d["rotors"][2]["spin"] = 0; },
                 {"rotors[2].spin: expected +1 or -1", "found 0"});
}

TEST(VehicleFile, RefusesSpinOfTwo) {
  expect_refused([](json& d) { d["rotors"][2]["spin"] = 2; },
                 {"rotors[2].spin: expected an integer in [-1, 1], found 2"});
}

TEST(VehicleFile, RefusesAnUnresolvedPropellerName) {
  expect_refused(
      [](json& d) { d["rotors"][5]["propeller"] = "big_prop"; },
      {"rotors[5].propeller: expected the name of a propeller in \"propellers\" (\"sd03_prop\"), "
       "found \"big_prop\""});
}

TEST(VehicleFile, RefusesADuplicateUnitLevelPair) {
  expect_refused([](json& d) { d["rotors"][1]["level"] = 0; },
                 {"rotors[1]: expected a unique (unit, level) pair, (0, 0) is also rotors[0]"});
}

TEST(VehicleFile, RefusesRotorsOutOfTheIdlOrder) {
  expect_refused([](json& d) { std::swap(d["rotors"][0], d["rotors"][2]); },
                 {"rotors[0]: expected unit 0, level 0 here", "found unit 1, level 0"});
}

TEST(VehicleFile, RefusesADuplicateRotorName) {
  expect_refused([](json& d) { d["rotors"][4]["name"] = "FL_upper"; },
                 {"rotors[4].name: expected a unique rotor name, \"FL_upper\" is also rotors[0]"});
}

TEST(VehicleFile, RefusesSevenRotors) {
  expect_refused([](json& d) { d["rotors"].erase(7); },
                 {"rotors: expected an array of 8 to 8 objects, found an array of 7"});
}

TEST(VehicleFile, RefusesAMisspeltRotorKey) {
  expect_refused([](json& d) { d["rotors"][6]["spin_sense"] = 1; },
                 {"rotors[6]: unknown key(s): spin_sense"});
}

TEST(VehicleFile, RefusesMalformedNacaDesignations) {
  for (const std::string bad : {"441", "44a2", "NACA4412", "44120"})
    expect_refused([&](json& d) { d["propellers"]["sd03_prop"]["section"] = bad; },
                   {"propellers.sd03_prop.section: expected a NACA four-digit designation",
                    "found \"" + bad + "\""});
}

TEST(VehicleFile, RefusesNacaSectionsWithoutThicknessOrCamberPosition) {
  expect_refused([](json& d) { d["propellers"]["sd03_prop"]["section"] = "4400"; },
                 {"propellers.sd03_prop.section: expected a NACA section with a thickness"});
  expect_refused([](json& d) { d["propellers"]["sd03_prop"]["section"] = "4012"; },
                 {"propellers.sd03_prop.section: expected a camber position"});
}

TEST(VehicleFile, AcceptsASymmetricNacaSection) {
  json document = sd03_document();
  document["propellers"]["sd03_prop"]["section"] = "0012";
  const TemporaryVehicleFile file(document.dump());
  EXPECT_EQ(flight::load_vehicle(file.path()).propellers.at(0).section, "0012");
}

TEST(VehicleFile, RefusesZeroPropellerRadius) {
  expect_refused([](json& d) { d["propellers"]["sd03_prop"]["radius_m"] = 0.0; },
                 {"propellers.sd03_prop.radius_m: expected a number in [0.01, 50] m, found 0"});
}

TEST(VehicleFile, RefusesAHubOutsideTheTip) {
  expect_refused(
      [](json& d) { d["propellers"]["sd03_prop"]["hub_radius_m"] = 0.8; },
      {"propellers.sd03_prop.hub_radius_m: expected less than radius_m = 0.7 m, found 0.8"});
}

TEST(VehicleFile, RefusesAMaximumSpeedBelowTheMinimum) {
  expect_refused([](json& d) { d["propellers"]["sd03_prop"]["max_speed_rad_s"] = 50.0; },
                 {"propellers.sd03_prop.max_speed_rad_s: expected more than min_speed_rad_s = 60 "
                  "rad/s, found 50"});
}

TEST(VehicleFile, RefusesAFractionalBladeCount) {
  expect_refused([](json& d) { d["propellers"]["sd03_prop"]["blade_count"] = 2.5; },
                 {"propellers.sd03_prop.blade_count: expected an integer in [1, 16], found 2.5"});
}

TEST(VehicleFile, RefusesAnUnknownPropellerKey) {
  expect_refused([](json& d) { d["propellers"]["sd03_prop"]["pitch_deg"] = 10.0; },
                 {"propellers.sd03_prop: unknown key(s): pitch_deg"});
}

TEST(VehicleFile, RefusesNoPropellers) {
  expect_refused([](json& d) { d["propellers"] = json::object(); },
                 {"propellers: expected at least one propeller"});
}

TEST(VehicleFile, RefusesADragCoefficientOfTheWrongType) {
  expect_refused([](json& d) { d["fuselage_drag"]["drag_coefficient"] = "high"; },
                 {"fuselage_drag.drag_coefficient: expected an array of 3 numbers, found string"});
}

TEST(VehicleFile, RefusesAFileThatIsNotJson) {
  const TemporaryVehicleFile file("{\"name\": \"sd03_like\",");
  expect_config_error([&] { flight::load_vehicle(file.path()); },
                      {file.path() + ": not valid JSON"});
}

}  // namespace
