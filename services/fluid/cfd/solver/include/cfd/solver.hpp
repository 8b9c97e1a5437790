#pragma once
// The compressible Euler solver on a fixed mesh, composed of the named parts:
//   physics.hpp    states, pressure, fluxes              (pure functions)
//   roe.hpp        the Riemann solver                    (one face)
//   boundary.hpp   slip wall and Riemann far field       (ghost states)
//   gradients.hpp  limited least-squares gradients       (a cell loop)
//   residual.hpp   MUSCL reconstruction + face fluxes    (a const face loop)
//   dual_time.hpp  BDF2 in physical time, 2-stage RK in pseudo time
// and this class, which owns the arrays and runs the loops.
//
// One pseudo-time stage is four passes, each parallel (OpenMP, static schedule) and each
// writing only its own entries, so results are bit-for-bit the same for any thread count:
//   1. boundary ghosts (boundary faces)       2. limited gradients, MUSCL face states (cells)
//   3. face fluxes (faces)                    4. gather fluxes per cell in the fixed stencil
//                                                order, stage update, primitives, norms
// Sums over cells (residual norms) are taken in fixed blocks of cells, then over the blocks in
// order.
//
// On one rank of a decomposed mesh (issue 11; SolverPart below, cfd/partition.hpp's MeshPart,
// the MPI side in cfd/parallel): the solver holds its owned cells and two halo layers, all in
// the global order. The one exchange per evaluation is of the primitives of both halo layers,
// so that the first layer's gradients and the faces between owned and halo cells are computed
// locally, from the same inputs as on one rank: the same bits. It is started before pass 1;
// passes 1-3 run first over what needs no halo (the owned cells' boundary faces, the owned
// cells with no halo neighbour and no interface face, the faces between those), then, once it
// has arrived, over the rest; pass 4 runs over the owned cells only. Nothing else needs fresh halo values: the LU-SGS sweeps couple
// only cells of one block (block Jacobi between blocks, lusgs.hpp), and a rank owns whole
// blocks. On a sliding mesh the overlap pieces read the interface cells' states and gradients
// from tables gathered from their owners (SlidingMotion, cfd/mesh_motion.hpp). The parts are
// made of whole blocks of cell_block_size cells (and of LU-SGS blocks)
// in the global order, so every sum over cells is the same sum of the same block sums, and
// every LU-SGS block the same sweep, for any number of ranks: results are identical bit for bit.

#include "cfd/dual_time.hpp"
#include "cfd/gradients.hpp"
#include "cfd/limiter.hpp"
#include "cfd/lusgs.hpp"
#include "cfd/mesh.hpp"
#include "cfd/mesh_motion.hpp"
#include "cfd/physics.hpp"
#include "cfd/rank_coupling.hpp"
#include "cfd/residual.hpp"
#include "cfd/sliding_interface.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace cfd {

// How the pseudo-time iterations march: the explicit two-stage Runge-Kutta scheme (dual_time.hpp)
// or the implicit LU-SGS sweeps (lusgs.hpp), which take CFL numbers of 50 and more.
enum class PseudoTimeSolver { runge_kutta, lusgs };

struct SolverConfig {
  TimeMode time_mode = TimeMode::dual_time_bdf2;
  PseudoTimeStep pseudo_time_step = PseudoTimeStep::local;
  PseudoTimeSolver pseudo_time_solver = PseudoTimeSolver::runge_kutta;
  LusgsOptions lusgs;                 // with PseudoTimeSolver::lusgs (local pseudo time steps)
  // Start each physical step's iterations from q^n + (dt/dt_previous)(q^n - q^(n-1)) instead of q^n.
  bool extrapolate_initial_guess = false;
  double cfl = 1.0;                   // pseudo-time CFL number
  int max_inner_iterations = 30;      // per physical step
  int min_inner_iterations = 1;
  double inner_residual_drop = 1e-3;  // stop when the density residual fell by this factor
  bool second_order = true;           // MUSCL reconstruction; false: first order
  LimiterKind limiter = LimiterKind::van_albada_smooth;
  double venkatakrishnan_k = 5.0;
  double smooth_region_switch_k = cfd::smooth_region_switch_k;  // michalak_ollivier_gooch_switched
  // What the gradients see beyond slip walls (residual.hpp). michalak_ollivier_gooch_switched
  // needs tangential (limiter.hpp); mirror is what every run had before it.
  WallGradientGhost wall_gradient_ghost = WallGradientGhost::mirror;
  double entropy_fix = 0.1;           // Harten's delta as a fraction of the sound speed
  // Cells per block of the fixed-order sums over cells (residual norms): the sum of each block
  // is taken in cell order, then the block sums in block order. A decomposed run's parts are
  // whole blocks (decomposition_block_size), which is what keeps its sums those of one rank.
  Index cell_block_size = 2048;
  // Rieper's LMRoe (roe.hpp), with the free stream's Mach number as a slip wall's least z and
  // the physical step's h / dt as every face's: steady spheres converge with it under LU-SGS
  // (CFL 100) at M 0.05 and 0.3 (README, "Resolved CFD").
  bool low_mach_fix = true;
};

// What a physical step (or a steady run) did.
struct IterationReport {
  int iterations = 0;            // pseudo-time iterations (two stages each)
  double first_residual = 0.0;   // RMS of the unsteady density residual, first iteration
  double last_residual = 0.0;    // ... last iteration
  bool converged = false;        // the residual fell by the requested factor
  double interface_update_s = 0.0;  // [s] wall time of this step's sliding-interface update
};

// Pressure force and torque of a patch: sum over its faces of p_w A n (n out of the fluid,
// so the force the fluid exerts on the wall), and sum of (x_f - moment_point) x p_w A n.
struct PatchLoads {
  Vec3 force = Vec3::Zero();   // [rho c^2 L^2]
  Vec3 torque = Vec3::Zero();  // [rho c^2 L^3]
};

// The unit of a decomposition for this configuration [cells]: a part must own whole blocks of
// this many consecutive cells (in the global order) for the solver to give one rank's bits: the
// least common multiple of cell_block_size and, with LU-SGS, its block_size.
Index decomposition_block_size(const SolverConfig& config);

class Solver {
 public:
  // The state starts as the paper's fluid at rest (rho = 1, p = 1/gamma, u = 0), the far-field
  // state likewise. The mesh must outlive the solver.
  Solver(const Mesh& mesh, const SolverConfig& config);
  // The multi-axis sliding mesh (cfd/sliding_interface.hpp): the solver works on
  // sliding.mesh(), and each step() first turns every rotating zone by its omega_i dt and
  // recomputes the interfaces' overlap pieces, the grid speeds and the gradient stencils of the
  // cells that moved or touch an interface (SlidingMotion, cfd/mesh_motion.hpp). The pieces'
  // fluxes are added to their two cells (+ to side A, - to side B). `sliding` must outlive the
  // solver and is changed only through it (or before it is built): set_zone_angular_speeds,
  // restore_flow_state.
  Solver(SlidingMesh& sliding, const SolverConfig& config);
  // One rank's part of a decomposed rigid mesh (cfd/partition.hpp's MeshPart.mesh): the stages
  // update the owned cells and exchange the halo through part.coupling. Throws
  // std::invalid_argument if the part does not own whole blocks of
  // decomposition_block_size(config) cells, and (as for any rigid mesh) if the part mesh has
  // sliding interfaces: those are not decomposed yet.
  Solver(const Mesh& part_mesh, const SolverConfig& config, const SolverPart& part);
  // One rank's part of a decomposed sliding mesh: `sliding` is the whole mesh (every rank holds
  // it; its interfaces are computed whole), part_mesh this rank's part of it, which the solver
  // keeps turned with it (SlidingMotion). The part needs all of SolverPart's fields.
  Solver(Mesh& part_mesh, SlidingMesh& sliding, const SolverConfig& config, const SolverPart& part);

  // The angular speed of each rotating zone of the sliding mesh [rad per time unit], by which
  // the next step() turns it (e.g. the commanded rotor speeds).
  void set_zone_angular_speeds(std::span<const double> angular_speed);

  void set_free_stream(const Primitive& far_field_state) { free_stream_ = far_field_state; }
  const Primitive& free_stream() const { return free_stream_; }
  // Initial condition from the cell centroids.
  void set_state(const std::function<Primitive(const Vec3&)>& state_at);
  void set_conserved(std::span<const Conserved> q);
  // x_dot.n per face [c] (the face's normal speed), zero for a fixed mesh.
  std::span<double> face_grid_speed() { return grid_speed_normal_; }

  // Moving computational domain (the paper's MCD, section 2.2): the whole mesh moves rigidly
  // with the body. The solver works in the mesh's (body) axes with the absolute velocity, so
  // the grid speed of face f is (V + omega x x_f) . n_f, and the rotation of the axes adds
  // the momentum source -omega x (rho u). Velocity V and angular velocity omega are in body
  // axes [c, c/L]; the far-field state (set_free_stream) is in body axes too. Because the mesh
  // never deforms, volumes are constant and the geometric conservation law reduces to
  // sum_f S_f = 0 and sum_f x_f x S_f = 0 per cell, which the planar faces satisfy to
  // round-off: a fluid at rest stays at rest under any motion.
  void set_rigid_motion(const Vec3& velocity, const Vec3& angular_velocity);

  // Re-reads the sliding mesh's geometry (after SlidingMesh::set_angles, say): overlaps,
  // grid speeds, stencils. step() does it itself (after turning the zones), and so does
  // iterate_steady after set_rigid_motion; with a sliding mesh, set_rigid_motion only records
  // the motion for the next refresh.
  void refresh_sliding_geometry();
  // Flux of each overlap piece of the last residual evaluation (out of cell_a), for tests.
  const std::vector<Conserved>& piece_fluxes() const { return motion_->pieces().flux; }

  // Where the last LU-SGS residual lives: the shares of the sum over cells of the squared
  // density residual (the RMS's square, before the mean) by zone (mesh zone order) and by the
  // boundaries a cell touches (a wall first, then an interface, then a far field; the rest are
  // interior). A diagnostic of the inner iterations (fluid_rig --log-steps); none on a
  // decomposed solver, before the first LU-SGS iteration, or after a two-stage march.
  struct ResidualShares {
    std::vector<double> zone;
    double wall = 0.0, interface = 0.0, far_field = 0.0, interior = 0.0;
  };
  std::optional<ResidualShares> residual_shares() const;

  // One physical step of dual time stepping (TimeMode::dual_time_bdf2).
  IterationReport step(double dt);
  // Pseudo-time iterations without a physical term (TimeMode::steady), until the density
  // residual fell by residual_drop or max_iterations ran.
  IterationReport iterate_steady(int max_iterations, double residual_drop);

  // What a restart needs to go on bit for bit (checkpoints): the state, the previous time level
  // of BDF2, the step history and the sliding mesh's zone angles [rad] (none without one).
  struct FlowState {
    std::vector<Conserved> q, q_n;
    double time = 0.0, previous_dt = 0.0;
    int completed_steps = 0;
    std::vector<double> zone_angles;
  };
  FlowState flow_state() const;
  void restore_flow_state(const FlowState& state);

  const std::vector<Conserved>& conserved() const { return q_; }
  Primitive primitive(Index cell) const { return w_[cell]; }
  double time() const { return time_; }
  // The global pseudo time step of the last iteration (PseudoTimeStep::global).
  double last_global_pseudo_time_step() const { return global_dtau_; }

  // Wall pressure loads of a patch, from the face fluxes of the last residual evaluation: of
  // p_w - reference_pressure (the gauge pressure, e.g. against the far field's), one loop over
  // the patch's faces.
  PatchLoads patch_loads(std::size_t patch_index, const Vec3& moment_point, double reference_pressure = 0.0) const;
  // The same of one wall face (patch_loads sums these in face order; a decomposed run gathers
  // them from the ranks and sums them in the global face order).
  PatchLoads face_loads(Index face, const Vec3& moment_point, double reference_pressure = 0.0) const;
  // Wall pressure p_w of boundary face f (from the same fluxes).
  double wall_pressure(Index face) const;

  std::size_t bytes_allocated() const;
  const SolverConfig& config() const { return config_; }
  const Vec3& frame_angular_velocity() const { return frame_angular_velocity_; }

 private:
  // The mesh's motion, made from the stencil as built for the mesh (rigid or sliding).
  using MotionFactory = std::function<std::unique_ptr<MeshMotion>(const CellStencil&)>;
  Solver(const Mesh& mesh, const SolverConfig& config, const MotionFactory& make_motion,
         const SolverPart* part = nullptr);
  // A run of consecutive owned cells [first, end) (local indices) that is the whole of global
  // block `global` of some block size.
  struct CellBlock {
    Index first, end, global;
  };
  // The owned cells cut into the global blocks of block_size cells; throws if a block is not
  // wholly owned.
  std::vector<CellBlock> owned_blocks(Index block_size) const;
  // Second halo layer cells (halo cells with no face to an owned cell): their faces are not all
  // held, so they get no gradient stencil. Empty without a part.
  std::vector<char> second_layer_cells() const;
  void evaluate_fluxes();
  void evaluate_fluxes_overlapping_the_halo();  // decomposed: the same, the exchange in flight
  MovingGeometry moving_geometry();  // the arrays that motion_ keeps up to date
  // Stage `stage` (0 or 1) of one pseudo-time iteration; returns the RMS density residual
  // (of the unsteady residual at the stage's input state).
  double update_cells(int stage, const BackwardDifference& bdf);
  // Net flux out of cell c with the rotating axes' source, and the sum of lambda A over its
  // faces and overlap pieces (from the fluxes of the last evaluation).
  Conserved cell_residual(Index c, double& wave_area) const;
  // RMS over the cells of per_cell(c) (each cell's squared density residual), summed in fixed
  // blocks of cells and then over the blocks in order, so for any thread count; throws if not finite.
  template <class PerCell>
  double rms_over_cells(PerCell&& per_cell);
  // LU-SGS: the right side -V R* and the diagonal of every cell, returning the RMS density
  // residual; then the sweeps and the update of the state.
  double implicit_residual(const BackwardDifference& bdf);
  void implicit_update();
  void update_implicit_cell(Index c);  // the state plus the (halved if need be) LU-SGS step
  IterationReport implicit_march(const BackwardDifference& bdf, int min_iterations, int max_iterations,
                                 double residual_drop);
  void extrapolate_initial_guess(double dt);
  void choose_global_pseudo_time_step();
  IterationReport pseudo_time_march(const BackwardDifference& bdf, int min_iterations, int max_iterations,
                                    double residual_drop);

  const Mesh& mesh_;
  SolverConfig config_;
  // The decomposition: this rank's part (null on one rank), the global cell count, and the
  // owned cells in blocks of config_.cell_block_size (the sums) and of the LU-SGS block size.
  std::optional<SolverPart> part_;
  Index global_cell_count_ = 0;
  std::vector<CellBlock> sum_blocks_;
  std::vector<std::array<Index, 2>> lusgs_blocks_;
  // Decomposed: what an evaluation computes while the halo travels (boundary faces of owned
  // cells; owned cells with no halo neighbour and no interface face, and the faces between
  // them) and what waits for it (the rest), each list ascending.
  struct HaloSplit {
    std::vector<Index> boundary_faces[2], cells[2], faces[2];  // [0] before the halo, [1] after
  };
  HaloSplit halo_split_;
  void split_for_the_halo();
  CellStencil stencil_;
  FaceGeometry geometry_;
  Primitive free_stream_;
  std::vector<double> grid_speed_normal_;
  std::vector<Vec3> face_grid_velocity_;  // x_dot per face [c], for the low-Mach fix's relative Mach number
  Vec3 frame_angular_velocity_ = Vec3::Zero();  // [c/L] rotation of the body axes
  // How the mesh moves: rigidly with the body, or with sliding zones (cfd/mesh_motion.hpp).
  std::unique_ptr<MeshMotion> motion_;
  std::vector<double> inverse_volume_;

  std::vector<Conserved> q_, q_stage0_, q_n_, q_nm1_;
  std::vector<Primitive> w_, boundary_w_;
  std::vector<Primitive> entry_state_;  // MUSCL states per stencil entry
  std::vector<Conserved> face_flux_;
  std::vector<double> face_wave_area_;
  std::vector<double> dtau_;
  std::vector<Conserved> implicit_rhs_, implicit_dq_;  // LU-SGS only
  bool implicit_rhs_current_ = false;  // implicit_rhs_ is the last march's final residual
  std::vector<double> implicit_diagonal_;
  std::vector<double> block_sum_;
  double global_dtau_ = 0.0;
  double time_ = 0.0;
  double previous_dt_ = 0.0;
  double current_dt_ = 0.0;  // the step being solved [L/c], 0 in steady mode (low-Mach fix's cut-off)
  int completed_steps_ = 0;
};

}  // namespace cfd
