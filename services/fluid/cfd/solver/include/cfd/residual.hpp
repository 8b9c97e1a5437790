#pragma once
// The spatial residual: second-order MUSCL reconstruction of the primitive variables to each
// face from the limited cell gradients, Roe fluxes (roe.hpp), boundary ghost states
// (boundary.hpp). A const face loop: each face's flux depends only on its two cells, so faces
// run in parallel, and the fluxes are summed per cell afterwards in the fixed face order of
// CellStencil (no atomics, results independent of the thread count).

#include "cfd/gradients.hpp"
#include "cfd/mesh.hpp"
#include "cfd/physics.hpp"

#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace cfd {

// Per-face geometry that the face loop needs, computed once.
struct FaceGeometry {
  std::vector<Vec3> unit_normal;        // owner -> neighbour (outward on the boundary)
  std::vector<double> area;             // [L^2]
  std::vector<BoundaryKind> boundary_kind;  // per boundary slot (face - interior_face_count)
  std::vector<double> cell_size;        // cube root of the smaller adjacent cell volume [L]
};

FaceGeometry build_face_geometry(const Mesh& mesh);

struct ResidualOptions {
  bool second_order = true;  // MUSCL; false: first-order (cell values on the faces)
  double entropy_fix = 0.1;  // Harten's delta / c~
  bool low_mach_fix = true;  // Rieper's LMRoe (roe.hpp)
  double physical_time_step = 0.0;  // dt [L/c] of a dual-time step, for the fix's cut-off; 0: steady
};

// What the gradients see beyond a slip wall (compute_boundary_values; the wall's flux always
// takes the mirror image of the reconstructed face state, boundary.hpp), at the mirror image of
// the cell's centroid in the wall.
enum class WallGradientGhost {
  // The mirror image of the cell's state (slip_wall_ghost): the fit takes the normal velocity
  // to zero at the wall, so the reconstructed face state has none, and the wall's Roe flux no
  // acoustic damping of it.
  mirror,
  // The cell's state without its normal velocity (slip_wall_state): the fit sees half the
  // normal velocity's fall to the wall. With mirror ghosts, the unlimited reconstruction and
  // the limiters that leave smooth slopes alone let transverse velocity grow at the walls of
  // the tests' tubes (simple wave, 1 x 1 and 4 x 4 cells across) until the run diverged, with
  // converged inner iterations too: unlimited, 100 cells along and 4 x 4 across, the
  // transverse speed reached 0.052 in wall cells and 0.005 inside. With these ghosts it stays
  // at 0.001, falling with h. (The cell's own state as the ghost, no normal derivative at all,
  // was stable too but raised the sphere's stagnation Cp from 1.09 to 1.29; these: 1.12.)
  tangential,
};

// The ghosts' names on command lines and in result files.
inline constexpr std::pair<std::string_view, WallGradientGhost> wall_gradient_ghost_names[] = {
    {"mirror", WallGradientGhost::mirror}, {"tangential", WallGradientGhost::tangential}};

inline std::string_view wall_gradient_ghost_name(WallGradientGhost ghost) {
  for (const auto& [n, g] : wall_gradient_ghost_names)
    if (g == ghost) return n;
  return "unknown";
}

// The inputs of a residual evaluation that are not the state.
struct BoundaryInputs {
  Primitive free_stream;                      // far-field state
  std::span<const double> grid_speed_normal;  // x_dot.n per face [c]; zeros for a fixed mesh
  // x_dot per face [c], for the relative Mach number of the low-Mach fix (only its tangential
  // part is read); empty: zero (a fixed mesh, or a motion without tangential face speeds).
  std::span<const Vec3> grid_velocity = {};
  WallGradientGhost wall_gradient_ghost = WallGradientGhost::mirror;
};

// Ghost states of the boundary faces from the (unreconstructed) cell values, for the gradients.
// only (if not empty): these boundary faces alone (mesh face indices), e.g. the part of a
// decomposed mesh's faces that does not wait for the halo; each face's result is the same.
void compute_boundary_values(const Mesh& mesh, const FaceGeometry& geometry, std::span<const Primitive> cell_w,
                             const BoundaryInputs& inputs, std::span<Primitive> boundary_w,
                             std::span<const Index> only = {});

// Flux through every face (times its area, owner -> neighbour) and area * max wave speed,
// for the local pseudo time step. entry_state: the reconstructed states of
// reconstruct_face_states (gradients.hpp), used when options.second_order. only (if not
// empty): these faces alone.
void compute_face_fluxes(const Mesh& mesh, const CellStencil& stencil, const FaceGeometry& geometry,
                         std::span<const Primitive> cell_w, std::span<const Primitive> entry_state,
                         const BoundaryInputs& inputs,
                         const ResidualOptions& options, std::span<Conserved> face_flux,
                         std::span<double> face_wave_area, std::span<const Index> only = {});

}  // namespace cfd
