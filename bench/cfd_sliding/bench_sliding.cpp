// Benchmark of the multi-axis sliding mesh: per physical step, the cost of turning every rotor
// zone and recomputing the overlap pieces of every interface with their closure correction
// (SlidingMesh::rotate + Solver::refresh_sliding_geometry), against the cost of one
// pseudo-time iteration of the solver on the same mesh.
//
//   bench_sliding <mesh_dir> <vehicle.json> [preset] [steps]   the zone files of flight_mesh
//   bench_sliding                                              the test's rotor box, refined
//
// Prints one JSON line: cells, interface faces, pieces, rim links, components, closure and
// consistency defects, milliseconds per step of the interface update (and per rotor zone),
// milliseconds per pseudo-time iteration, one thread, and the largest deviation of a fluid at
// rest after three steps with the zones turned but not spinning (round-off where the
// interfaces close).
#include "cfd/gmsh_reader.hpp"
#include "cfd/mesh_builder.hpp"
#include "cfd/sliding_interface.hpp"
#include "cfd/solver.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "geometry/zone_manifest.hpp"
#include "flight/vehicle.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Setup {
  cfd::Mesh mesh;
  std::vector<cfd::RotatingZone> zones;
  std::vector<cfd::InterfacePair> pairs;  // coaxial pairs' common planes
};

// The vehicle's zone files; each rotor turns by about 0.05 rad per unit time, alternating
// senses (the speeds do not change the cost).
Setup vehicle_setup(const std::string& dir, const std::string& vehicle_path, const std::string& preset_name) {
  const flight::Vehicle vehicle = flight::load_vehicle(vehicle_path, flight::RotorCountRule::one_to_eight);
  const cfd::MeshPreset preset = cfd::mesh_preset(preset_name);
  std::vector<std::string> paths;
  for (const std::string& zone : cfd::zone_names(vehicle)) paths.push_back(dir + "/" + zone + ".msh");
  Setup setup{cfd::read_zone_files(paths, cfd::vehicle_patch_kinds(vehicle)), {},
              cfd::interface_pairs(cfd::vehicle_patches(vehicle))};
  const std::vector<cfd::RotorZone> rotors = cfd::rotor_zones(vehicle, preset.geometry);
  for (std::size_t i = 0; i < rotors.size(); ++i)
    setup.zones.push_back({"rotor_" + std::to_string(i), rotors[i].hub_m, rotors[i].axis, 0.05 + 0.01 * static_cast<double>(i),
                           i % 2 == 0 ? cfd::RotationSense::counter_clockwise : cfd::RotationSense::clockwise});
  return setup;
}

Setup rotor_box_setup() {
  cfd::PatchKinds kinds{{"outer", cfd::BoundaryKind::far_field}};
  for (const char* name : {"interface_rotor_0", "interface_rotor_1", "interface_rotor_0_rotor_1", "interface_rotor_2"})
    kinds[name] = cfd::BoundaryKind::interface;
  cfd::MeshElements elements = cfd::mesh_geo_file(BENCH_ROTOR_BOX_GEO, {{"h", 0.12}, {"hr", 0.05}}, kinds);
  cfd::separate_zones_at_interfaces(elements);
  return {cfd::build_mesh(elements),
          {{"rotor_0", cfd::Vec3(-0.4, 0, 0), cfd::Vec3::UnitZ(), 2.0, cfd::RotationSense::counter_clockwise},
           {"rotor_1", cfd::Vec3(-0.4, 0, 0), cfd::Vec3::UnitZ(), 3.0, cfd::RotationSense::clockwise},
           {"rotor_2", cfd::Vec3(0.45, 0, 0.1), cfd::Vec3::UnitY(), 2.5, cfd::RotationSense::counter_clockwise}},
          {}};  // the common disc of rotor_0 and rotor_1 is one patch with both sides
}

}  // namespace

int main(int argc, char** argv) {
  try {
    omp_set_num_threads(1);
    const int steps = argc > 4 ? std::atoi(argv[4]) : 10;
    const auto load_start = Clock::now();
    Setup setup = argc > 2 ? vehicle_setup(argv[1], argv[2], argc > 3 ? argv[3] : "coarse") : rotor_box_setup();
    const double load_seconds = seconds_since(load_start);
    const std::size_t rotor_count = setup.zones.size();
    cfd::SlidingMesh sliding(std::move(setup.mesh), std::move(setup.zones), setup.pairs);
    cfd::SolverConfig config;
    cfd::Solver solver(sliding, config);
    std::size_t interface_faces = 0;
    for (cfd::Index f = 0; f < sliding.mesh().face_count(); ++f) interface_faces += sliding.is_interface_face(f) ? 1 : 0;

    // The interface update of a physical step, as Solver::step does it.
    const auto update_start = Clock::now();
    for (int step = 0; step < steps; ++step) {
      sliding.rotate(0.5);
      solver.refresh_sliding_geometry();
    }
    const double update_ms = 1e3 * seconds_since(update_start) / steps;
    // Only the overlaps and their correction (no solver caches).
    std::vector<double> face_speed(static_cast<std::size_t>(sliding.mesh().face_count()));
    const auto overlap_start = Clock::now();
    for (int step = 0; step < steps; ++step) sliding.update_interfaces(cfd::Vec3::Zero(), cfd::Vec3::Zero(), face_speed);
    const double overlap_ms = 1e3 * seconds_since(overlap_start) / steps;
    solver.refresh_sliding_geometry();
    // One physical step for scale (its inner iterations as configured by default).
    const auto iteration_start = Clock::now();
    const int inner = config.max_inner_iterations;
    const cfd::IterationReport report = solver.step(1e-3);
    const double step_ms = 1e3 * seconds_since(iteration_start);
    // Closure of the interfaces on this mesh: fluid at rest, the zones turned (non-conforming)
    // but not spinning, so that walls (blades, fuselage) are at rest too and only an interface
    // that does not close can set the fluid moving; three steps of 5 inner iterations.
    for (std::size_t i = 0; i < rotor_count; ++i) sliding.set_angular_speed(i, 0.0);
    cfd::SolverConfig uniform_config;
    uniform_config.min_inner_iterations = 5;
    uniform_config.max_inner_iterations = 5;
    cfd::Solver uniform(sliding, uniform_config);
    const cfd::Primitive wind = cfd::fluid_at_rest();
    for (int step = 0; step < 3; ++step) uniform.step(0.5);
    double deviation = 0.0;
    for (cfd::Index c = 0; c < sliding.mesh().cell_count(); ++c)
      for (int k = 0; k < cfd::variable_count; ++k)
        deviation = std::max(deviation, std::abs(uniform.primitive(c)[k] - wind[k]));
    const cfd::InterfaceDiagnostics& d = sliding.diagnostics();
    std::printf(
        "{\"bench\":\"sliding\",\"cells\":%d,\"rotor_zones\":%zu,\"interface_faces\":%zu,\"pieces\":%zu,\"rim_links\":%zu,"
        "\"components\":%zu,\"closure_defect\":%.3g,\"consistency_defect\":%.3g,"
        "\"largest_correction\":%.3g,\"load_s\":%.2f,\"interface_update_ms_per_step\":%.2f,"
        "\"overlaps_ms_per_step\":%.2f,\"interface_update_ms_per_rotor_zone\":%.2f,\"physical_step_ms\":%.2f,"
        "\"inner_iterations\":%d,\"pseudo_iteration_ms\":%.2f,\"rest_max_deviation\":%.3g}\n",
        sliding.mesh().cell_count(), rotor_count, interface_faces, d.pieces, d.rim_links, d.components,
        d.closure_defect, d.consistency_defect, d.largest_correction, load_seconds, update_ms,
        overlap_ms, update_ms / static_cast<double>(rotor_count), step_ms, report.iterations > 0 ? report.iterations : inner,
        step_ms / (report.iterations > 0 ? report.iterations : inner), deviation);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sliding: %s\n", e.what());
    return 1;
  }
}
