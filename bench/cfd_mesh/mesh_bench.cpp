// Meshes the solver benchmark's body-in-sphere domain through the Gmsh API and builds the
// face-based mesh; prints one JSON line of figures. Usage: cfd_mesh_bench [body_sphere.geo] [g]

#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/renumber.hpp"

#include <chrono>
#include <cstdio>
#include <string>

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string geo = argc > 1 ? argv[1] : CFD_MESH_BENCH_GEO;
  const double g = argc > 2 ? std::stod(argv[2]) : 0.145;
  try {
    auto start = std::chrono::steady_clock::now();
    const cfd::MeshElements elements = cfd::mesh_geo_file(
        geo, {{"g", g}}, {{"body", cfd::BoundaryKind::slip_wall}, {"farfield", cfd::BoundaryKind::far_field}});
    const double mesh_seconds = seconds_since(start);

    start = std::chrono::steady_clock::now();
    const cfd::Mesh as_given = cfd::build_mesh(elements, cfd::CellOrdering::as_given);
    const double build_given_seconds = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const cfd::Mesh mesh = cfd::build_mesh(elements);
    const double build_seconds = seconds_since(start);

    long tetrahedra = 0;
    for (const auto type : mesh.cell_type) tetrahedra += type == cfd::CellType::tetrahedron;
    std::printf(
        "{\"bench\":\"mesh\",\"g\":%g,\"cells\":%d,\"tetrahedra\":%ld,\"faces\":%d,\"boundary_faces\":%d,"
        "\"nodes\":%d,\"gmsh_seconds\":%.3f,\"build_seconds\":%.3f,\"build_seconds_without_renumbering\":%.3f,"
        "\"bytes_per_cell\":%.1f,\"bandwidth_gmsh_order\":%d,\"bandwidth_rcm\":%d,"
        "\"mean_index_distance_gmsh_order\":%.1f,\"mean_index_distance_rcm\":%.1f}\n",
        g, mesh.cell_count(), tetrahedra, mesh.face_count(), mesh.face_count() - mesh.interior_face_count,
        mesh.node_count(), mesh_seconds, build_seconds, build_given_seconds,
        double(cfd::mesh_memory_bytes(mesh)) / mesh.cell_count(), cfd::bandwidth(as_given), cfd::bandwidth(mesh),
        cfd::mean_index_distance(as_given), cfd::mean_index_distance(mesh));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "cfd_mesh_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
