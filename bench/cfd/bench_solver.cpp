// Benchmark of the Euler solver: the cost of one pseudo-time iteration (two Runge-Kutta
// stages, each: boundary ghosts, limited least-squares gradients, MUSCL reconstruction and
// Roe fluxes, gather and update) per cell, on body_sphere.geo meshed with g = 0.145.
//
//   bench_solver [geo_file] [iterations]
//
// Prints one JSON line per thread count (1 and 2):
//   {"bench":"solver","cells":...,"threads":...,"us_per_cell_iteration":...,
//    "us_per_cell_stage":...,"bytes_per_cell":...}
// bytes_per_cell counts the solver's arrays and the mesh's.
#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/solver.hpp"

#include <omp.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

// CPU time of the whole process (all threads) [s]: on a shared machine it shows the work done,
// while the wall time of the JSON lines also holds the time other processes took the cores.
double process_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::size_t mesh_bytes(const cfd::Mesh& m) {
  using cfd::bytes_of;  // cfd/mesh_motion.hpp
  return bytes_of(m.node_position) + bytes_of(m.cell_type) + bytes_of(m.cell_node_offset) + bytes_of(m.cell_node) +
         bytes_of(m.cell_volume) + bytes_of(m.cell_centroid) + bytes_of(m.face_owner) + bytes_of(m.face_neighbour) +
         bytes_of(m.face_area_vector) + bytes_of(m.face_centroid) + bytes_of(m.face_node_offset) +
         bytes_of(m.face_node) + bytes_of(m.cell_face_offset) + bytes_of(m.cell_face);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string geo_file = argc > 1 ? argv[1] : BENCH_GEO_FILE;
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 20;
  if (iterations < 1) {
    std::fprintf(stderr, "bench_solver: iterations must be at least 1\n");
    return 2;
  }
  try {
    // Mesh as `gmsh -3 -setnumber g 0.145 body_sphere.geo` does.
    const cfd::PatchKinds kinds{{"body", cfd::BoundaryKind::slip_wall}, {"farfield", cfd::BoundaryKind::far_field}};
    const cfd::Mesh mesh = cfd::build_mesh(cfd::mesh_geo_file(geo_file, {{"g", 0.145}}, kinds));
    const double cells = static_cast<double>(mesh.cell_count());

    for (const int threads : {1, 2}) {
      omp_set_num_threads(threads);
      cfd::SolverConfig config;
      config.time_mode = cfd::TimeMode::steady;
      cfd::Solver solver(mesh, config);
      const cfd::Primitive stream = cfd::free_stream(0.3, cfd::Vec3(1.0, 0.0, 0.0));
      solver.set_free_stream(stream);
      solver.set_state([&](const cfd::Vec3&) { return stream; });
      solver.iterate_steady(3, 0.0);  // warm up: pages touched, flow around the body started

      const double cpu_start = process_cpu_seconds();
      const auto start = std::chrono::steady_clock::now();
      solver.iterate_steady(iterations, 0.0);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double cpu_seconds = process_cpu_seconds() - cpu_start;

      const double us_per_cell_iteration = seconds * 1e6 / (cells * iterations);
      std::printf(
          "{\"bench\":\"solver\",\"cells\":%d,\"threads\":%d,\"us_per_cell_iteration\":%.4f,"
          "\"us_per_cell_stage\":%.4f,\"bytes_per_cell\":%.0f}\n",
          mesh.cell_count(), threads, us_per_cell_iteration, 0.5 * us_per_cell_iteration,
          static_cast<double>(solver.bytes_allocated() + mesh_bytes(mesh)) / cells);
      std::fflush(stdout);
      std::fprintf(stderr, "bench_solver: %d thread(s): %d iterations, wall %.3f s, process CPU %.3f s (%.4f us per cell iteration)\n",
                   threads, iterations, seconds, cpu_seconds, cpu_seconds * 1e6 / (cells * iterations));
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_solver: %s\n", error.what());
    return 1;
  }
  return 0;
}
