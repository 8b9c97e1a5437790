// The zone manifest (geometry/zone_manifest.hpp), the typed contract between flight_mesh and the
// resolved flow: patch names made from their roles, the loads component of every role, a
// manifest read back as written, refusals naming the file and key; and the presets as data.
#include "geometry/mesh_presets.hpp"
#include "geometry/zone_manifest.hpp"

#include "flight/json_config.hpp"
#include "flight/vehicle.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

namespace {

using namespace cfd;

const std::string sd03 = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";

std::string temporary(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("zone_manifest_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

// The coarse sd03 manifest written to a temporary file and its text changed by edit; the path.
std::string edited_sd03_manifest(const std::string& name, const std::function<void(std::string&)>& edit) {
  const std::string path = temporary(name);
  write_zone_manifest(path, make_zone_manifest(flight::load_vehicle(sd03), sd03, mesh_preset("coarse")));
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  edit(text);
  std::ofstream(path) << text;
  return path;
}

TEST(ZoneManifest, PatchNamesComeFromTheirRoleAndRotorAndTheLoadsFollowTheRole) {
  EXPECT_EQ(patch_name({PatchRole::blades, 3}), "blades_3");
  EXPECT_EQ(patch_name({PatchRole::hub, 0}), "hub_0");
  EXPECT_EQ(patch_name({PatchRole::interface, 1}), "interface_rotor_1");
  EXPECT_EQ(patch_name({PatchRole::interface, 1, 5}), "interface_rotor_1_rotor_5");
  EXPECT_EQ(patch_name({PatchRole::farfield}), "farfield");
  EXPECT_EQ(load_component({PatchRole::blades, 3}), 3);
  EXPECT_EQ(load_component({PatchRole::hub, 7}), 7);
  EXPECT_EQ(load_component({PatchRole::fuselage}), -1);
  EXPECT_EQ(boundary_kind(PatchRole::interface), BoundaryKind::interface);
  EXPECT_EQ(boundary_kind(PatchRole::hub), BoundaryKind::slip_wall);
  EXPECT_EQ(boundary_kind(PatchRole::farfield), BoundaryKind::far_field);
}

// The two sides of a common plane are paired from the patches' roles, rotors and partners (what
// SlidingMesh is given), once per pair of rotors and each side with its mirror.
TEST(ZoneManifest, InterfacePairsJoinEachRotorsPlaneTowardsItsPartnerWithThePartnersTowardsIt) {
  const flight::Vehicle vehicle = flight::load_vehicle(sd03);
  const ZoneManifest manifest = make_zone_manifest(vehicle, sd03, mesh_preset("coarse"));
  const std::vector<InterfacePair> pairs = manifest.interface_pairs();
  const int n = static_cast<int>(vehicle.rotors.size());
  EXPECT_EQ(pairs.size(), static_cast<std::size_t>(n * (n - 1) / 2));
  for (const InterfacePair& pair : pairs) {
    const ZonePatch a = manifest.patch(pair.side_a), b = manifest.patch(pair.side_b);
    EXPECT_EQ(a.role, PatchRole::interface);
    EXPECT_EQ(b.role, PatchRole::interface);
    EXPECT_LT(a.rotor, a.partner) << pair.side_a;
    EXPECT_EQ(b.rotor, a.partner) << pair.side_b;
    EXPECT_EQ(b.partner, a.rotor) << pair.side_b;
  }
  EXPECT_NE(std::find(pairs.begin(), pairs.end(), InterfacePair{"interface_rotor_0_rotor_1", "interface_rotor_1_rotor_0"}),
            pairs.end());
}

TEST(ZoneManifest, Sd03ManifestReadsBackAsWrittenWithEveryRotorZoneInPlace) {
  const flight::Vehicle vehicle = flight::load_vehicle(sd03);
  MeshPreset preset = mesh_preset("coarse");
  preset.sizes.blade_m = 0.07;  // as flight_mesh --blade-size writes it
  const ZoneManifest written = make_zone_manifest(vehicle, sd03, preset);
  const std::string path = temporary("sd03.json");
  write_zone_manifest(path, written);
  const ZoneManifest read = read_zone_manifest(path);
  std::filesystem::remove(path);
  EXPECT_EQ(read.preset, "coarse");
  EXPECT_EQ(read.sizes.blade_m, 0.07);
  EXPECT_EQ(read.geometry.zone_radius_factor, written.geometry.zone_radius_factor);
  EXPECT_EQ(read.zones, written.zones);
  ASSERT_EQ(read.rotor_zones.size(), vehicle.rotors.size());
  for (std::size_t i = 0; i < vehicle.rotors.size(); ++i) {
    EXPECT_EQ(read.rotor_zones[i].hub_m, written.rotor_zones[i].hub_m);  // bit for bit through JSON
    EXPECT_EQ(read.rotor_zones[i].axis, written.rotor_zones[i].axis);
    EXPECT_EQ(read.rotor_zones[i].partner_above, written.rotor_zones[i].partner_above);
  }
  EXPECT_EQ(read.patches, written.patches);
  EXPECT_EQ(read.patch("hub_4"), (ZonePatch{PatchRole::hub, 4}));
  EXPECT_THROW(read.patch("nacelle_4"), std::invalid_argument);
}

TEST(ZoneManifest, RefusesAMissingFileAndAnUnknownRoleNamingFileAndKey) {
  try {
    read_zone_manifest(temporary("absent.json"));
    FAIL() << "a missing manifest was accepted";
  } catch (const flight::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("flight_mesh"), std::string::npos) << e.what();
  }
  const std::string path = edited_sd03_manifest("bad_role.json", [](std::string& text) {
    text.replace(text.find("\"role\": \"hub\""), 13, "\"role\": \"nacelle\"");
  });
  try {
    read_zone_manifest(path);
    FAIL() << "an unknown role was accepted";
  } catch (const flight::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("role"), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

// Meshes of the polygon blades (manifests before 2026-12-21, without "blade_sections") are
// refused with what to do, so that nobody flies their sliver cells unknowingly.
TEST(ZoneManifest, RefusesTheManifestOfAnOlderBladeGeometrySayingToMeshAgain) {
  EXPECT_NO_THROW(read_zone_manifest(edited_sd03_manifest("new_blades.json", [](std::string&) {})));
  std::filesystem::remove(temporary("new_blades.json"));
  const std::string key = "\"blade_sections\": \"splines\",";
  const std::string path = edited_sd03_manifest("old_blades.json", [&key](std::string& text) {
    ASSERT_NE(text.find(key), std::string::npos) << text;
    text.erase(text.find(key), key.size());
  });
  try {
    read_zone_manifest(path);
    FAIL() << "a manifest of the polygon blades was accepted";
  } catch (const flight::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("blade_sections"), std::string::npos) << what;
    EXPECT_NE(what.find("flight_mesh --output"), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

TEST(MeshPresets, TheCoarsePresetOfThePresetsFileIsTheDefaultGeometryAndSizes) {
  const MeshPreset coarse = mesh_preset("coarse");
  const GeometryOptions g;
  const MeshSizes s;
  EXPECT_EQ(coarse.geometry.zone_radius_factor, g.zone_radius_factor);
  EXPECT_EQ(coarse.geometry.zone_height_m, g.zone_height_m);
  EXPECT_EQ(coarse.geometry.farfield_diameter_per_length, g.farfield_diameter_per_length);
  EXPECT_EQ(coarse.geometry.section_points_per_side, g.section_points_per_side);
  EXPECT_EQ(coarse.geometry.span_stations, g.span_stations);
  EXPECT_EQ(coarse.sizes.blade_m, s.blade_m);
  EXPECT_EQ(coarse.sizes.hub_m, s.hub_m);
  EXPECT_EQ(coarse.sizes.rotor_zone_m, s.rotor_zone_m);
  EXPECT_EQ(coarse.sizes.fuselage_m, s.fuselage_m);
  EXPECT_EQ(coarse.sizes.farfield_m, s.farfield_m);
  EXPECT_EQ(coarse.sizes.blade_edge_m, 0.0);  // no refinement at the blade edges unless asked
  EXPECT_EQ(s.blade_edge_m, 0.0);
  EXPECT_EQ(mesh_preset_names(), (std::vector<std::string>{"coarse", "medium", "paper"}));
  EXPECT_THROW(mesh_preset("fine"), std::invalid_argument);
}

// sizes.blade_edge_m in a presets file: absent is 0 (off), a size up to blade_m is taken, one
// above blade_m or negative is refused naming the file and the key.
TEST(MeshPresets, BladeEdgeSizeIsOptionalAndRefusedAboveTheBladeSizeNamingFileAndKey) {
  const auto presets_with = [](const std::string& name, const std::string& edge_entry) {
    const std::string path = temporary(name);
    std::ofstream(path) << R"({"presets": {"p": {"geometry": {"zone_radius_factor": 1.07, "zone_height_m": 0.3,
        "farfield_diameter_per_length": 30, "section_points_per_side": 12, "span_stations": 6},
        "sizes": {"blade_m": 0.015, "hub_m": 0.03, "rotor_zone_m": 0.14, "fuselage_m": 0.2,
        "farfield_m": 6.0)" + edge_entry + "}}}}";
    return path;
  };
  const std::string absent = presets_with("edge_absent.json", "");
  EXPECT_EQ(load_mesh_presets(absent).front().sizes.blade_edge_m, 0.0);
  const std::string taken = presets_with("edge_taken.json", R"(, "blade_edge_m": 0.005)");
  EXPECT_EQ(load_mesh_presets(taken).front().sizes.blade_edge_m, 0.005);
  for (const std::string bad : {"0.02", "-0.004", "0.00005"}) {
    const std::string path = presets_with("edge_bad.json", R"(, "blade_edge_m": )" + bad);
    try {
      load_mesh_presets(path);
      ADD_FAILURE() << "blade_edge_m " << bad << " was accepted";
    } catch (const flight::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("blade_edge_m"), std::string::npos) << what;
    }
    std::filesystem::remove(path);
  }
  std::filesystem::remove(absent);
  std::filesystem::remove(taken);
}

}  // namespace
