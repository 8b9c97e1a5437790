// decomposition_bench: the resolved fluid's mesh cut into N parts by METIS (cfd/partition.hpp)
// as an MPI run would cut it, what each part holds (owned cells, two halo layers, sliding-
// interface faces, neighbours), what a halo exchange moves, and from a per-cell cost measured on
// this machine and a stated network model, the projected wall time per bus step and of the
// whole turn. Nothing is run in parallel: it is METIS and arithmetic. One JSON line per part
// count on stdout, a table on stderr.
//   decomposition_bench --mesh-dir DIR [--vehicle FILE] [--parts 16,64,256] [--iterations 1,20,80]
//
// The model, per bus step of a rank that owns n cells and f interface faces, with I inner
// iterations (sub-steps times pseudo-time iterations) of a two-stage march:
//   compute  = I n c_cell + f c_face
//   exchange = 2 I (k latency + 40 B (h + f) / bandwidth)  k neighbours (+1 across its interfaces),
//                                                         h cells in its two halo layers, and the
//                                                         donor state of every interface face (an
//                                                         upper bound: some donors are its own)
//   global   = I 2 log2(P) latency                        the residual norm's allreduce
//            + P 48 B / bandwidth + 2 log2(P) latency     interface bounding boxes, loads' reduction
// and the step takes the slowest rank's sum (no overlap of exchange and interior work assumed:
// an upper bound). c_cell and c_face default to bench_resolved's coarse figures (README, "Cost").
#include "cfd/partition.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "resolved/reference_scales.hpp"
#include "resolved/vehicle_zones.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

struct CostModel {
  // [core s] per cell and inner iteration: bench_resolved, coarse sd03 (278,629 cells), 2 threads,
  // 2026-12-17: 0.133 s per step at one iteration of which 0.041 s the interface update.
  double cell_iteration_s = (0.133 - 0.041) * 2.0 / 278629.0;
  double interface_step_s = 0.041 * 2.0;  // [core s] per step for the coarse mesh's interface faces
  double coarse_interface_faces = 0.0;    // set from --coarse-interface-faces
  double latency_s = 1.5e-6;              // [s] InfiniBand HDR, MPI point-to-point, small message
  double bandwidth_B_s = 12.0e9;          // [B/s] HDR100 (100 Gb/s), per link
};

struct Projection {
  double compute_s = 0.0, exchange_s = 0.0, global_s = 0.0;
  double step_s() const { return compute_s + exchange_s + global_s; }
};

Projection project(const cfd::Decomposition& d, int iterations, const CostModel& m) {
  const double parts = static_cast<double>(d.parts.size());
  const double per_face = m.coarse_interface_faces > 0 ? m.interface_step_s / m.coarse_interface_faces : 0.0;
  Projection worst;
  for (const cfd::PartLoad& p : d.parts) {
    const double compute = iterations * p.owned_cells * m.cell_iteration_s + p.interface_faces * per_face;
    // 5 doubles per cell and stage, for the halo and for each interface face's donor.
    const double bytes = 40.0 * (p.halo_cells[0] + p.halo_cells[1] + p.interface_faces);
    const double messages = p.neighbour_parts + (p.interface_faces > 0 ? 1.0 : 0.0);
    const double exchange = 2.0 * iterations * (messages * m.latency_s + bytes / m.bandwidth_B_s);
    if (compute + exchange > worst.compute_s + worst.exchange_s) {
      worst.compute_s = compute;
      worst.exchange_s = exchange;
    }
  }
  const double log_parts = std::log2(std::max(parts, 2.0));
  worst.global_s = iterations * 2.0 * log_parts * m.latency_s + parts * 48.0 / m.bandwidth_B_s + 2.0 * log_parts * m.latency_s;
  return worst;
}

template <class F>
double largest(const cfd::Decomposition& d, F value) {
  double v = 0.0;
  for (const cfd::PartLoad& p : d.parts) v = std::max(v, static_cast<double>(value(p)));
  return v;
}
template <class F>
double mean(const cfd::Decomposition& d, F value) {
  double v = 0.0;
  for (const cfd::PartLoad& p : d.parts) v += static_cast<double>(value(p));
  return v / static_cast<double>(d.parts.size());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"METIS decompositions of the resolved fluid's mesh and their projected cost on a cluster"};
  std::string mesh_dir, vehicle_file = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";
  std::vector<int> part_counts{16, 64, 256}, iteration_counts{1, 20, 80};
  cfd::PartitionWeights weights;
  CostModel model;
  double steps = 21000;  // the turn: 1 s of spin-up and 20 s of flight at 1 ms
  app.add_option("--mesh-dir", mesh_dir, "flight_mesh --output folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--vehicle", vehicle_file, "vehicle file")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--parts", part_counts, "part counts")->delimiter(',')->check(CLI::PositiveNumber);
  app.add_option("--iterations", iteration_counts, "inner iterations per bus step (sub-steps x pseudo-time iterations)")
      ->delimiter(',')->check(CLI::PositiveNumber);
  app.add_option("--interface-weight", weights.interface_cell, "METIS weight added to a cell on a sliding interface")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--cell-iteration-s", model.cell_iteration_s, "[core s] per cell and inner iteration")->capture_default_str();
  app.add_option("--interface-step-s", model.interface_step_s, "[core s] interface update per step of the coarse mesh")->capture_default_str();
  app.add_option("--coarse-interface-faces", model.coarse_interface_faces,
                 "interface faces of the coarse mesh that --interface-step-s was measured on (0: this mesh's)");
  app.add_option("--latency-s", model.latency_s, "[s] network latency per message")->capture_default_str();
  app.add_option("--bandwidth", model.bandwidth_B_s, "[B/s] network bandwidth per rank")->capture_default_str();
  app.add_option("--steps", steps, "bus steps of the flight")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const Vehicle vehicle = load_vehicle(vehicle_file, RotorCountRule::one_to_eight);
  const Scenario scenario = load_scenario(std::string(FLIGHT_SOURCE_DIR) + "/scenarios/turn.json");
  const double length_m = resolved::reference_scales(vehicle, scenario).length_m;
  const auto manifest = resolved::read_mesh_manifest(mesh_dir, vehicle);
  const cfd::Mesh mesh = resolved::read_vehicle_mesh(mesh_dir, manifest, length_m);
  const cfd::Decomposition whole = cfd::describe_decomposition(mesh, std::vector<int>(mesh.cell_count(), 0), 1, weights);
  if (model.coarse_interface_faces <= 0) model.coarse_interface_faces = whole.parts[0].interface_faces;
  std::fprintf(stderr, "%s: %d cells, %d interface faces; model: %.3g core-us per cell-iteration, %.3g core-s interface "
               "update per %0.f faces, latency %.2g us, %.3g GB/s\n",
               mesh_dir.c_str(), mesh.cell_count(), whole.parts[0].interface_faces, model.cell_iteration_s * 1e6,
               model.interface_step_s, model.coarse_interface_faces, model.latency_s * 1e6, model.bandwidth_B_s * 1e-9);
  std::fprintf(stderr, "%6s %10s %10s %10s %8s %9s %12s %5s %12s %12s\n", "parts", "cells/rank", "max cells", "halo/rank",
               "max halo", "if share", "max B/stage", "iters", "step [s]", "turn [h]");
  for (const int parts : part_counts) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> part = cfd::partition_cells(mesh, parts, weights);
    const double metis_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const cfd::Decomposition d = cfd::describe_decomposition(mesh, part, parts, weights);
    const auto halo = [](const cfd::PartLoad& p) { return p.halo_cells[0] + p.halo_cells[1]; };
    const auto exchanged = [](const cfd::PartLoad& p) { return p.halo_cells[0] + p.halo_cells[1] + p.interface_faces; };
    const double interface_share =
        whole.parts[0].interface_faces > 0
            ? largest(d, [](const cfd::PartLoad& p) { return p.interface_faces; }) / whole.parts[0].interface_faces
            : 0.0;
    const double max_bytes = 40.0 * largest(d, exchanged);
    double total_bytes = 0.0;
    for (const cfd::PartLoad& p : d.parts) total_bytes += 40.0 * exchanged(p);
    for (const int iterations : iteration_counts) {
      const Projection pr = project(d, iterations, model);
      std::fprintf(stderr, "%6d %10.0f %10.0f %10.0f %8.0f %8.1f%% %12.0f %5d %12.4f %12.2f\n", parts,
                   mean(d, [](const cfd::PartLoad& p) { return p.owned_cells; }),
                   largest(d, [](const cfd::PartLoad& p) { return p.owned_cells; }), mean(d, halo), largest(d, halo),
                   100.0 * interface_share, max_bytes, iterations, pr.step_s(), pr.step_s() * steps / 3600.0);
      std::printf("{\"bench\": \"decomposition\", \"mesh_dir\": \"%s\", \"cells\": %d, \"parts\": %d, \"metis_s\": %.3f, "
                  "\"cut_faces\": %d, \"mean_cells_per_rank\": %.1f, \"max_cells_per_rank\": %.0f, "
                  "\"mean_halo_cells_per_rank\": %.1f, \"max_halo_cells_per_rank\": %.0f, \"max_neighbours\": %.0f, "
                  "\"largest_interface_share\": %.4f, \"max_bytes_per_stage\": %.0f, \"total_bytes_per_stage\": %.0f, "
                  "\"iterations_per_step\": %d, \"step_compute_s\": %.5f, \"step_exchange_s\": %.5f, \"step_global_s\": %.6f, "
                  "\"step_s\": %.5f, \"turn_h\": %.3f}\n",
                  mesh_dir.c_str(), mesh.cell_count(), parts, metis_s, d.cut_faces,
                  mean(d, [](const cfd::PartLoad& p) { return p.owned_cells; }),
                  largest(d, [](const cfd::PartLoad& p) { return p.owned_cells; }), mean(d, halo), largest(d, halo),
                  largest(d, [](const cfd::PartLoad& p) { return p.neighbour_parts; }), interface_share, max_bytes,
                  total_bytes, iterations, pr.compute_s, pr.exchange_s, pr.global_s, pr.step_s(), pr.step_s() * steps / 3600.0);
    }
  }
  return 0;
}
