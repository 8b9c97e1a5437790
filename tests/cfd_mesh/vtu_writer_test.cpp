// .vtu and .pvd files read back with VTK (python3-vtk9): what we wrote is what VTK sees,
// including the cell volumes VTK computes from our node orderings.

#include "cfd/gmsh_reader.hpp"
#include "test_support/box_mesh.hpp"
#include "cfd/vtu_writer.hpp"
#include "test_meshes.hpp"
#include "test_support/file_size_limit.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

namespace cfd {
namespace {

const std::string python = "/usr/bin/python3";
const std::string script = std::string(CFD_MESH_TEST_DIR) + "/read_vtu.py";

bool python_has_vtk() {
  return std::system((python + " -c 'import vtk' > /dev/null 2>&1").c_str()) == 0;
}

// Runs the reader script; returns its output lines keyed by their first word.
std::map<std::string, std::vector<std::string>> run_reader(const std::string& arguments) {
  FILE* pipe = ::popen((python + " " + script + " " + arguments + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  EXPECT_EQ(pipe ? ::pclose(pipe) : -1, 0) << output;
  std::map<std::string, std::vector<std::string>> result;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    while (words >> word) result[key].push_back(word);
  }
  return result;
}

std::filesystem::path scratch() {
  const auto folder = std::filesystem::temp_directory_path() / ("cfd_vtu_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return folder;
}

double total_volume(const Mesh& mesh) {
  double v = 0.0;
  for (const double x : mesh.cell_volume) v += x;
  return v;
}

void expect_vtk_reads_cells(const Mesh& mesh, const std::string& name) {
  std::vector<double> x(static_cast<std::size_t>(mesh.cell_count()));
  std::vector<Vec3> velocity(x.size());
  for (Index c = 0; c < mesh.cell_count(); ++c) {
    x[c] = mesh.cell_centroid[c].x();
    velocity[c] = Vec3(1.0, -2.0, 0.5 * c);
  }
  const auto path = scratch() / (name + ".vtu");
  write_cell_vtu(path, mesh, {{{"centroid_x", x}}, {{"velocity", velocity}}});
  const auto read = run_reader(path.string() + " centroid_x velocity");
  ASSERT_EQ(read.count("cells"), 1u) << name;
  EXPECT_EQ(std::stol(read.at("cells")[0]), mesh.cell_count()) << name;
  EXPECT_NEAR(std::stod(read.at("volume")[0]), total_volume(mesh), 1e-12 * total_volume(mesh)) << name;
  const auto& read_x = read.at("values:centroid_x");
  ASSERT_EQ(read_x.size(), x.size()) << name;
  for (std::size_t c = 0; c < x.size(); ++c) EXPECT_EQ(std::stod(read_x[c]), x[c]) << name;  // bit-exact
  const auto& read_velocity = read.at("values:velocity");
  ASSERT_EQ(read_velocity.size(), 3 * x.size());
  for (std::size_t c = 0; c < x.size(); ++c)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::stod(read_velocity[3 * c + k]), velocity[c][k]) << name;
}

TEST(VtuWriter, VtkReadsBackTetrahedraAndHexahedraWithTheirFieldsAndVolume) {
  if (!python_has_vtk()) GTEST_SKIP() << "python3-vtk9 is not installed";
  expect_vtk_reads_cells(build_mesh(box_tetrahedra(3, 2, 2, Vec3(0, 0, 0), Vec3(1, 2, 3))), "tetrahedra");
  expect_vtk_reads_cells(build_mesh(box_hexahedra(3, 2, 2, Vec3(0, 0, 0), Vec3(1, 2, 3))), "hexahedra");
}

TEST(VtuWriter, VtkReadsBackPrismsAndPyramidsWithPositiveVolumes) {
  if (!python_has_vtk()) GTEST_SKIP() << "python3-vtk9 is not installed";
  expect_vtk_reads_cells(test::extruded_hexahedra_prisms(), "prisms");
  expect_vtk_reads_cells(test::hexahedra_pyramids_tetrahedra(), "pyramids");
}

TEST(VtuWriter, WallSurfaceHoldsTheChosenPatchesWithTheirFaceFieldAndArea) {
  if (!python_has_vtk()) GTEST_SKIP() << "python3-vtk9 is not installed";
  BoxPatches patches = box_sides(BoundaryKind::far_field);
  patches[int(BoxSide::z_min)] = {"floor", BoundaryKind::slip_wall};
  const Mesh mesh = build_mesh(box_tetrahedra(4, 3, 2, Vec3(0, 0, 0), Vec3(2, 1.5, 1), patches));
  std::vector<double> pressure_coefficient(static_cast<std::size_t>(mesh.face_count()), -7.0);
  std::vector<double> expected;
  for (const std::string name : {"floor", "x_max"})
    for (const Patch& patch : mesh.patches)
      if (patch.name == name)
        for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
        pressure_coefficient[f] = mesh.face_centroid[f].x() + mesh.face_centroid[f].y();
        expected.push_back(pressure_coefficient[f]);
      }
  const auto path = scratch() / "wall.vtu";
  write_wall_vtu(path, mesh, {"floor", "x_max"}, {{{"cp", pressure_coefficient}}, {}});
  const auto read = run_reader(path.string() + " cp");
  ASSERT_EQ(read.count("cells"), 1u);
  EXPECT_EQ(std::stoul(read.at("cells")[0]), expected.size());
  EXPECT_NEAR(std::stod(read.at("area")[0]), 2.0 * 1.5 + 1.5 * 1.0, 1e-12);
  const auto& cp = read.at("values:cp");
  ASSERT_EQ(cp.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(std::stod(cp[i]), expected[i]);
}

TEST(VtuWriter, PvdCollectionIsValidAfterEverySnapshot) {
  const auto folder = scratch();
  const auto pvd = folder / "flow.pvd";
  PvdWriter series(pvd);
  EXPECT_EQ(run_reader("--pvd " + pvd.string())["datasets"], std::vector<std::string>{"0"});
  const Mesh mesh = build_mesh(box_hexahedra(1, 1, 1, Vec3(0, 0, 0), Vec3(1, 1, 1)));
  for (int step = 0; step < 3; ++step) {
    const auto snapshot = folder / ("flow_" + std::to_string(step) + ".vtu");
    write_cell_vtu(snapshot, mesh, {});
    series.add(0.25 * step, snapshot);
    const auto read = run_reader("--pvd " + pvd.string());
    EXPECT_EQ(read.at("datasets"), std::vector<std::string>{std::to_string(step + 1)});
    EXPECT_EQ(std::stod(read.at("times").back()), 0.25 * step);
    EXPECT_EQ(read.at("files").back(), "flow_" + std::to_string(step) + ".vtu");  // relative to the .pvd
  }
  EXPECT_FALSE(std::filesystem::exists(pvd.string() + ".tmp"));
}

TEST(VtuWriter, FieldOfTheWrongLengthIsRefused) {
  const Mesh mesh = build_mesh(box_hexahedra(2, 1, 1, Vec3(0, 0, 0), Vec3(1, 1, 1)));
  const std::vector<double> short_field(1, 0.0);
  EXPECT_THROW(write_cell_vtu(scratch() / "bad.vtu", mesh, {{{"p", short_field}}, {}}), std::invalid_argument);
  EXPECT_THROW(write_wall_vtu(scratch() / "bad.vtu", mesh, {"no_such_patch"}, {}), std::invalid_argument);
}

// A snapshot on a full disk (issue 16): the write fails naming the file and the system's reason,
// the snapshot it would have replaced is kept, and no temporary file is left to fill the disk.
TEST(VtuWriter, FullDiskFailsNamingTheFileAndKeepsThePreviousSnapshot) {
  const auto folder = scratch();
  const auto snapshot = folder / "flow_000000.vtu";
  write_cell_vtu(snapshot, build_mesh(box_hexahedra(1, 1, 1, Vec3(0, 0, 0), Vec3(1, 1, 1))), {});
  const auto good_size = std::filesystem::file_size(snapshot);
  const Mesh big = build_mesh(box_hexahedra(20, 20, 20, Vec3(0, 0, 0), Vec3(1, 1, 1)));  // ~1 MB of .vtu
  std::string error;
  {
    const test_support::FileSizeLimit full(64 * 1024);
    try {
      write_cell_vtu(snapshot, big, {});
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  ASSERT_FALSE(error.empty()) << "a snapshot beyond the disk's limit passed for success";
  EXPECT_NE(error.find(snapshot.string()), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_EQ(std::filesystem::file_size(snapshot), good_size) << "the previous snapshot was replaced";
  EXPECT_FALSE(std::filesystem::exists(snapshot.string() + ".tmp")) << "the temporary file was left behind";
}

}  // namespace
}  // namespace cfd
