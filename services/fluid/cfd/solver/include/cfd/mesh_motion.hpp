#pragma once
// How the mesh under the solver moves, behind one interface that Solver calls at fixed points
// of its step, so the solver has no branch on the kind of mesh:
//   RigidMotion    one mesh moving rigidly with the body (the paper's MCD, section 2.2): the
//                  grid speeds of the frame's motion, no zones, no interfaces
//   SlidingMotion  the multi-axis sliding mesh (section 2.3, cfd/sliding_interface.hpp): the
//                  rotating zones turned every step, and the fluxes over the overlap pieces of
//                  their non-conforming interfaces
//
// in:  the frame's motion (Solver::set_rigid_motion), the zones' angular speeds and angles
//      (Solver::set_zone_angular_speeds, restore_flow_state), the cell states of a residual
//      evaluation
// out: the solver's moving geometry (grid speeds, rotated normals and stencil vectors, the
//      interface cells' least-squares weights), the interface faces' ghost states, and the
//      overlap pieces' fluxes that every cell's residual adds (PieceFluxes, empty for a
//      rigid mesh)
//
// Why SlidingMotion lives with the solver and not in cfd/sliding: it is the flow numerics on
// the sliding mesh (Roe fluxes and MUSCL states on the pieces, the interface cells' gradients),
// which need the solver's parts (roe.hpp, boundary.hpp, the stencil); cfd/sliding stays the
// geometry (rotation, clipping, closure) and knows nothing of the flow.
//
// Call order, per physical step: advance(dt) (turn the zones, refresh the geometry); per
// residual evaluation: interface_ghosts after the boundary ghosts, interface_fluxes after the
// face fluxes; then every cell adds pieces().gather(c, ...) after its faces, in piece order, so
// the sums are the same for any thread count.

#include "cfd/gradients.hpp"
#include "cfd/mesh.hpp"
#include "cfd/physics.hpp"
#include "cfd/rank_coupling.hpp"
#include "cfd/residual.hpp"
#include "cfd/sliding_interface.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace cfd {

// The bytes a vector holds (its capacity), for the solvers' bytes_allocated.
template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

// The solver's arrays that depend on where the mesh is and how it moves.
struct MovingGeometry {
  CellStencil& stencil;               // to_face and least-squares weights turn with a zone
  FaceGeometry& geometry;             // unit normals turn with a zone
  std::span<double> grid_speed_normal;  // x_dot.n per face [c]
  std::span<Vec3> grid_velocity;        // x_dot per face [c]
};

// The state of one residual evaluation that the interface fluxes read.
struct InterfaceFluxInputs {
  const CellStencil& stencil;
  std::span<const Primitive> cell_w;
  std::span<const Primitive> entry_state;  // MUSCL states per stencil entry (second order)
  std::span<const Vec3> grid_velocity;     // x_dot per face [c]
  ResidualOptions options;
};

// The overlap pieces' fluxes and, per cell, its pieces (CSR, in piece order, with the sign of
// the piece's flux out of that cell). Empty for a rigid mesh: every cell has no pieces.
struct PieceFluxes {
  std::vector<Index> cell_offset;  // cells + 1
  std::vector<Index> cell_piece;
  std::vector<double> cell_sign;
  std::vector<Conserved> flux;     // per piece, out of its cell_a
  std::vector<double> wave_area;   // per piece, max wave speed times area

  // Adds cell c's pieces to its net outflow and its sum of lambda A, in piece order.
  void gather(Index c, Conserved& residual, double& wave_area_sum) const {
    for (Index e = cell_offset[c]; e < cell_offset[c + 1]; ++e) {
      const Conserved& piece_flux = flux[cell_piece[e]];
      const double sign = cell_sign[e];
      for (int k = 0; k < variable_count; ++k) residual[k] += sign * piece_flux[k];
      wave_area_sum += wave_area[cell_piece[e]];
    }
  }
  void add_wave_area(Index c, double& wave_area_sum) const {
    for (Index e = cell_offset[c]; e < cell_offset[c + 1]; ++e) wave_area_sum += wave_area[cell_piece[e]];
  }
  std::size_t bytes_allocated() const;
};

class MeshMotion {
 public:
  virtual ~MeshMotion() = default;

  // The whole domain's rigid motion in body axes [c, c/L]: its grid speeds now (rigid mesh) or
  // at the next refresh (sliding mesh, once per step however often the motion is set).
  virtual void set_frame_motion(const Vec3& velocity, const Vec3& angular_velocity, const MovingGeometry& moving) = 0;
  // One angular speed per rotating zone [rad per time unit], by which advance() turns it.
  virtual void set_zone_angular_speeds(std::span<const double> angular_speed) = 0;
  virtual std::size_t rotating_zone_count() const = 0;
  virtual std::vector<double> zone_angles() const = 0;  // [rad], one per rotating zone
  // To these angles (a restart); the geometry is refreshed before the next march.
  virtual void set_zone_angles(std::span<const double> angles) = 0;

  // Before a physical step of dt: the zones turn to their place at the step's end (the BDF2
  // step is implicit) and the geometry follows.
  virtual void advance(double dt, const MovingGeometry& moving) = 0;
  // Re-reads the geometry (overlaps, grid speeds, stencils): always, or only when the motion
  // or the angles changed since the last refresh.
  virtual void refresh(const MovingGeometry& moving, bool only_if_stale) = 0;

  // The ghost states of the interface faces, for the gradients (after compute_boundary_values).
  virtual void interface_ghosts(std::span<const Primitive> cell_w, std::span<Primitive> boundary_w) = 0;
  // The interface faces' own fluxes replaced by the pieces' (after compute_face_fluxes).
  virtual void interface_fluxes(const InterfaceFluxInputs& inputs, std::span<Conserved> face_flux,
                                std::span<double> face_wave_area) = 0;
  const PieceFluxes& pieces() const { return pieces_; }

  virtual std::size_t bytes_allocated() const { return pieces_.bytes_allocated(); }

 protected:
  PieceFluxes pieces_;
};

// A single mesh moving rigidly with the body: grid speed (V + omega x x_f) . n_f per face.
class RigidMotion final : public MeshMotion {
 public:
  // Throws if the mesh has interface patches (they need the sliding mesh).
  explicit RigidMotion(const Mesh& mesh);
  void set_frame_motion(const Vec3& velocity, const Vec3& angular_velocity, const MovingGeometry& moving) override;
  void set_zone_angular_speeds(std::span<const double> angular_speed) override;
  std::size_t rotating_zone_count() const override { return 0; }
  std::vector<double> zone_angles() const override { return {}; }
  void set_zone_angles(std::span<const double> angles) override;
  void advance(double, const MovingGeometry&) override {}
  void refresh(const MovingGeometry&, bool) override {}
  void interface_ghosts(std::span<const Primitive>, std::span<Primitive>) override {}
  void interface_fluxes(const InterfaceFluxInputs&, std::span<Conserved>, std::span<double>) override {}

 private:
  const Mesh& mesh_;
};

// The sliding mesh: each step turns every rotating zone by omega_i dt (SlidingMesh::rotate),
// recomputes the interfaces' overlap pieces, the grid speeds and the gradient stencils of the
// cells that moved or touch an interface; the pieces' fluxes go to their two cells (+ to side
// A, - to side B). `sliding` must outlive this object and changes only through it.
//
// On one rank of a decomposed mesh (part_mesh and part given; issue 11 item 2): `sliding` is the
// whole mesh, held by every rank, and its interfaces (rotation, clipping, closure) are computed
// whole on every rank, the same bits everywhere; the part mesh's geometry is copied from it
// after every turn. Across the interfaces the two sides of a piece may live on different ranks:
// the states of all interface cells (and, second order, their limited gradients) are gathered
// from their owners into tables indexed by interface cell, once per residual evaluation each,
// and the ghosts and piece fluxes read the tables. One rank reads the same tables (filled from
// its own arrays), so the bits are the same for any number of ranks. Each rank evaluates the
// pieces with a side that it owns. (The interface geometry is not yet decomposed: every rank
// does all of it.)
class SlidingMotion final : public MeshMotion {
 public:
  // stencil: the solver's, as built for the mesh (the part mesh) at its current angles.
  SlidingMotion(SlidingMesh& sliding, const CellStencil& stencil, Mesh* part_mesh = nullptr,
                const SolverPart* part = nullptr);
  void set_frame_motion(const Vec3& velocity, const Vec3& angular_velocity, const MovingGeometry& moving) override;
  void set_zone_angular_speeds(std::span<const double> angular_speed) override;
  std::size_t rotating_zone_count() const override { return sliding_.rotating_zones().size(); }
  std::vector<double> zone_angles() const override;
  void set_zone_angles(std::span<const double> angles) override;
  void advance(double dt, const MovingGeometry& moving) override;
  void refresh(const MovingGeometry& moving, bool only_if_stale) override;
  void interface_ghosts(std::span<const Primitive> cell_w, std::span<Primitive> boundary_w) override;
  void interface_fluxes(const InterfaceFluxInputs& inputs, std::span<Conserved> face_flux,
                        std::span<double> face_wave_area) override;
  std::size_t bytes_allocated() const override;

 private:
  // The parts of refresh: the whole x_dot per face; the rotating cells' normals and stencils;
  // the pieces per cell and the cells across every interface face; the interface cells'
  // least-squares weights.
  void update_grid_velocity(std::span<Vec3> grid_velocity);
  void rotate_stencils(const MovingGeometry& moving) const;
  void index_pieces();
  void recompute_interface_least_squares(const MovingGeometry& moving) const;
  // The limited gradient of every interface cell, recovered from its MUSCL states.
  void recover_interface_gradients(const InterfaceFluxInputs& inputs);
  void evaluate_piece_fluxes(const InterfaceFluxInputs& inputs);
  // Decomposed: the part mesh's geometry and grid speeds copied from the turned whole mesh.
  void copy_global_geometry(const MovingGeometry& moving);
  // x_dot at x of a face of rotating zone z (-1: none) [c].
  Vec3 grid_velocity_at(const Vec3& x, int z) const;
  int zone_of(Index local_cell) const { return sliding_.rotating_zone_of_cell(global_cell(local_cell)); }
  Index global_cell(Index c) const { return part_ ? part_->global_cell[c] : c; }
  Index global_face(Index f) const { return part_ ? part_->global_face[f] : f; }
  // The tables of the interface cells' states and gradients, from their owners.
  void fill_state_table(std::span<const Primitive> cell_w);
  void fill_gradient_table();

  SlidingMesh& sliding_;
  const Mesh& global_;   // sliding_.mesh()
  Mesh* part_mesh_;      // the part mesh (decomposed), null on one rank
  const Mesh& mesh_;     // the mesh the solver works on: the part mesh, or the whole
  std::optional<SolverPart> part_;
  std::vector<double> global_grid_speed_;   // decomposed: x_dot.n of every global face [c]
  std::vector<Index> local_cell_of_global_; // decomposed: -1 where not held
  // The interface cells of the whole mesh (owners of interface faces, in face order) and the
  // tables indexed like them; the interface faces of the whole mesh and their x_dot.
  std::vector<Index> table_cell_;
  std::vector<Index> table_slot_of_cell_;   // per global cell, -1 if none
  std::vector<Primitive> table_w_;
  std::vector<std::array<Vec3, variable_count>> table_gradient_;
  std::vector<Index> table_face_slot_;      // per global boundary face, -1 if not an interface face
  std::vector<Index> table_face_;
  std::vector<Vec3> table_face_velocity_;
  std::vector<Index> owned_table_slot_;     // decomposed: the slots this rank owns, ascending
  std::vector<Index> gather_order_;         // decomposed: slots by (owning rank, slot)
  std::vector<Index> active_pieces_;        // pieces with a side this rank owns (all on one rank)
  Vec3 frame_velocity_ = Vec3::Zero();          // [c]
  Vec3 frame_angular_velocity_ = Vec3::Zero();  // [c/L]
  bool stale_ = false;  // the motion or the angles changed since the last refresh
  std::vector<Vec3> unrotated_to_face_, unrotated_weight_;  // stencil vectors at zero angles
  std::vector<Index> interface_faces_;         // boundary faces of interface patches
  std::vector<Index> interface_slot_of_face_;  // per face: index in interface_faces_, -1 if none
  std::vector<Index> across_offset_;           // CSR per interface face: cells across (global), overlap weights
  std::vector<Index> across_cell_;
  std::vector<double> across_weight_;
  std::vector<Index> interface_cells_;         // cells with an interface face
  std::vector<Index> interface_cell_slot_;     // per cell: index in interface_cells_, -1 if none
  std::vector<std::array<Vec3, variable_count>> interface_gradient_;  // limited, per interface cell
};

}  // namespace cfd
