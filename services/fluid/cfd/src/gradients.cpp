#include "cfd/gradients.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace cfd {

CellStencil build_cell_stencil(const Mesh& mesh) {
  const Index cells = mesh.cell_count();
  const Index faces = mesh.face_count();
  CellStencil stencil;
  stencil.offset.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (Index f = 0; f < faces; ++f) {
    ++stencil.offset[static_cast<std::size_t>(mesh.face_owner[f]) + 1];
    if (f < mesh.interior_face_count) ++stencil.offset[static_cast<std::size_t>(mesh.face_neighbour[f]) + 1];
  }
  for (Index c = 0; c < cells; ++c) stencil.offset[c + 1] += stencil.offset[c];
  const std::size_t entries = static_cast<std::size_t>(stencil.offset[cells]);
  stencil.face.resize(entries);
  stencil.other.resize(entries);
  stencil.sign.resize(entries);
  stencil.to_face.resize(entries);
  stencil.least_squares_weight.resize(entries);

  // Faces in increasing order: each cell's entries come out sorted by face.
  std::vector<Index> fill(stencil.offset.begin(), stencil.offset.end() - 1);
  for (Index f = 0; f < faces; ++f) {
    const Index owner = mesh.face_owner[f];
    const bool interior = f < mesh.interior_face_count;
    const Index neighbour = interior ? mesh.face_neighbour[f] : -1;
    Index e = fill[owner]++;
    stencil.face[e] = f;
    stencil.other[e] = interior ? neighbour : -1 - (f - mesh.interior_face_count);
    stencil.sign[e] = 1.0;
    stencil.to_face[e] = mesh.face_centroid[f] - mesh.cell_centroid[owner];
    if (interior) {
      e = fill[neighbour]++;
      stencil.face[e] = f;
      stencil.other[e] = owner;
      stencil.sign[e] = -1.0;
      stencil.to_face[e] = mesh.face_centroid[f] - mesh.cell_centroid[neighbour];
    }
  }

  // Weighted least-squares: M = sum w d d^T, weight_e = M^-1 w_e d_e, w_e = 1/|d_e|^2.
  for (Index c = 0; c < cells; ++c) {
    Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
    auto offset_of = [&](Index e) {
      const Index other = stencil.other[e];
      return other >= 0 ? Vec3(mesh.cell_centroid[other] - mesh.cell_centroid[c]) : stencil.to_face[e];
    };
    for (Index e = stencil.offset[c]; e < stencil.offset[c + 1]; ++e) {
      const Vec3 d = offset_of(e);
      normal_matrix += d * d.transpose() / d.squaredNorm();
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal_matrix);
    if (lu.rank() < 3)
      throw std::runtime_error("least-squares gradient: the neighbours of cell " + std::to_string(c) +
                               " do not span three dimensions");
    const Eigen::Matrix3d inverse = lu.inverse();
    for (Index e = stencil.offset[c]; e < stencil.offset[c + 1]; ++e) {
      const Vec3 d = offset_of(e);
      stencil.least_squares_weight[e] = inverse * d / d.squaredNorm();
    }
  }
  return stencil;
}

namespace {

// Gradient of one cell and the range of its neighbours' values, then the limiter.
inline void limited_gradient_of_cell(Index c, const CellStencil& stencil, const Primitive* cell_w,
                                     const Primitive* boundary_w, const GradientOptions& options,
                                     double eps2, Gradient& out) {
  const Primitive& wc = cell_w[c];
  Gradient g{};
  Primitive lowest = wc, highest = wc;
  const Index begin = stencil.offset[c], end = stencil.offset[c + 1];
  for (Index e = begin; e < end; ++e) {
    const Index other = stencil.other[e];
    const Primitive& wn = other >= 0 ? cell_w[other] : boundary_w[CellStencil::boundary_slot_of(other)];
    const Vec3& weight = stencil.least_squares_weight[e];
    for (int k = 0; k < variable_count; ++k) {
      const double difference = wn[k] - wc[k];
      g[3 * k] += weight.x() * difference;
      g[3 * k + 1] += weight.y() * difference;
      g[3 * k + 2] += weight.z() * difference;
      lowest[k] = std::min(lowest[k], wn[k]);
      highest[k] = std::max(highest[k], wn[k]);
    }
  }
  if (options.limiter != LimiterKind::none) {
    std::array<double, variable_count> phi;
    phi.fill(1.0);
    for (Index e = begin; e < end; ++e) {
      const Vec3& r = stencil.to_face[e];
      for (int k = 0; k < variable_count; ++k) {
        const double increment = g[3 * k] * r.x() + g[3 * k + 1] * r.y() + g[3 * k + 2] * r.z();
        if (increment == 0.0) continue;
        const double allowed = increment > 0.0 ? highest[k] - wc[k] : lowest[k] - wc[k];
        phi[k] = std::min(phi[k], limiter_factor(options.limiter, allowed, increment, eps2));
      }
    }
    for (int k = 0; k < variable_count; ++k) {
      g[3 * k] *= phi[k];
      g[3 * k + 1] *= phi[k];
      g[3 * k + 2] *= phi[k];
    }
  }
  out = g;
}

}  // namespace

void compute_limited_gradients(const Mesh& mesh, const CellStencil& stencil, std::span<const Primitive> cell_w,
                               std::span<const Primitive> boundary_w, const GradientOptions& options,
                               std::span<Gradient> gradient) {
  const Index cells = mesh.cell_count();
  const double k3 = options.venkatakrishnan_k * options.venkatakrishnan_k * options.venkatakrishnan_k;
  const bool venkatakrishnan = options.limiter == LimiterKind::venkatakrishnan;
  const Primitive* w = cell_w.data();
  const Primitive* wb = boundary_w.data();
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < cells; ++c) {
    // (K h)^3 with h the cube root of the volume.
    const double eps2 = venkatakrishnan ? k3 * mesh.cell_volume[c] : 0.0;
    limited_gradient_of_cell(c, stencil, w, wb, options, eps2, gradient[c]);
  }
}

}  // namespace cfd
