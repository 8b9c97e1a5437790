// Gmsh meshes read back through the API: volumes, patch areas and zone cell counts against
// the geometry and the structured counts of the extruded layers.

#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_check.hpp"
#include "test_meshes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace cfd {
namespace {

const std::string geo_folder = CFD_MESH_TEST_GEO_DIR;

std::filesystem::path scratch_folder() {
  const auto folder = std::filesystem::temp_directory_path() / ("cfd_mesh_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return folder;
}

double patch_area(const Mesh& mesh, const std::string& name) {
  for (const Patch& patch : mesh.patches) {
    if (patch.name != name) continue;
    double area = 0.0;
    for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) area += mesh.face_area_vector[f].norm();
    return area;
  }
  ADD_FAILURE() << "no patch " << name;
  return 0.0;
}

const Zone& zone_named(const Mesh& mesh, const std::string& name) {
  for (const Zone& zone : mesh.zones)
    if (zone.name == name) return zone;
  throw std::runtime_error("no zone " + name);
}

double zone_volume(const Mesh& mesh, const Zone& zone) {
  double volume = 0.0;
  for (Index c = zone.first_cell; c < zone.first_cell + zone.cell_count; ++c) volume += mesh.cell_volume[c];
  return volume;
}

Index count_cells_of_type(const Mesh& mesh, const Zone& zone, CellType type) {
  return static_cast<Index>(std::count(mesh.cell_type.begin() + zone.first_cell,
                                       mesh.cell_type.begin() + zone.first_cell + zone.cell_count, type));
}

// Number of 3D elements in an MSH 4 file, counted from its text (a second reader).
long count_volume_elements_in_msh(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line != "$Elements") {}
  long blocks = 0, total = 0, tags_low = 0, tags_high = 0, count = 0;
  in >> blocks >> total >> tags_low >> tags_high;
  long volume_elements = 0;
  for (long b = 0; b < blocks; ++b) {
    int dim = 0, entity = 0, type = 0;
    in >> dim >> entity >> type >> count;
    std::getline(in, line);
    for (long e = 0; e < count; ++e) std::getline(in, line);
    if (dim == 3) volume_elements += count;
  }
  return volume_elements;
}

std::string gmsh_refusal(const std::string& geo_text, const PatchKinds& kinds, std::string& path) {
  path = (scratch_folder() / "refused.geo").string();
  std::ofstream(path) << geo_text;
  try {
    mesh_geo_file(path, {}, kinds);
  } catch (const GmshError& error) {
    return error.what();
  }
  return "";
}

TEST(GmshReader, TetrahedralBoxFromAnMshFileHasItsVolumePatchAreasAndCellCount) {
  const auto msh = (scratch_folder() / "box_tetrahedra.msh").string();
  write_msh_from_geo(geo_folder + "/box_tetrahedra.geo", {{"h", 0.3}}, msh);
  const Mesh mesh = read_gmsh(msh, {{"ends", BoundaryKind::far_field}, {"walls", BoundaryKind::slip_wall}});
  ASSERT_EQ(mesh.zones.size(), 1u);
  EXPECT_EQ(mesh.zones[0].name, "air");
  EXPECT_EQ(mesh.cell_count(), count_volume_elements_in_msh(msh));
  EXPECT_GT(mesh.cell_count(), 100);
  EXPECT_NEAR(zone_volume(mesh, mesh.zones[0]), 2.0, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "ends"), 2.0, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "walls"), 8.0, 1e-12);
  for (const Patch& patch : mesh.patches)
    EXPECT_EQ(patch.kind, patch.name == "ends" ? BoundaryKind::far_field : BoundaryKind::slip_wall);
}

TEST(GmshReader, ExtrudedHexahedraAndPrismsKeepTheirStructuredCountsPerZone) {
  const Mesh& mesh = test::extruded_hexahedra_prisms();
  const Zone& hexa = zone_named(mesh, "hexa");
  const Zone& prism = zone_named(mesh, "prism");
  EXPECT_EQ(hexa.cell_count, 4 * 4 * 3);
  EXPECT_EQ(count_cells_of_type(mesh, hexa, CellType::hexahedron), 4 * 4 * 3);
  EXPECT_EQ(prism.cell_count, 4 * 4 * 2 * 3);
  EXPECT_EQ(count_cells_of_type(mesh, prism, CellType::prism), 4 * 4 * 2 * 3);
  EXPECT_NEAR(zone_volume(mesh, hexa), 1.0, 1e-12);
  EXPECT_NEAR(zone_volume(mesh, prism), 1.0, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "bottom"), 2.0, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "top"), 2.0, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "sides"), 6.0, 1e-12);
}

TEST(GmshReader, PyramidsJoinAHexahedralLayerToTetrahedra) {
  const Mesh& mesh = test::hexahedra_pyramids_tetrahedra();
  const Zone& layer = zone_named(mesh, "layer");
  const Zone& block = zone_named(mesh, "block");
  EXPECT_EQ(layer.cell_count, 4 * 4 * 2);
  // One pyramid on each of the 4 x 4 quadrangles between the layer and the block.
  EXPECT_EQ(count_cells_of_type(mesh, block, CellType::pyramid), 16);
  EXPECT_EQ(count_cells_of_type(mesh, block, CellType::tetrahedron) + 16, block.cell_count);
  EXPECT_NEAR(zone_volume(mesh, layer), 0.25, 1e-12);
  EXPECT_NEAR(zone_volume(mesh, block), 0.75, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "wall"), 1.0, 1e-12);
  EXPECT_NEAR(patch_area(mesh, "far"), 1.0 + 4.0, 1e-12);
}

TEST(GmshReader, APhysicalSurfaceWithoutAKindIsRefusedNamingFileAndGroup) {
  std::string path;
  const std::string message = gmsh_refusal(
      "SetFactory(\"OpenCASCADE\");\nBox(1) = {0,0,0,1,1,1};\nPhysical Volume(\"air\") = {1};\n"
      "Physical Surface(\"hull\") = Boundary{ Volume{1}; };\nMesh.MeshSizeMax = 0.5;\n",
      {{"wall", BoundaryKind::slip_wall}}, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("physical surface 'hull'"), std::string::npos) << message;
  EXPECT_NE(message.find("no boundary kind"), std::string::npos) << message;
  EXPECT_NE(message.find("'wall'"), std::string::npos) << message;
}

TEST(GmshReader, ABoundarySurfaceWithoutAPhysicalGroupIsRefusedNamingFileAndEntity) {
  std::string path;
  const std::string message = gmsh_refusal(
      "SetFactory(\"OpenCASCADE\");\nBox(1) = {0,0,0,1,1,1};\nPhysical Volume(\"air\") = {1};\n"
      "Physical Surface(\"wall\") = {1, 2, 3, 4, 5};\nMesh.MeshSizeMax = 0.5;\n",
      {{"wall", BoundaryKind::slip_wall}}, path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("surface entity 6"), std::string::npos) << message;
  EXPECT_NE(message.find("in no physical surface"), std::string::npos) << message;
}

TEST(GmshReader, AMissingFileIsRefusedByName) {
  try {
    read_gmsh("/nonexistent/mesh.msh", {});
    FAIL() << "accepted";
  } catch (const GmshError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/mesh.msh"), std::string::npos);
  }
}

}  // namespace
}  // namespace cfd
