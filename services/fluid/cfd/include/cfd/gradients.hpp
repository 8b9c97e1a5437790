#pragma once
// Limited least-squares gradients of the primitive variables, for MUSCL reconstruction.
//
// Why least squares and not Green-Gauss: on tetrahedra, Green-Gauss with face values taken as
// means of the two cell values is not exact for a linear field (the face centroid is not the
// midpoint of the two cell centroids), which costs the reconstruction its second order on the
// meshes we use. The least-squares fit over the face neighbours is exact for linear fields on
// any mesh. Weights 1/|d|^2 (d = centroid offset) make it the fit of directional differences,
// which behaves on stretched cells. The 3x3 normal matrices are inverted once: a cell's
// gradient is then sum_f weight_f (w_f - w_c), three multiply-adds per neighbour and variable.
//
// Boundary faces take part with the face centroid as the point and the mean of the cell and
// its ghost state (boundary.hpp) as the value, so cells with several boundary faces (box
// corners) still have a full-rank fit and see the wall (zero normal velocity on the face).

#include "cfd/limiter.hpp"
#include "cfd/mesh.hpp"
#include "cfd/physics.hpp"

#include <array>
#include <span>
#include <vector>

namespace cfd {

// For every cell, its faces in increasing face order (a fixed order, so every sum over a
// cell's faces is the same whatever the thread count), CSR.
struct CellStencil {
  std::vector<Index> offset;  // cells + 1
  std::vector<Index> face;
  std::vector<Index> other;   // neighbouring cell, or -1 - b for boundary face slot b
  std::vector<double> sign;   // +1 where the cell owns the face (its flux leaves), -1 otherwise
  std::vector<Vec3> least_squares_weight;
  std::vector<Vec3> to_face;  // face centroid - cell centroid [L]

  static Index boundary_slot_of(Index other) { return -1 - other; }
};

CellStencil build_cell_stencil(const Mesh& mesh);

// d w_k / d x_j stored at [3 k + j].
using Gradient = std::array<double, 3 * variable_count>;

struct GradientOptions {
  LimiterKind limiter = LimiterKind::van_albada_smooth;
  double venkatakrishnan_k = 5.0;  // K of eps^2 = (K h)^3
};

// Limited gradients of every cell (parallel over cells). cell_w is indexed by cell,
// boundary_w by boundary slot (face - interior_face_count).
void compute_limited_gradients(const Mesh& mesh, const CellStencil& stencil, std::span<const Primitive> cell_w,
                               std::span<const Primitive> boundary_w, const GradientOptions& options,
                               std::span<Gradient> gradient);

}  // namespace cfd
