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

// METIS's k-way partition of a graph in CSR form (adjwgt empty: unit edge weights), with a
// fixed seed so that the same graph gives the same parts on every call; `what` names the
// caller and the graph in the error.
std::vector<idx_t> metis_parts(std::vector<idx_t>& xadj, std::vector<idx_t>& adjncy, std::vector<idx_t>& vwgt,
                               std::vector<idx_t>& adjwgt, int parts, const std::string& what) {
  idx_t vertex_count = static_cast<idx_t>(vwgt.size()), constraints = 1, part_count = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // the same partition every run
  std::vector<idx_t> part(vwgt.size());
  const int status =
      METIS_PartGraphKway(&vertex_count, &constraints, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                          adjwgt.empty() ? nullptr : adjwgt.data(), &part_count, nullptr, nullptr, options, &cut,
                          part.data());
  if (status != METIS_OK)
    throw std::runtime_error(what + ": METIS_PartGraphKway failed (status " + std::to_string(status) + ") for " +
                             std::to_string(parts) + " parts");
  return part;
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
  std::vector<idx_t> no_edge_weights;
  const std::vector<idx_t> part = metis_parts(xadj, adjncy, vwgt, no_edge_weights, parts,
                                              "partition_cells (" + std::to_string(cells) + " cells)");
  return {part.begin(), part.end()};
}

std::vector<int> partition_cell_blocks(const Mesh& mesh, int parts, Index block_size, const PartitionWeights& weights) {
  const Index cells = mesh.cell_count();
  if (block_size < 1) throw std::invalid_argument("partition_cell_blocks: block_size " + std::to_string(block_size));
  const Index blocks = (cells + block_size - 1) / block_size;
  if (parts < 1 || parts > blocks)
    throw std::invalid_argument("partition_cell_blocks: " + std::to_string(parts) + " parts for a mesh of " +
                                std::to_string(blocks) + " blocks of " + std::to_string(block_size) + " cells (" +
                                std::to_string(cells) + " cells)");
  if (parts == 1) return std::vector<int>(static_cast<std::size_t>(cells), 0);
  // The block graph in METIS's CSR form: per block, its neighbour blocks ascending with the
  // number of faces to each (a map per block keeps the order fixed).
  std::vector<std::vector<std::pair<idx_t, idx_t>>> links(static_cast<std::size_t>(blocks));
  for (Index f = 0; f < mesh.interior_face_count; ++f) {
    const Index a = mesh.face_owner[f] / block_size, b = mesh.face_neighbour[f] / block_size;
    if (a == b) continue;
    for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      auto& list = links[from];
      const auto it = std::lower_bound(list.begin(), list.end(), std::pair<idx_t, idx_t>(static_cast<idx_t>(to), 0));
      if (it != list.end() && it->first == to)
        ++it->second;
      else
        list.insert(it, {static_cast<idx_t>(to), 1});
    }
  }
  std::vector<idx_t> xadj{0}, adjncy, adjwgt, vwgt(static_cast<std::size_t>(blocks), 0);
  for (Index b = 0; b < blocks; ++b) {
    for (const auto& [to, faces] : links[b]) {
      adjncy.push_back(to);
      adjwgt.push_back(faces);
    }
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  const std::vector<char> on_interface = cells_on_interfaces(mesh);
  for (Index c = 0; c < cells; ++c) vwgt[c / block_size] += weights.cell + (on_interface[c] ? weights.interface_cell : 0);
  const std::vector<idx_t> block_part = metis_parts(xadj, adjncy, vwgt, adjwgt, parts,
                                                    "partition_cell_blocks (" + std::to_string(blocks) + " blocks)");
  std::vector<int> part(static_cast<std::size_t>(cells));
  for (Index c = 0; c < cells; ++c) part[c] = static_cast<int>(block_part[c / block_size]);
  return part;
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
  for (Index f = 0; f < mesh.interior_face_count; ++f)
    if (part[mesh.face_owner[f]] != part[mesh.face_neighbour[f]]) ++d.cut_faces;
  const std::vector<HaloLayers> halos = halo_layers(mesh, part, parts);
  std::vector<int> seen_part(static_cast<std::size_t>(parts), -1);
  for (int p = 0; p < parts; ++p) {
    PartLoad& load = d.parts[p];
    load.halo_cells = {static_cast<Index>(halos[p].first.size()), static_cast<Index>(halos[p].second.size())};
    for (const auto* layer : {&halos[p].first, &halos[p].second})
      for (const Index h : *layer)
        if (seen_part[part[h]] != p) {
          seen_part[part[h]] = p;
          ++load.neighbour_parts;
        }
  }
  return d;
}

std::vector<HaloLayers> halo_layers(const Mesh& mesh, std::span<const int> part, int parts) {
  std::vector<HaloLayers> halos(static_cast<std::size_t>(parts));
  // First layer of each part: the other side of its cut faces.
  for (Index f = 0; f < mesh.interior_face_count; ++f) {
    const Index a = mesh.face_owner[f], b = mesh.face_neighbour[f];
    if (part[a] == part[b]) continue;
    halos[part[a]].first.push_back(b);
    halos[part[b]].first.push_back(a);
  }
  // Second layer: face neighbours of the first that are neither owned nor in the first.
  // `stamp` marks, for the part at hand, the cells already taken (reused across parts).
  std::vector<int> stamp(static_cast<std::size_t>(mesh.cell_count()), -1);
  for (int p = 0; p < parts; ++p) {
    std::vector<Index>& first = halos[p].first;
    std::sort(first.begin(), first.end());
    first.erase(std::unique(first.begin(), first.end()), first.end());
    for (const Index h : first) stamp[h] = p;
    std::vector<Index>& second = halos[p].second;
    for (const Index h : first)
      for (Index e = mesh.cell_face_offset[h]; e < mesh.cell_face_offset[h + 1]; ++e) {
        const Index n = face_neighbour_of(mesh, mesh.cell_face[e], h);
        if (n < 0 || part[n] == p || stamp[n] == p) continue;
        stamp[n] = p;
        second.push_back(n);
      }
    std::sort(second.begin(), second.end());
  }
  return halos;
}

namespace {

// The global indices in `take` (ascending) as local ones: local[global] = position, -1 elsewhere.
std::vector<Index> local_numbers(std::size_t global_count, const std::vector<Index>& take) {
  std::vector<Index> local(global_count, -1);
  for (std::size_t i = 0; i < take.size(); ++i) local[take[i]] = static_cast<Index>(i);
  return local;
}

// Copies a CSR list (offset, items) for the chosen rows, items mapped through `map`.
void copy_csr(const std::vector<Index>& offset, const std::vector<Index>& items, const std::vector<Index>& rows,
              const std::vector<Index>& map, std::vector<Index>& new_offset, std::vector<Index>& new_items) {
  new_offset.assign(1, 0);
  for (const Index r : rows) {
    for (Index e = offset[r]; e < offset[r + 1]; ++e) new_items.push_back(map[items[e]]);
    new_offset.push_back(static_cast<Index>(new_items.size()));
  }
}

}  // namespace

MeshPart extract_part(const Mesh& g, std::span<const int> part, int parts, int rank) {
  if (static_cast<Index>(part.size()) != g.cell_count() || rank < 0 || rank >= parts)
    throw std::invalid_argument("extract_part: part " + std::to_string(rank) + " of " + std::to_string(parts) +
                                " for " + std::to_string(part.size()) + " cell parts of a mesh of " +
                                std::to_string(g.cell_count()) + " cells");
  const std::vector<HaloLayers> halos = halo_layers(g, part, parts);
  MeshPart m;
  // Cells: owned and both layers, ascending; `complete` marks those whose faces are all held.
  std::vector<char> complete(static_cast<std::size_t>(g.cell_count()), 0);
  for (Index c = 0; c < g.cell_count(); ++c)
    if (part[c] == rank) complete[c] = 1;
  for (const Index h : halos[rank].first) complete[h] = 1;
  m.global_cell = halos[rank].first;
  m.global_cell.insert(m.global_cell.end(), halos[rank].second.begin(), halos[rank].second.end());
  for (Index c = 0; c < g.cell_count(); ++c)
    if (part[c] == rank) m.global_cell.push_back(c);
  std::sort(m.global_cell.begin(), m.global_cell.end());
  const std::vector<Index> local_cell = local_numbers(static_cast<std::size_t>(g.cell_count()), m.global_cell);
  // Faces of the complete cells, ascending (interior faces stay first, patches stay in order).
  for (Index f = 0; f < g.face_count(); ++f) {
    const Index n = g.face_neighbour[f];
    if (complete[g.face_owner[f]] || (n >= 0 && complete[n])) m.global_face.push_back(f);
  }
  const std::vector<Index> local_face = local_numbers(static_cast<std::size_t>(g.face_count()), m.global_face);
  // Nodes of the held cells, ascending.
  std::vector<char> node_used(static_cast<std::size_t>(g.node_count()), 0);
  for (const Index c : m.global_cell)
    for (Index e = g.cell_node_offset[c]; e < g.cell_node_offset[c + 1]; ++e) node_used[g.cell_node[e]] = 1;
  for (Index v = 0; v < g.node_count(); ++v)
    if (node_used[v]) m.global_node.push_back(v);
  const std::vector<Index> local_node = local_numbers(static_cast<std::size_t>(g.node_count()), m.global_node);

  Mesh& l = m.mesh;
  for (const Index v : m.global_node) l.node_position.push_back(g.node_position[v]);
  for (const Index c : m.global_cell) {
    l.cell_type.push_back(g.cell_type[c]);
    l.cell_volume.push_back(g.cell_volume[c]);
    l.cell_centroid.push_back(g.cell_centroid[c]);
    m.owned.push_back(part[c] == rank ? 1 : 0);
  }
  copy_csr(g.cell_node_offset, g.cell_node, m.global_cell, local_node, l.cell_node_offset, l.cell_node);
  for (const Index f : m.global_face) {
    if (f < g.interior_face_count) ++l.interior_face_count;
    l.face_owner.push_back(local_cell[g.face_owner[f]]);
    l.face_neighbour.push_back(g.face_neighbour[f] >= 0 ? local_cell[g.face_neighbour[f]] : -1);
    l.face_area_vector.push_back(g.face_area_vector[f]);
    l.face_centroid.push_back(g.face_centroid[f]);
  }
  copy_csr(g.face_node_offset, g.face_node, m.global_face, local_node, l.face_node_offset, l.face_node);
  // Each cell's held faces, in the global order of its face list.
  l.cell_face_offset.assign(1, 0);
  for (const Index c : m.global_cell) {
    for (Index e = g.cell_face_offset[c]; e < g.cell_face_offset[c + 1]; ++e)
      if (const Index f = local_face[g.cell_face[e]]; f >= 0) l.cell_face.push_back(f);
    l.cell_face_offset.push_back(static_cast<Index>(l.cell_face.size()));
  }
  // Zones and patches: the held part of each range (contiguous, as the order is kept).
  const auto local_range = [](const std::vector<Index>& held, Index first, Index count) {
    const auto lo = std::lower_bound(held.begin(), held.end(), first);
    const auto hi = std::lower_bound(held.begin(), held.end(), first + count);
    return std::pair<Index, Index>(static_cast<Index>(lo - held.begin()), static_cast<Index>(hi - lo));
  };
  for (const Zone& z : g.zones) {
    const auto [first, count] = local_range(m.global_cell, z.first_cell, z.cell_count);
    l.zones.push_back({z.name, first, count});
  }
  for (const Patch& p : g.patches) {
    const auto [first, count] = local_range(m.global_face, p.first_face, p.face_count);
    l.patches.push_back({p.name, p.kind, first, count});
  }
  // The exchange: halo cells by owner, and own cells in each other part's halo.
  m.receive.resize(static_cast<std::size_t>(parts));
  m.send.resize(static_cast<std::size_t>(parts));
  for (Index i = 0; i < l.cell_count(); ++i)
    if (!m.owned[i]) m.receive[part[m.global_cell[i]]].push_back(i);
  for (int q = 0; q < parts; ++q) {
    if (q == rank) continue;
    std::vector<Index> theirs = halos[q].first;
    theirs.insert(theirs.end(), halos[q].second.begin(), halos[q].second.end());
    std::sort(theirs.begin(), theirs.end());
    for (const Index c : theirs)
      if (part[c] == rank) m.send[q].push_back(local_cell[c]);
  }
  return m;
}

}  // namespace cfd
