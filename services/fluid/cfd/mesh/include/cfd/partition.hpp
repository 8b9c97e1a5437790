#pragma once
// Domain decomposition of the fluid's cells for MPI (issue 11), and what a decomposition costs.
//
// The cells of all zones form one graph, joined by their interior faces (the sliding interfaces
// are not in it: their pairs change every step). METIS's multilevel k-way partitioner (Karypis
// and Kumar 1998; Debian's libmetis) cuts it into parts of equal weight with few cut faces. A
// cell weighs PartitionWeights::cell, plus PartitionWeights::interface_cell when it has a
// sliding-interface face, so that the overlap clipping and the conservative exchange, which
// cost several times a cell's residual, balance too.
//
// A part's halo is what its owned cells' residuals read from other parts: the first layer (the
// face neighbours: the Roe fluxes) and the second (their neighbours: the least-squares
// gradients of the first layer, which MUSCL reconstructs from), so a part that exchanges the
// state of two layers per stage computes everything else itself.
//   in:  a cfd::Mesh (cfd/mesh.hpp), a part count
//   out: a part per cell; per part its owned, halo and interface counts

#include "cfd/mesh.hpp"

#include <array>
#include <span>
#include <vector>

namespace cfd {

struct PartitionWeights {
  int cell = 1;            // [-] a cell's residual
  int interface_cell = 4;  // [-] added for a cell with a sliding-interface face
};

// part[c] in [0, parts) for every cell. METIS runs with a fixed seed, so the same mesh gives the
// same partition on every call. Throws std::invalid_argument for parts < 1 or more parts than
// cells, std::runtime_error if METIS fails.
std::vector<int> partition_cells(const Mesh& mesh, int parts, const PartitionWeights& weights = {});

// The same, but every part made of whole blocks of block_size consecutive cells (in the mesh's
// order; the last block may be shorter): METIS cuts the graph of the blocks (a block weighs the
// sum of its cells' weights, two blocks are joined with the number of faces between them). This
// is what the solver's decomposed runs need to give one rank's bits (cfd/solver.hpp,
// decomposition_block_size): its sums over cells and its LU-SGS sweeps go by such blocks. The
// cells are renumbered for locality (cfd/renumber.hpp), so a block is a compact piece of a zone;
// the price is a coarser balance, within about one block per part. Throws
// std::invalid_argument for block_size < 1, parts < 1 or more parts than blocks.
std::vector<int> partition_cell_blocks(const Mesh& mesh, int parts, Index block_size,
                                       const PartitionWeights& weights = {});

struct PartLoad {
  Index owned_cells = 0;
  std::array<Index, 2> halo_cells{0, 0};  // other parts' cells within one face, and in the second layer
  Index interface_faces = 0;              // sliding-interface faces of its owned cells
  int neighbour_parts = 0;                // parts that own some of its two halo layers
  std::int64_t weight = 0;                // [-] PartitionWeights summed over its owned cells
};

struct Decomposition {
  std::vector<PartLoad> parts;
  Index cut_faces = 0;  // interior faces whose two cells lie in different parts
};

// Counts of a given decomposition (part.size() == cell_count, values in [0, parts)).
Decomposition describe_decomposition(const Mesh& mesh, std::span<const int> part, int parts,
                                     const PartitionWeights& weights = {});

// The two halo layers of every part, each ascending in global cell index.
struct HaloLayers {
  std::vector<Index> first, second;
};
std::vector<HaloLayers> halo_layers(const Mesh& mesh, std::span<const int> part, int parts);

// What one rank holds of a decomposed mesh: its owned cells and their two halo layers as a
// cfd::Mesh of its own. Everything keeps the global mesh's order: cells, faces and nodes are
// the global ones that it holds, ascending in global index, so that zones stay contiguous (a
// rotor zone turns its halo cells too), every cell's faces come in the global order (each
// residual sums its faces as one rank would: the same bits), and geometry is copied, not
// recomputed. It holds every face of its owned and first-layer cells (so the first layer's
// gradients are complete) and, of the second layer's cells, only the faces they share with the
// first; the second layer's own residuals are therefore meaningless and are never used: the
// exchange overwrites both halo layers with their owners' values.
struct MeshPart {
  Mesh mesh;
  std::vector<Index> global_cell, global_face, global_node;  // local index -> global index
  std::vector<char> owned;                                  // per local cell: 1 owned, 0 halo
  // Per other part q (empty where nothing is exchanged), local cell indices ascending in global
  // index: the halo cells q owns (received), and this part's owned cells in q's halo (sent).
  std::vector<std::vector<Index>> receive, send;
};
MeshPart extract_part(const Mesh& mesh, std::span<const int> part, int parts, int rank);

}  // namespace cfd
