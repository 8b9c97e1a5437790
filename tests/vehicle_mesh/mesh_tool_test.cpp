// The flight_mesh command: it refuses bad vehicle files with a clear message and exit status
// 2, and its per-zone files and report agree with what cfd::read_gmsh reads back.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cfd/gmsh_reader.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "geometry/zone_manifest.hpp"
#include "flight/vehicle.hpp"

namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

ToolRun run_tool(const std::string& arguments) {
  const std::string command = std::string(FLIGHT_MESH_TOOL) + " " + arguments + " 2>&1";
  ToolRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

fs::path scratch_dir(const std::string& stem) {
  const fs::path dir = fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(MeshTool, RefusesAVehicleFileWithABadKeyNamingFileAndKey) {
  const fs::path dir = scratch_dir("flight_mesh_bad");
  std::ifstream in(FLIGHT_SOURCE_DIR "/vehicles/isolated_rotor.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string json = text.str();
  const std::string good = "\"section\": \"4412\"";
  ASSERT_NE(json.find(good), std::string::npos);
  json.replace(json.find(good), good.size(), "\"section\": \"44x2\"");
  const fs::path bad = dir / "bad_vehicle.json";
  std::ofstream(bad) << json;
  const ToolRun run = run_tool("--vehicle " + bad.string() + " --output " + (dir / "out").string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("bad vehicle file"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("bad_vehicle.json"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("section"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "fuselage_zone.msh"));
  fs::remove_all(dir);
}

TEST(MeshTool, RefusesAnUnknownPreset) {
  const ToolRun run = run_tool(std::string("--vehicle ") + FLIGHT_SOURCE_DIR
                               "/vehicles/isolated_rotor.json --preset huge --output /tmp/unused");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("coarse, medium, paper"), std::string::npos) << run.output;
}

TEST(MeshTool, RefusesABladeEdgeSizeAboveTheBladeSizeNamingTheOption) {
  const fs::path dir = scratch_dir("flight_mesh_edge");
  const ToolRun run = run_tool(std::string("--vehicle ") + FLIGHT_SOURCE_DIR
                               "/vehicles/isolated_rotor.json --blade-size 0.01 --blade-edge-size 0.012 --output " +
                               (dir / "out").string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("--blade-edge-size"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("0.01"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "rotor_0.msh"));
  fs::remove_all(dir);
}

// Reads "<zone> <tetrahedra> ..." lines of mesh_report.txt.
std::map<std::string, long long> report_cells(const fs::path& report) {
  std::map<std::string, long long> cells;
  std::ifstream in(report);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string zone;
    long long tets = 0;
    fields >> zone >> tets;
    cells[zone] = tets;
  }
  return cells;
}

TEST(MeshTool, IsolatedRotorGivesOneMeshPerZoneWithTheReportedCellCountsAndTheirManifest) {
  const fs::path dir = scratch_dir("flight_mesh_isolated");
  const std::string vehicle_path = FLIGHT_SOURCE_DIR "/vehicles/isolated_rotor.json";
  const ToolRun run = run_tool("--vehicle " + vehicle_path + " --preset coarse --output " +
                               dir.string() + " --no-mass-properties");
  ASSERT_EQ(run.status, 0) << run.output;
  const auto cells = report_cells(dir / "mesh_report.txt");
  ASSERT_EQ(cells.size(), 2u) << run.output;
  const flight::Vehicle vehicle =
      flight::load_vehicle(vehicle_path, flight::RotorCountRule::one_to_eight);
  for (const std::string& zone : cfd::zone_names(vehicle)) {
    const cfd::Mesh mesh =
        cfd::read_gmsh((dir / (zone + ".msh")).string(), cfd::vehicle_patch_kinds(vehicle));
    ASSERT_EQ(mesh.zones.size(), 1u);
    EXPECT_EQ(mesh.zones[0].name, zone);
    EXPECT_EQ(mesh.cell_count(), cells.at(zone)) << zone;
    EXPECT_NE(run.output.find(zone), std::string::npos) << run.output;
  }
  // Its progress (not a terminal here: plain lines) counts the zones as they are done and ends
  // with the whole.
  EXPECT_NE(run.output.find("[mesh] zone 1 of 2   50 %  elapsed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("[mesh] zone 2 of 2  100 %  took"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("2 zones, " + std::to_string(cells.at("fuselage_zone") + cells.at("rotor_0")) + " cells"),
            std::string::npos)
      << run.output;
  // The manifest says what every patch of the files is and where the rotor zone lies.
  const cfd::ZoneManifest manifest = cfd::read_zone_manifest((dir / cfd::zone_manifest_file).string());
  EXPECT_EQ(manifest.zones, cfd::zone_names(vehicle));
  EXPECT_EQ(manifest.preset, "coarse");
  ASSERT_EQ(manifest.rotor_zones.size(), 1u);
  EXPECT_EQ(manifest.rotor_zones[0].hub_m, cfd::rotor_zones(vehicle, cfd::mesh_preset("coarse").geometry)[0].hub_m);
  for (const std::string& zone : cfd::zone_names(vehicle))
    for (const cfd::Patch& patch : cfd::read_gmsh((dir / (zone + ".msh")).string(), manifest.patch_kinds()).patches)
      EXPECT_NO_THROW(manifest.patch(patch.name)) << zone << ": " << patch.name;
  fs::remove_all(dir);
}

double patch_area_m2(const cfd::Mesh& mesh, const std::string& name) {
  double area = 0.0;
  for (const cfd::Patch& p : mesh.patches)
    if (p.name == name)
      for (cfd::Index f = p.first_face; f < p.first_face + p.face_count; ++f)
        area += mesh.face_area_vector[f].norm();
  return area;
}

// The whole coarse sd03 (about 30 s on two idle cores): every zone a valid mesh, the cells in
// the coarse target, and the two sides of every interface covering the same surface.
TEST(MeshTool, CoarseSd03ZonesAreValidAndBothSidesOfEveryInterfaceMatch) {
  const fs::path dir = scratch_dir("flight_mesh_sd03");
  const std::string vehicle_path = FLIGHT_SOURCE_DIR "/vehicles/sd03.json";
  const ToolRun run = run_tool("--vehicle " + vehicle_path + " --preset coarse --output " +
                               dir.string() + " --no-mass-properties");
  ASSERT_EQ(run.status, 0) << run.output;
  const flight::Vehicle vehicle = flight::load_vehicle(vehicle_path);
  std::map<std::string, cfd::Mesh> meshes;
  long long cells = 0;
  for (const std::string& zone : cfd::zone_names(vehicle)) {
    meshes[zone] =
        cfd::read_gmsh((dir / (zone + ".msh")).string(), cfd::vehicle_patch_kinds(vehicle));
    cells += meshes[zone].cell_count();
  }
  EXPECT_GT(cells, 150000);  // the coarse target of issue 4: 150-300 thousand cells
  EXPECT_LT(cells, 300000);
  const auto zones = cfd::rotor_zones(vehicle, cfd::mesh_preset("coarse").geometry);
  for (int i = 0; i < 8; ++i) {
    const std::string rotor = "rotor_" + std::to_string(i);
    const std::string interface = "interface_rotor_" + std::to_string(i);
    const double rotor_side = patch_area_m2(meshes[rotor], interface);
    const double fuselage_side = patch_area_m2(meshes["fuselage_zone"], interface);
    // The lower zones' fuselage side lacks the arm footprint (about 0.01 m^2 of 3.14 m^2).
    EXPECT_NEAR(rotor_side, fuselage_side, 0.005 * rotor_side) << interface;
    const int partner = std::max(zones[i].partner_above, zones[i].partner_below);
    ASSERT_GE(partner, 0) << rotor;
    const std::string pair = interface + "_rotor_" + std::to_string(partner);
    const std::string back =
        "interface_rotor_" + std::to_string(partner) + "_rotor_" + std::to_string(i);
    EXPECT_NEAR(patch_area_m2(meshes[rotor], pair),
                patch_area_m2(meshes["rotor_" + std::to_string(partner)], back), 1e-3)
        << pair;
    EXPECT_GT(patch_area_m2(meshes[rotor], pair), 1.5);
  }
  fs::remove_all(dir);
}

}  // namespace
