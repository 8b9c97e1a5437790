#include "cfd/residual.hpp"

#include "cfd/boundary.hpp"
#include "cfd/roe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cfd {

FaceGeometry build_face_geometry(const Mesh& mesh) {
  const Index faces = mesh.face_count();
  FaceGeometry geometry;
  geometry.unit_normal.resize(faces);
  geometry.area.resize(faces);
  for (Index f = 0; f < faces; ++f) {
    geometry.area[f] = mesh.face_area_vector[f].norm();
    geometry.unit_normal[f] = mesh.face_area_vector[f] / geometry.area[f];
  }
  geometry.cell_size.resize(faces);
  for (Index f = 0; f < faces; ++f) {
    double volume = mesh.cell_volume[mesh.face_owner[f]];
    if (f < mesh.interior_face_count) volume = std::min(volume, mesh.cell_volume[mesh.face_neighbour[f]]);
    geometry.cell_size[f] = std::cbrt(volume);
  }
  geometry.boundary_kind.resize(faces - mesh.interior_face_count);
  for (const Patch& patch : mesh.patches) {
    // Interface faces (BoundaryKind::interface) get their fluxes from the overlap pieces of the
    // sliding mesh (cfd/sliding_interface.hpp); the Solver refuses them without one.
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

inline bool physical(const Primitive& w) { return w[0] > 0.0 && w[4] > 0.0; }

}  // namespace

void compute_boundary_values(const Mesh& mesh, const FaceGeometry& geometry, std::span<const Primitive> cell_w,
                             const BoundaryInputs& inputs, std::span<Primitive> boundary_w,
                             std::span<const Index> only) {
  const Index first = mesh.interior_face_count;
  const Index count = only.empty() ? mesh.face_count() - first : static_cast<Index>(only.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < count; ++i) {
    const Index f = only.empty() ? first + i : only[i];
    const Index b = f - first;
    const Primitive& interior = cell_w[mesh.face_owner[f]];
    const BoundaryKind kind = geometry.boundary_kind[b];
    if (kind == BoundaryKind::slip_wall && inputs.wall_gradient_ghost == WallGradientGhost::tangential) {
      boundary_w[b] = slip_wall_state(interior, geometry.unit_normal[f], inputs.grid_speed_normal[f]);
      continue;
    }
    boundary_w[b] = ghost_state(kind, interior, geometry.unit_normal[f], inputs.grid_speed_normal[f],
                                inputs.free_stream);
  }
}

void compute_face_fluxes(const Mesh& mesh, const CellStencil& stencil, const FaceGeometry& geometry,
                         std::span<const Primitive> cell_w, std::span<const Primitive> entry_state,
                         const BoundaryInputs& inputs, const ResidualOptions& options, std::span<Conserved> face_flux,
                         std::span<double> face_wave_area, std::span<const Index> only) {
  const Index interior_faces = mesh.interior_face_count;
  const Index faces = only.empty() ? mesh.face_count() : static_cast<Index>(only.size());
  const bool second_order = options.second_order;
  const double inverse_dt = options.physical_time_step > 0.0 ? 1.0 / options.physical_time_step : 0.0;
  const bool moving_tangentially = !inputs.grid_velocity.empty();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < faces; ++i) {
    const Index f = only.empty() ? i : only[i];
    const Index owner = mesh.face_owner[f];
    const Vec3& n = geometry.unit_normal[f];
    const double grid_speed = inputs.grid_speed_normal[f];
    Primitive left = second_order ? entry_state[stencil.owner_entry[f]] : cell_w[owner];
    Primitive right;
    if (f < interior_faces) {
      const Index neighbour = mesh.face_neighbour[f];
      if (second_order) {
        right = entry_state[stencil.neighbour_entry[f]];
        // A reconstruction that leaves the physical states falls back to first order.
        if (!physical(left) || !physical(right)) {
          left = cell_w[owner];
          right = cell_w[neighbour];
        }
      } else {
        right = cell_w[neighbour];
      }
    } else {
      if (!physical(left)) left = cell_w[owner];
      right = ghost_state(geometry.boundary_kind[f - interior_faces], left, n, grid_speed, inputs.free_stream);
    }
    const Vec3 grid_velocity = moving_tangentially ? inputs.grid_velocity[f] : Vec3::Zero();
    double cutoff_speed = geometry.cell_size[f] * inverse_dt;
    if (options.low_mach_fix && f >= interior_faces &&
        geometry.boundary_kind[f - interior_faces] == BoundaryKind::slip_wall) {
      // A wall keeps the free stream's Mach number relative to it as its least z (roe.hpp).
      const Vec3 wall_velocity = grid_velocity - grid_velocity.dot(n) * n + grid_speed * n;
      const Vec3 free_stream_velocity(inputs.free_stream[1], inputs.free_stream[2], inputs.free_stream[3]);
      cutoff_speed = std::max(cutoff_speed, (free_stream_velocity - wall_velocity).norm());
    }
    const RoeOptions roe{options.entropy_fix, options.low_mach_fix, cutoff_speed};
    const RiemannFlux result = roe_flux(left, right, n, geometry.area[f], grid_speed, roe, grid_velocity);
    face_flux[f] = result.flux;
    face_wave_area[f] = result.max_wave_speed * geometry.area[f];
  }
}

}  // namespace cfd
