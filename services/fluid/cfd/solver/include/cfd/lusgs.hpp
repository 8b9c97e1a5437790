#pragma once
// Implicit pseudo-time iterations: matrix-free LU-SGS (lower-upper symmetric Gauss-Seidel,
// Jameson and Yoon, AIAA J. 25(7), 1987), in the unstructured, face-based form of Sharov and
// Nakahashi (AIAA J. 36(3), 1998), the implicit solver of the FaSTAR/TAS family of codes whose
// limiter the paper uses.
//
// One pseudo-time iteration of the dual-time system R*(q) = R(q)/V + S(q) = 0 (dual_time.hpp)
// linearises it about q and solves, approximately,
//
//   [ (1/dtau_i + a0/dt) V_i + (omega/2) sum_f lambda_f A_f ] dq_i
//       + sum_f 1/2 [ A_f (F(q_j + dq_j) - F(q_j)) . n_f - omega lambda_f A_f dq_j ] = -V_i R*_i(q)
//
// (j the cell across face f, n_f out of cell i, lambda_f = |u_n - x_dot.n| + c the face's largest
// wave speed). It is the first-order Rusanov flux's Jacobian: on a closed cell the own-cell part
// of the Jacobian sums to zero (sum_f A_f n_f = 0, and sum_f A_f x_dot.n_f = 0 for a rigid
// motion, the geometric conservation law), which leaves the diagonal a scalar D_i times I, so
// nothing is inverted but a number. The product with the neighbour's dq_j is the difference of
// two flux evaluations, so no Jacobian matrix is stored (matrix-free).
//
// The system is solved by one forward and one backward Gauss-Seidel sweep, (D + L) D^-1 (D + U):
//   forward   dq*_i = (rhs_i - sum_{j<i} off_ij(dq*_j)) / D_i
//   backward  dq_i  = dq*_i - sum_{j>i} off_ij(dq_j) / D_i
// Because the left side only approximates the Jacobian of the second-order residual, the
// iterations converge to R* = 0 itself (defect correction): the converged step is exactly the
// BDF2 step, whatever the implicit operator.
//
// Parallel and deterministic: the cells are cut into fixed blocks of block_size consecutive
// cells (cells are renumbered for locality, so a block is a compact piece of a zone); each
// block is swept on its own, its couplings to other blocks and the boundary ghosts are left out
// of the operator (block Jacobi between blocks). The blocks do not depend on the thread count,
// so the result is identical for any number of threads. Couplings across sliding interfaces
// (overlap pieces) enter the diagonal only, as do boundary faces.

#include "cfd/gradients.hpp"
#include "cfd/mesh.hpp"
#include "cfd/physics.hpp"
#include "cfd/residual.hpp"

#include <array>
#include <span>

namespace cfd {

struct LusgsOptions {
  Index block_size = 2048;    // cells per independently swept block (fixed: thread-count free)
  double omega = 1.5;         // [-] over-relaxation of the spectral radius, 1 <= omega <= 2
};

// What the sweeps read of the mesh and the flow, besides the state.
struct ImplicitOperator {
  const Mesh& mesh;
  const CellStencil& stencil;
  const FaceGeometry& geometry;
  std::span<const double> grid_speed_normal;  // x_dot.n per face [c], owner -> neighbour
  std::span<const double> face_wave_area;     // lambda_f A_f per face [c L^2]
};

// The scalar diagonal D_i of cell i: (1/dtau_i + a0/dt) V_i + (omega/2) wave_area_i, where
// wave_area_i is the sum of lambda_f A_f over all of the cell's faces and overlap pieces, and
// dtau_i = cfl V_i / wave_area_i (local pseudo time step). inverse_dt = 0 for steady runs.
inline double lusgs_diagonal(double volume, double wave_area, double cfl, double a0_inverse_dt,
                             const LusgsOptions& options) {
  return wave_area / cfl + a0_inverse_dt * volume + 0.5 * options.omega * wave_area;
}

// One symmetric sweep: dq from rhs (= -V R*, per cell) and the diagonal (per cell). q and w are
// the state the operator is linearised about (conserved and primitive, per cell).
void lusgs_sweeps(const ImplicitOperator& op, std::span<const Conserved> q, std::span<const Primitive> w,
                  std::span<const double> diagonal, std::span<const Conserved> rhs, const LusgsOptions& options,
                  std::span<Conserved> dq);
// The same over given blocks of consecutive cells [first, end) (a rank's owned blocks of a
// decomposed mesh, cfd/solver.hpp): the blocks of block_size cells of the global order that it
// owns, so that every block is swept as on one rank. Cells outside the blocks keep their dq.
void lusgs_sweeps(const ImplicitOperator& op, std::span<const Conserved> q, std::span<const Primitive> w,
                  std::span<const double> diagonal, std::span<const Conserved> rhs, const LusgsOptions& options,
                  std::span<const std::array<Index, 2>> blocks, std::span<Conserved> dq);

}  // namespace cfd
