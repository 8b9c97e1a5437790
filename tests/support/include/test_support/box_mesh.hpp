#pragma once
// Box meshes for the tests and benchmarks of the Euler solver: an axis-aligned box of
// hexahedra, or of tetrahedra split from them, with a patch per side, as raw cfd::MeshElements
// for build_mesh (cfd/mesh_builder.hpp).

#include "cfd/mesh_builder.hpp"
#include "cfd/mesh_elements.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace cfd {

// The six sides of an axis-aligned box, in this order.
enum class BoxSide : std::uint8_t { x_min, x_max, y_min, y_max, z_min, z_max };
// The patch of each side, indexed by BoxSide. Sides that share a name become one patch
// (their kinds must then agree).
using BoxPatches = std::array<PatchSpec, 6>;
// Every side its own patch "x_min" ... "z_max", all of one kind.
BoxPatches box_sides(BoundaryKind kind);
// All six sides one patch of the given name and kind.
BoxPatches box_single_patch(const std::string& name, BoundaryKind kind);

enum class TetSplit : std::uint8_t {
  six,   // Kuhn split of every hexahedron along its main diagonal, same in every box cell
  five,  // one central and four corner tetrahedra, mirrored in alternate box cells
};

// nx * ny * nz hexahedra spanning [lo, hi] [L], one zone "box".
MeshElements box_hexahedra(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi,
                           const BoxPatches& patches = box_sides(BoundaryKind::slip_wall));
// The same box, each hexahedron split into tetrahedra (conforming between box cells).
MeshElements box_tetrahedra(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi,
                            const BoxPatches& patches = box_sides(BoundaryKind::slip_wall),
                            TetSplit split = TetSplit::six);

// Two zones side by side that meet at non-conforming interface patches ("interface_left" and
// "interface_right"), like a rotor zone and the fuselage zone: 6 x 4 x 4 boxes of tetrahedra in
// [0, 1.5] x [0, 1] x [0, 1] (zone "left") and 5 x 3 x 3 in [1.5, 3] x [0, 1] x [0, 1] (zone
// "right"), every other side a slip wall.
Mesh two_zone_box_mesh();

}  // namespace cfd
