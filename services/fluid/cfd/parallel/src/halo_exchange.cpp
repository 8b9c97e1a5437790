// The halo exchange; see cfd/halo_exchange.hpp.

#include "cfd/halo_exchange.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cfd {
namespace {

constexpr int halo_tag = 71;  // one exchange at a time per communicator: a fixed tag suffices

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("HaloExchange: ") + what + " failed");
}

}  // namespace

HaloExchange::HaloExchange(MPI_Comm comm, const MeshPart& part, int width) : comm_(comm), width_(width) {
  int size = 0;
  check(MPI_Comm_size(comm, &size), "MPI_Comm_size");
  if (static_cast<int>(part.send.size()) != size || static_cast<int>(part.receive.size()) != size)
    throw std::invalid_argument("HaloExchange: a part of " + std::to_string(part.send.size()) +
                                " parts on a communicator of " + std::to_string(size) + " ranks");
  for (int q = 0; q < size; ++q) {
    if (part.send[q].empty() && part.receive[q].empty()) continue;
    Neighbour n{q, &part.send[q], &part.receive[q], {}, {}};
    n.send_buffer.resize(part.send[q].size() * static_cast<std::size_t>(width));
    n.receive_buffer.resize(part.receive[q].size() * static_cast<std::size_t>(width));
    neighbours_.push_back(std::move(n));
  }
  requests_.reserve(2 * neighbours_.size());
}

HaloExchange::~HaloExchange() {
  if (under_way_) MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
}

void HaloExchange::start(std::span<double> values) {
  if (under_way_) throw std::logic_error("HaloExchange::start: the previous exchange has not finished");
  values_ = values;
  requests_.clear();
  const auto w = static_cast<std::size_t>(width_);
  for (Neighbour& n : neighbours_) {
    if (n.receive_buffer.empty()) continue;
    requests_.emplace_back();
    check(MPI_Irecv(n.receive_buffer.data(), static_cast<int>(n.receive_buffer.size()), MPI_DOUBLE, n.rank, halo_tag,
                    comm_, &requests_.back()),
          "MPI_Irecv");
  }
  for (Neighbour& n : neighbours_) {
    if (n.send_buffer.empty()) continue;
    for (std::size_t i = 0; i < n.send->size(); ++i)
      std::copy_n(values.begin() + static_cast<std::ptrdiff_t>((*n.send)[i] * w), w, n.send_buffer.begin() + static_cast<std::ptrdiff_t>(i * w));
    requests_.emplace_back();
    check(MPI_Isend(n.send_buffer.data(), static_cast<int>(n.send_buffer.size()), MPI_DOUBLE, n.rank, halo_tag, comm_,
                    &requests_.back()),
          "MPI_Isend");
  }
  under_way_ = true;
}

void HaloExchange::finish() {
  if (!under_way_) throw std::logic_error("HaloExchange::finish: no exchange under way");
  check(MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  under_way_ = false;
  const auto w = static_cast<std::size_t>(width_);
  for (const Neighbour& n : neighbours_)
    for (std::size_t i = 0; i < n.receive->size(); ++i)
      std::copy_n(n.receive_buffer.begin() + static_cast<std::ptrdiff_t>(i * w), w,
                  values_.begin() + static_cast<std::ptrdiff_t>((*n.receive)[i] * w));
}

std::size_t HaloExchange::bytes_sent_per_exchange() const {
  std::size_t bytes = 0;
  for (const Neighbour& n : neighbours_) bytes += n.send_buffer.size() * sizeof(double);
  return bytes;
}

}  // namespace cfd
