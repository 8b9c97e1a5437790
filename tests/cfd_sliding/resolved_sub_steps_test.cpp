// Rotor angle per fluid step (issue 10 item 4): the resolved flow splits a bus step into n equal
// fluid sub-steps. Checked against the unsplit flow (max_rotor_angle_deg 0) stepped by hand
// through the same sequence of small steps, on flight_mesh's zone files of the isolated rotor
// at test sizes: bit for bit, since both make the same calls of cfd::Solver::step with the same
// dt (the split computes dt_s / n as the caller does, and the solver cannot tell who called).
// Also: the sub-step rule, a checkpoint taken between steps of different n, and 1 against 2
// threads.
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "resolved/flow_checkpoint.hpp"
#include "resolved/resolved_flow.hpp"
#include "tiny_rotor_mesh.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace {

using flight::resolved::ResolvedFlow;
using flight::resolved::ResolvedOptions;

struct Rig {
  flight::Vehicle vehicle = flight::load_vehicle(tiny_rotor_vehicle_file, flight::RotorCountRule::one_to_eight);
  flight::Scenario scenario = flight::load_scenario(FLIGHT_SCENARIOS_DIR "/hover.json");
  ResolvedOptions options;
  explicit Rig(const std::string& mesh_dir, double max_angle_deg) {
    options.mesh_dir = mesh_dir;
    options.spin_up_s = 0.0;
    options.inner_iterations = 2;
    options.max_rotor_angle_deg = max_angle_deg;
  }
};

// The bus steps' rotor speeds [rad/s] and what 3 degrees per fluid step makes of them at 1 ms:
// 222 rad/s turns 12.72 degrees, so 5; 100 rad/s turns 5.73 degrees (2 by the angle), but after
// sub-steps of dt/5 the step-ratio rule asks dt/(2 dt/5) = 2.5, so 3; 160 rad/s turns 9.17
// degrees, so 4.
const std::vector<double> bus_speeds{222.0, 222.0, 100.0, 160.0};
const std::vector<int> expected_sub_steps{5, 5, 3, 4};

flight::resolved::FlowCheckpoint state_of(const ResolvedFlow& flow, const std::string& path) {
  flow.save(path);
  return flight::resolved::load_flow_checkpoint(path, flow.cell_count(), 1);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same_flow(const flight::resolved::FlowCheckpoint& a, const flight::resolved::FlowCheckpoint& b) {
  EXPECT_TRUE(same_bits(a.state.q, b.state.q));
  EXPECT_TRUE(same_bits(a.state.q_n, b.state.q_n));
  EXPECT_TRUE(same_bits(a.state.zone_angles, b.state.zone_angles));
  EXPECT_EQ(a.state.time, b.state.time);
  EXPECT_EQ(a.state.previous_dt, b.state.previous_dt);
  EXPECT_EQ(a.state.completed_steps, b.state.completed_steps);
}

TEST(FluidSubSteps, KeepEveryRotorWithinTheAngleAndTheStepRatioAtMostTwo) {
  using flight::resolved::fluid_sub_steps;
  const double dt = 1e-3;  // [s]
  const std::vector<double> speeds{100.0, -222.0};  // [rad/s]; the sense does not count
  EXPECT_EQ(fluid_sub_steps(speeds, dt, 3.0), 5);    // 12.72 / 3 = 4.24
  EXPECT_EQ(fluid_sub_steps(speeds, dt, 12.8), 1);
  EXPECT_EQ(fluid_sub_steps(speeds, dt, 12.7), 2);
  EXPECT_EQ(fluid_sub_steps(speeds, dt, 0.0), 1);    // no limit: one fluid step per bus step
  // A whole number of angles is that many sub-steps, whatever the round-off of the speed.
  const double four_steps_of_2_deg = 4.0 * 2.0 * std::numbers::pi / 180.0 / dt;  // [rad/s]
  EXPECT_EQ(fluid_sub_steps(std::vector<double>{four_steps_of_2_deg}, dt, 2.0), 4);
  // At rest, or slowed after small sub-steps: the step at most doubles.
  EXPECT_EQ(fluid_sub_steps(std::vector<double>{0.0}, dt, 3.0, dt / 5), 3);
  EXPECT_EQ(fluid_sub_steps(std::vector<double>{0.0}, dt, 3.0, dt / 2), 1);
  EXPECT_EQ(fluid_sub_steps(std::vector<double>{0.0}, dt, 3.0, dt), 1);
  EXPECT_THROW(fluid_sub_steps(speeds, dt, 1e-5), std::invalid_argument);
}

TEST(ResolvedSubSteps, BusStepsOfNFluidStepsEqualTheFluidStepsTakenOneByOneBitForBit) {
  const std::string mesh = tiny_rotor_mesh("sub_steps_by_hand");
  const Rig split_rig(mesh, 3.0), by_hand_rig(mesh, 0.0);
  ResolvedFlow split(split_rig.vehicle, split_rig.scenario, split_rig.options);
  ResolvedFlow by_hand(by_hand_rig.vehicle, by_hand_rig.scenario, by_hand_rig.options);
  const double dt = split_rig.scenario.time_step_s;
  const fluid::BodyMotion still;
  for (std::size_t k = 0; k < bus_speeds.size(); ++k) {
    const std::vector<double> speed{bus_speeds[k]};
    const fluid::AeroLoads a = split.step(still, speed, dt).total;
    EXPECT_EQ(split.last_step().sub_steps, expected_sub_steps[k]) << "bus step " << k;
    int iterations = 0;
    fluid::AeroLoads b;
    for (int i = 0; i < expected_sub_steps[k]; ++i) {
      b = by_hand.step(still, speed, dt / expected_sub_steps[k]).total;
      EXPECT_EQ(by_hand.last_step().sub_steps, 1);
      iterations += by_hand.last_inner_iterations();
    }
    EXPECT_EQ(split.last_inner_iterations(), iterations) << "bus step " << k;
    EXPECT_EQ(a.rotor_thrust_N[0], b.rotor_thrust_N[0]) << "bus step " << k;
    EXPECT_EQ(a.rotor_shaft_torque_Nm[0], b.rotor_shaft_torque_Nm[0]) << "bus step " << k;
    EXPECT_TRUE(a.force_world == b.force_world) << "bus step " << k;
  }
  EXPECT_GT(split.summary().total_iterations(), 0);
  EXPECT_EQ(split.summary().steps(), 4);
  EXPECT_EQ(split.summary().total_sub_steps(), 17);
  expect_same_flow(state_of(split, CFD_SLIDING_WORK_DIR "/sub_steps_split.flow"),
                   state_of(by_hand, CFD_SLIDING_WORK_DIR "/sub_steps_by_hand.flow"));
}

// A flow restored from the checkpoint after the two steps of 5 sub-steps takes the next bus
// step in 3 (the step-ratio rule needs the previous sub-step, which the checkpoint carries) and
// goes on as the uninterrupted one.
TEST(ResolvedSubSteps, ACheckpointBetweenStepsOfDifferentSubStepCountsResumesBitForBit) {
  const std::string mesh = tiny_rotor_mesh("sub_steps_checkpoint");
  const Rig rig(mesh, 3.0);
  ResolvedFlow whole(rig.vehicle, rig.scenario, rig.options);
  const double dt = rig.scenario.time_step_s;
  const fluid::BodyMotion still;
  const std::string checkpoint = CFD_SLIDING_WORK_DIR "/sub_steps_checkpoint.flow";
  for (std::size_t k = 0; k < bus_speeds.size(); ++k) {
    if (k == 2) whole.save(checkpoint);
    whole.step(still, std::vector<double>{bus_speeds[k]}, dt);
  }
  ResolvedFlow resumed(rig.vehicle, rig.scenario, rig.options);
  resumed.restore(checkpoint);
  for (std::size_t k = 2; k < bus_speeds.size(); ++k) {
    resumed.step(still, std::vector<double>{bus_speeds[k]}, dt);
    EXPECT_EQ(resumed.last_step().sub_steps, expected_sub_steps[k]) << "bus step " << k;
  }
  expect_same_flow(state_of(whole, CFD_SLIDING_WORK_DIR "/sub_steps_whole.flow"),
                   state_of(resumed, CFD_SLIDING_WORK_DIR "/sub_steps_resumed.flow"));
}

// Both pseudo-time marches (two-stage RK and LU-SGS).
TEST(ResolvedSubSteps, SubSteppedFlowIsTheSameBitForBitForOneAndTwoThreads) {
  const std::string mesh = tiny_rotor_mesh("sub_steps_threads");
  for (const bool implicit : {false, true}) {
    std::vector<flight::resolved::FlowCheckpoint> results;
    for (const int threads : {1, 2}) {
      Rig rig(mesh, 3.0);
      rig.options.threads = threads;
      flight::resolved::choose_pseudo_time_solver(rig.options, implicit ? "lusgs" : "rk", /*cfl_given=*/false);
      ResolvedFlow flow(rig.vehicle, rig.scenario, rig.options);
      for (const double speed : bus_speeds) flow.step(fluid::BodyMotion{}, std::vector<double>{speed}, rig.scenario.time_step_s);
      results.push_back(state_of(flow, CFD_SLIDING_WORK_DIR "/sub_steps_threads_" + std::to_string(threads) + ".flow"));
    }
    omp_set_num_threads(1);
    SCOPED_TRACE(implicit ? "LU-SGS" : "two-stage RK");
    expect_same_flow(results[0], results[1]);
  }
}

}  // namespace
