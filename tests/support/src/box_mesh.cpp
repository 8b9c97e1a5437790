// Box meshes for tests and benchmarks; see test_support/box_mesh.hpp.

#include "test_support/box_mesh.hpp"

#include "cfd/mesh_check.hpp"
#include "cfd/multi_zone.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace cfd {

BoxPatches box_sides(BoundaryKind kind) {
  return {PatchSpec{"x_min", kind}, PatchSpec{"x_max", kind}, PatchSpec{"y_min", kind},
          PatchSpec{"y_max", kind}, PatchSpec{"z_min", kind}, PatchSpec{"z_max", kind}};
}

BoxPatches box_single_patch(const std::string& name, BoundaryKind kind) {
  BoxPatches patches;
  patches.fill(PatchSpec{name, kind});
  return patches;
}

namespace {

// The nodes of local face `face` of cell `cell`, in the local face's order.
std::vector<Index> cell_face_nodes(const MeshElements& elements, Index cell, int face) {
  const LocalFace& local = local_faces(elements.cell_type[cell])[static_cast<std::size_t>(face)];
  std::vector<Index> nodes;
  for (int i = 0; i < local.node_count; ++i)
    nodes.push_back(elements.cell_node[elements.cell_node_offset[cell] + local.node[static_cast<std::size_t>(i)]]);
  return nodes;
}

// The lattice of box nodes and, for every box side, which patch of `elements` it is.
struct BoxLattice {
  int nx, ny, nz;
  std::array<Index, 6> side_patch{};

  Index node(int i, int j, int k) const { return (k * (ny + 1) + j) * (nx + 1) + i; }
  std::array<int, 3> lattice_of(Index n) const {
    return {static_cast<int>(n % (nx + 1)), static_cast<int>((n / (nx + 1)) % (ny + 1)),
            static_cast<int>(n / ((nx + 1) * (ny + 1)))};
  }
};

BoxLattice start_box(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi,
                     const BoxPatches& patches, MeshElements& elements) {
  if (nx < 1 || ny < 1 || nz < 1 || !(lo.array() < hi.array()).all())
    throw MeshError("box mesh: need nx, ny, nz >= 1 and lo < hi componentwise");
  BoxLattice lattice{nx, ny, nz};
  for (int side = 0; side < 6; ++side) {
    const auto same = std::find_if(elements.patches.begin(), elements.patches.end(),
                                   [&](const PatchSpec& p) { return p.name == patches[side].name; });
    if (same == elements.patches.end()) {
      elements.patches.push_back(patches[side]);
      lattice.side_patch[side] = static_cast<Index>(elements.patches.size()) - 1;
    } else {
      if (same->kind != patches[side].kind)
        throw MeshError("box mesh: sides named '" + same->name + "' have different kinds");
      lattice.side_patch[side] = static_cast<Index>(same - elements.patches.begin());
    }
  }
  elements.zone_names = {"box"};
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const Vec3 fraction(double(i) / nx, double(j) / ny, double(k) / nz);
        elements.add_node(lo + fraction.cwiseProduct(hi - lo));
      }
  return lattice;
}

// Every cell face whose nodes all lie on one box side becomes a boundary face of that side.
void add_box_boundary_faces(const BoxLattice& lattice, MeshElements& elements) {
  const std::array<int, 3> extent{lattice.nx, lattice.ny, lattice.nz};
  for (Index c = 0; c < elements.cell_count(); ++c) {
    const auto faces = local_faces(elements.cell_type[c]);
    for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
      const auto nodes = cell_face_nodes(elements, c, f);
      for (int side = 0; side < 6; ++side) {
        const int axis = side / 2;
        const int plane = side % 2 == 0 ? 0 : extent[axis];
        const bool on_side = std::all_of(nodes.begin(), nodes.end(), [&](Index n) {
          return lattice.lattice_of(n)[axis] == plane;
        });
        if (on_side) elements.add_boundary_face(nodes, lattice.side_patch[side]);
      }
    }
  }
}

double signed_tetrahedron_volume(const MeshElements& elements, const std::array<Index, 4>& n) {
  const auto& x = elements.node_position;
  return (x[n[1]] - x[n[0]]).cross(x[n[2]] - x[n[0]]).dot(x[n[3]] - x[n[0]]) / 6.0;
}

void add_positive_tetrahedron(std::array<Index, 4> nodes, MeshElements& elements) {
  if (signed_tetrahedron_volume(elements, nodes) < 0.0) std::swap(nodes[1], nodes[2]);
  elements.add_cell(CellType::tetrahedron, nodes, 0);
}

// Corners of box cell (i, j, k) in Gmsh hexahedron order.
std::array<Index, 8> hexahedron_corners(const BoxLattice& lattice, int i, int j, int k) {
  return {lattice.node(i, j, k),         lattice.node(i + 1, j, k),
          lattice.node(i + 1, j + 1, k), lattice.node(i, j + 1, k),
          lattice.node(i, j, k + 1),     lattice.node(i + 1, j, k + 1),
          lattice.node(i + 1, j + 1, k + 1), lattice.node(i, j + 1, k + 1)};
}

void add_kuhn_tetrahedra(const BoxLattice& lattice, int i, int j, int k, MeshElements& elements) {
  // Each tetrahedron is a monotone lattice path from corner (0,0,0) to (1,1,1).
  constexpr std::array<std::array<int, 3>, 6> axis_orders{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& order : axis_orders) {
    std::array<int, 3> at{i, j, k};
    std::array<Index, 4> nodes{lattice.node(i, j, k)};
    for (int step = 0; step < 3; ++step) {
      ++at[order[step]];
      nodes[step + 1] = lattice.node(at[0], at[1], at[2]);
    }
    add_positive_tetrahedron(nodes, elements);
  }
}

void add_five_tetrahedra(const BoxLattice& lattice, int i, int j, int k, MeshElements& elements) {
  const auto h = hexahedron_corners(lattice, i, j, k);
  // Corner tetrahedra cut off the corners 0, 2, 5, 7 (even cells) or 1, 3, 4, 6 (odd cells),
  // so that neighbouring cells split their shared square along the same diagonal.
  const bool even = (i + j + k) % 2 == 0;
  if (even) {
    add_positive_tetrahedron({h[0], h[1], h[3], h[4]}, elements);
    add_positive_tetrahedron({h[2], h[1], h[3], h[6]}, elements);
    add_positive_tetrahedron({h[5], h[1], h[4], h[6]}, elements);
    add_positive_tetrahedron({h[7], h[3], h[4], h[6]}, elements);
    add_positive_tetrahedron({h[1], h[3], h[4], h[6]}, elements);
  } else {
    add_positive_tetrahedron({h[1], h[0], h[2], h[5]}, elements);
    add_positive_tetrahedron({h[3], h[0], h[2], h[7]}, elements);
    add_positive_tetrahedron({h[4], h[0], h[5], h[7]}, elements);
    add_positive_tetrahedron({h[6], h[2], h[5], h[7]}, elements);
    add_positive_tetrahedron({h[0], h[2], h[5], h[7]}, elements);
  }
}

}  // namespace

MeshElements box_hexahedra(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi,
                           const BoxPatches& patches) {
  MeshElements elements;
  const BoxLattice lattice = start_box(nx, ny, nz, lo, hi, patches, elements);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        elements.add_cell(CellType::hexahedron, hexahedron_corners(lattice, i, j, k), 0);
  add_box_boundary_faces(lattice, elements);
  return elements;
}

MeshElements box_tetrahedra(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi,
                            const BoxPatches& patches, TetSplit split) {
  MeshElements elements;
  const BoxLattice lattice = start_box(nx, ny, nz, lo, hi, patches, elements);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (split == TetSplit::six) add_kuhn_tetrahedra(lattice, i, j, k, elements);
        else add_five_tetrahedra(lattice, i, j, k, elements);
      }
  add_box_boundary_faces(lattice, elements);
  return elements;
}

Mesh two_zone_box_mesh() {
  BoxPatches left = box_sides(BoundaryKind::slip_wall), right = box_sides(BoundaryKind::slip_wall);
  left[static_cast<int>(BoxSide::x_max)] = {"interface_left", BoundaryKind::interface};
  right[static_cast<int>(BoxSide::x_min)] = {"interface_right", BoundaryKind::interface};
  MeshElements a = box_tetrahedra(6, 4, 4, Vec3(0, 0, 0), Vec3(1.5, 1, 1), left);
  MeshElements b = box_tetrahedra(5, 3, 3, Vec3(1.5, 0, 0), Vec3(3, 1, 1), right);
  a.zone_names = {"left"};
  b.zone_names = {"right"};
  return build_mesh(join_zone_elements({a, b}));
}

}  // namespace cfd
