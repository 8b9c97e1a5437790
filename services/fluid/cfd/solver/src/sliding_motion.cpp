// The flow numerics on the sliding mesh (cfd/mesh_motion.hpp): the geometry the solver reads
// after every turn of the zones, the interface faces' ghosts, and the overlap pieces' fluxes.

#include "cfd/mesh_motion.hpp"

#include "cfd/boundary.hpp"
#include "cfd/roe.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace cfd {

namespace {

// What index_interface fills: a mesh's interface faces (boundary faces, in face order) with
// their slots, and the cells that own them (in the order first met) with theirs; -1: none.
struct InterfaceIndex {
  std::vector<Index>& faces;
  std::vector<Index>& face_slot;  // per face from index_interface's first_slotted_face on
  std::vector<Index>& cells;
  std::vector<Index>& cell_slot;  // per cell
};

// The same indexing for the solver's mesh (every face slotted) and for the whole mesh's tables
// (boundary faces only, first_slotted_face = interior_face_count, to spare a slot per interior face).
void index_interface(const Mesh& mesh, Index first_slotted_face, const std::function<bool(Index)>& is_interface,
                     InterfaceIndex out) {
  out.cell_slot.assign(static_cast<std::size_t>(mesh.cell_count()), -1);
  out.face_slot.assign(static_cast<std::size_t>(mesh.face_count() - first_slotted_face), -1);
  for (Index f = mesh.interior_face_count; f < mesh.face_count(); ++f) {
    if (!is_interface(f)) continue;
    out.face_slot[f - first_slotted_face] = static_cast<Index>(out.faces.size());
    out.faces.push_back(f);
    const Index owner = mesh.face_owner[f];
    if (out.cell_slot[owner] < 0) {
      out.cell_slot[owner] = static_cast<Index>(out.cells.size());
      out.cells.push_back(owner);
    }
  }
}

}  // namespace

SlidingMotion::SlidingMotion(SlidingMesh& sliding, const CellStencil& stencil, Mesh* part_mesh,
                             const SolverPart* part)
    : sliding_(sliding), global_(sliding.mesh()), part_mesh_(part_mesh), mesh_(part_mesh ? *part_mesh : sliding.mesh()) {
  if ((part_mesh == nullptr) != (part == nullptr))
    throw std::invalid_argument("SlidingMotion: a part mesh and its SolverPart come together");
  if (part) {
    part_ = *part;
    if (part->global_face.size() != static_cast<std::size_t>(part_mesh->face_count()) ||
        part->global_node.size() != static_cast<std::size_t>(part_mesh->node_count()) ||
        part->cell_part.size() != static_cast<std::size_t>(global_.cell_count()))
      throw std::invalid_argument("SlidingMotion: a decomposed sliding mesh needs the part's global face and node "
                                  "indices and the part of every global cell (SolverPart)");
  }
  const Index cells = mesh_.cell_count();
  // The stencil vectors of rotating cells as they would be at zero angles, to rotate from.
  unrotated_to_face_ = stencil.to_face;
  unrotated_weight_ = stencil.least_squares_weight;
  for (Index c = 0; c < cells; ++c) {
    const int z = zone_of(c);
    if (z < 0) continue;
    const Eigen::Matrix3d back = sliding_.rotation(static_cast<std::size_t>(z)).transpose();
    for (Index e = stencil.offset[c]; e < stencil.offset[c + 1]; ++e) {
      unrotated_to_face_[e] = back * stencil.to_face[e];
      unrotated_weight_[e] = back * stencil.least_squares_weight[e];
    }
  }
  // This mesh's interface faces and the cells that own them (all of whose faces it holds: a
  // part holds the interface faces of its owned and first-layer cells only).
  index_interface(mesh_, 0, [&](Index f) { return sliding_.is_interface_face(global_face(f)); },
                  {interface_faces_, interface_slot_of_face_, interface_cells_, interface_cell_slot_});
  interface_gradient_.resize(interface_cells_.size());
  // The whole mesh's interface cells and faces: the tables' slots.
  index_interface(global_, global_.interior_face_count, [&](Index f) { return sliding_.is_interface_face(f); },
                  {table_face_, table_face_slot_, table_cell_, table_slot_of_cell_});
  table_w_.resize(table_cell_.size());
  table_gradient_.resize(table_cell_.size());
  table_face_velocity_.resize(table_face_.size());
  if (part_) {
    local_cell_of_global_.assign(static_cast<std::size_t>(global_.cell_count()), -1);
    for (Index c = 0; c < cells; ++c) local_cell_of_global_[part_->global_cell[c]] = c;
    for (Index slot = 0; slot < static_cast<Index>(table_cell_.size()); ++slot)
      if (part_->cell_part[table_cell_[slot]] == part_->rank) owned_table_slot_.push_back(slot);
    gather_order_.resize(table_cell_.size());
    std::iota(gather_order_.begin(), gather_order_.end(), Index{0});
    std::stable_sort(gather_order_.begin(), gather_order_.end(), [&](Index a, Index b) {
      return part_->cell_part[table_cell_[a]] < part_->cell_part[table_cell_[b]];
    });
  }
}

void SlidingMotion::set_frame_motion(const Vec3& velocity, const Vec3& angular_velocity, const MovingGeometry&) {
  // The grid speeds and piece grid fluxes depend on the motion; advance() recomputes them with
  // the interfaces (once per step, however often the motion is set).
  frame_velocity_ = velocity;
  frame_angular_velocity_ = angular_velocity;
  stale_ = true;
}

void SlidingMotion::set_zone_angular_speeds(std::span<const double> angular_speed) {
  if (angular_speed.size() != sliding_.rotating_zones().size())
    throw std::invalid_argument("Solver::set_zone_angular_speeds: one speed per rotating zone of the sliding mesh");
  for (std::size_t i = 0; i < angular_speed.size(); ++i) sliding_.set_angular_speed(i, angular_speed[i]);
}

std::vector<double> SlidingMotion::zone_angles() const {
  std::vector<double> angles;
  for (std::size_t i = 0; i < sliding_.rotating_zones().size(); ++i) angles.push_back(sliding_.angle(i));
  return angles;
}

void SlidingMotion::set_zone_angles(std::span<const double> angles) {
  sliding_.set_angles(angles);
  stale_ = true;
}

void SlidingMotion::advance(double dt, const MovingGeometry& moving) {
  sliding_.rotate(dt);
  refresh(moving, false);
}

void SlidingMotion::refresh(const MovingGeometry& moving, bool only_if_stale) {
  if (only_if_stale && !stale_) return;
  stale_ = false;
  if (part_mesh_) {
    global_grid_speed_.resize(static_cast<std::size_t>(global_.face_count()));
    sliding_.update_interfaces(frame_velocity_, frame_angular_velocity_, global_grid_speed_);
    copy_global_geometry(moving);
  } else {
    sliding_.update_interfaces(frame_velocity_, frame_angular_velocity_, moving.grid_speed_normal);
  }
  update_grid_velocity(moving.grid_velocity);
  rotate_stencils(moving);
  index_pieces();
  recompute_interface_least_squares(moving);
}

void SlidingMotion::copy_global_geometry(const MovingGeometry& moving) {
  // Copies, not recomputations: the part's geometry is the whole mesh's, bit for bit.
  Mesh& m = *part_mesh_;
  for (Index v = 0; v < m.node_count(); ++v) m.node_position[v] = global_.node_position[part_->global_node[v]];
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index g = part_->global_face[f];
    m.face_centroid[f] = global_.face_centroid[g];
    m.face_area_vector[f] = global_.face_area_vector[g];
    moving.grid_speed_normal[f] = global_grid_speed_[g];
  }
  for (Index c = 0; c < m.cell_count(); ++c) m.cell_centroid[c] = global_.cell_centroid[part_->global_cell[c]];
}

Vec3 SlidingMotion::grid_velocity_at(const Vec3& x, int z) const {
  Vec3 velocity = frame_velocity_ + frame_angular_velocity_.cross(x);
  if (z >= 0)
    velocity += sliding_.zone_angular_velocity(static_cast<std::size_t>(z))
                    .cross(x - sliding_.rotating_zones()[static_cast<std::size_t>(z)].axis_point);
  return velocity;
}

// The whole x_dot, as update_interfaces sets only its normal part; and that of every interface
// face of the whole mesh, which the pieces read on either side.
void SlidingMotion::update_grid_velocity(std::span<Vec3> grid_velocity) {
  const Index faces = mesh_.face_count();
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < faces; ++f) grid_velocity[f] = grid_velocity_at(mesh_.face_centroid[f], zone_of(mesh_.face_owner[f]));
  for (std::size_t i = 0; i < table_face_.size(); ++i) {
    const Index f = table_face_[i];
    table_face_velocity_[i] =
        grid_velocity_at(global_.face_centroid[f], sliding_.rotating_zone_of_cell(global_.face_owner[f]));
  }
}

// Faces and stencils of the rotating cells turn with them.
void SlidingMotion::rotate_stencils(const MovingGeometry& moving) const {
  const Index cells = mesh_.cell_count();
  const Index faces = mesh_.face_count();
  FaceGeometry& geometry = moving.geometry;
  CellStencil& stencil = moving.stencil;
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < faces; ++f)
    if (zone_of(mesh_.face_owner[f]) >= 0)
      geometry.unit_normal[f] = mesh_.face_area_vector[f] / geometry.area[f];
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < cells; ++c) {
    const int z = zone_of(c);
    if (z < 0) continue;
    const Eigen::Matrix3d& r = sliding_.rotation(static_cast<std::size_t>(z));
    for (Index e = stencil.offset[c]; e < stencil.offset[c + 1]; ++e) {
      stencil.to_face[e] = r * unrotated_to_face_[e];
      stencil.least_squares_weight[e] = r * unrotated_weight_[e];
    }
  }
}

// Pieces per cell (in piece order: a fixed order of summation), and per interface face the
// cells across it (global indices) with their overlap shares. Decomposed: the pieces of the
// owned cells only, and the interface faces that the part holds.
void SlidingMotion::index_pieces() {
  const Index cells = mesh_.cell_count();
  const std::vector<OverlapPiece>& pieces = sliding_.pieces();
  // The local cell of a piece's side whose residual takes it (owned), -1 if none here.
  auto owned_local = [&](Index global) -> Index {
    if (!part_) return global;
    if (global < 0) return -1;
    const Index c = local_cell_of_global_[global];
    return c >= 0 && part_->owned[c] ? c : -1;
  };
  // The local interface slot of a global interface face, -1 if the part does not hold it.
  auto local_slot = [&](Index global_face_index) -> Index {
    if (!part_) return interface_slot_of_face_[global_face_index];
    const Index cell = local_cell_of_global_[global_.face_owner[global_face_index]];
    if (cell < 0 || interface_cell_slot_[cell] < 0) return -1;
    for (Index e = mesh_.cell_face_offset[cell]; e < mesh_.cell_face_offset[cell + 1]; ++e)
      if (const Index f = mesh_.cell_face[e]; part_->global_face[f] == global_face_index) return interface_slot_of_face_[f];
    return -1;
  };
  PieceFluxes& p = pieces_;
  p.cell_offset.assign(static_cast<std::size_t>(cells) + 1, 0);
  active_pieces_.clear();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Index a = owned_local(pieces[k].cell_a), b = owned_local(pieces[k].cell_b);
    if (a >= 0) ++p.cell_offset[static_cast<std::size_t>(a) + 1];
    if (b >= 0) ++p.cell_offset[static_cast<std::size_t>(b) + 1];
    if (a >= 0 || b >= 0) active_pieces_.push_back(static_cast<Index>(k));
  }
  for (Index c = 0; c < cells; ++c) p.cell_offset[c + 1] += p.cell_offset[c];
  p.cell_piece.resize(static_cast<std::size_t>(p.cell_offset[cells]));
  p.cell_sign.resize(p.cell_piece.size());
  std::vector<Index> fill(p.cell_offset.begin(), p.cell_offset.end() - 1);
  std::vector<std::vector<std::pair<Index, double>>> across(interface_faces_.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const OverlapPiece& piece = pieces[k];
    if (const Index a = owned_local(piece.cell_a); a >= 0) {
      const Index e = fill[a]++;
      p.cell_piece[e] = static_cast<Index>(k);
      p.cell_sign[e] = 1.0;
    }
    if (piece.cell_b < 0) continue;  // an uncovered remainder: a wall of cell_a only
    if (const Index b = owned_local(piece.cell_b); b >= 0) {
      const Index e = fill[b]++;
      p.cell_piece[e] = static_cast<Index>(k);
      p.cell_sign[e] = -1.0;
    }
    if (piece.overlap_area > 0.0) {
      if (const Index slot = local_slot(piece.face_a); slot >= 0) across[slot].emplace_back(piece.cell_b, piece.overlap_area);
      if (const Index slot = local_slot(piece.face_b); slot >= 0) across[slot].emplace_back(piece.cell_a, piece.overlap_area);
    }
  }
  across_offset_.assign(1, 0);
  across_cell_.clear();
  across_weight_.clear();
  for (const auto& list : across) {
    double total = 0.0;
    for (const auto& [cell, weight] : list) total += weight;
    for (const auto& [cell, weight] : list) {
      across_cell_.push_back(cell);
      across_weight_.push_back(weight / total);
    }
    across_offset_.push_back(static_cast<Index>(across_cell_.size()));
  }
  p.flux.assign(pieces.size(), Conserved{});
  p.wave_area.assign(pieces.size(), 0.0);
}

void SlidingMotion::recompute_interface_least_squares(const MovingGeometry& moving) const {
  // A cell with interface faces fits its gradient with, for each of them, the overlap-weighted
  // mean of the cells across (value and centroid), so a linear field is fitted exactly across
  // the interface as inside a zone. A face with nothing across (a gap in the interface) takes
  // the cell's own value at the mirror point, as a wall would.
  CellStencil& stencil = moving.stencil;
  const FaceGeometry& geometry = moving.geometry;
  const Index count = static_cast<Index>(interface_cells_.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < count; ++i) {
    const Index c = interface_cells_[static_cast<std::size_t>(i)];
    const Index begin = stencil.offset[c], end = stencil.offset[c + 1];
    std::vector<Vec3> offset(static_cast<std::size_t>(end - begin));
    Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
    for (Index e = begin; e < end; ++e) {
      const Index other = stencil.other[e];
      const Index f = stencil.face[e];
      Vec3 d;
      if (other >= 0) {
        d = mesh_.cell_centroid[other] - mesh_.cell_centroid[c];
      } else if (const Index slot = interface_slot_of_face_[f]; slot >= 0 && across_offset_[slot + 1] > across_offset_[slot]) {
        Vec3 mean = Vec3::Zero();
        for (Index k = across_offset_[slot]; k < across_offset_[slot + 1]; ++k)
          mean += across_weight_[k] * global_.cell_centroid[across_cell_[k]];
        d = mean - mesh_.cell_centroid[c];
      } else {
        const Vec3& n = geometry.unit_normal[f];
        d = 2.0 * stencil.to_face[e].dot(n) * n;
      }
      offset[static_cast<std::size_t>(e - begin)] = d;
      normal_matrix += d * d.transpose() / d.squaredNorm();
    }
    const Eigen::Matrix3d inverse = normal_matrix.inverse();
    for (Index e = begin; e < end; ++e) {
      const Vec3& d = offset[static_cast<std::size_t>(e - begin)];
      stencil.least_squares_weight[e] = inverse * d / d.squaredNorm();
    }
  }
}

// Interface faces: the "ghost" is the overlap-weighted mean of the cells across (for the
// gradients only; their fluxes come from the pieces).
void SlidingMotion::interface_ghosts(std::span<const Primitive> cell_w, std::span<Primitive> boundary_w) {
  fill_state_table(cell_w);
  for (std::size_t i = 0; i < interface_faces_.size(); ++i) {
    const Index f = interface_faces_[i];
    Primitive& ghost = boundary_w[static_cast<std::size_t>(f - mesh_.interior_face_count)];
    if (across_offset_[i + 1] == across_offset_[i]) {
      ghost = cell_w[mesh_.face_owner[f]];
      continue;
    }
    ghost = Primitive{};
    for (Index k = across_offset_[i]; k < across_offset_[i + 1]; ++k)
      for (int v = 0; v < variable_count; ++v)
        ghost[v] += across_weight_[k] * table_w_[table_slot_of_cell_[across_cell_[k]]][v];
  }
}

// One rank: its own states. Decomposed: every owner's states of its interface cells, gathered
// in (rank, slot) order. The halo exchange came first, so an owner's w is current.
void SlidingMotion::fill_state_table(std::span<const Primitive> cell_w) {
  if (!part_) {
    for (std::size_t s = 0; s < table_cell_.size(); ++s) table_w_[s] = cell_w[table_cell_[s]];
    return;
  }
  std::vector<double> mine;
  mine.reserve(owned_table_slot_.size() * variable_count);
  for (const Index s : owned_table_slot_) {
    const Primitive& w = cell_w[local_cell_of_global_[table_cell_[s]]];
    mine.insert(mine.end(), w.begin(), w.end());
  }
  const std::vector<double> all = part_->coupling->all_gather(mine);
  if (all.size() != gather_order_.size() * variable_count)
    throw std::logic_error("SlidingMotion: the ranks' interface cells do not add up to the mesh's");
  for (std::size_t i = 0; i < gather_order_.size(); ++i)
    std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(i * variable_count), variable_count,
                table_w_[gather_order_[i]].begin());
}

void SlidingMotion::fill_gradient_table() {
  auto gradient_of = [&](Index global) -> const std::array<Vec3, variable_count>& {
    const Index c = part_ ? local_cell_of_global_[global] : global;
    return interface_gradient_[static_cast<std::size_t>(interface_cell_slot_[c])];
  };
  if (!part_) {
    for (std::size_t s = 0; s < table_cell_.size(); ++s) table_gradient_[s] = gradient_of(table_cell_[s]);
    return;
  }
  constexpr int width = 3 * variable_count;
  std::vector<double> mine;
  mine.reserve(owned_table_slot_.size() * width);
  for (const Index s : owned_table_slot_)
    for (const Vec3& g : gradient_of(table_cell_[s])) mine.insert(mine.end(), {g.x(), g.y(), g.z()});
  const std::vector<double> all = part_->coupling->all_gather(mine);
  if (all.size() != gather_order_.size() * width)
    throw std::logic_error("SlidingMotion: the ranks' interface cells do not add up to the mesh's");
  for (std::size_t i = 0; i < gather_order_.size(); ++i)
    for (int k = 0; k < variable_count; ++k) {
      const double* g = &all[i * width + 3 * static_cast<std::size_t>(k)];
      table_gradient_[gather_order_[i]][k] = Vec3(g[0], g[1], g[2]);
    }
}

void SlidingMotion::interface_fluxes(const InterfaceFluxInputs& inputs, std::span<Conserved> face_flux,
                                     std::span<double> face_wave_area) {
  for (const Index f : interface_faces_) {
    face_flux[f] = Conserved{};
    face_wave_area[f] = 0.0;
  }
  if (inputs.options.second_order) {
    recover_interface_gradients(inputs);
    fill_gradient_table();
  }
  evaluate_piece_fluxes(inputs);
}

// The limited gradient of each interface cell, recovered from its MUSCL face states
// (w_e - w_c = G (x_e - x_c) for every entry): to take it to the piece centroids.
void SlidingMotion::recover_interface_gradients(const InterfaceFluxInputs& inputs) {
  const CellStencil& stencil = inputs.stencil;
  const Index count = static_cast<Index>(interface_cells_.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < count; ++i) {
    const Index c = interface_cells_[i];
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (Index e = stencil.offset[c]; e < stencil.offset[c + 1]; ++e)
      moment += stencil.to_face[e] * stencil.to_face[e].transpose();
    const Eigen::Matrix3d inverse = moment.inverse();
    for (int k = 0; k < variable_count; ++k) {
      Vec3 sum = Vec3::Zero();
      for (Index e = stencil.offset[c]; e < stencil.offset[c + 1]; ++e)
        sum += (inputs.entry_state[e][k] - inputs.cell_w[c][k]) * stencil.to_face[e];
      interface_gradient_[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = inverse * sum;
    }
  }
}

void SlidingMotion::evaluate_piece_fluxes(const InterfaceFluxInputs& inputs) {
  const std::vector<OverlapPiece>& pieces = sliding_.pieces();
  const auto active_count = static_cast<Index>(active_pieces_.size());
  const ResidualOptions& options = inputs.options;
  // Both sides from the tables (global cells): a side may live on another rank.
  auto w = [&](Index cell) -> const Primitive& { return table_w_[table_slot_of_cell_[cell]]; };
  auto velocity_of_face = [&](Index f) -> const Vec3& {
    return table_face_velocity_[table_face_slot_[f - global_.interior_face_count]];
  };
  const double inverse_dt = options.physical_time_step > 0.0 ? 1.0 / options.physical_time_step : 0.0;
  auto state_at = [&](Index cell, const Vec3& x) {
    Primitive state = w(cell);
    if (!options.second_order) return state;
    const auto& gradient = table_gradient_[table_slot_of_cell_[cell]];
    const Vec3 d = x - global_.cell_centroid[cell];
    for (int k = 0; k < variable_count; ++k) state[k] += gradient[k].dot(d);
    return state;
  };
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < active_count; ++i) {
    const Index k = active_pieces_[i];
    const OverlapPiece& p = pieces[k];
    const double area = p.area_vector.norm();
    if (!(area > 0.0)) {
      pieces_.flux[k] = Conserved{};
      pieces_.wave_area[k] = 0.0;
      continue;
    }
    const Vec3 n = p.area_vector / area;
    const double grid_speed = p.grid_flux / area;
    Primitive left = state_at(p.cell_a, p.centroid);
    Primitive right;
    if (p.cell_b >= 0) {
      right = state_at(p.cell_b, p.centroid);
      if (!(left[0] > 0.0 && left[4] > 0.0 && right[0] > 0.0 && right[4] > 0.0)) {
        left = w(p.cell_a);
        right = w(p.cell_b);
      }
    } else {
      if (!(left[0] > 0.0 && left[4] > 0.0)) left = w(p.cell_a);
      right = slip_wall_ghost(left, n, grid_speed);
    }
    // The relative Mach number of the low-Mach fix with the mean x_dot of the two sides (a rotor
    // zone's side moves tangentially, the other does not).
    const Vec3 grid_velocity = p.face_b >= 0
                                   ? Vec3(0.5 * (velocity_of_face(p.face_a) + velocity_of_face(p.face_b)))
                                   : velocity_of_face(p.face_a);
    const double volume = p.cell_b >= 0 ? std::min(global_.cell_volume[p.cell_a], global_.cell_volume[p.cell_b])
                                        : global_.cell_volume[p.cell_a];
    const RoeOptions roe{options.entropy_fix, options.low_mach_fix, std::cbrt(volume) * inverse_dt};
    const RiemannFlux result = roe_flux(left, right, n, area, grid_speed, roe, grid_velocity);
    pieces_.flux[k] = result.flux;
    pieces_.wave_area[k] = result.max_wave_speed * area;
  }
}

std::size_t SlidingMotion::bytes_allocated() const {
  return MeshMotion::bytes_allocated() + bytes_of(unrotated_to_face_) + bytes_of(unrotated_weight_) +
         bytes_of(interface_faces_) + bytes_of(interface_slot_of_face_) + bytes_of(across_offset_) +
         bytes_of(across_cell_) + bytes_of(across_weight_) + bytes_of(interface_cells_) +
         bytes_of(interface_cell_slot_) + bytes_of(interface_gradient_) + bytes_of(global_grid_speed_) +
         bytes_of(local_cell_of_global_) + bytes_of(table_cell_) + bytes_of(table_slot_of_cell_) + bytes_of(table_w_) +
         bytes_of(table_gradient_) + bytes_of(table_face_slot_) + bytes_of(table_face_) +
         bytes_of(table_face_velocity_) + bytes_of(owned_table_slot_) + bytes_of(gather_order_) +
         bytes_of(active_pieces_);
}

}  // namespace cfd
