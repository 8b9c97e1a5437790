// The Euler solver over real MPI ranks (issue 11 item 1): a box with far-field ends and slip
// walls, a pressure pulse in a wind, the mesh moving rigidly; every rank runs the decomposed
// solver on its part and, beside it, the undecomposed solver on the whole mesh (the second
// implementation the bits are checked against). Each step's residual history, the loads of a
// wall and the final flow gathered in the global cell order must equal the undecomposed
// solver's bit for bit, for the explicit march (local and global pseudo time steps) and for
// LU-SGS, on as many ranks as the test runs on (tests/parallel/CMakeLists.txt: 1 to 4). And the
// same on the sliding suite's box of spinning rotor zones (issue 11 item 2), whose overlap
// pieces join cells of different ranks.
#include "cfd/decomposed_solver.hpp"
#include "cfd/gmsh_reader.hpp"
#include "cfd/multi_zone.hpp"
#include "cfd/sliding_interface.hpp"
#include "test_support/box_mesh.hpp"

#include "mpi_ranks.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <stdexcept>

namespace cfd {
namespace {

using test::rank;
using test::ranks;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// 1440 tetrahedra (renumbered by reverse Cuthill-McKee, as every mesh is): 23 blocks of 64.
Mesh wind_tunnel() {
  BoxPatches patches = box_sides(BoundaryKind::slip_wall);
  patches[static_cast<std::size_t>(BoxSide::x_min)] = {"inlet", BoundaryKind::far_field};
  patches[static_cast<std::size_t>(BoxSide::x_max)] = {"outlet", BoundaryKind::far_field};
  return build_mesh(box_tetrahedra(8, 6, 5, Vec3(-1.0, -0.6, -0.5), Vec3(1.0, 0.6, 0.5), patches));
}

std::size_t patch_named(const Mesh& mesh, const std::string& name) {
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    if (mesh.patches[p].name == name) return p;
  throw std::invalid_argument("no patch " + name);
}

const Primitive wind{1.0, 0.3, 0.05, 0.0, 1.0 / heat_capacity_ratio};

// The wind plus a pulse of pressure and density off the centre, so that the flow is neither
// uniform nor symmetric and every cell's residual differs.
Primitive pulse(const Vec3& x) {
  const double bump = 0.2 * std::exp(-12.0 * (x - Vec3(-0.2, 0.1, 0.05)).squaredNorm());
  Primitive w = wind;
  w[0] += bump;
  w[4] += bump / heat_capacity_ratio;
  return w;
}

void expect_same_report(const IterationReport& serial, const IterationReport& parallel, int step) {
  EXPECT_EQ(serial.iterations, parallel.iterations) << "step " << step;
  EXPECT_EQ(serial.converged, parallel.converged) << "step " << step;
  EXPECT_EQ(bits(serial.first_residual), bits(parallel.first_residual)) << "step " << step << ": "
      << serial.first_residual << " against " << parallel.first_residual;
  EXPECT_EQ(bits(serial.last_residual), bits(parallel.last_residual)) << "step " << step << ": "
      << serial.last_residual << " against " << parallel.last_residual;
}

void expect_same_loads(const PatchLoads& serial, const PatchLoads& parallel, int step) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(bits(serial.force[k]), bits(parallel.force[k])) << "step " << step << ", force " << k;
    EXPECT_EQ(bits(serial.torque[k]), bits(parallel.torque[k])) << "step " << step << ", torque " << k;
  }
}

// Runs `steps` physical steps (or steady blocks of iterations) on both solvers and compares:
// every step's report and the loads of patch `wall`, then the gathered flow.
void expect_same_runs(const Mesh& mesh, Solver& serial, DecomposedSolver& decomposed, const SolverConfig& config,
                      int steps, const std::string& wall_name) {
  const std::size_t wall = patch_named(mesh, wall_name);
  const Vec3 moment_point(0.1, -0.2, 0.3);
  const double reference_pressure = wind[4];
  const Vec3 velocity(0.04, -0.02, 0.01), angular_velocity(0.1, -0.2, 0.15);
  for (Solver* s : {&serial, &decomposed.solver()}) {
    s->set_free_stream(wind);
    s->set_state(pulse);
    s->set_rigid_motion(velocity, angular_velocity);
  }
  const bool steady = config.time_mode == TimeMode::steady;
  for (int step = 0; step < steps; ++step) {
    const IterationReport a = steady ? serial.iterate_steady(4, 1e-6) : serial.step(0.05);
    const IterationReport b = steady ? decomposed.solver().iterate_steady(4, 1e-6) : decomposed.solver().step(0.05);
    expect_same_report(a, b, step);
    expect_same_loads(serial.patch_loads(wall, moment_point, reference_pressure),
                      decomposed.patch_loads(wall, moment_point, reference_pressure), step);
  }
  const std::vector<Conserved> gathered = decomposed.gather_conserved(0);
  if (rank() != 0) {
    EXPECT_TRUE(gathered.empty());
    return;
  }
  ASSERT_EQ(gathered.size(), serial.conserved().size());
  Index differing = 0;
  double moved = 0.0;  // how far the flow went from its start: the test must not pass at rest
  for (Index c = 0; c < mesh.cell_count(); ++c)
    for (int k = 0; k < variable_count; ++k) {
      if (bits(gathered[c][k]) != bits(serial.conserved()[c][k])) ++differing;
      moved = std::max(moved, std::abs(serial.conserved()[c][k] - to_conserved(pulse(mesh.cell_centroid[c]))[k]));
    }
  EXPECT_EQ(differing, 0) << "of " << mesh.cell_count() * variable_count << " values, on " << ranks() << " ranks";
  EXPECT_GT(moved, 1e-3);
}

void expect_decomposed_equals_serial(const SolverConfig& config, int steps) {
  const Mesh mesh = wind_tunnel();
  Solver serial(mesh, config);
  DecomposedSolver decomposed(MPI_COMM_WORLD, mesh, config);
  expect_same_runs(mesh, serial, decomposed, config, steps, "y_min");
}

SolverConfig small_blocks() {
  SolverConfig config;
  config.cell_block_size = 64;  // 23 blocks: parts of several blocks even on 4 ranks
  config.min_inner_iterations = 2;
  config.max_inner_iterations = 6;
  config.inner_residual_drop = 0.2;  // some steps converge before the last iteration
  return config;
}

TEST(DecomposedSolver, ExplicitDualTimeMarchEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.cfl = 1.5;
  config.extrapolate_initial_guess = true;
  expect_decomposed_equals_serial(config, 4);
}

TEST(DecomposedSolver, SteadyMarchWithAGlobalPseudoTimeStepEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.time_mode = TimeMode::steady;
  config.pseudo_time_step = PseudoTimeStep::global;
  config.limiter = LimiterKind::venkatakrishnan;
  expect_decomposed_equals_serial(config, 3);
}

TEST(DecomposedSolver, LusgsDualTimeMarchEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.pseudo_time_solver = PseudoTimeSolver::lusgs;
  config.lusgs.block_size = 32;  // the parts are then whole blocks of lcm(64, 32) = 64 cells
  config.cfl = 30.0;
  expect_decomposed_equals_serial(config, 4);
}

TEST(DecomposedSolver, FirstOrderLusgsSteadyEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.time_mode = TimeMode::steady;
  config.second_order = false;
  config.pseudo_time_solver = PseudoTimeSolver::lusgs;
  config.lusgs.block_size = 128;  // parts of whole 128-cell blocks
  config.cfl = 50.0;
  expect_decomposed_equals_serial(config, 3);
}

// The sliding suite's box (tests/cfd_sliding/rotor_zones.geo): three rotor zones, a coaxial
// pair spinning in opposite senses and one on another axis, inside a closed box.
Mesh rotor_box() {
  PatchKinds kinds{{"outer", BoundaryKind::slip_wall}};
  for (const char* name : {"interface_rotor_0", "interface_rotor_1", "interface_rotor_0_rotor_1", "interface_rotor_2"})
    kinds[name] = BoundaryKind::interface;
  MeshElements elements = mesh_geo_file(CFD_SLIDING_TEST_DIR "/rotor_zones.geo", {{"h", 0.3}, {"hr", 0.15}}, kinds);
  separate_zones_at_interfaces(elements);
  return build_mesh(elements);
}

std::vector<RotatingZone> spinning_zones() {
  return {{"rotor_0", Vec3(-0.4, 0.0, 0.0), Vec3::UnitZ(), 2.0, RotationSense::counter_clockwise},
          {"rotor_1", Vec3(-0.4, 0.0, 0.0), Vec3::UnitZ(), 3.0, RotationSense::clockwise},
          {"rotor_2", Vec3(0.45, 0.0, 0.1), Vec3::UnitY(), 2.5, RotationSense::counter_clockwise}};
}

void expect_decomposed_sliding_equals_serial(const SolverConfig& config, int steps) {
  const Mesh mesh = rotor_box();
  SlidingMesh serial_mesh(Mesh(mesh), spinning_zones());
  SlidingMesh decomposed_mesh(Mesh(mesh), spinning_zones());  // every rank turns its own copy
  Solver serial(serial_mesh, config);
  DecomposedSolver decomposed(MPI_COMM_WORLD, decomposed_mesh, config, PartitionWeights{});
  // The interfaces must cross ranks for the test to mean something: some piece joins cells of
  // two parts.
  if (ranks() > 1) {
    Index crossing = 0;
    for (const OverlapPiece& p : serial_mesh.pieces())
      if (p.cell_b >= 0 && decomposed.cell_part()[p.cell_a] != decomposed.cell_part()[p.cell_b]) ++crossing;
    EXPECT_GT(crossing, 0) << "no overlap piece joins two ranks";
  }
  expect_same_runs(mesh, serial, decomposed, config, steps, "outer");
}

TEST(DecomposedSolver, SpinningZonesExplicitMarchEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.cfl = 1.5;
  expect_decomposed_sliding_equals_serial(config, 3);
}

TEST(DecomposedSolver, SpinningZonesLusgsEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.pseudo_time_solver = PseudoTimeSolver::lusgs;
  config.lusgs.block_size = 64;
  config.cfl = 20.0;
  expect_decomposed_sliding_equals_serial(config, 3);
}

TEST(DecomposedSolver, SpinningZonesFirstOrderEqualsOneRankBitForBit) {
  SolverConfig config = small_blocks();
  config.second_order = false;
  expect_decomposed_sliding_equals_serial(config, 2);
}

// A flow state gathered on rank 0 of `comm`, on every rank of it.
Solver::FlowState broadcast(Solver::FlowState state, Index cells, MPI_Comm comm) {
  state.q.resize(static_cast<std::size_t>(cells));
  state.q_n.resize(static_cast<std::size_t>(cells));
  MPI_Bcast(state.q.data(), cells * variable_count, MPI_DOUBLE, 0, comm);
  MPI_Bcast(state.q_n.data(), cells * variable_count, MPI_DOUBLE, 0, comm);
  double scalars[3] = {state.time, state.previous_dt, static_cast<double>(state.completed_steps)};
  MPI_Bcast(scalars, 3, MPI_DOUBLE, 0, comm);
  int angles = static_cast<int>(state.zone_angles.size());
  MPI_Bcast(&angles, 1, MPI_INT, 0, comm);
  state.zone_angles.resize(static_cast<std::size_t>(angles));
  MPI_Bcast(state.zone_angles.data(), angles, MPI_DOUBLE, 0, comm);
  state.time = scalars[0];
  state.previous_dt = scalars[1];
  state.completed_steps = static_cast<int>(scalars[2]);
  return state;
}

// A checkpoint of a decomposed run restores on another number of ranks and goes on bit for bit
// (issue 11 item 4 at the solver's level): 2 steps on `first_ranks` ranks, the flow state
// gathered, then 2 more on `second_ranks`, against 4 steps of the undecomposed solver.
// make(comm) builds the decomposed solver (and whatever mesh it turns) on a communicator.
template <class MakeSerial, class MakeDecomposed>
void expect_resume_equals_serial(MakeSerial make_serial, MakeDecomposed make_decomposed, const Mesh& mesh,
                                 int first_ranks, int second_ranks) {
  const Vec3 velocity(0.04, -0.02, 0.01), angular_velocity(0.1, -0.2, 0.15);
  auto set_up = [&](Solver& s) {
    s.set_free_stream(wind);
    s.set_state(pulse);
    s.set_rigid_motion(velocity, angular_velocity);
  };
  auto serial_holder = make_serial();
  Solver& serial = serial_holder->solver();
  set_up(serial);
  std::vector<IterationReport> serial_reports;
  for (int step = 0; step < 4; ++step) serial_reports.push_back(serial.step(0.05));

  auto on_first = [&](int ranks_wanted) {
    MPI_Comm comm = MPI_COMM_NULL;
    MPI_Comm_split(MPI_COMM_WORLD, rank() < ranks_wanted ? 0 : MPI_UNDEFINED, rank(), &comm);
    return comm;
  };
  MPI_Comm first_comm = on_first(first_ranks);
  Solver::FlowState checkpoint;
  if (first_comm != MPI_COMM_NULL) {
    auto first = make_decomposed(first_comm);
    set_up(first->decomposed().solver());
    for (int step = 0; step < 2; ++step) expect_same_report(serial_reports[step], first->decomposed().solver().step(0.05), step);
    checkpoint = first->decomposed().flow_state(0);
  }
  checkpoint = broadcast(checkpoint, mesh.cell_count(), MPI_COMM_WORLD);  // world rank 0 is the first run's root
  MPI_Comm second_comm = on_first(second_ranks);
  if (second_comm != MPI_COMM_NULL) {
    auto second = make_decomposed(second_comm);
    set_up(second->decomposed().solver());
    second->decomposed().restore_flow_state(checkpoint);
    for (int step = 2; step < 4; ++step)
      expect_same_report(serial_reports[step], second->decomposed().solver().step(0.05), step);
    const std::vector<Conserved> gathered = second->decomposed().gather_conserved(0);
    if (rank() == 0) {
      Index differing = 0;
      for (Index c = 0; c < mesh.cell_count(); ++c)
        for (int k = 0; k < variable_count; ++k) differing += bits(gathered[c][k]) != bits(serial.conserved()[c][k]);
      EXPECT_EQ(differing, 0) << "checkpointed on " << first_ranks << " ranks, resumed on " << second_ranks;
    }
  }
  for (MPI_Comm* comm : {&first_comm, &second_comm})
    if (*comm != MPI_COMM_NULL) MPI_Comm_free(comm);
}

// Holders that keep a solver's mesh alive beside it.
struct SerialRigid {
  explicit SerialRigid(const Mesh& m, const SolverConfig& c) : s(m, c) {}
  Solver& solver() { return s; }
  Solver s;
};
struct DecomposedRigid {
  DecomposedRigid(MPI_Comm comm, const Mesh& m, const SolverConfig& c) : d(comm, m, c) {}
  DecomposedSolver& decomposed() { return d; }
  DecomposedSolver d;
};
struct SerialSliding {
  SerialSliding(const Mesh& m, const SolverConfig& c) : sliding(Mesh(m), spinning_zones()), s(sliding, c) {}
  Solver& solver() { return s; }
  SlidingMesh sliding;
  Solver s;
};
struct DecomposedSliding {
  DecomposedSliding(MPI_Comm comm, const Mesh& m, const SolverConfig& c)
      : sliding(Mesh(m), spinning_zones()), d(comm, sliding, c) {}
  DecomposedSolver& decomposed() { return d; }
  SlidingMesh sliding;
  DecomposedSolver d;
};

TEST(DecomposedSolver, ACheckpointResumesOnAnotherRankCountBitForBit) {
  const Mesh mesh = wind_tunnel();
  const SolverConfig config = small_blocks();
  const int fewer = std::max(1, ranks() - 1);
  for (const auto& [first, second] : {std::pair{fewer, ranks()}, std::pair{ranks(), fewer}})
    expect_resume_equals_serial([&] { return std::make_unique<SerialRigid>(mesh, config); },
                                [&](MPI_Comm comm) { return std::make_unique<DecomposedRigid>(comm, mesh, config); },
                                mesh, first, second);
}

TEST(DecomposedSolver, ASpinningCheckpointResumesOnAnotherRankCountBitForBit) {
  const Mesh mesh = rotor_box();
  SolverConfig config = small_blocks();
  config.pseudo_time_solver = PseudoTimeSolver::lusgs;
  config.lusgs.block_size = 64;
  config.cfl = 20.0;
  const int fewer = std::max(1, ranks() - 1);
  for (const auto& [first, second] : {std::pair{fewer, ranks()}, std::pair{ranks(), fewer}})
    expect_resume_equals_serial([&] { return std::make_unique<SerialSliding>(mesh, config); },
                                [&](MPI_Comm comm) { return std::make_unique<DecomposedSliding>(comm, mesh, config); },
                                mesh, first, second);
}

TEST(DecomposedSolver, PartsThatSplitABlockAreRefused) {
  // METIS on the cells (not the blocks) cuts through blocks: the solver would then sum and
  // sweep in other blocks than one rank does, and refuses the part.
  if (ranks() == 1) GTEST_SKIP() << "one rank owns every block whole";
  const Mesh mesh = wind_tunnel();
  SolverConfig config = small_blocks();
  const MeshPart part = extract_part(mesh, partition_cells(mesh, ranks()), ranks(), rank());
  MpiRankCoupling coupling(MPI_COMM_WORLD, part);
  SolverPart solver_part;
  solver_part.owned = part.owned;
  solver_part.global_cell = part.global_cell;
  solver_part.global_cell_count = mesh.cell_count();
  solver_part.coupling = &coupling;
  int refused = 0;
  try {
    Solver solver(part.mesh, config, solver_part);
  } catch (const std::invalid_argument&) {
    refused = 1;
  }
  int any = 0;
  MPI_Allreduce(&refused, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(any, 1);
}

TEST(DecomposedSolver, MoreRanksThanBlocksAreRefused) {
  SolverConfig config = small_blocks();
  config.cell_block_size = 1024;  // two blocks of the 1440 cells
  if (ranks() <= 2) GTEST_SKIP() << "two blocks feed two ranks";
  EXPECT_THROW(DecomposedSolver(MPI_COMM_WORLD, wind_tunnel(), config), std::invalid_argument);
}

}  // namespace
}  // namespace cfd
