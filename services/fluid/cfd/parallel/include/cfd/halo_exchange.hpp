#pragma once
// The halo exchange of a decomposed mesh (issue 11): each rank sends the values of its owned
// cells that other ranks hold as halo, and receives its halo cells' values from their owners,
// with non-blocking point-to-point messages (MPI_Isend / MPI_Irecv), one per neighbour and
// direction. start() posts them and returns, so the caller can work on cells that need no halo
// while they travel; finish() waits and unpacks. Values travel as bits: a halo cell ends with
// exactly its owner's value.
//   in:  cfd::MeshPart's send and receive lists (cfd/partition.hpp), an MPI communicator whose
//        rank r holds part r
//   out: the halo entries of a per-cell array of `width` doubles per cell

#include "cfd/partition.hpp"

#include <mpi.h>

#include <span>
#include <vector>

namespace cfd {

class HaloExchange {
 public:
  // width: doubles per cell (5 for the conserved state, 15 for its gradients).
  HaloExchange(MPI_Comm comm, const MeshPart& part, int width);
  ~HaloExchange();
  HaloExchange(const HaloExchange&) = delete;
  HaloExchange& operator=(const HaloExchange&) = delete;

  // values: width doubles per local cell, cell-major. Owned entries are read at start(); halo
  // entries are written by finish(). Between the two, `values` must stay alive and its owned
  // entries unchanged. Throws std::logic_error if an exchange is already under way.
  void start(std::span<double> values);
  void finish();

  int neighbour_count() const { return static_cast<int>(neighbours_.size()); }
  std::size_t bytes_sent_per_exchange() const;

 private:
  struct Neighbour {
    int rank;
    const std::vector<Index>* send;     // local cells, ascending global index
    const std::vector<Index>* receive;  // local cells, ascending global index
    std::vector<double> send_buffer, receive_buffer;
  };
  MPI_Comm comm_;
  int width_;
  std::vector<Neighbour> neighbours_;
  std::vector<MPI_Request> requests_;
  std::span<double> values_;
  bool under_way_ = false;
};

}  // namespace cfd
