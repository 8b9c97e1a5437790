#pragma once
// One rank's share of a decomposed mesh (issue 11) as the solver sees it, and what couples the
// ranks, behind an interface so that the solver does not depend on MPI (cfd/parallel implements
// it with cfd::HaloExchange and collectives; cfd/decomposed_solver.hpp).

#include "cfd/mesh.hpp"

#include <span>
#include <vector>

namespace cfd {

// Every call is collective: all ranks make it, in the same order.
class RankCoupling {
 public:
  virtual ~RankCoupling() = default;
  // The halo cells' entries of `values` (width doubles per local cell) set to their owners':
  // start_halo sends the owned entries and returns (they must not change until finish_halo),
  // finish_halo waits and writes the halo entries; work that needs no halo goes between.
  virtual void start_halo(std::span<double> values, int width) = 0;
  virtual void finish_halo() = 0;
  void exchange_halo(std::span<double> values, int width) {
    start_halo(values, width);
    finish_halo();
  }
  // Every entry replaced by its sum over the ranks (the solver gives each entry nonzero on one
  // rank only, so the sum is that value, exactly).
  virtual void sum_over_ranks(std::span<double> values) = 0;
  virtual double min_over_ranks(double value) = 0;
  // Every rank's `mine`, concatenated in rank order (sizes may differ).
  virtual std::vector<double> all_gather(std::span<const double> mine) = 0;
};

// One rank's share of a decomposed mesh (cfd/partition.hpp's MeshPart): per local cell whether
// this rank owns it and its global index (ascending: the global order is kept), and the global
// mesh's cell count. With a sliding mesh also the local faces' and nodes' global indices, the
// rank that owns every global cell, and this rank. The spans and the coupling must outlive the
// solver.
struct SolverPart {
  std::span<const char> owned;
  std::span<const Index> global_cell;
  Index global_cell_count = 0;
  RankCoupling* coupling = nullptr;
  std::span<const Index> global_face, global_node;  // sliding meshes only
  std::span<const int> cell_part;                   // per global cell (sliding meshes only)
  int rank = 0;
};

}  // namespace cfd
