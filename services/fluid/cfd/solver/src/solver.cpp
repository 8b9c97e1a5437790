#include "cfd/solver.hpp"

#include "cfd/boundary.hpp"
#include "cfd/lusgs.hpp"
#include "cfd/roe.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace cfd {

Index decomposition_block_size(const SolverConfig& config) {
  if (config.pseudo_time_solver != PseudoTimeSolver::lusgs) return config.cell_block_size;
  return std::lcm(config.cell_block_size, config.lusgs.block_size);
}

namespace {

GradientOptions gradient_options(const SolverConfig& config) {
  return {config.limiter, config.venkatakrishnan_k, config.smooth_region_switch_k};
}

}  // namespace

Solver::Solver(const Mesh& mesh, const SolverConfig& config)
    : Solver(mesh, config, [&](const CellStencil&) { return std::make_unique<RigidMotion>(mesh); }) {}

Solver::Solver(SlidingMesh& sliding, const SolverConfig& config)
    : Solver(sliding.mesh(), config,
             [&](const CellStencil& stencil) { return std::make_unique<SlidingMotion>(sliding, stencil); }) {}

Solver::Solver(const Mesh& part_mesh, const SolverConfig& config, const SolverPart& part)
    : Solver(part_mesh, config, [&](const CellStencil&) { return std::make_unique<RigidMotion>(part_mesh); }, &part) {}

Solver::Solver(Mesh& part_mesh, SlidingMesh& sliding, const SolverConfig& config, const SolverPart& part)
    : Solver(part_mesh, config,
             [&](const CellStencil& stencil) {
               return std::make_unique<SlidingMotion>(sliding, stencil, &part_mesh, &*part_);
             },
             &part) {}

Solver::Solver(const Mesh& mesh, const SolverConfig& config, const MotionFactory& make_motion, const SolverPart* part)
    : mesh_(mesh),
      config_(config),
      part_(part ? std::optional<SolverPart>(*part) : std::nullopt),
      global_cell_count_(part ? part->global_cell_count : mesh.cell_count()),
      stencil_(build_cell_stencil(mesh, second_layer_cells())),
      geometry_(build_face_geometry(mesh)),
      free_stream_(fluid_at_rest()) {
  if (!(config_.cfl > 0.0)) throw std::invalid_argument("SolverConfig: cfl must be positive");
  if (config_.max_inner_iterations < 1 || config_.min_inner_iterations < 1)
    throw std::invalid_argument("SolverConfig: inner iteration counts must be at least 1");
  if (config_.cell_block_size < 1) throw std::invalid_argument("SolverConfig: cell_block_size must be at least 1");
  const bool implicit = config_.pseudo_time_solver == PseudoTimeSolver::lusgs;
  if (implicit && config_.lusgs.block_size < 1)
    throw std::invalid_argument("LusgsOptions: block_size must be at least 1");
  const Index cells = mesh.cell_count();
  const Index faces = mesh.face_count();
  grid_speed_normal_.assign(faces, 0.0);
  face_grid_velocity_.assign(faces, Vec3::Zero());
  inverse_volume_.resize(cells);
  for (Index c = 0; c < cells; ++c) inverse_volume_[c] = 1.0 / mesh.cell_volume[c];
  q_.assign(cells, to_conserved(fluid_at_rest()));
  q_stage0_ = q_;
  if (config_.time_mode == TimeMode::dual_time_bdf2) {
    q_n_ = q_;
    q_nm1_ = q_;
  }
  w_.assign(cells, fluid_at_rest());
  boundary_w_.assign(faces - mesh.interior_face_count, fluid_at_rest());
  entry_state_.assign(stencil_.face.size(), fluid_at_rest());
  face_flux_.assign(faces, Conserved{});
  face_wave_area_.assign(faces, 0.0);
  dtau_.assign(cells, 0.0);
  if (config_.pseudo_time_solver == PseudoTimeSolver::lusgs) {
    implicit_rhs_.assign(cells, Conserved{});
    implicit_dq_.assign(cells, Conserved{});
    implicit_diagonal_.assign(cells, 0.0);
  }
  sum_blocks_ = owned_blocks(config_.cell_block_size);
  if (implicit)
    for (const CellBlock& b : owned_blocks(config_.lusgs.block_size)) lusgs_blocks_.push_back({b.first, b.end});
  block_sum_.assign((global_cell_count_ + config_.cell_block_size - 1) / config_.cell_block_size, 0.0);

  motion_ = make_motion(stencil_);
  motion_->refresh(moving_geometry(), false);
  if (part_) split_for_the_halo();
}

void Solver::split_for_the_halo() {
  const Mesh& m = mesh_;
  std::vector<char> early(static_cast<std::size_t>(m.cell_count()));
  for (Index c = 0; c < m.cell_count(); ++c) early[c] = part_->owned[c];
  for (Index f = 0; f < m.interior_face_count; ++f)
    if (!part_->owned[m.face_owner[f]] || !part_->owned[m.face_neighbour[f]]) early[m.face_owner[f]] = early[m.face_neighbour[f]] = 0;
  for (Index f = m.interior_face_count; f < m.face_count(); ++f)
    if (geometry_.boundary_kind[f - m.interior_face_count] == BoundaryKind::interface) early[m.face_owner[f]] = 0;
  HaloSplit& s = halo_split_;
  for (Index c = 0; c < m.cell_count(); ++c) s.cells[early[c] ? 0 : 1].push_back(c);
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index n = m.face_neighbour[f];
    s.faces[early[m.face_owner[f]] && (n < 0 || early[n]) ? 0 : 1].push_back(f);
  }
  for (Index f = m.interior_face_count; f < m.face_count(); ++f) s.boundary_faces[part_->owned[m.face_owner[f]] ? 0 : 1].push_back(f);
}

std::vector<char> Solver::second_layer_cells() const {
  if (!part_) return {};
  const Mesh& m = mesh_;
  if (part_->owned.size() != static_cast<std::size_t>(m.cell_count()) ||
      part_->global_cell.size() != static_cast<std::size_t>(m.cell_count()) || part_->coupling == nullptr)
    throw std::invalid_argument("Solver: a SolverPart needs one owned flag and one global index per cell of the part "
                                "mesh (" + std::to_string(m.cell_count()) + " cells) and a coupling");
  std::vector<char> second(part_->owned.size());
  for (std::size_t c = 0; c < second.size(); ++c) second[c] = part_->owned[c] ? 0 : 1;
  for (Index f = 0; f < m.interior_face_count; ++f) {
    const Index a = m.face_owner[f], b = m.face_neighbour[f];
    if (part_->owned[a]) second[b] = 0;
    if (part_->owned[b]) second[a] = 0;
  }
  return second;
}

std::vector<Solver::CellBlock> Solver::owned_blocks(Index block_size) const {
  std::vector<CellBlock> blocks;
  const Index cells = mesh_.cell_count();
  if (!part_) {
    for (Index first = 0, b = 0; first < cells; first += block_size, ++b)
      blocks.push_back({first, std::min(cells, first + block_size), b});
    return blocks;
  }
  for (Index c = 0; c < cells; ++c) {
    if (!part_->owned[c]) continue;
    const Index global = part_->global_cell[c] / block_size;
    if (blocks.empty() || blocks.back().global != global || blocks.back().end != c)
      blocks.push_back({c, c + 1, global});
    else
      ++blocks.back().end;
  }
  for (const CellBlock& b : blocks) {
    const Index whole = std::min(block_size, global_cell_count_ - b.global * block_size);
    // (A block split by a halo cell, or over ranks, has a run shorter than the whole block.)
    if (b.end - b.first != whole)
      throw std::invalid_argument("Solver: this rank owns " + std::to_string(b.end - b.first) + " cells in a row of the " +
                                  std::to_string(whole) + " of block " + std::to_string(b.global) + " (blocks of " +
                                  std::to_string(block_size) + " cells); a decomposed run needs parts of whole blocks "
                                  "(partition_cell_blocks with decomposition_block_size(config))");
  }
  return blocks;
}

MovingGeometry Solver::moving_geometry() {
  return MovingGeometry{stencil_, geometry_, grid_speed_normal_, face_grid_velocity_};
}

void Solver::refresh_sliding_geometry() { motion_->refresh(moving_geometry(), false); }

void Solver::set_state(const std::function<Primitive(const Vec3&)>& state_at) {
  for (Index c = 0; c < mesh_.cell_count(); ++c) {
    w_[c] = state_at(mesh_.cell_centroid[c]);
    q_[c] = to_conserved(w_[c]);
  }
}

void Solver::set_conserved(std::span<const Conserved> q) {
  if (q.size() != q_.size()) throw std::invalid_argument("Solver::set_conserved: one state per cell expected");
  std::copy(q.begin(), q.end(), q_.begin());
  for (std::size_t c = 0; c < q_.size(); ++c) w_[c] = to_primitive(q_[c]);
}

void Solver::set_zone_angular_speeds(std::span<const double> angular_speed) {
  motion_->set_zone_angular_speeds(angular_speed);
}

Solver::FlowState Solver::flow_state() const {
  return FlowState{q_, q_n_, time_, previous_dt_, completed_steps_, motion_->zone_angles()};
}

void Solver::restore_flow_state(const FlowState& state) {
  if (state.q.size() != q_.size() || state.q_n.size() != q_.size())
    throw std::invalid_argument("Solver::restore_flow_state: " + std::to_string(state.q.size()) +
                                " cell states for a mesh of " + std::to_string(q_.size()) + " cells");
  const std::size_t zones = motion_->rotating_zone_count();
  if (state.zone_angles.size() != zones)
    throw std::invalid_argument("Solver::restore_flow_state: " + std::to_string(state.zone_angles.size()) +
                                " zone angles for a mesh of " + std::to_string(zones) + " rotating zones");
  motion_->set_zone_angles(state.zone_angles);  // the geometry follows before the next march
  set_conserved(state.q);
  q_n_ = state.q_n;
  time_ = state.time;
  previous_dt_ = state.previous_dt;
  completed_steps_ = state.completed_steps;
}

void Solver::evaluate_fluxes() {
  if (part_) return evaluate_fluxes_overlapping_the_halo();
  const BoundaryInputs inputs{free_stream_, grid_speed_normal_, face_grid_velocity_, config_.wall_gradient_ghost};
  compute_boundary_values(mesh_, geometry_, w_, inputs, boundary_w_);
  motion_->interface_ghosts(w_, boundary_w_);
  if (config_.second_order)
    reconstruct_face_states(mesh_, stencil_, w_, boundary_w_, gradient_options(config_),
                            entry_state_);
  const ResidualOptions options{config_.second_order, config_.entropy_fix, config_.low_mach_fix, current_dt_};
  compute_face_fluxes(mesh_, stencil_, geometry_, w_, entry_state_, inputs, options, face_flux_, face_wave_area_);
  motion_->interface_fluxes(InterfaceFluxInputs{stencil_, w_, entry_state_, face_grid_velocity_, options}, face_flux_,
                            face_wave_area_);
}

// On a decomposed mesh both halo layers take their owners' primitives (the one exchange of an
// evaluation) while the faces and cells that do not need them are computed; every face and cell
// is computed from the same inputs as in evaluate_fluxes, so the bits are the same, and the
// interface ghosts still come after every boundary value.
void Solver::evaluate_fluxes_overlapping_the_halo() {
  const BoundaryInputs inputs{free_stream_, grid_speed_normal_, face_grid_velocity_, config_.wall_gradient_ghost};
  const GradientOptions gradients = gradient_options(config_);
  const ResidualOptions options{config_.second_order, config_.entropy_fix, config_.low_mach_fix, current_dt_};
  const HaloSplit& s = halo_split_;
  // An empty list would mean "all" to the passes: skip it instead.
  auto passes = [&](int after_halo) {
    if (!s.boundary_faces[after_halo].empty())
      compute_boundary_values(mesh_, geometry_, w_, inputs, boundary_w_, s.boundary_faces[after_halo]);
    if (after_halo) motion_->interface_ghosts(w_, boundary_w_);
    if (config_.second_order && !s.cells[after_halo].empty())
      reconstruct_face_states(mesh_, stencil_, w_, boundary_w_, gradients, entry_state_, s.cells[after_halo]);
    if (!s.faces[after_halo].empty())
      compute_face_fluxes(mesh_, stencil_, geometry_, w_, entry_state_, inputs, options, face_flux_, face_wave_area_,
                          s.faces[after_halo]);
  };
  part_->coupling->start_halo({w_.front().data(), w_.size() * static_cast<std::size_t>(variable_count)},
                              variable_count);
  passes(0);
  part_->coupling->finish_halo();
  passes(1);
  motion_->interface_fluxes(InterfaceFluxInputs{stencil_, w_, entry_state_, face_grid_velocity_, options}, face_flux_,
                            face_wave_area_);
}

void Solver::choose_global_pseudo_time_step() {
  const auto blocks = static_cast<Index>(sum_blocks_.size());
  std::fill(block_sum_.begin(), block_sum_.end(), std::numeric_limits<double>::infinity());
#pragma omp parallel for schedule(static)
  for (Index block = 0; block < blocks; ++block) {
    double smallest = std::numeric_limits<double>::infinity();
    const CellBlock& b = sum_blocks_[block];
    for (Index c = b.first; c < b.end; ++c) {
      double wave_area = 0.0;
      for (Index e = stencil_.offset[c]; e < stencil_.offset[c + 1]; ++e) wave_area += face_wave_area_[stencil_.face[e]];
      motion_->pieces().add_wave_area(c, wave_area);
      smallest = std::min(smallest, config_.cfl * mesh_.cell_volume[c] / wave_area);
    }
    block_sum_[b.global] = smallest;
  }
  global_dtau_ = *std::min_element(block_sum_.begin(), block_sum_.end());
  if (part_) global_dtau_ = part_->coupling->min_over_ranks(global_dtau_);  // a minimum is exact in any order
}

void Solver::set_rigid_motion(const Vec3& velocity, const Vec3& angular_velocity) {
  frame_angular_velocity_ = angular_velocity;
  motion_->set_frame_motion(velocity, angular_velocity, moving_geometry());
}

Conserved Solver::cell_residual(Index c, double& wave_area) const {
  // Net flux out of the cell, summed in the fixed stencil order.
  Conserved residual{};
  wave_area = 0.0;
  for (Index e = stencil_.offset[c]; e < stencil_.offset[c + 1]; ++e) {
    const Index f = stencil_.face[e];
    const double sign = stencil_.sign[e];
    const Conserved& flux = face_flux_[f];
    for (int k = 0; k < variable_count; ++k) residual[k] += sign * flux[k];
    wave_area += face_wave_area_[f];
  }
  // Overlap pieces of the sliding interfaces (none on a rigid mesh), in piece order.
  motion_->pieces().gather(c, residual, wave_area);
  // Rotating body axes: the absolute momentum's components change by -omega x (rho u).
  const Vec3 momentum(q_[c][1], q_[c][2], q_[c][3]);
  const Vec3 axes_rotation = mesh_.cell_volume[c] * frame_angular_velocity_.cross(momentum);
  for (int k = 0; k < 3; ++k) residual[1 + k] += axes_rotation[k];
  return residual;
}

template <class PerCell>
double Solver::rms_over_cells(PerCell&& per_cell) {
  const auto blocks = static_cast<Index>(sum_blocks_.size());
  if (part_) std::fill(block_sum_.begin(), block_sum_.end(), 0.0);  // other ranks' blocks
#pragma omp parallel for schedule(static)
  for (Index block = 0; block < blocks; ++block) {
    double sum = 0.0;
    const CellBlock& b = sum_blocks_[block];
    for (Index c = b.first; c < b.end; ++c) sum += per_cell(c);
    block_sum_[b.global] = sum;
  }
  // Each block's sum comes from its one owner (0 from every other rank): the sum over ranks is
  // that block sum exactly, and every rank adds the same block sums in the same order.
  if (part_) part_->coupling->sum_over_ranks(block_sum_);
  double total = 0.0;
  for (const double partial : block_sum_) total += partial;  // in block order
  const double rms = std::sqrt(total / static_cast<double>(global_cell_count_));
  if (!std::isfinite(rms))
    throw std::runtime_error("Euler solver diverged (non-finite residual) at time " + std::to_string(time_));
  return rms;
}

double Solver::update_cells(int stage, const BackwardDifference& bdf) {
  const double stage_coefficient = TwoStageRungeKutta::stage_coefficient[static_cast<std::size_t>(stage)];
  const bool local = config_.pseudo_time_step == PseudoTimeStep::local;
  const bool dual = config_.time_mode == TimeMode::dual_time_bdf2;
  if (!local && stage == 0) choose_global_pseudo_time_step();
  const Conserved* qn = dual ? q_n_.data() : q_stage0_.data();
  const Conserved* qnm1 = dual ? q_nm1_.data() : q_stage0_.data();
  const double cfl = config_.cfl;
  const double global_dtau = global_dtau_;
  return rms_over_cells([&](Index c) {
    double wave_area = 0.0;
    const Conserved residual = cell_residual(c, wave_area);
    if (stage == 0) {
      q_stage0_[c] = q_[c];
      dtau_[c] = local ? cfl * mesh_.cell_volume[c] / wave_area : global_dtau;
    }
    const Conserved unsteady = pseudo_time_stage(residual, inverse_volume_[c], q_stage0_[c], qn[c], qnm1[c], bdf,
                                                 stage_coefficient * dtau_[c], q_[c]);
    w_[c] = to_primitive(q_[c]);
    return unsteady[0] * unsteady[0];
  });
}

double Solver::implicit_residual(const BackwardDifference& bdf) {
  const bool dual = config_.time_mode == TimeMode::dual_time_bdf2;
  const double a0_inverse_dt = bdf.a0 * bdf.inverse_dt;
  return rms_over_cells([&](Index c) {
    double wave_area = 0.0;
    const Conserved residual = cell_residual(c, wave_area);
    const double volume = mesh_.cell_volume[c];
    Conserved& rhs = implicit_rhs_[c];
    double density_residual = 0.0;
    for (int k = 0; k < variable_count; ++k) {
      const double physical =
          dual ? (bdf.a0 * q_[c][k] + bdf.a1 * q_n_[c][k] + bdf.a2 * q_nm1_[c][k]) * bdf.inverse_dt : 0.0;
      const double unsteady = residual[k] * inverse_volume_[c] + physical;
      rhs[k] = -volume * unsteady;
      if (k == 0) density_residual = unsteady;
    }
    implicit_diagonal_[c] = lusgs_diagonal(volume, wave_area, config_.cfl, a0_inverse_dt, config_.lusgs);
    return density_residual * density_residual;
  });
}

void Solver::implicit_update() {
  const ImplicitOperator op{mesh_, stencil_, geometry_, grid_speed_normal_, face_wave_area_};
  lusgs_sweeps(op, q_, w_, implicit_diagonal_, implicit_rhs_, config_.lusgs, lusgs_blocks_, implicit_dq_);
  const auto blocks = static_cast<Index>(sum_blocks_.size());
#pragma omp parallel for schedule(static)
  for (Index block = 0; block < blocks; ++block) {
    for (Index c = sum_blocks_[block].first; c < sum_blocks_[block].end; ++c) update_implicit_cell(c);
  }
}

void Solver::update_implicit_cell(Index c) {
  // A step that would leave the density or the pressure negative is halved until it does
  // not (a safeguard of the first iterations of an impulsive start; it changes no converged
  // answer, which is R* = 0 whatever the step).
  double factor = 1.0;
  for (int halving = 0; halving < 20; ++halving, factor *= 0.5) {
    Conserved next;
    for (int k = 0; k < variable_count; ++k) next[k] = q_[c][k] + factor * implicit_dq_[c][k];
    const Primitive w = to_primitive(next);
    if (w[0] > 0.0 && w[4] > 0.0) {
      q_[c] = next;
      w_[c] = w;
      break;
    }
  }
}

IterationReport Solver::pseudo_time_march(const BackwardDifference& bdf, int min_iterations, int max_iterations,
                                          double residual_drop) {
  implicit_rhs_current_ = config_.pseudo_time_solver == PseudoTimeSolver::lusgs;
  if (config_.pseudo_time_solver == PseudoTimeSolver::lusgs)
    return implicit_march(bdf, min_iterations, max_iterations, residual_drop);
  IterationReport report;
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    evaluate_fluxes();
    const double residual = update_cells(0, bdf);
    if (iteration == 1) report.first_residual = residual;
    report.last_residual = residual;
    const bool converged = residual <= residual_drop * report.first_residual;
    if (iteration > min_iterations && converged) {
      // The state before this iteration is the answer: undo its first stage. The face fluxes
      // are those of that state, so the loads match it.
      q_ = q_stage0_;
      for (Index c = 0; c < mesh_.cell_count(); ++c) w_[c] = to_primitive(q_[c]);
      report.converged = true;
      return report;
    }
    evaluate_fluxes();
    update_cells(1, bdf);
    report.iterations = iteration;
  }
  return report;
}

IterationReport Solver::implicit_march(const BackwardDifference& bdf, int min_iterations, int max_iterations,
                                       double residual_drop) {
  IterationReport report;
  for (int iteration = 1;; ++iteration) {
    // The residual of the current state; the fluxes it comes from are the loads' fluxes.
    evaluate_fluxes();
    const double residual = implicit_residual(bdf);
    if (iteration == 1) report.first_residual = residual;
    report.last_residual = residual;
    report.converged = residual <= residual_drop * report.first_residual;
    if ((iteration > min_iterations && report.converged) || iteration > max_iterations) return report;
    implicit_update();
    report.iterations = iteration;
  }
}

std::optional<Solver::ResidualShares> Solver::residual_shares() const {
  if (part_ || !implicit_rhs_current_) return std::nullopt;
  enum Contact : std::uint8_t { interior, far_field, interface, wall };  // ascending priority
  std::vector<std::uint8_t> contact(static_cast<std::size_t>(mesh_.cell_count()), interior);
  for (const Patch& patch : mesh_.patches) {
    const Contact kind = patch.kind == BoundaryKind::slip_wall   ? wall
                         : patch.kind == BoundaryKind::interface ? interface
                                                                 : far_field;
    for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
      std::uint8_t& c = contact[static_cast<std::size_t>(mesh_.face_owner[f])];
      c = std::max<std::uint8_t>(c, kind);
    }
  }
  ResidualShares shares;
  shares.zone.assign(mesh_.zones.size(), 0.0);
  std::array<double, 4> by_contact{};
  double total = 0.0;
  for (std::size_t z = 0; z < mesh_.zones.size(); ++z) {
    const Zone& zone = mesh_.zones[z];
    for (Index c = zone.first_cell; c < zone.first_cell + zone.cell_count; ++c) {
      const double r = implicit_rhs_[c][0] * inverse_volume_[c];  // -R*_rho
      shares.zone[z] += r * r;
      by_contact[contact[static_cast<std::size_t>(c)]] += r * r;
      total += r * r;
    }
  }
  if (!(total > 0.0)) return std::nullopt;
  for (double& share : shares.zone) share /= total;
  shares.interior = by_contact[interior] / total;
  shares.far_field = by_contact[far_field] / total;
  shares.interface = by_contact[interface] / total;
  shares.wall = by_contact[wall] / total;
  return shares;
}

IterationReport Solver::step(double dt) {
  if (config_.time_mode != TimeMode::dual_time_bdf2)
    throw std::logic_error("Solver::step needs TimeMode::dual_time_bdf2; use iterate_steady");
  const BackwardDifference bdf = backward_difference(dt, previous_dt_, completed_steps_ > 0);
  const auto interface_start = std::chrono::steady_clock::now();
  motion_->advance(dt, moving_geometry());  // the zones turn to their place at the step's end
  const double interface_update_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - interface_start).count();
  q_nm1_.swap(q_n_);
  q_n_ = q_;  // q^n, and the initial guess of q^(n+1)
  current_dt_ = dt;
  if (config_.extrapolate_initial_guess && completed_steps_ > 0) extrapolate_initial_guess(dt);
  IterationReport report =
      pseudo_time_march(bdf, config_.min_inner_iterations, config_.max_inner_iterations, config_.inner_residual_drop);
  report.interface_update_s = interface_update_s;
  previous_dt_ = dt;
  ++completed_steps_;
  time_ += dt;
  return report;
}

void Solver::extrapolate_initial_guess(double dt) {
  // q^(n+1) ~ q^n + (dt / dt_previous) (q^n - q^(n-1)), where that keeps rho and p positive.
  const double ratio = dt / previous_dt_;
  const Index cells = mesh_.cell_count();
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < cells; ++c) {
    Conserved guess;
    for (int k = 0; k < variable_count; ++k) guess[k] = q_n_[c][k] + ratio * (q_n_[c][k] - q_nm1_[c][k]);
    const Primitive w = to_primitive(guess);
    if (w[0] > 0.0 && w[4] > 0.0) {
      q_[c] = guess;
      w_[c] = w;
    }
  }
}

IterationReport Solver::iterate_steady(int max_iterations, double residual_drop) {
  if (config_.time_mode != TimeMode::steady)
    throw std::logic_error("Solver::iterate_steady needs TimeMode::steady");
  motion_->refresh(moving_geometry(), true);
  return pseudo_time_march(BackwardDifference{}, 1, max_iterations, residual_drop);
}

double Solver::wall_pressure(Index face) const {
  const Conserved& flux = face_flux_[face];
  const Vec3& n = geometry_.unit_normal[face];
  return (flux[1] * n.x() + flux[2] * n.y() + flux[3] * n.z()) / geometry_.area[face];
}

PatchLoads Solver::patch_loads(std::size_t patch_index, const Vec3& moment_point, double reference_pressure) const {
  const Patch& patch = mesh_.patches.at(patch_index);
  if (patch.kind != BoundaryKind::slip_wall)
    throw std::invalid_argument("patch_loads: patch '" + patch.name + "' is not a wall");
  PatchLoads loads;
  for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
    const PatchLoads face = face_loads(f, moment_point, reference_pressure);
    loads.force += face.force;
    loads.torque += face.torque;
  }
  return loads;
}

PatchLoads Solver::face_loads(Index face, const Vec3& moment_point, double reference_pressure) const {
  // The wall flux carries no mass and its momentum part is p_w A n (roe.hpp), so the
  // momentum flux is the pressure force on the wall.
  const Vec3 force = (wall_pressure(face) - reference_pressure) * mesh_.face_area_vector[face];
  return PatchLoads{force, (mesh_.face_centroid[face] - moment_point).cross(force)};
}

std::size_t Solver::bytes_allocated() const {
  return bytes_of(stencil_.offset) + bytes_of(stencil_.face) + bytes_of(stencil_.other) + bytes_of(stencil_.sign) +
         bytes_of(stencil_.least_squares_weight) + bytes_of(stencil_.to_face) + bytes_of(geometry_.unit_normal) +
         bytes_of(geometry_.area) + bytes_of(stencil_.owner_entry) + bytes_of(stencil_.neighbour_entry) +
         bytes_of(geometry_.boundary_kind) + bytes_of(grid_speed_normal_) + bytes_of(face_grid_velocity_) +
         bytes_of(inverse_volume_) +
         bytes_of(q_) + bytes_of(q_stage0_) + bytes_of(q_n_) + bytes_of(q_nm1_) + bytes_of(w_) +
         bytes_of(boundary_w_) + bytes_of(entry_state_) + bytes_of(face_flux_) + bytes_of(face_wave_area_) +
         bytes_of(dtau_) + bytes_of(block_sum_) + motion_->bytes_allocated() + bytes_of(implicit_rhs_) +
         bytes_of(implicit_dq_) + bytes_of(implicit_diagonal_);
}

}  // namespace cfd
