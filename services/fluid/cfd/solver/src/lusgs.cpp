#include "cfd/lusgs.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace cfd {

namespace {

// off_ij(dq_j) = 1/2 [ A_f (F(q_j + dq_j) - F(q_j)) . n_out - omega lambda_f A_f dq_j ] for stencil
// entry e of a cell (n_out = sign_e n_f: normal_flux is odd in (n, x_dot.n)).
Conserved off_diagonal_product(const ImplicitOperator& op, Index e, const Conserved& qj,
                               const Primitive& wj, const Conserved& dqj, double omega) {
  const Index f = op.stencil.face[e];
  const Vec3& n = op.geometry.unit_normal[f];
  const double g = op.grid_speed_normal[f];
  Conserved moved;
  for (int k = 0; k < variable_count; ++k) moved[k] = qj[k] + dqj[k];
  const Conserved f_moved = normal_flux(to_primitive(moved), n, g);
  const Conserved f_base = normal_flux(wj, n, g);
  const double signed_area = op.stencil.sign[e] * op.geometry.area[f];
  const double dissipation = omega * op.face_wave_area[f];
  Conserved product;
  for (int k = 0; k < variable_count; ++k)
    product[k] = 0.5 * (signed_area * (f_moved[k] - f_base[k]) - dissipation * dqj[k]);
  return product;
}

void sweep_block(const ImplicitOperator& op, std::span<const Conserved> q, std::span<const Primitive> w,
                 std::span<const double> diagonal, std::span<const Conserved> rhs, double omega, Index first,
                 Index end, std::span<Conserved> dq) {
  const CellStencil& s = op.stencil;
  // Forward: (D + L) dq* = rhs, lower neighbours (first <= j < i) already hold dq*.
  for (Index i = first; i < end; ++i) {
    Conserved sum = rhs[i];
    for (Index e = s.offset[i]; e < s.offset[i + 1]; ++e) {
      const Index j = s.other[e];
      if (j < first || j >= i) continue;  // boundary (j < 0), other block, or upper
      const Conserved off = off_diagonal_product(op, e, q[j], w[j], dq[j], omega);
      for (int k = 0; k < variable_count; ++k) sum[k] -= off[k];
    }
    const double inverse = 1.0 / diagonal[i];
    for (int k = 0; k < variable_count; ++k) dq[i][k] = sum[k] * inverse;
  }
  // Backward: (D + U) dq = D dq*, upper neighbours (i < j < end) already hold dq.
  for (Index i = end - 1; i >= first; --i) {
    Conserved sum{};
    for (Index e = s.offset[i]; e < s.offset[i + 1]; ++e) {
      const Index j = s.other[e];
      if (j <= i || j >= end) continue;
      const Conserved off = off_diagonal_product(op, e, q[j], w[j], dq[j], omega);
      for (int k = 0; k < variable_count; ++k) sum[k] += off[k];
    }
    const double inverse = 1.0 / diagonal[i];
    for (int k = 0; k < variable_count; ++k) dq[i][k] -= sum[k] * inverse;
  }
}

void check_options(const LusgsOptions& options) {
  if (options.block_size < 1) throw std::invalid_argument("LusgsOptions: block_size must be at least 1");
  if (!(options.omega >= 1.0 && options.omega <= 2.0))
    throw std::invalid_argument("LusgsOptions: omega must lie in [1, 2]");
}

}  // namespace

void lusgs_sweeps(const ImplicitOperator& op, std::span<const Conserved> q, std::span<const Primitive> w,
                  std::span<const double> diagonal, std::span<const Conserved> rhs, const LusgsOptions& options,
                  std::span<Conserved> dq) {
  check_options(options);
  const Index cells = op.mesh.cell_count();
  std::vector<std::array<Index, 2>> blocks;
  for (Index first = 0; first < cells; first += options.block_size)
    blocks.push_back({first, std::min(cells, first + options.block_size)});
  lusgs_sweeps(op, q, w, diagonal, rhs, options, blocks, dq);
}

void lusgs_sweeps(const ImplicitOperator& op, std::span<const Conserved> q, std::span<const Primitive> w,
                  std::span<const double> diagonal, std::span<const Conserved> rhs, const LusgsOptions& options,
                  std::span<const std::array<Index, 2>> blocks, std::span<Conserved> dq) {
  check_options(options);
  const auto count = static_cast<Index>(blocks.size());
#pragma omp parallel for schedule(static)
  for (Index block = 0; block < count; ++block)
    sweep_block(op, q, w, diagonal, rhs, options.omega, blocks[block][0], blocks[block][1], dq);
}

}  // namespace cfd
