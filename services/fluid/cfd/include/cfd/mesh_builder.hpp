#pragma once
// From raw elements (nodes, cells, boundary faces, as a Gmsh file or a generator gives them) to
// the face-based cfd::Mesh of mesh.hpp.
//
// build_mesh finds the unique faces from the cells, matches the given boundary faces, computes
// the geometry and refuses bad meshes (cfd/mesh_check.hpp) with a message that says what and
// where. Geometry: every quadrilateral face is split into four triangles about the mean of its
// nodes, and a cell's volume is the sum of the tetrahedra between the cell's node mean and the
// sub-triangles of its faces. This is exact for planar faces, and for warped quadrilaterals it
// keeps each face's area vector the vector area of its node loop, so the outward area vectors
// of every closed cell sum to zero to round-off (free-stream preservation needs that) and the
// cell volumes tile the domain exactly.

#include "cfd/mesh.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace cfd {

// A boundary patch as the caller names it (a Gmsh physical surface, a box side).
struct PatchSpec {
  std::string name;
  BoundaryKind kind = BoundaryKind::slip_wall;
};

// Raw mesh input. Cells use Gmsh's node orderings (positive Jacobian); boundary faces may have
// either orientation (they are matched by their node sets and oriented from their cell).
struct MeshElements {
  std::vector<Vec3> node_position;

  std::vector<CellType> cell_type;
  std::vector<Index> cell_node_offset{0};  // CSR, size cell_count() + 1
  std::vector<Index> cell_node;
  std::vector<Index> cell_zone;            // index into zone_names, one per cell
  std::vector<std::string> zone_names;

  std::vector<Index> boundary_face_node_offset{0};  // CSR, 3 or 4 nodes per face
  std::vector<Index> boundary_face_node;
  std::vector<Index> boundary_face_patch;           // index into patches, one per face
  std::vector<PatchSpec> patches;

  Index add_node(const Vec3& position);
  void add_cell(CellType type, std::span<const Index> nodes, Index zone);
  void add_boundary_face(std::span<const Index> nodes, Index patch);

  Index cell_count() const { return static_cast<Index>(cell_type.size()); }
  Index boundary_face_count() const { return static_cast<Index>(boundary_face_patch.size()); }
};

// How build_mesh numbers the cells. Cells are always grouped by zone (zone order of
// zone_names); within a zone they keep the given order or are renumbered by reverse
// Cuthill-McKee (cfd/renumber.hpp) for locality. Faces are then sorted by (owner, neighbour).
enum class CellOrdering : std::uint8_t { as_given, reverse_cuthill_mckee };

Mesh build_mesh(const MeshElements& elements,
                CellOrdering ordering = CellOrdering::reverse_cuthill_mckee);

// Bytes held by the mesh's arrays (sizes, not capacities), for bytes-per-cell figures.
std::size_t mesh_memory_bytes(const Mesh& mesh);

// Reference elements: the faces of each cell type as local node indices, ordered so that the
// right-hand normal points out of a positively oriented cell (Gmsh orderings).
struct LocalFace {
  int node_count;               // 3 or 4
  std::array<int, 4> node;      // local node indices, node[3] unused for triangles
};
int cell_node_count(CellType type);
std::span<const LocalFace> local_faces(CellType type);
const char* cell_type_name(CellType type);

// --- Generators for tests and benchmarks -------------------------------------------------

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

}  // namespace cfd
