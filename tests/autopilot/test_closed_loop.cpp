// The whole cascade in closed loop on a rigid-body model: quadratic rotors (T = c_T Omega^2,
// Q = c_Q Omega^2, so the linear design model is only exact at hover), quadratic fuselage
// drag, Newton-Euler with the diagonal inertia, 1 ms steps. The paper's turn must come out
// as the physics of a coordinated turn says: r = v^2 / (g tan(bank)).

#include "test_support.hpp"

#include <autopilot/autopilot.hpp>
#include <flight/frames.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using autopilot::Autopilot;
using autopilot::StateSample;

constexpr double dt_s = 1e-3;
constexpr double g = flight::standard_gravity;
constexpr double drag_area_m2 = 0.5;  // [m^2] Cd * A of the fuselage, every direction

struct RigidBody {
  const flight::Vehicle& vehicle;
  StateSample state;
  double model_error = 1.0;  // [-] true rotor thrust and torque over the design model's

  void step(const std::array<double, 8>& speeds) {
    const double c_t = model_error * autopilot_test::hover_thrust_N / std::pow(autopilot_test::hover_speed_rad_s, 2);
    const double c_q = model_error * autopilot_test::hover_torque_Nm / std::pow(autopilot_test::hover_speed_rad_s, 2);
    Eigen::Vector3d force_body = Eigen::Vector3d::Zero(), moment_body = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < 8; ++i) {
      const flight::Rotor& r = vehicle.rotors[i];
      const Eigen::Vector3d thrust = c_t * speeds[i] * speeds[i] * r.axis;
      force_body += thrust;
      moment_body += vehicle.rotor_position_body(i).cross(thrust) -
                     r.spin * r.axis * c_q * speeds[i] * speeds[i];
    }
    const double m = vehicle.mass_properties.mass_kg;
    const Eigen::Matrix3d& inertia = vehicle.mass_properties.inertia_kg_m2;
    const Eigen::Vector3d& v = state.velocity_m_s;
    const Eigen::Vector3d drag = -0.5 * 1.2 * drag_area_m2 * v.norm() * v;
    const Eigen::Vector3d accel = (state.orientation * force_body + drag) / m - g * Eigen::Vector3d::UnitY();
    Eigen::Vector3d& w = state.angular_velocity_rad_s;
    const Eigen::Vector3d w_dot = inertia.inverse() * (moment_body - w.cross(inertia * w));
    state.velocity_m_s += accel * dt_s;
    state.position_m += state.velocity_m_s * dt_s;
    w += w_dot * dt_s;
    const double angle = w.norm() * dt_s;
    if (angle > 0.0)
      state.orientation = (state.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()))).normalized();
    state.step += 1;
    state.time_s = state.step * dt_s;
  }
};

struct Record {
  autopilot::Status status;
  Eigen::Vector3d position, velocity;
};

std::vector<Record> fly(const flight::Vehicle& vehicle, const flight::FlightPlan& plan,
                        double duration_s, StateSample start = {}, double model_error = 1.0) {
  Autopilot ap(autopilot::default_autopilot_config(), vehicle, plan, autopilot_test::test_plant(), dt_s);
  RigidBody body{vehicle, start, model_error};
  std::vector<Record> history;
  const auto steps = static_cast<int>(duration_s / dt_s);
  for (int k = 0; k < steps; ++k) {
    const autopilot::Output out = ap.update(body.state);
    history.push_back({out.status, body.state.position_m, body.state.velocity_m_s});
    body.step(out.rotor_speed_rad_s);
  }
  return history;
}

// Least-squares circle x^2 + z^2 + D x + E z + F = 0 (Kasa fit); returns the radius.
double fitted_radius(const std::vector<Eigen::Vector2d>& points) {
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    a.row(i) << points[i].x(), points[i].y(), 1.0;
    b(i) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return std::sqrt(0.25 * (c(0) * c(0) + c(1) * c(1)) - c(2));
}

// The X8 built in code, the shipped vehicle file (its computed inertia and centre of mass),
// and the code X8 whose rotors are 15 % weaker than the design model (the integrators must
// find the real hover speed and trim).
struct TurnCase {
  const char* name;
  bool vehicle_file;
  double model_error;
};

class ClosedLoopTurn : public ::testing::TestWithParam<TurnCase> {};

TEST_P(ClosedLoopTurn, PapersTurnFliesACoordinatedCircleOfTheTheoreticalRadius) {
  const flight::Vehicle vehicle =
      GetParam().vehicle_file ? flight::load_vehicle(std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json")
                              : autopilot_test::make_x8();
  flight::FlightPlan plan;
  plan.kind = flight::FlightPlan::Kind::turn;
  plan.target_speed_m_s = flight::kmh_to_ms(60.0);
  plan.speed_tolerance_m_s = flight::kmh_to_ms(2.0);
  plan.bank_rad = flight::deg_to_rad(30.0);
  plan.turn_heading_rad = flight::deg_to_rad(90.0);
  plan.pitch_limit_rad = flight::deg_to_rad(15.0);
  const std::vector<Record> h = fly(vehicle, plan, 24.0, {}, GetParam().model_error);

  // Phases in order, each once.
  std::vector<std::uint32_t> phases{h.front().status.phase};
  double turn_start = -1.0, turn_end = -1.0, peak_roll = 0.0;
  for (const Record& r : h) {
    if (r.status.phase != phases.back()) phases.push_back(r.status.phase);
    if (r.status.phase == 1 && turn_start < 0) turn_start = r.status.time;
    if (r.status.phase == 2 && turn_end < 0) turn_end = r.status.time;
    peak_roll = std::max(peak_roll, r.status.roll);
  }
  ASSERT_EQ(phases, (std::vector<std::uint32_t>{0, 1, 2}));
  RecordProperty("time_to_target_speed_s", std::to_string(turn_start));
  RecordProperty("peak_roll_deg", std::to_string(flight::rad_to_deg(peak_roll)));

  // Steady part of the turn: roll on target, speed and altitude held, no sideslip.
  std::vector<Eigen::Vector2d> circle;
  double speed_sum = 0.0, worst_altitude = 0.0, worst_sideslip = 0.0;
  for (const Record& r : h) {
    worst_altitude = std::max(worst_altitude, std::abs(r.position.y()));
    if (r.status.phase != 1 || std::abs(r.status.roll - plan.bank_rad) > flight::deg_to_rad(1.0)) continue;
    circle.emplace_back(r.position.x(), r.position.z());
    speed_sum += std::hypot(r.velocity.x(), r.velocity.z());
    const Eigen::Vector3d right(std::sin(r.status.yaw), 0.0, std::cos(r.status.yaw));
    worst_sideslip = std::max(worst_sideslip, std::abs(r.velocity.dot(right)));
  }
  ASSERT_GT(circle.size(), 2000u);  // at least 2 s of steady turn
  const double speed = speed_sum / circle.size();
  const double theory = speed * speed / (g * std::tan(plan.bank_rad));
  const double radius = fitted_radius(circle);
  RecordProperty("turning_radius_m", std::to_string(radius));
  RecordProperty("theory_radius_m", std::to_string(theory));
  EXPECT_NEAR(speed, plan.target_speed_m_s, plan.speed_tolerance_m_s);
  EXPECT_NEAR(radius, theory, 0.02 * theory);
  EXPECT_LT(worst_sideslip, 0.5);   // [m/s] the nose follows the velocity
  EXPECT_LT(worst_altitude, 0.5);   // [m]
  EXPECT_LT(peak_roll, plan.bank_rad + flight::deg_to_rad(3.0));

  // After the turn: level, on the new heading, flying straight.
  const Record& last = h.back();
  EXPECT_NEAR(last.status.roll, 0.0, flight::deg_to_rad(0.5));
  EXPECT_GE(std::abs(last.status.heading_change), plan.turn_heading_rad);
  EXPECT_NEAR(last.status.forward_speed, plan.target_speed_m_s, plan.speed_tolerance_m_s);
  EXPECT_LT(std::abs(last.status.target_rates[1]), 0.02);
  std::printf("%s turn: target speed at %.2f s, turn ends %.2f s, peak roll %.2f deg, radius %.4f m vs %.4f m, "
              "sideslip %.3f m/s, altitude %.3f m\n",
              GetParam().name, turn_start, turn_end, flight::rad_to_deg(peak_roll), radius, theory, worst_sideslip, worst_altitude);
}

INSTANTIATE_TEST_SUITE_P(Vehicles, ClosedLoopTurn,
                         ::testing::Values(TurnCase{"CodeX8", false, 1.0}, TurnCase{"Sd03File", true, 1.0},
                                           TurnCase{"WeakerRotorsThanDesigned", false, 0.85}),
                         [](const ::testing::TestParamInfo<TurnCase>& p) { return p.param.name; });

TEST(ClosedLoop, HoverPlanReturnsToItsPointAfterAPush) {
  flight::FlightPlan plan;
  plan.kind = flight::FlightPlan::Kind::hover;
  plan.pitch_limit_rad = flight::deg_to_rad(15.0);
  StateSample start;
  start.position_m = Eigen::Vector3d(0.0, 10.0, 0.0);
  start.velocity_m_s = Eigen::Vector3d(1.0, 0.5, -1.0);
  start.angular_velocity_rad_s = Eigen::Vector3d(0.05, 0.05, -0.05);
  const std::vector<Record> h = fly(autopilot_test::make_x8(), plan, 40.0, start);
  const Record& last = h.back();
  EXPECT_LT((last.position - start.position_m).norm(), 0.05);
  EXPECT_LT(last.velocity.norm(), 0.01);
  EXPECT_NEAR(last.status.yaw, 0.0, 1e-3);
  for (const Record& r : h) ASSERT_EQ(r.status.phase, 3u);
  std::printf("hover: final offset %.4f m, speed %.4f m/s\n", (last.position - start.position_m).norm(),
              last.velocity.norm());
}

}  // namespace
