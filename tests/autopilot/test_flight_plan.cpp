// The flight plan's phases and the cascade's targets, on synthetic states.

#include "test_support.hpp"

#include <autopilot/autopilot.hpp>
#include <autopilot/flight_plan.hpp>
#include <flight/frames.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using autopilot::Autopilot;
using autopilot::Phase;
using autopilot::StateSample;

constexpr double dt_s = 1e-3;

flight::FlightPlan paper_turn(double bank_deg = 30.0) {
  flight::FlightPlan plan;
  plan.kind = flight::FlightPlan::Kind::turn;
  plan.target_speed_m_s = flight::kmh_to_ms(60.0);
  plan.speed_tolerance_m_s = flight::kmh_to_ms(2.0);
  plan.bank_rad = flight::deg_to_rad(bank_deg);
  plan.turn_heading_rad = flight::deg_to_rad(90.0);
  plan.pitch_limit_rad = flight::deg_to_rad(15.0);
  return plan;
}

flight::FlightPlan hover() {
  flight::FlightPlan plan;
  plan.kind = flight::FlightPlan::Kind::hover;
  plan.pitch_limit_rad = flight::deg_to_rad(15.0);
  return plan;
}

Autopilot make_autopilot(const flight::FlightPlan& plan) {
  return Autopilot(autopilot::default_autopilot_config(), autopilot_test::make_x8(), plan,
                   autopilot_test::test_plant(), dt_s);
}

// Level flight at `speed` along heading `yaw` (velocity along the nose), altitude y.
StateSample flying(double speed, double yaw, double roll = 0.0, double altitude = 0.0) {
  StateSample s;
  s.orientation = flight::quaternion_from_euler({roll, 0.0, yaw});
  s.velocity_m_s = speed * Eigen::Vector3d(std::cos(yaw), 0.0, -std::sin(yaw));
  s.position_m.y() = altitude;
  return s;
}

TEST(FlightPlan, PhasesFollowThePapersSequence) {
  const flight::FlightPlan plan = paper_turn();
  const double v = plan.target_speed_m_s, tol = plan.speed_tolerance_m_s;
  EXPECT_EQ(autopilot::initial_phase(plan), Phase::accelerate);
  EXPECT_EQ(autopilot::initial_phase(hover()), Phase::hold);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::accelerate, v - 1.01 * tol, 0.0), Phase::accelerate);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::accelerate, v - 0.99 * tol, 0.0), Phase::turn);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::accelerate, v + 0.99 * tol, 0.0), Phase::turn);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::turn, v, -0.99 * plan.turn_heading_rad), Phase::turn);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::turn, v, -plan.turn_heading_rad), Phase::straight);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::turn, v, plan.turn_heading_rad), Phase::straight);
  EXPECT_EQ(autopilot::next_phase(plan, Phase::straight, 0.0, 0.0), Phase::straight);
  EXPECT_EQ(autopilot::next_phase(hover(), Phase::hold, 10.0, 2.0), Phase::hold);
}

TEST(FlightPlan, AutopilotWalksThePhasesOnSyntheticStatesAcrossTheYawWrap) {
  // A left turn (negative bank turns towards -z, yaw increasing) started at yaw 150 deg, so
  // the heading change must be counted across +-180 deg.
  const flight::FlightPlan plan = paper_turn(-30.0);
  Autopilot ap = make_autopilot(plan);
  const double start_yaw = flight::deg_to_rad(150.0);
  const double slow = plan.target_speed_m_s - 1.5 * plan.speed_tolerance_m_s;
  auto out = ap.update(flying(slow, start_yaw));
  EXPECT_EQ(out.status.phase, 0u);
  EXPECT_DOUBLE_EQ(out.status.target_roll, 0.0);
  out = ap.update(flying(plan.target_speed_m_s - 0.5 * plan.speed_tolerance_m_s, start_yaw));
  EXPECT_EQ(out.status.phase, 1u);
  EXPECT_DOUBLE_EQ(out.status.target_roll, plan.bank_rad);

  double yaw = start_yaw;
  const double step = flight::deg_to_rad(0.5);
  for (int k = 1; k < 180; ++k) {  // 89.5 deg
    yaw = flight::wrap_angle(yaw + step);
    out = ap.update(flying(plan.target_speed_m_s, yaw, plan.bank_rad));
    ASSERT_EQ(out.status.phase, 1u) << k;
  }
  EXPECT_NEAR(out.status.heading_change, flight::deg_to_rad(89.5), 1e-9);
  yaw = flight::wrap_angle(yaw + 1.01 * step);  // 90.005 deg: past the plan's 90
  out = ap.update(flying(plan.target_speed_m_s, yaw, 0.0));  // level: no coordinated yaw
  EXPECT_EQ(out.status.phase, 2u);
  EXPECT_DOUBLE_EQ(out.status.target_roll, 0.0);
  EXPECT_NEAR(out.status.target_yaw, yaw, 1e-12);  // levels out on the heading reached
}

TEST(FlightPlan, AcceleratingForwardAsksForNoseDownWithinThePitchLimit) {
  // With the default speed set-point weight 0 the set-point enters through the integral, so
  // the target pitch starts at 0 and runs into the limit within a fraction of a second.
  const flight::FlightPlan plan = paper_turn();
  Autopilot slow = make_autopilot(plan);
  Autopilot fast = make_autopilot(plan);
  EXPECT_LT(slow.update(flying(0.0, 0.0)).status.target_pitch, 0.0);
  EXPECT_GT(fast.update(flying(2.0 * plan.target_speed_m_s, 0.0)).status.target_pitch, 0.0);
  for (int k = 0; k < 1000; ++k) {
    slow.update(flying(0.0, 0.0));
    fast.update(flying(2.0 * plan.target_speed_m_s, 0.0));
  }
  EXPECT_DOUBLE_EQ(slow.update(flying(0.0, 0.0)).status.target_pitch, -plan.pitch_limit_rad);
  EXPECT_DOUBLE_EQ(fast.update(flying(2.0 * plan.target_speed_m_s, 0.0)).status.target_pitch,
                   plan.pitch_limit_rad);
}

TEST(FlightPlan, InTheTurnTheYawTargetMovesAtTheCoordinatedRate) {
  const flight::FlightPlan plan = paper_turn();
  Autopilot ap = make_autopilot(plan);
  const double v = plan.target_speed_m_s;
  ap.update(flying(v, 0.0, plan.bank_rad));  // enters the turn
  const double yaw0 = ap.update(flying(v, 0.0, plan.bank_rad)).status.target_yaw;
  const double yaw1 = ap.update(flying(v, 0.0, plan.bank_rad)).status.target_yaw;
  // Right turn (positive bank, towards +z) is negative yaw: psi' = -g tan(bank) / v.
  EXPECT_NEAR((yaw1 - yaw0) / dt_s, -flight::standard_gravity * std::tan(plan.bank_rad) / v, 1e-9);
}

TEST(FlightPlan, HoverHoldsTheFirstPositionAltitudeAndHeading) {
  Autopilot ap = make_autopilot(hover());
  StateSample s = flying(0.0, 0.3);
  s.position_m = Eigen::Vector3d(5.0, 20.0, -3.0);
  auto out = ap.update(s);
  EXPECT_EQ(out.status.phase, 3u);
  EXPECT_DOUBLE_EQ(out.status.target_altitude, 20.0);
  EXPECT_NEAR(out.status.target_yaw, 0.3, 1e-12);

  // Heading 0: the hold point is now ahead (+x) and to the right (+z), and above.
  Autopilot level = make_autopilot(hover());
  level.update(StateSample{});
  StateSample behind_left_low;
  behind_left_low.position_m = Eigen::Vector3d(-2.0, -1.0, -2.0);
  out = level.update(behind_left_low);
  EXPECT_GT(out.status.target_forward_speed, 0.0);
  EXPECT_LT(out.status.target_pitch, 0.0);  // nose down to move forward
  EXPECT_GT(out.status.target_roll, 0.0);   // roll right to move towards +z
  EXPECT_GT(out.status.target_vertical_speed, 0.0);
  EXPECT_GT(out.status.throttle, 0.0);
}

TEST(Autopilot, RestoredStateReproducesTheCommandsBitForBit) {
  const flight::FlightPlan plan = paper_turn();
  Autopilot ap = make_autopilot(plan);
  auto sample = [](int k) {
    StateSample s = flying(10.0 + 0.01 * k, 0.001 * k, 0.002 * k, 0.3 * std::sin(0.01 * k));
    s.step = static_cast<std::uint64_t>(k);
    s.time_s = k * dt_s;
    s.angular_velocity_rad_s = Eigen::Vector3d(0.01, -0.02, 0.03) * std::cos(0.02 * k);
    return s;
  };
  for (int k = 0; k < 500; ++k) ap.update(sample(k));
  const autopilot::AutopilotState saved = ap.state();
  std::vector<std::array<double, 8>> first;
  for (int k = 500; k < 800; ++k) first.push_back(ap.update(sample(k)).rotor_speed_rad_s);

  Autopilot other = make_autopilot(plan);
  other.restore(saved);
  for (int k = 500; k < 800; ++k) {
    const auto out = other.update(sample(k));
    ASSERT_EQ(out.rotor_speed_rad_s, first[k - 500]) << k;
    EXPECT_EQ(out.status.step, static_cast<std::uint64_t>(k));
  }
}

TEST(Autopilot, RefusesAPlanWithoutAPitchLimitAndATooFastLoop) {
  flight::FlightPlan plan = paper_turn();
  plan.pitch_limit_rad = 0.0;
  EXPECT_THROW(make_autopilot(plan), std::invalid_argument);
  autopilot::AutopilotConfig fast = autopilot::default_autopilot_config();
  fast.roll_rate.bandwidth_rad_s = 150.0;  // 0.15 at dt 1 ms is fine, at 5 ms it is not
  EXPECT_NO_THROW(Autopilot(fast, autopilot_test::make_x8(), paper_turn(), autopilot_test::test_plant(), 1e-3));
  EXPECT_THROW(Autopilot(fast, autopilot_test::make_x8(), paper_turn(), autopilot_test::test_plant(), 5e-3),
               std::invalid_argument);
}

}  // namespace

namespace {

TEST(Autopilot, ShippedScenariosVehicleAndConfigBuildAnAutopilotThatStartsInTheRightPhase) {
  const std::string root = FLIGHT_SOURCE_DIR;
  const flight::Vehicle vehicle = flight::load_vehicle(root + "/vehicles/sd03.json");
  const auto config = autopilot::load_autopilot_config(root + "/deploy/autopilot.json");
  for (const auto& [file, phase] : {std::pair{"/scenarios/turn.json", 0u}, std::pair{"/scenarios/hover.json", 3u}}) {
    const flight::Scenario scenario = flight::load_scenario(root + file);
    Autopilot ap(config, vehicle, scenario.plan, autopilot_test::test_plant(), scenario.time_step_s,
                 scenario.gravity_m_s2);
    StateSample s;
    s.position_m = scenario.initial_position_m;
    const auto out = ap.update(s);
    EXPECT_EQ(out.status.phase, phase) << file;
    EXPECT_DOUBLE_EQ(out.status.target_altitude, scenario.initial_position_m.y()) << file;
    for (double speed : out.rotor_speed_rad_s) EXPECT_NEAR(speed, autopilot_test::hover_speed_rad_s, 1.0) << file;
  }
}

}  // namespace
