#include "cfd/residual.hpp"

#include "cfd/boundary.hpp"
#include "cfd/roe.hpp"

#include <stdexcept>

namespace cfd {

FaceGeometry build_face_geometry(const Mesh& mesh) {
  const Index faces = mesh.face_count();
  FaceGeometry geometry;
  geometry.unit_normal.resize(faces);
  geometry.area.resize(faces);
  geometry.owner_to_face.resize(faces);
  geometry.neighbour_to_face.assign(mesh.interior_face_count, Vec3::Zero());
  for (Index f = 0; f < faces; ++f) {
    geometry.area[f] = mesh.face_area_vector[f].norm();
    geometry.unit_normal[f] = mesh.face_area_vector[f] / geometry.area[f];
    geometry.owner_to_face[f] = mesh.face_centroid[f] - mesh.cell_centroid[mesh.face_owner[f]];
    if (f < mesh.interior_face_count)
      geometry.neighbour_to_face[f] = mesh.face_centroid[f] - mesh.cell_centroid[mesh.face_neighbour[f]];
  }
  geometry.boundary_kind.resize(faces - mesh.interior_face_count);
  for (const Patch& patch : mesh.patches) {
    if (patch.kind == BoundaryKind::interface)
      throw std::runtime_error("patch '" + patch.name + "': sliding interfaces are not supported by this solver yet");
    for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f)
      geometry.boundary_kind[f - mesh.interior_face_count] = patch.kind;
  }
  return geometry;
}

namespace {

inline Primitive ghost_state(BoundaryKind kind, const Primitive& interior, const Vec3& n, double grid_speed,
                             const Primitive& free_stream) {
  return kind == BoundaryKind::slip_wall ? slip_wall_ghost(interior, n, grid_speed)
                                         : far_field_ghost(interior, free_stream, n, grid_speed);
}

inline Primitive reconstruct(const Primitive& w, const Gradient& g, const Vec3& r) {
  Primitive face;
  for (int k = 0; k < variable_count; ++k)
    face[k] = w[k] + g[3 * k] * r.x() + g[3 * k + 1] * r.y() + g[3 * k + 2] * r.z();
  return face;
}

inline bool physical(const Primitive& w) { return w[0] > 0.0 && w[4] > 0.0; }

}  // namespace

void compute_boundary_values(const Mesh& mesh, const FaceGeometry& geometry, std::span<const Primitive> cell_w,
                             const BoundaryInputs& inputs, std::span<Primitive> boundary_w) {
  const Index first = mesh.interior_face_count;
  const Index count = mesh.face_count() - first;
#pragma omp parallel for schedule(static)
  for (Index b = 0; b < count; ++b) {
    const Index f = first + b;
    const Primitive& interior = cell_w[mesh.face_owner[f]];
    const Primitive ghost = ghost_state(geometry.boundary_kind[b], interior, geometry.unit_normal[f],
                                        inputs.grid_speed_normal[f], inputs.free_stream);
    for (int k = 0; k < variable_count; ++k) boundary_w[b][k] = 0.5 * (interior[k] + ghost[k]);
  }
}

void compute_face_fluxes(const Mesh& mesh, const FaceGeometry& geometry, std::span<const Primitive> cell_w,
                         std::span<const Gradient> gradient, const BoundaryInputs& inputs,
                         const ResidualOptions& options, std::span<Conserved> face_flux,
                         std::span<double> face_wave_area) {
  const Index interior_faces = mesh.interior_face_count;
  const Index faces = mesh.face_count();
  const bool second_order = options.second_order;
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < faces; ++f) {
    const Index owner = mesh.face_owner[f];
    const Vec3& n = geometry.unit_normal[f];
    const double grid_speed = inputs.grid_speed_normal[f];
    Primitive left = cell_w[owner];
    Primitive right;
    if (f < interior_faces) {
      const Index neighbour = mesh.face_neighbour[f];
      right = cell_w[neighbour];
      if (second_order) {
        const Primitive left_face = reconstruct(left, gradient[owner], geometry.owner_to_face[f]);
        const Primitive right_face = reconstruct(right, gradient[neighbour], geometry.neighbour_to_face[f]);
        // A reconstruction that leaves the physical states falls back to first order.
        if (physical(left_face) && physical(right_face)) {
          left = left_face;
          right = right_face;
        }
      }
    } else {
      if (second_order) {
        const Primitive left_face = reconstruct(left, gradient[owner], geometry.owner_to_face[f]);
        if (physical(left_face)) left = left_face;
      }
      right = ghost_state(geometry.boundary_kind[f - interior_faces], left, n, grid_speed, inputs.free_stream);
    }
    const RiemannFlux result = roe_flux(left, right, n, geometry.area[f], grid_speed, options.entropy_fix);
    face_flux[f] = result.flux;
    face_wave_area[f] = result.max_wave_speed * geometry.area[f];
  }
}

}  // namespace cfd
