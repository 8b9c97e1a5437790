// decomposed_step_bench (issue 11 item 6): the resolved fluid's cost per physical step on a
// flight_mesh mesh run over MPI ranks (cfd::DecomposedSolver), to measure what ranks buy against
// threads on this machine: run it under mpirun with -np N and OMP_NUM_THREADS=T. Every rotor
// zone spins at --rotor-speed from a fluid at rest, with the bus step of the turn scenario; each
// timed step is the slowest rank's. One JSON line on stdout (rank 0), progress on stderr; the
// last residual also in hexadecimal, which must be the same for any rank count, and the largest
// rank's peak memory (it holds the whole mesh besides its part).
//   mpirun -np N decomposed_step_bench --mesh-dir DIR [--steps 4] [--iterations 3] [--rotor-speed 300]
#include "cfd/decomposed_solver.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "resolved/reference_scales.hpp"
#include "resolved/vehicle_zones.hpp"

#include <CLI/CLI.hpp>
#include <mpi.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double max_over_ranks(double value) {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return value;
}

// [MB] this process's peak resident memory.
double peak_memory_MB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

int run(int argc, char** argv, int rank, int ranks) {
  using namespace flight;
  CLI::App app{"The resolved fluid's step over MPI ranks: time per step"};
  std::string mesh_dir, vehicle_file = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";
  int steps = 4, iterations = 3;
  double rotor_speed_rad_s = 300.0, cfl = 1.0;
  bool implicit = false;
  cfd::PartitionWeights weights;
  app.add_option("--mesh-dir", mesh_dir, "flight_mesh --output folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--vehicle", vehicle_file, "vehicle file")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--steps", steps, "timed physical steps (after one untimed)")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--iterations", iterations, "pseudo-time iterations per step")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--rotor-speed", rotor_speed_rad_s, "[rad/s] every rotor")->capture_default_str();
  app.add_option("--cfl", cfl, "pseudo-time CFL number")->capture_default_str();
  app.add_flag("--implicit", implicit, "LU-SGS instead of the explicit two-stage march");
  app.add_option("--interface-weight", weights.interface_cell,
                 "partition weight added for a cell on a sliding interface (cfd/partition.hpp)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto setup_start = std::chrono::steady_clock::now();
  const Vehicle vehicle = load_vehicle(vehicle_file, RotorCountRule::one_to_eight);
  const Scenario scenario = load_scenario(std::string(FLIGHT_SOURCE_DIR) + "/scenarios/turn.json");
  const resolved::ReferenceScales scales = resolved::reference_scales(vehicle, scenario);
  const auto manifest = resolved::read_mesh_manifest(mesh_dir, vehicle);
  cfd::SlidingMesh sliding(resolved::read_vehicle_mesh(mesh_dir, manifest, scales.length_m),
                           resolved::rotating_zones(vehicle, manifest, scales.length_m), manifest.interface_pairs());
  cfd::SolverConfig config;
  config.cfl = cfl;
  config.min_inner_iterations = config.max_inner_iterations = iterations;
  config.inner_residual_drop = 0.0;  // always the full count
  if (implicit) config.pseudo_time_solver = cfd::PseudoTimeSolver::lusgs;
  cfd::DecomposedSolver decomposed(MPI_COMM_WORLD, sliding, config, weights);
  const std::vector<double> zone_speed(sliding.rotating_zones().size(), rotor_speed_rad_s * scales.time_s());
  decomposed.solver().set_zone_angular_speeds(zone_speed);
  const double dt = scenario.time_step_s / scales.time_s();
  const double setup_s = max_over_ranks(seconds_since(setup_start));
  const auto owned = static_cast<double>(std::count(decomposed.part().owned.begin(), decomposed.part().owned.end(), 1));
  const double max_owned = max_over_ranks(owned);
  if (rank == 0)
    std::fprintf(stderr, "%s: %d cells on %d ranks x %d threads (largest part %.0f cells), set up in %.1f s\n",
                 mesh_dir.c_str(), sliding.mesh().cell_count(), ranks, omp_get_max_threads(), max_owned, setup_s);
  decomposed.solver().step(dt);  // untimed: first touches, the exchanges' buffers
  double total_s = 0.0, interface_s = 0.0, residual = 0.0;
  for (int step = 0; step < steps; ++step) {
    MPI_Barrier(MPI_COMM_WORLD);
    const auto start = std::chrono::steady_clock::now();
    const cfd::IterationReport report = decomposed.solver().step(dt);
    const double step_s = max_over_ranks(seconds_since(start));
    total_s += step_s;
    interface_s += max_over_ranks(report.interface_update_s);
    residual = report.last_residual;
    if (rank == 0) std::fprintf(stderr, "step %d: %.3f s, residual %.3e\n", step + 1, step_s, residual);
  }
  const double memory_MB = max_over_ranks(peak_memory_MB());
  if (rank == 0)
    std::printf("{\"bench\": \"decomposed_step\", \"mesh_dir\": \"%s\", \"cells\": %d, \"ranks\": %d, \"threads\": %d, "
                "\"max_cells_per_rank\": %.0f, \"iterations\": %d, \"implicit\": %s, \"steps\": %d, \"step_s\": %.4f, "
                "\"interface_update_s\": %.4f, \"last_residual\": %.6e, \"last_residual_bits\": \"%a\", \"setup_s\": %.1f, \"max_rank_memory_MB\": %.0f, \"interface_weight\": %d}\n",
                mesh_dir.c_str(), sliding.mesh().cell_count(), ranks, omp_get_max_threads(), max_owned, iterations,
                implicit ? "true" : "false", steps, total_s / steps, interface_s / steps, residual, residual, setup_s, memory_MB, weights.interface_cell);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int status = 0;
  try {
    status = run(argc, argv, rank, ranks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "decomposed_step_bench (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return status;
}
