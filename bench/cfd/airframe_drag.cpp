// airframe_drag (issue 10 item 6, the airframe; README "Resolved CFD"; run by
// bench/cfd/airframe_drag_study.sh, not CI): the vehicle held in a free stream on the resolved
// flow, and its drag per component: the airframe wall's faces given to the nearest airframe
// solid (fuselage body, arms, nacelles, skids: resolved/airframe_components.hpp) and each
// rotor's blades and hub (drag along the stream and in-plane force H).
// - Rotors stopped (--speed 0): the steady problem (ResolvedOptions::steady, LU-SGS with local
//   pseudo-time steps), in chunks of --chunk iterations, until the drag over the last --window
//   chunks spans at most --tolerance of its mean (SteadyWindow) or --max-chunks; checkpoints
//   (--checkpoint FILE: FILE and FILE.flow every --checkpoint-every chunks; resumed if FILE
//   exists). The loads are their mean over the last --window chunks (the last chunk's, within
//   the tolerance, when steady). Printed: the iterations, the residual's drop from the first
//   iteration, and the cells whose density still moved most over the last chunk.
// - Rotors turning (--speed W): dual time steps of --dt, --revolutions revolutions from an
//   impulsive start, the loads averaged over the last one. No checkpoints.
// Drag D [N] is the force along the air's velocity past the vehicle, drag area D / q [m^2] with
// q = rho |U|^2 / 2. Also the flow's spurious entropy as a total-pressure loss
// Delta p0_s / q = (1 - exp(-Delta s / R)) p0 / q (zero in exact inviscid flow without shocks),
// its largest value and where, and its integral over slabs behind the vehicle (for low Mach and
// once the wake's static pressure has recovered, the drag area that the entropy accounts for).
// Frames: body axes, x forward, y up; a vehicle flying forward at U sees --free-stream -U 0 0.
// One rank. Exit status 0, 2 for a bad input, 1 for anything else.
#include "cfd/physics.hpp"
#include "cfd/scheme_options.hpp"
#include "cfd/solver.hpp"
#include "flight/file_sync.hpp"
#include "flight/json_config.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "geometry/vehicle_geometry.hpp"
#include "resolved/airframe_components.hpp"
#include "resolved/resolved_flow.hpp"
#include "resolved/settling.hpp"

#include <CLI/CLI.hpp>
#include <mpi.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>

namespace {

using namespace flight;

struct Options {
  std::string vehicle_path = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";
  std::string scenario_path = std::string(FLIGHT_SOURCE_DIR) + "/scenarios/hover.json";
  resolved::ResolvedOptions resolved;
  std::vector<double> free_stream{-7.7, 0.0, 0.0};  // [m/s] air past the vehicle, body axes
  double speed_rad_s = 0.0;                         // [rad/s] every rotor; 0 stopped
  double dt_s = 0.001;                              // [s] physical step (turning)
  int chunk = 50;                                   // [-] steady iterations between looks at the drag (stopped)
  int max_steps = 100;                              // [chunks] at most (stopped)
  int window = 6;                                   // [chunks] steady judged over these
  double tolerance = 0.01;                          // [-] of the drag's span over the window
  int revolutions = 3;                              // turning: this many, the last averaged
  int checkpoint_every = 2;                         // [chunks]
  std::string checkpoint_path, out_path;
  std::string start_flow_path;                      // a saved flow of this mesh as the initial guess
  double start_flow_speed_m_s = 0.0;                // [m/s] its free stream's speed (0: this run's)
  std::string save_flow_path;
  double max_face_distance_m = 0.1;                 // [m] a face farther from every solid: refused (half the coarse airframe size)
};

// The entropy's total-pressure loss and the wake planes (the header comment).
nlohmann::json loss_field(const resolved::ResolvedFlow& flow, const Eigen::Vector3d& air_nd, double q_nd,
                          double length_m, double x_tail_m) {
  const cfd::Solver& solver = flow.solver_on_one_rank();
  const cfd::Mesh& mesh = flow.mesh_on_one_rank();
  constexpr double g = cfd::heat_capacity_ratio;
  const double p_inf = 1.0 / g, rho_inf = 1.0;
  const double mach2 = air_nd.squaredNorm();  // c = 1
  const double p0_inf = p_inf * std::pow(1.0 + 0.5 * (g - 1.0) * mach2, g / (g - 1.0));
  const Eigen::Vector3d along = air_nd.normalized();
  double worst = 0.0;
  Eigen::Vector3d worst_at = Eigen::Vector3d::Zero();
  // Slabs of thickness h behind the tail, at these distances downstream [m].
  const std::vector<double> planes_m{0.5, 1.0, 2.0, 4.0};
  const double h_m = 0.4;
  std::vector<double> deficit(planes_m.size(), 0.0);
  double lossy_volume_m3 = 0.0;
  for (cfd::Index c = 0; c < mesh.cell_count(); ++c) {
    const cfd::Primitive w = solver.primitive(c);
    const double entropy = (std::log(w[4] / p_inf) - g * std::log(w[0] / rho_inf)) / (g - 1.0);  // Delta s / c_v (g-1) = Delta s / R
    const double loss = (1.0 - std::exp(-entropy)) * p0_inf / q_nd;                               // Delta p0_s / q
    const Eigen::Vector3d x_m = mesh.cell_centroid[c] * length_m;
    if (loss > worst) {
      worst = loss;
      worst_at = x_m;
    }
    if (loss > 0.05) lossy_volume_m3 += mesh.cell_volume[c] * std::pow(length_m, 3);
    const double downstream = x_m.dot(along) - x_tail_m;
    for (std::size_t k = 0; k < planes_m.size(); ++k)
      if (std::abs(downstream - planes_m[k]) <= 0.5 * h_m)
        deficit[k] += loss * mesh.cell_volume[c] * std::pow(length_m, 3) / h_m;  // integral of Delta p0_s / q dA [m^2]
  }
  nlohmann::json planes = nlohmann::json::array();
  for (std::size_t k = 0; k < planes_m.size(); ++k)
    planes.push_back({{"downstream_of_tail_m", planes_m[k]}, {"slab_m", h_m}, {"loss_area_m2", deficit[k]}});
  return {{"worst_loss_over_q", worst},
          {"worst_at_m", {worst_at.x(), worst_at.y(), worst_at.z()}},
          {"volume_with_loss_over_5pct_of_q_m3", lossy_volume_m3},
          {"wake_planes", planes}};
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Where the flow still changes: the cells whose density moved most over the last chunk (from
// `before`, the conserved state at its start), with their zone, place [m], volume [m^3], speed
// relative to the vehicle over |U| and Cp.
nlohmann::json still_changing(const resolved::ResolvedFlow& flow, const std::vector<cfd::Conserved>& before,
                              const Eigen::Vector3d& air_nd, double length_m, int count) {
  const cfd::Solver& solver = flow.solver_on_one_rank();
  const cfd::Mesh& mesh = flow.mesh_on_one_rank();
  const std::vector<cfd::Conserved>& now = solver.conserved();
  std::vector<std::pair<double, cfd::Index>> change;
  for (cfd::Index c = 0; c < mesh.cell_count(); ++c) change.emplace_back(std::abs(now[c][0] - before[c][0]), c);
  const auto top = change.begin() + std::min<std::ptrdiff_t>(count, static_cast<std::ptrdiff_t>(change.size()));
  std::partial_sort(change.begin(), top, change.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const double q_nd = 0.5 * air_nd.squaredNorm();
  nlohmann::json cells = nlohmann::json::array();
  for (auto it = change.begin(); it != top; ++it) {
    const cfd::Index c = it->second;
    std::string zone;
    for (const cfd::Zone& z : mesh.zones)
      if (c >= z.first_cell && c < z.first_cell + z.cell_count) zone = z.name;
    const cfd::Primitive w = solver.primitive(c);
    const Eigen::Vector3d u(w[1], w[2], w[3]);
    // Relative to the vehicle, which moves at -air: u_rel = u + air.
    cells.push_back({{"density_change", it->first}, {"zone", zone}, {"at_m", vec(mesh.cell_centroid[c] * length_m)},
                     {"volume_m3", mesh.cell_volume[c] * std::pow(length_m, 3)},
                     {"relative_speed_over_U", (u + air_nd).norm() / air_nd.norm()},
                     {"cp", (w[4] - 1.0 / cfd::heat_capacity_ratio) / q_nd}});
  }
  return cells;
}

int run(const Options& o) {
  const Vehicle vehicle = load_vehicle(o.vehicle_path, RotorCountRule::one_to_eight);
  const Scenario scenario = load_scenario(o.scenario_path);
  if (o.free_stream.size() != 3) throw ConfigError("--free-stream: expected three components [m/s]");
  const Eigen::Vector3d air(o.free_stream[0], o.free_stream[1], o.free_stream[2]);  // [m/s] past the vehicle
  if (!(air.norm() > 0.0)) throw ConfigError("--free-stream: expected a non-zero air speed [m/s]");
  if (o.speed_rad_s < 0.0) throw ConfigError("--speed: expected >= 0 rad/s (0: rotors stopped)");
  if (!(o.dt_s > 0.0)) throw ConfigError("--dt: expected > 0 s");
  resolved::SteadyWindow steady(o.window, o.tolerance, 1.0 /* N */);  // refuses a bad window or tolerance
  const Eigen::Vector3d along = air.normalized();
  const double q_pa = 0.5 * scenario.air_density_kg_m3 * air.squaredNorm();  // [Pa]
  const std::vector<Solid> solids =
      resolved::solids_in_body_frame(cfd::fuselage_solids(vehicle), vehicle.mass_properties.center_of_mass_m);
  const std::size_t rotors = vehicle.rotors.size();
  const std::vector<double> speeds(rotors, o.speed_rad_s);

  const bool turning = o.speed_rad_s > 0.0;
  resolved::ResolvedOptions resolved_options = o.resolved;
  resolved_options.steady = !turning;  // stopped: the steady problem, local pseudo-time steps
  resolved::ResolvedFlow flow(vehicle, scenario, resolved_options);
  fluid::BodyMotion held;
  held.velocity_world = -air;  // the vehicle moves against the air: the same flow seen from it
  // Turning: physical steps of dt; stopped: chunks of o.chunk steady iterations.
  const long per_revolution = turning ? resolved::steps_per_revolution(o.speed_rad_s, o.dt_s) : 0;
  const long max_steps = turning ? o.revolutions * per_revolution : o.max_steps;

  // Checkpoint (stopped rotors): FILE (JSON: chunks, iterations, first residual, drag history)
  // names FILE.flow; resumed if it exists.
  long step = 0, iterations = 0;
  double first_residual = 0.0, last_residual = 0.0;
  std::vector<double> drag_history;
  if (!o.checkpoint_path.empty() && std::filesystem::exists(o.checkpoint_path)) {
    if (turning) throw ConfigError("--checkpoint: for stopped rotors only");
    const nlohmann::json c = ConfigNode::load_file(o.checkpoint_path).json();
    if (c.at("chunk").get<int>() != o.chunk || c.at("free_stream_m_s").get<std::vector<double>>() != o.free_stream)
      throw ConfigError("--checkpoint " + o.checkpoint_path + ": another run's (chunk or free stream differ)");
    flow.restore(o.checkpoint_path + ".flow");
    step = c.at("chunks").get<long>();
    iterations = c.at("iterations").get<long>();
    first_residual = c.at("first_residual").get<double>();
    last_residual = c.at("last_residual").get<double>();
    drag_history = c.at("drag_N").get<std::vector<double>>();
    for (double d : drag_history) steady.add(d);
    std::fprintf(stderr, "airframe_drag: continued from %s after %ld chunks\n", o.checkpoint_path.c_str(), step);
  }

  if (step == 0 && !o.start_flow_path.empty()) {
    flow.restore(o.start_flow_path);
    if (o.start_flow_speed_m_s > 0.0) flow.rescale_speed(air.norm() / o.start_flow_speed_m_s);
    std::fprintf(stderr, "airframe_drag: started from %s (rescaled from %.2f m/s)\n", o.start_flow_path.c_str(),
                 o.start_flow_speed_m_s > 0.0 ? o.start_flow_speed_m_s : air.norm());
  }

  // Turning: the loads of the last revolution averaged (face forces and rotor forces).
  std::vector<resolved::WallFaceForce> mean_faces;
  std::vector<Eigen::Vector3d> mean_rotor(rotors, Eigen::Vector3d::Zero());
  long averaged = 0;
  resolved::WallLoads last;
  const auto start = std::chrono::steady_clock::now();
  std::string stop = turning ? "revolutions" : "chunk cap";
  std::vector<cfd::Conserved> before_chunk;
  std::deque<std::vector<resolved::WallFaceForce>> window_faces;  // stopped: the last window's chunks
  std::deque<std::vector<Eigen::Vector3d>> window_rotors;
  while (step < max_steps) {
    if (turning) {
      last = flow.step(held, speeds, o.dt_s);
    } else {
      before_chunk = flow.solver_on_one_rank().conserved();
      const cfd::IterationReport r = flow.iterate_steady(held, o.chunk);
      if (iterations == 0) first_residual = r.first_residual;
      iterations += r.iterations;
      last_residual = r.last_residual;
      last = flow.loads(held.orientation);
    }
    ++step;
    const double drag = last.total.force_world.dot(along);
    drag_history.push_back(drag);
    steady.add(drag);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (turning)
      std::fprintf(stderr,
                   "airframe_drag: step %ld t %.4f s: drag %.2f N (D/q %.4f m^2; airframe %.2f N), %d inner iterations, "
                   "residual %.3e -> %.3e (drop %.2e), %.1f s wall\n",
                   step, static_cast<double>(step) * o.dt_s, drag, drag / q_pa,
                   last.total.fuselage_force_world.dot(along), flow.last_step().inner_iterations,
                   flow.last_step().residual_initial, flow.last_step().residual_final, flow.last_step().drop(), wall);
    else
      std::fprintf(stderr,
                   "airframe_drag: %ld iterations: drag %.3f N (D/q %.5f m^2; airframe %.3f N), residual %.3e "
                   "(drop %.2e from the first), window span %.4f, %.1f s wall\n",
                   iterations, drag, drag / q_pa, last.total.fuselage_force_world.dot(along), last_residual,
                   last_residual / first_residual, steady.relative_span(), wall);
    if (turning && step > max_steps - per_revolution) {
      const std::vector<resolved::WallFaceForce> faces = flow.airframe_face_forces();
      if (mean_faces.empty()) mean_faces.assign(faces.size(), {});
      for (std::size_t f = 0; f < faces.size(); ++f) {
        mean_faces[f].centroid_m = faces[f].centroid_m;  // the airframe's faces do not move
        mean_faces[f].force_N += faces[f].force_N;
      }
      for (std::size_t i = 0; i < rotors; ++i) mean_rotor[i] += last.total.rotor_force_world[i];
      ++averaged;
    }
    if (!turning && !o.checkpoint_path.empty() && step % o.checkpoint_every == 0) {
      flow.save(o.checkpoint_path + ".flow");  // written whole or not at all (write_file_atomically)
      write_file_atomically(o.checkpoint_path,
                            nlohmann::json{{"chunk", o.chunk}, {"free_stream_m_s", o.free_stream}, {"chunks", step},
                                           {"iterations", iterations}, {"first_residual", first_residual},
                                           {"last_residual", last_residual}, {"drag_N", drag_history}}
                                    .dump() + "\n");
    }
    if (!turning) {  // the last window's chunks, for the loads' mean over them
      window_faces.push_back(flow.airframe_face_forces());
      window_rotors.push_back(last.total.rotor_force_world);
      if (window_faces.size() > static_cast<std::size_t>(o.window)) {
        window_faces.pop_front();
        window_rotors.pop_front();
      }
    }
    if (!turning && steady.steady()) {
      stop = "steady";
      break;
    }
  }
  if (step == 0) throw ConfigError("--max-chunks: nothing run");
  if (!turning) {
    // The mean over the last window's chunks (the current flow's after a resume that ran none):
    // when steady within the tolerance, the last chunk's to that tolerance; when not, the mean
    // of what the iteration swings about.
    if (window_faces.empty()) {
      last = flow.loads(held.orientation);
      window_faces.push_back(flow.airframe_face_forces());
      window_rotors.push_back(last.total.rotor_force_world);
    }
    mean_faces.assign(window_faces.back().size(), {});
    for (std::size_t k = 0; k < window_faces.size(); ++k) {
      for (std::size_t f = 0; f < mean_faces.size(); ++f) {
        mean_faces[f].centroid_m = window_faces[k][f].centroid_m;
        mean_faces[f].force_N += window_faces[k][f].force_N / static_cast<double>(window_faces.size());
      }
      for (std::size_t i = 0; i < rotors; ++i)
        mean_rotor[i] += window_rotors[k][i] / static_cast<double>(window_rotors.size());
    }
    averaged = static_cast<long>(window_faces.size());
  } else {
    for (auto& f : mean_faces) f.force_N /= static_cast<double>(averaged);
    for (auto& r : mean_rotor) r /= static_cast<double>(averaged);
  }

  if (!o.save_flow_path.empty()) flow.save(o.save_flow_path);
  const resolved::AirframeSplit split = resolved::split_airframe(solids, mean_faces, o.max_face_distance_m);
  nlohmann::json components = nlohmann::json::array();
  if (turning)
    std::printf("airframe_drag: |U| %.2f m/s, q %.2f Pa, rotors at %.1f rad/s, %ld steps of %.4f s (%d revolutions, the "
                "last averaged), stop: %s\n", air.norm(), q_pa, o.speed_rad_s, step, o.dt_s, o.revolutions, stop.c_str());
  else
    std::printf("airframe_drag: |U| %.2f m/s, q %.2f Pa, rotors stopped, steady: %ld iterations, residual drop %.2e, "
                "drag span over the last %d chunks %.4f of its mean, stop: %s; loads: their mean over those chunks\n", air.norm(), q_pa, iterations,
                last_residual / first_residual, o.window, steady.relative_span(), stop.c_str());
  std::printf("  %-22s %8s %12s %12s\n", "component", "faces", "drag [N]", "D/q [m^2]");
  Eigen::Vector3d total = split.total_N;
  for (const auto& g : split.groups) {
    const double d = g.force_N.dot(along);
    std::printf("  %-22s %8zu %12.3f %12.5f\n", g.name.c_str(), g.faces, d, d / q_pa);
    components.push_back({{"name", g.name}, {"kind", "airframe group"}, {"faces", g.faces}, {"force_N", vec(g.force_N)},
                          {"drag_N", d}, {"drag_area_m2", d / q_pa}});
  }
  nlohmann::json solids_json = nlohmann::json::array();
  for (const auto& s : split.solids)
    solids_json.push_back({{"name", s.name}, {"faces", s.faces}, {"force_N", vec(s.force_N)},
                           {"drag_N", s.force_N.dot(along)}, {"drag_area_m2", s.force_N.dot(along) / q_pa}});
  double rotor_drag = 0.0;
  for (std::size_t i = 0; i < rotors; ++i) {
    const Eigen::Vector3d axis = vehicle.rotors[i].axis.normalized();
    const Eigen::Vector3d in_plane = mean_rotor[i] - mean_rotor[i].dot(axis) * axis;
    const double d = mean_rotor[i].dot(along);
    rotor_drag += d;
    total += mean_rotor[i];
    std::printf("  %-22s %8s %12.3f %12.5f   (in-plane H %.3f N, thrust %.2f N)\n",
                ("rotor " + std::to_string(i) + " " + vehicle.rotors[i].name).c_str(), "-", d, d / q_pa,
                in_plane.norm(), mean_rotor[i].dot(axis));
    components.push_back({{"name", vehicle.rotors[i].name}, {"kind", "rotor (blades and hub)"}, {"rotor", i},
                          {"force_N", vec(mean_rotor[i])}, {"drag_N", d}, {"drag_area_m2", d / q_pa},
                          {"in_plane_N", in_plane.norm()}, {"thrust_N", mean_rotor[i].dot(axis)}});
  }
  const double total_drag = total.dot(along);
  std::printf("  %-22s %8s %12.3f %12.5f   (airframe %.3f N, rotors %.3f N; lift %.2f N)\n", "total", "-", total_drag,
              total_drag / q_pa, split.total_N.dot(along), rotor_drag, total.y());
  std::printf("  airframe faces: %zu, farthest from its solid %.4f m\n", split.face_solid.size(), split.worst_distance_m);
  const resolved::ConvergenceSummary& summary = flow.summary();
  if (turning) std::printf("  inner iterations: %s\n", summary.text().c_str());

  double x_tail_m = 0.0;  // the airframe's last point downstream
  for (const auto& f : mean_faces) x_tail_m = std::max(x_tail_m, f.centroid_m.dot(along));
  const resolved::ReferenceScales& s = flow.scales();
  const Eigen::Vector3d air_nd = air / s.sound_speed_m_s;
  const double q_nd = 0.5 * air_nd.squaredNorm();  // rho = 1
  const nlohmann::json loss = loss_field(flow, air_nd, q_nd, s.length_m, x_tail_m);
  const nlohmann::json changing =
      before_chunk.empty() ? nlohmann::json::array() : still_changing(flow, before_chunk, air_nd, s.length_m, 12);
  for (const auto& c : changing)
    std::printf("  still changing: density by %.2e in %s at [%.3f %.3f %.3f] m, %.2e m^3, |u_rel|/U %.2f, Cp %.2f\n",
                c["density_change"].get<double>(), c["zone"].get<std::string>().c_str(), c["at_m"][0].get<double>(),
                c["at_m"][1].get<double>(), c["at_m"][2].get<double>(), c["volume_m3"].get<double>(),
                c["relative_speed_over_U"].get<double>(), c["cp"].get<double>());
  std::printf("  entropy loss: worst Delta p0_s / q %.3f at [%.2f %.2f %.2f] m; volume above 0.05 q %.3f m^3\n",
              loss["worst_loss_over_q"].get<double>(), loss["worst_at_m"][0].get<double>(),
              loss["worst_at_m"][1].get<double>(), loss["worst_at_m"][2].get<double>(),
              loss["volume_with_loss_over_5pct_of_q_m3"].get<double>());
  for (const auto& p : loss["wake_planes"])
    std::printf("  wake plane %.1f m behind the tail: integral of Delta p0_s / q dA = %.4f m^2\n",
                p["downstream_of_tail_m"].get<double>(), p["loss_area_m2"].get<double>());

  if (!o.out_path.empty())
    write_file_atomically(
        o.out_path,
        nlohmann::json{{"vehicle", o.vehicle_path}, {"mesh_dir", o.resolved.mesh_dir},
                       {"free_stream_m_s", o.free_stream}, {"dynamic_pressure_Pa", q_pa},
                       {"limiter", cfd::limiter_name(o.resolved.limiter)},
                       {"wall_ghost", cfd::wall_gradient_ghost_name(o.resolved.wall_gradient_ghost)},
                       {"low_mach_fix", o.resolved.low_mach_fix}, {"cfl", o.resolved.cfl},
                       {"first_order", o.resolved.first_order},
                       {"start_flow", o.start_flow_path}, {"start_flow_speed_m_s", o.start_flow_speed_m_s},
                       {"speed_rad_s", o.speed_rad_s}, {"dt_s", turning ? nlohmann::json(o.dt_s) : nlohmann::json()},
                       {"steps_or_chunks", step}, {"chunk_iterations", turning ? 0 : o.chunk},
                       {"steady_iterations", iterations},
                       {"steady_residual_drop", turning ? nlohmann::json() : nlohmann::json(last_residual / first_residual)},
                       {"stop", stop},
                       {"window_steps", o.window}, {"tolerance", o.tolerance},
                       {"window_relative_span", std::isfinite(steady.relative_span()) ? nlohmann::json(steady.relative_span()) : nlohmann::json()},
                       {"averaged_steps_or_chunks", averaged}, {"components", components}, {"solids", solids_json},
                       {"airframe_drag_N", split.total_N.dot(along)}, {"rotor_drag_N", rotor_drag},
                       {"total_force_N", vec(total)}, {"total_drag_N", total_drag},
                       {"total_drag_area_m2", total_drag / q_pa}, {"drag_N_history", drag_history},
                       {"worst_face_distance_m", split.worst_distance_m}, {"entropy_loss", loss},
                       {"still_changing_cells", changing},
                       {"inner_iterations", {{"steps", summary.steps()}, {"total", summary.total_iterations()},
                                             {"mean_per_step", summary.mean_iterations()},
                                             {"steps_at_cap", summary.capped_steps()},
                                             {"median_residual_drop", summary.median_drop()},
                                             {"worst_residual_drop", summary.worst_drop()}}}}
                .dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"airframe_drag: drag per component of the held vehicle in a free stream (resolved CFD)"};
  Options o;
  app.add_option("--vehicle", o.vehicle_path, "vehicle JSON file")->capture_default_str();
  app.add_option("--scenario", o.scenario_path, "scenario JSON file: air density")->capture_default_str();
  app.add_option("--mesh-dir", o.resolved.mesh_dir, "flight_mesh output folder for this vehicle")->required();
  app.add_option("--free-stream", o.free_stream, "air velocity past the vehicle [m/s], body axes (forward flight: -U 0 0)")
      ->expected(3)->capture_default_str();
  app.add_option("--speed", o.speed_rad_s, "every rotor's speed [rad/s]; 0: stopped, run until the drag is steady")
      ->capture_default_str();
  app.add_option("--dt", o.dt_s, "physical time step [s] (rotors turning)")->capture_default_str();
  app.add_option("--chunk", o.chunk, "rotors stopped: steady pseudo-time iterations between looks at the drag")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-chunks", o.max_steps, "rotors stopped: chunks at most")->capture_default_str();
  app.add_option("--window", o.window, "steady: the drag's span over this many chunks ...")->capture_default_str();
  app.add_option("--tolerance", o.tolerance, "... within this fraction of its mean (or of 1 N)")->capture_default_str();
  app.add_option("--revolutions", o.revolutions, "rotors turning: this many revolutions, the last averaged")
      ->capture_default_str();
  app.add_option("--inner-iterations", o.resolved.inner_iterations, "pseudo-time iterations per step at most")
      ->capture_default_str();
  app.add_option("--residual-drop", o.resolved.residual_drop, "a step's inner iterations end at this drop")
      ->capture_default_str();
  app.add_option("--cfl", o.resolved.cfl, "pseudo-time CFL (LU-SGS)")->capture_default_str();
  app.add_option("--max-rotor-angle", o.resolved.max_rotor_angle_deg, "most degrees a rotor turns per fluid step")
      ->capture_default_str();
  app.add_flag("--first-order", o.resolved.first_order, "no reconstruction (first order in space)");
  cfd::add_limiter_option(app, o.resolved.limiter);
  cfd::add_wall_ghost_option(app, o.resolved.wall_gradient_ghost);
  app.add_flag("--low-mach-fix,!--no-low-mach-fix", o.resolved.low_mach_fix,
               "Rieper's low-Mach correction of Roe's dissipation (cfd/roe.hpp), on or off")
      ->capture_default_str();
  app.add_option("--checkpoint", o.checkpoint_path, "save every --checkpoint-every steps here (stopped rotors); resume if it exists");
  app.add_option("--checkpoint-every", o.checkpoint_every, "[chunks]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--max-face-distance", o.max_face_distance_m, "[m] an airframe face farther from every solid is refused")
      ->capture_default_str();
  app.add_option("--start-flow", o.start_flow_path, "start from this saved flow of the same mesh (not on a resume)")
      ->check(CLI::ExistingFile);
  app.add_option("--start-flow-speed", o.start_flow_speed_m_s,
                 "[m/s] the start flow's free-stream speed: its perturbation is rescaled to this run's")
      ->capture_default_str();
  app.add_option("--save-flow", o.save_flow_path, "write the final flow here");
  app.add_option("--out", o.out_path, "write the results as JSON here");
  CLI11_PARSE(app, argc, argv);
  MPI_Init(&argc, &argv);
  int status = 1;
  try {
    status = run(o);
  } catch (const ConfigError& e) {
    std::cerr << "airframe_drag: error: " << e.what() << std::endl;
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "airframe_drag: error: " << e.what() << std::endl;
    status = 1;
  }
  MPI_Finalize();
  return status;
}
