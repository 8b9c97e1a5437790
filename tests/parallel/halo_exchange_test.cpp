// The halo exchange over real MPI ranks: every rank holds its part of a two-zone mesh decomposed
// by METIS, fills its owned cells with a function of the global cell, and after the exchange
// every halo cell holds exactly its owner's value, for the state's width and the gradients'.
// Runs as many parts as there are ranks (tests/parallel/CMakeLists.txt: 1 to 4).
#include "cfd/halo_exchange.hpp"
#include "test_support/box_mesh.hpp"

#include "mpi_ranks.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>

namespace cfd {
namespace {

using test::rank;
using test::ranks;


// A value no other cell or component shares, irrational in its bits.
double value_of(Index global_cell, int component) {
  return std::sin(0.1 * global_cell + 1.7 * component) + global_cell;
}

void expect_exchange_fills_the_halo(int width) {
  const Mesh g = two_zone_box_mesh();
  const std::vector<int> part = partition_cells(g, ranks());
  const MeshPart p = extract_part(g, part, ranks(), rank());
  std::vector<double> values(static_cast<std::size_t>(p.mesh.cell_count()) * width,
                             std::numeric_limits<double>::quiet_NaN());
  for (Index i = 0; i < p.mesh.cell_count(); ++i)
    if (p.owned[i])
      for (int k = 0; k < width; ++k) values[i * width + k] = value_of(p.global_cell[i], k);
  HaloExchange exchange(MPI_COMM_WORLD, p, width);
  for (int round = 0; round < 3; ++round) {  // the buffers are reused
    exchange.start(values);
    exchange.finish();
  }
  Index halo = 0;
  for (Index i = 0; i < p.mesh.cell_count(); ++i) {
    halo += p.owned[i] ? 0 : 1;
    for (int k = 0; k < width; ++k)
      ASSERT_EQ(values[i * width + k], value_of(p.global_cell[i], k))
          << "rank " << rank() << " of " << ranks() << ", global cell " << p.global_cell[i] << ", component " << k;
  }
  // A rank may hold no halo (METIS may give it a whole zone, which meets the others only at
  // sliding interfaces), but some rank must, or the test would pass by default.
  Index all_halo = 0;
  MPI_Allreduce(&halo, &all_halo, 1, MPI_INT32_T, MPI_SUM, MPI_COMM_WORLD);
  if (ranks() == 1) {
    EXPECT_EQ(all_halo, 0);
  } else {
    EXPECT_GT(all_halo, 0) << "no rank holds a halo";
  }
}

TEST(HaloExchange, HaloCellsGetTheirOwnersStateBitForBit) { expect_exchange_fills_the_halo(5); }
TEST(HaloExchange, HaloCellsGetTheirOwnersGradientsBitForBit) { expect_exchange_fills_the_halo(15); }

TEST(HaloExchange, AnExchangeMustFinishBeforeTheNextStarts) {
  const Mesh g = two_zone_box_mesh();
  const MeshPart p = extract_part(g, partition_cells(g, ranks()), ranks(), rank());
  std::vector<double> values(static_cast<std::size_t>(p.mesh.cell_count()) * 5, 1.0);
  HaloExchange exchange(MPI_COMM_WORLD, p, 5);
  EXPECT_THROW(exchange.finish(), std::logic_error);
  exchange.start(values);
  EXPECT_THROW(exchange.start(values), std::logic_error);
  exchange.finish();
}

}  // namespace
}  // namespace cfd
