// METIS partitions of the cell graph and their halo counts (cfd/partition.hpp), checked against
// counts that follow from the box's geometry and against a random partition's cut.
#include "cfd/partition.hpp"

#include "test_support/box_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace cfd {
namespace {

// A box of 8 x 4 x 4 hexahedra cut at x = 0.5 into two parts of 4 x 4 x 4.
TEST(Partition, HalvesOfABoxHaveOneFaceLayerOfHaloEachWay) {
  const Mesh mesh = build_mesh(box_hexahedra(8, 4, 4, Vec3(0, 0, 0), Vec3(1, 0.5, 0.5)));
  std::vector<int> part(static_cast<std::size_t>(mesh.cell_count()));
  for (Index c = 0; c < mesh.cell_count(); ++c) part[c] = mesh.cell_centroid[c].x() < 0.5 ? 0 : 1;
  const Decomposition d = describe_decomposition(mesh, part, 2);
  EXPECT_EQ(d.cut_faces, 16);  // the 4 x 4 faces of the plane x = 0.5
  for (const PartLoad& p : d.parts) {
    EXPECT_EQ(p.owned_cells, 64);
    EXPECT_EQ(p.halo_cells[0], 16);  // the other half's first slab
    EXPECT_EQ(p.halo_cells[1], 16);  // and its second
    EXPECT_EQ(p.neighbour_parts, 1);
    EXPECT_EQ(p.interface_faces, 0);
  }
}

// Four slabs along x: the inner ones see two neighbours, and a slab one cell thick has its
// second halo layer in the parts beyond its neighbours.
TEST(Partition, ThinSlabsReachTheirSecondLayerInTheNextPartButOne) {
  const Mesh mesh = build_mesh(box_hexahedra(4, 3, 2, Vec3(0, 0, 0), Vec3(4, 3, 2)));
  std::vector<int> part(static_cast<std::size_t>(mesh.cell_count()));
  for (Index c = 0; c < mesh.cell_count(); ++c) part[c] = static_cast<int>(mesh.cell_centroid[c].x());
  const Decomposition d = describe_decomposition(mesh, part, 4);
  EXPECT_EQ(d.cut_faces, 3 * 6);
  const std::array<Index, 4> first{6, 12, 12, 6}, second{6, 6, 6, 6};
  const std::array<int, 4> neighbours{2, 3, 3, 2};  // two layers reach two parts each way
  for (int p = 0; p < 4; ++p) {
    EXPECT_EQ(d.parts[p].halo_cells[0], first[p]) << "part " << p;
    EXPECT_EQ(d.parts[p].halo_cells[1], second[p]) << "part " << p;
    EXPECT_EQ(d.parts[p].neighbour_parts, neighbours[p]) << "part " << p;
  }
}

TEST(Partition, MetisBalancesTheCellsAndCutsFarFewerFacesThanChance) {
  const Mesh mesh = build_mesh(box_tetrahedra(12, 12, 12, Vec3(0, 0, 0), Vec3(1, 1, 1)));
  for (int parts : {2, 3, 4, 7}) {
    const std::vector<int> part = partition_cells(mesh, parts);
    ASSERT_EQ(static_cast<Index>(part.size()), mesh.cell_count());
    const Decomposition d = describe_decomposition(mesh, part, parts);
    const double mean = static_cast<double>(mesh.cell_count()) / parts;
    for (const PartLoad& p : d.parts) {
      EXPECT_GT(p.owned_cells, 0);
      EXPECT_LE(p.owned_cells, 1.05 * mean) << parts << " parts";  // METIS's default tolerance is 3 %
    }
    // A random assignment cuts a face with probability 1 - 1/parts.
    const double random_cut = (1.0 - 1.0 / parts) * mesh.interior_face_count;
    EXPECT_LT(d.cut_faces, 0.15 * random_cut) << parts << " parts";
    EXPECT_EQ(partition_cells(mesh, parts), part) << "METIS gave another partition on a second call";
  }
}

// The solver's decomposed runs need parts of whole blocks of consecutive cells (cfd/solver.hpp):
// every block lies in one part, the parts balance within a block of the mean, and the cut stays
// well below chance (the blocks of the reverse Cuthill-McKee order are compact slabs).
TEST(Partition, BlockPartitionsKeepEveryBlockWholeAndBalanceWithinABlock) {
  const Mesh mesh = build_mesh(box_tetrahedra(12, 12, 12, Vec3(0, 0, 0), Vec3(1, 1, 1)));  // 10368 cells
  const Index block = 256;
  for (int parts : {2, 3, 4, 7}) {
    const std::vector<int> part = partition_cell_blocks(mesh, parts, block);
    ASSERT_EQ(static_cast<Index>(part.size()), mesh.cell_count());
    for (Index c = 0; c < mesh.cell_count(); ++c)
      ASSERT_EQ(part[c], part[c / block * block]) << "cell " << c << " left its block, " << parts << " parts";
    const Decomposition d = describe_decomposition(mesh, part, parts);
    const double mean = static_cast<double>(mesh.cell_count()) / parts;
    for (const PartLoad& p : d.parts) {
      EXPECT_GT(p.owned_cells, 0);
      EXPECT_LE(p.owned_cells, mean + block) << parts << " parts";
    }
    const double random_cut = (1.0 - 1.0 / parts) * mesh.interior_face_count;
    EXPECT_LT(d.cut_faces, 0.3 * random_cut) << parts << " parts";
    EXPECT_EQ(partition_cell_blocks(mesh, parts, block), part) << "METIS gave another partition on a second call";
  }
  EXPECT_THROW(partition_cell_blocks(mesh, 42, block), std::invalid_argument);  // 10368 cells: 41 blocks, the last short
  EXPECT_THROW(partition_cell_blocks(mesh, 2, 0), std::invalid_argument);
}

TEST(Partition, CellsOnSlidingInterfacesWeighMoreAndTheWeightsBalance) {
  BoxPatches patches = box_sides(BoundaryKind::slip_wall);
  patches[static_cast<int>(BoxSide::x_min)] = {"interface_x", BoundaryKind::interface};
  const Mesh mesh = build_mesh(box_hexahedra(16, 4, 4, Vec3(0, 0, 0), Vec3(4, 1, 1), patches));
  const PartitionWeights weights{1, 9};
  const std::vector<int> part = partition_cells(mesh, 2, weights);
  const Decomposition d = describe_decomposition(mesh, part, 2, weights);
  const std::int64_t total = d.parts[0].weight + d.parts[1].weight;
  EXPECT_EQ(total, mesh.cell_count() + 9 * 16);  // 16 cells touch the x_min side
  EXPECT_EQ(d.parts[0].interface_faces + d.parts[1].interface_faces, 16);
  for (const PartLoad& p : d.parts) EXPECT_LE(p.weight, 1.05 * total / 2.0);
  // Balanced by weight, not by count: the part with the interface owns fewer cells.
  const PartLoad& heavy = d.parts[0].interface_faces > 0 ? d.parts[0] : d.parts[1];
  EXPECT_LT(heavy.owned_cells, mesh.cell_count() / 2);
}

TEST(Partition, ImpossiblePartCountsAreRefused) {
  const Mesh mesh = build_mesh(box_hexahedra(2, 1, 1, Vec3(0, 0, 0), Vec3(1, 1, 1)));
  EXPECT_THROW(partition_cells(mesh, 0), std::invalid_argument);
  EXPECT_THROW(partition_cells(mesh, 3), std::invalid_argument);
  EXPECT_EQ(partition_cells(mesh, 1), std::vector<int>(2, 0));
}

// Every rank's part of a decomposed two-zone mesh (test_support/box_mesh.hpp): what it owns covers the mesh once; its owned and
// first-layer cells have all their faces, in the global order, with the global geometry bit for
// bit; zones and patches hold the same cells and faces; what one rank receives from another is
// exactly what that one sends.
TEST(Partition, EachRanksPartHoldsItsCellsWholeInTheGlobalOrderAndTheExchangesMatch) {
  const Mesh g = two_zone_box_mesh();
  for (int parts : {1, 2, 3, 4}) {
    const std::vector<int> part = partition_cells(g, parts);
    const std::vector<HaloLayers> halos = halo_layers(g, part, parts);
    std::vector<MeshPart> ranks;
    for (int r = 0; r < parts; ++r) ranks.push_back(extract_part(g, part, parts, r));
    std::vector<int> owners(static_cast<std::size_t>(g.cell_count()), 0);
    for (int r = 0; r < parts; ++r) {
      const MeshPart& m = ranks[r];
      const Mesh& l = m.mesh;
      std::vector<char> first(static_cast<std::size_t>(g.cell_count()), 0);
      for (const Index h : halos[r].first) first[h] = 1;
      for (Index i = 0; i < l.cell_count(); ++i) {
        const Index c = m.global_cell[i];
        ASSERT_EQ(m.owned[i] != 0, part[c] == r);
        if (m.owned[i]) ++owners[c];
        EXPECT_EQ(l.cell_volume[i], g.cell_volume[c]);
        EXPECT_EQ(l.cell_centroid[i], g.cell_centroid[c]);
        for (std::size_t z = 0; z < g.zones.size(); ++z) {
          const bool local_in = i >= l.zones[z].first_cell && i < l.zones[z].first_cell + l.zones[z].cell_count;
          const bool global_in = c >= g.zones[z].first_cell && c < g.zones[z].first_cell + g.zones[z].cell_count;
          EXPECT_EQ(local_in, global_in) << "cell " << c << " zone " << g.zones[z].name;
        }
        if (!m.owned[i] && !first[c]) continue;  // the second layer holds only some faces
        std::vector<Index> faces, expected(g.cell_face.begin() + g.cell_face_offset[c],
                                           g.cell_face.begin() + g.cell_face_offset[c + 1]);
        for (Index e = l.cell_face_offset[i]; e < l.cell_face_offset[i + 1]; ++e) {
          const Index f = l.cell_face[e], gf = m.global_face[f];
          faces.push_back(gf);
          EXPECT_EQ(l.face_area_vector[f], g.face_area_vector[gf]);
          EXPECT_EQ(m.global_cell[l.face_owner[f]], g.face_owner[gf]);
          EXPECT_EQ(l.face_neighbour[f] < 0 ? -1 : m.global_cell[l.face_neighbour[f]], g.face_neighbour[gf]);
        }
        EXPECT_EQ(faces, expected) << "rank " << r << " of " << parts << ", cell " << c;
      }
      for (std::size_t p = 0; p < g.patches.size(); ++p)
        for (Index f = l.patches[p].first_face; f < l.patches[p].first_face + l.patches[p].face_count; ++f) {
          const Index gf = m.global_face[f];
          EXPECT_TRUE(gf >= g.patches[p].first_face && gf < g.patches[p].first_face + g.patches[p].face_count);
        }
      for (int q = 0; q < parts; ++q) {
        std::vector<Index> received, sent;
        for (const Index i : m.receive[q]) received.push_back(m.global_cell[i]);
        for (const Index i : ranks[q].send[r]) sent.push_back(ranks[q].global_cell[i]);
        EXPECT_EQ(received, sent) << "rank " << r << " receives from " << q;
      }
    }
    EXPECT_EQ(std::count(owners.begin(), owners.end(), 1), g.cell_count()) << parts << " parts";
  }
}

}  // namespace
}  // namespace cfd
