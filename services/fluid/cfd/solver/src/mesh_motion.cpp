// The rigid mesh's motion and the piece fluxes' storage; the sliding mesh's is in
// sliding_motion.cpp (cfd/mesh_motion.hpp says why both sit with the solver).

#include "cfd/mesh_motion.hpp"

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace cfd {

std::size_t PieceFluxes::bytes_allocated() const {
  return bytes_of(cell_offset) + bytes_of(cell_piece) + bytes_of(cell_sign) + bytes_of(flux) + bytes_of(wave_area);
}

RigidMotion::RigidMotion(const Mesh& mesh) : mesh_(mesh) {
  for (const Patch& patch : mesh.patches)
    if (patch.kind == BoundaryKind::interface)
      throw std::runtime_error("patch '" + patch.name + "': a sliding interface needs the sliding-mesh solver (Solver(SlidingMesh&, ...))");
  pieces_.cell_offset.assign(static_cast<std::size_t>(mesh.cell_count()) + 1, 0);  // no cell has pieces
}

void RigidMotion::set_frame_motion(const Vec3& velocity, const Vec3& angular_velocity, const MovingGeometry& moving) {
  for (Index f = 0; f < mesh_.face_count(); ++f) {
    moving.grid_velocity[f] = velocity + angular_velocity.cross(mesh_.face_centroid[f]);
    moving.grid_speed_normal[f] = moving.grid_velocity[f].dot(moving.geometry.unit_normal[f]);
  }
}

void RigidMotion::set_zone_angular_speeds(std::span<const double>) {
  throw std::invalid_argument("Solver::set_zone_angular_speeds: one speed per rotating zone of the sliding mesh");
}

void RigidMotion::set_zone_angles(std::span<const double> angles) {
  if (!angles.empty()) throw std::invalid_argument("RigidMotion::set_zone_angles: a rigid mesh has no rotating zones");
}

}  // namespace cfd
