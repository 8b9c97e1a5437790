#pragma once
// The cell-centred, face-based unstructured mesh of the Euler solver (DESIGN.md section 5).
// Built once from a Gmsh file (cfd/gmsh_reader.hpp) or in code (tests), then renumbered for
// locality. Everything here is plain data: the solver's loops read it, nothing in it knows
// of DDS. Layout is structure-of-arrays so that face and cell loops stream memory, and so
// that a later MPI decomposition can append halo cells after the owned ones without a rewrite.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace cfd {

using Index = std::int32_t;
using Vec3 = Eigen::Vector3d;

// Element types with the node counts and orderings of Gmsh (and VTK, which agrees for these).
enum class CellType : std::uint8_t { tetrahedron, pyramid, prism, hexahedron };

enum class BoundaryKind : std::uint8_t {
  slip_wall,   // inviscid wall: zero normal velocity relative to the (moving) wall
  far_field,   // Riemann (characteristic) far field
  interface,   // non-conforming sliding interface between zones (issue 4)
};

// A contiguous range of boundary faces from one Gmsh physical surface.
struct Patch {
  std::string name;
  BoundaryKind kind = BoundaryKind::slip_wall;
  Index first_face = 0;  // index into the face arrays
  Index face_count = 0;
};

// Two one-sided interface patches that are the two sides of one sliding interface (each zone
// file holds its own side, e.g. of a coaxial pair's common plane), by their patch names. Made
// where the meshes are made (geometry/zone_manifest.hpp: interface_pairs) and handed to
// SlidingMesh: the pairing is said, never read from the names.
struct InterfacePair {
  std::string side_a, side_b;

  bool operator==(const InterfacePair&) const = default;
};

// A contiguous range of cells from one Gmsh physical volume (a rotor zone, the fuselage zone).
struct Zone {
  std::string name;
  Index first_cell = 0;
  Index cell_count = 0;
};

struct Mesh {
  // Nodes.
  std::vector<Vec3> node_position;

  // Cells [0, cell_count()): owned cells, grouped by zone, renumbered for locality.
  std::vector<CellType> cell_type;
  std::vector<Index> cell_node_offset;   // CSR: nodes of cell c are [offset[c], offset[c+1])
  std::vector<Index> cell_node;
  std::vector<double> cell_volume;       // [L^3]
  std::vector<Vec3> cell_centroid;       // [L]
  std::vector<Zone> zones;

  // Faces: interior faces first, [0, interior_face_count), then the boundary faces grouped
  // by patch. The area vector points from owner to neighbour (outward on the boundary), and
  // its norm is the face area.
  Index interior_face_count = 0;
  std::vector<Index> face_owner;
  std::vector<Index> face_neighbour;     // -1 on boundary faces
  std::vector<Vec3> face_area_vector;    // [L^2]
  std::vector<Vec3> face_centroid;       // [L]
  std::vector<Index> face_node_offset;   // CSR: nodes of face f, counter-clockwise seen from the neighbour side
  std::vector<Index> face_node;
  std::vector<Patch> patches;

  // Faces of each cell (added by the mesh layer, cfd/mesh_builder.hpp): CSR, the faces of cell c
  // are cell_face[cell_face_offset[c] .. cell_face_offset[c+1]), ascending, so that a cell loop
  // can gather face values without write races (deterministic OpenMP). The cell is the face's
  // owner or its neighbour; the area vector points out of the cell exactly when it is the owner.
  std::vector<Index> cell_face_offset;
  std::vector<Index> cell_face;

  Index cell_count() const { return static_cast<Index>(cell_volume.size()); }
  Index face_count() const { return static_cast<Index>(face_owner.size()); }
  Index node_count() const { return static_cast<Index>(node_position.size()); }
};

}  // namespace cfd
