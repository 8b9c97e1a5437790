// METIS partitions of the cell graph and their halo counts; see cfd/partition.hpp.

#include "cfd/partition.hpp"

#include <metis.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cfd {
namespace {

std::vector<char> cells_on_interfaces(const Mesh& mesh) {
  std::vector<char> on(static_cast<std::size_t>(mesh.cell_count()), 0);
  for (const Patch& patch : mesh.patches)
    if (patch.kind == BoundaryKind::interface)
      for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) on[mesh.face_owner[f]] = 1;
  return on;
}

Index face_neighbour_of(const Mesh& mesh, Index f, Index c) {
  if (f >= mesh.interior_face_count) return -1;
  return mesh.face_owner[f] == c ? mesh.face_neighbour[f] : mesh.face_owner[f];
}

}  // namespace

std::vector<int> partition_cells(const Mesh& mesh, int parts, const PartitionWeights& weights) {
  const Index cells = mesh.cell_count();
  if (parts < 1 || parts > cells)
    throw std::invalid_argument("partition_cells: " + std::to_string(parts) + " parts for a mesh of " +
                                std::to_string(cells) + " cells");
  if (parts == 1) return std::vector<int>(static_cast<std::size_t>(cells), 0);
  // The graph in METIS's CSR form, from the cells' face lists (ascending face order).
  std::vector<idx_t> xadj(static_cast<std::size_t>(cells) + 1, 0), adjncy, vwgt(static_cast<std::size_t>(cells));
  adjncy.reserve(2 * static_cast<std::size_t>(mesh.interior_face_count));
  const std::vector<char> on_interface = cells_on_interfaces(mesh);
  for (Index c = 0; c < cells; ++c) {
    for (Index e = mesh.cell_face_offset[c]; e < mesh.cell_face_offset[c + 1]; ++e)
      if (const Index n = face_neighbour_of(mesh, mesh.cell_face[e], c); n >= 0) adjncy.push_back(n);
    xadj[c + 1] = static_cast<idx_t>(adjncy.size());
    vwgt[c] = weights.cell + (on_interface[c] ? weights.interface_cell : 0);
  }
  idx_t vertex_count = cells, constraints = 1, part_count = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // the same partition every run
  std::vector<idx_t> part(static_cast<std::size_t>(cells));
  const int status = METIS_PartGraphKway(&vertex_count, &constraints, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                         nullptr, &part_count, nullptr, nullptr, options, &cut, part.data());
  if (status != METIS_OK)
    throw std::runtime_error("partition_cells: METIS_PartGraphKway failed (status " + std::to_string(status) + ") for " +
                             std::to_string(parts) + " parts of " + std::to_string(cells) + " cells");
  return {part.begin(), part.end()};
}

Decomposition describe_decomposition(const Mesh& mesh, std::span<const int> part, int parts,
                                     const PartitionWeights& weights) {
  const Index cells = mesh.cell_count();
  if (static_cast<Index>(part.size()) != cells)
    throw std::invalid_argument("describe_decomposition: " + std::to_string(part.size()) + " parts given for " +
                                std::to_string(cells) + " cells");
  Decomposition d;
  d.parts.resize(static_cast<std::size_t>(parts));
  const std::vector<char> on_interface = cells_on_interfaces(mesh);
  for (Index c = 0; c < cells; ++c) {
    if (part[c] < 0 || part[c] >= parts) throw std::invalid_argument("describe_decomposition: cell " + std::to_string(c) + " in part " + std::to_string(part[c]));
    PartLoad& load = d.parts[part[c]];
    ++load.owned_cells;
    load.weight += weights.cell + (on_interface[c] ? weights.interface_cell : 0);
  }
  for (const Patch& patch : mesh.patches)
    if (patch.kind == BoundaryKind::interface)
      for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) ++d.parts[part[mesh.face_owner[f]]].interface_faces;
  // First halo layer of each part: the other side of its cut faces.
  std::vector<std::vector<Index>> first(static_cast<std::size_t>(parts));
  for (Index f = 0; f < mesh.interior_face_count; ++f) {
    const Index a = mesh.face_owner[f], b = mesh.face_neighbour[f];
    if (part[a] == part[b]) continue;
    ++d.cut_faces;
    first[part[a]].push_back(b);
    first[part[b]].push_back(a);
  }
  // Second layer: face neighbours of the first layer that are neither owned nor in the first
  // layer. `stamp` marks, for the part at hand, the cells already counted (reused across parts).
  std::vector<int> stamp(static_cast<std::size_t>(cells), -1), seen_part(static_cast<std::size_t>(parts), -1);
  for (int p = 0; p < parts; ++p) {
    std::vector<Index>& layer = first[p];
    std::sort(layer.begin(), layer.end());
    layer.erase(std::unique(layer.begin(), layer.end()), layer.end());
    for (const Index h : layer) stamp[h] = p;
    PartLoad& load = d.parts[p];
    load.halo_cells[0] = static_cast<Index>(layer.size());
    const auto count_neighbour_part = [&](Index h) {
      if (seen_part[part[h]] != p) {
        seen_part[part[h]] = p;
        ++load.neighbour_parts;
      }
    };
    for (const Index h : layer) {
      count_neighbour_part(h);
      for (Index e = mesh.cell_face_offset[h]; e < mesh.cell_face_offset[h + 1]; ++e) {
        const Index n = face_neighbour_of(mesh, mesh.cell_face[e], h);
        if (n < 0 || part[n] == p || stamp[n] == p) continue;
        stamp[n] = p;
        ++load.halo_cells[1];
        count_neighbour_part(n);
      }
    }
  }
  return d;
}

}  // namespace cfd
