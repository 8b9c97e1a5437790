#pragma once
// The resolved flow in a checkpoint (README "Checkpoints"): the solver's state, its BDF2
// history, the zone angles and the step counts, in a binary file beside the checkpoint's JSON
// (<step>.json.flow), so that a resumed flight goes on bit for bit.
//   in/out: cfd::Solver::FlowState (zone angles included) and the flight steps flown

#include "cfd/solver.hpp"

#include <cstdint>
#include <string>

namespace flight::resolved {

struct FlowCheckpoint {
  cfd::Solver::FlowState state;
  std::int64_t flight_steps = 0;  // steps flown since the release (not the spin-up's)
};

// Written, fsynced and renamed into place (flight::write_file_atomically); throws
// std::runtime_error naming the file and the system's reason, and keeps the previous file.
void save_flow_checkpoint(const std::string& path, const FlowCheckpoint& checkpoint);
// Refuses (ConfigError naming the file) a file of another version, cut short, or of a mesh
// with another number of cells or rotating zones than expected.
FlowCheckpoint load_flow_checkpoint(const std::string& path, std::uint64_t cells, std::uint64_t zones);

}  // namespace flight::resolved
