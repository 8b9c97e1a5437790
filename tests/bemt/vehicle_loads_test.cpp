// Whole-vehicle loads: frames, lever arms, reaction torques, fuselage drag and hover trim.

#include <gtest/gtest.h>

#include <bemt/bemt_model.hpp>
#include <cmath>
#include <flight/frames.hpp>
#include <stdexcept>
#include <vector>

#include "test_vehicles.hpp"

namespace {

constexpr double rho = 1.2;  // [kg/m^3]

void expect_vectors_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                         double tolerance) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, tolerance)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

TEST(RotorLoads, AnOffsetRotorAddsTheMomentOfItsThrustAndTheReactionOfItsShaftTorque) {
  const Eigen::Vector3d hub(1.3, 0.45, -1.3);  // [m] from the centre of mass
  const std::vector<double> speed{200.0};
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(bemt_test::test_propeller(), hub, +1),
                              rho);
  const fluid::AeroLoads loads = model.compute(fluid::BodyMotion{}, speed);
  const double thrust = loads.rotor_thrust_N[0];
  const double torque = loads.rotor_shaft_torque_Nm[0];
  ASSERT_GT(thrust, 0.0);
  ASSERT_GT(torque, 0.0);
  expect_vectors_near(loads.rotor_force_world[0], Eigen::Vector3d(0.0, thrust, 0.0), 1e-9);
  // r x (0, T, 0) = (-r_z T, 0, r_x T); a rotor spinning along +y drags the airframe along -y.
  expect_vectors_near(loads.rotor_torque_body[0],
                      Eigen::Vector3d(1.3 * thrust, -torque, 1.3 * thrust), 1e-9);
  expect_vectors_near(loads.torque_body, loads.rotor_torque_body[0], 1e-12);
  expect_vectors_near(loads.force_world, loads.rotor_force_world[0], 1e-12);

  const bemt::BemtModel reversed(
      bemt_test::single_rotor_vehicle(bemt_test::test_propeller(), hub, -1), rho);
  const fluid::AeroLoads opposite = reversed.compute(fluid::BodyMotion{}, speed);
  EXPECT_DOUBLE_EQ(opposite.rotor_thrust_N[0], thrust);
  EXPECT_DOUBLE_EQ(opposite.rotor_shaft_torque_Nm[0], torque);
  expect_vectors_near(opposite.rotor_torque_body[0],
                      Eigen::Vector3d(1.3 * thrust, +torque, 1.3 * thrust), 1e-9);
}

TEST(RotorLoads, ForcesTurnWithTheBodyAndTorquesStayInBodyAxes) {
  const std::vector<double> speed{200.0};
  const bemt::BemtModel model(
      bemt_test::single_rotor_vehicle(bemt_test::test_propeller(), {0.5, 0.2, 0.0}), rho);
  const fluid::AeroLoads level = model.compute(fluid::BodyMotion{}, speed);
  fluid::BodyMotion banked;
  banked.orientation =
      flight::quaternion_from_euler({flight::deg_to_rad(30.0), flight::deg_to_rad(-10.0), 1.0});
  const fluid::AeroLoads tilted = model.compute(banked, speed);
  // At rest in still air the rotor sees the same flow whatever the attitude.
  expect_vectors_near(tilted.rotor_force_world[0], banked.orientation * level.rotor_force_world[0],
                      1e-9);
  expect_vectors_near(tilted.torque_body, level.torque_body, 1e-9);
}

TEST(RotorLoads, BodyRotationMovesAnOffsetHubLikeTranslationAtOmegaCrossR) {
  const std::vector<double> speed{200.0};
  const bemt::BemtModel offset(
      bemt_test::single_rotor_vehicle(bemt_test::test_propeller(), {2.0, 0.0, 0.0}), rho);
  const bemt::BemtModel centred(bemt_test::single_rotor_vehicle(bemt_test::test_propeller()), rho);
  fluid::BodyMotion yawing;
  yawing.angular_velocity_body =
      Eigen::Vector3d(0.0, 1.5, 0.0);  // [rad/s]: hub velocity (0, 0, -3) m/s
  fluid::BodyMotion translating;
  translating.velocity_world = Eigen::Vector3d(0.0, 0.0, -3.0);
  const bemt::RotorSolution a = offset.solve_rotors(yawing, speed)[0];
  const bemt::RotorSolution b = centred.solve_rotors(translating, speed)[0];
  EXPECT_NEAR(a.in_plane_velocity_m_s, 3.0, 1e-12);
  EXPECT_NEAR(a.thrust_N, b.thrust_N, 1e-9 * b.thrust_N);
  expect_vectors_near(a.in_plane_force_body, b.in_plane_force_body, 1e-9);
}

TEST(RotorLoads, ContraRotatingPairCancelsTheLiftAsymmetryRollInForwardFlight) {
  // Two identical rotors side by side without interference, spinning opposite ways.
  flight::Vehicle v = bemt_test::empty_vehicle();
  v.propellers.push_back(bemt_test::test_propeller());
  v.rotors.push_back(bemt_test::make_rotor("a", 0, 0, Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::UnitY(), 1, "test_prop"));
  v.rotors.push_back(bemt_test::make_rotor("b", 1, 0, Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::UnitY(), -1, "test_prop"));
  const bemt::BemtModel model(v, rho);
  fluid::BodyMotion cruise;
  cruise.velocity_world = Eigen::Vector3d(16.7, 0.0, 0.0);
  const std::vector<bemt::RotorSolution> s =
      model.solve_rotors(cruise, std::vector<double>{200.0, 200.0});
  // The advancing blade lifts more, so each rotor rolls about the flight direction...
  EXPECT_GT(std::abs(s[0].hub_moment_body.x()), 1.0);
  // ...in opposite senses for opposite spins, and the H-force points downstream for both.
  expect_vectors_near(s[0].hub_moment_body + s[1].hub_moment_body, Eigen::Vector3d::Zero(), 1e-9);
  EXPECT_LT(s[0].in_plane_force_body.x(), 0.0);
  expect_vectors_near(s[0].in_plane_force_body, s[1].in_plane_force_body, 1e-9);
}

TEST(FuselageDrag, OpposesTheVelocityWithHalfRhoVSquaredCdAAlongEachBodyAxis) {
  const bemt::BemtModel model(bemt_test::octorotor_vehicle(bemt_test::test_propeller()), rho);
  const flight::FuselageDrag& drag = model.vehicle().fuselage_drag;
  const std::vector<double> parked(8, 0.0);
  // Flying along world x with the nose turned 90 degrees to port: the air meets body +z.
  fluid::BodyMotion sideways;
  sideways.orientation = flight::quaternion_from_euler({0.0, 0.0, flight::deg_to_rad(90.0)});
  sideways.velocity_world = Eigen::Vector3d(20.0, 0.0, 0.0);
  const fluid::AeroLoads loads = model.compute(sideways, parked);
  const double expected = 0.5 * rho * 20.0 * 20.0 * drag.drag_coefficient.z() * drag.area_m2.z();
  expect_vectors_near(loads.fuselage_force_world, Eigen::Vector3d(-expected, 0.0, 0.0), 1e-9);
  expect_vectors_near(loads.fuselage_torque_body, Eigen::Vector3d::Zero(), 0.0);

  // Any direction: F_i = -1/2 rho |V| V_i Cd_i A_i in body axes, opposing the motion.
  const Eigen::Vector3d velocity_body(12.0, -3.0, 5.0);
  const Eigen::Vector3d force = model.fuselage_drag_body(velocity_body);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(force[i],
                -0.5 * rho * velocity_body.norm() * velocity_body[i] * drag.drag_coefficient[i] *
                    drag.area_m2[i],
                1e-12);
  }
  EXPECT_LT(force.dot(velocity_body), 0.0);
}

TEST(BemtModel, RefusesARotorSpeedListOfTheWrongLength) {
  const bemt::BemtModel model(bemt_test::octorotor_vehicle(bemt_test::test_propeller()), rho);
  EXPECT_THROW(model.compute(fluid::BodyMotion{}, std::vector<double>(7, 200.0)),
               std::invalid_argument);
}

TEST(HoverTrim, CarriesTheWeightAndItsSlopesAreThoseOfThrustAndTorqueGrowingAsSpeedSquared) {
  const bemt::BemtModel model(bemt_test::octorotor_vehicle(bemt_test::test_propeller()), rho);
  const double weight = 400.0 * flight::standard_gravity;  // [N]
  const bemt::HoverTrim trim = bemt::hover_trim(model, weight);
  const fluid::AeroLoads loads =
      model.compute(fluid::BodyMotion{}, std::vector<double>(8, trim.speed_rad_s));
  EXPECT_NEAR(loads.force_world.y(), weight, 1e-9 * weight);
  EXPECT_NEAR(loads.force_world.x(), 0.0, 1e-9 * weight);
  EXPECT_NEAR(trim.mean_thrust_N * 8.0, weight, 1e-9 * weight);
  // Balanced contra-rotation: no net yaw, roll or pitch in hover.
  expect_vectors_near(loads.torque_body, Eigen::Vector3d::Zero(), 1e-9 * weight);
  // T and Q ~ Omega^2 in still air, so dT/dOmega = 2 T / Omega and dQ/dOmega = 2 Q / Omega.
  EXPECT_NEAR(trim.thrust_per_speed_N_per_rad_s, 2.0 * trim.mean_thrust_N / trim.speed_rad_s,
              1e-6 * trim.thrust_per_speed_N_per_rad_s);
  EXPECT_NEAR(trim.torque_per_speed_Nm_per_rad_s,
              2.0 * trim.mean_shaft_torque_Nm / trim.speed_rad_s,
              1e-6 * trim.torque_per_speed_Nm_per_rad_s);
  EXPECT_NEAR(trim.total_shaft_power_W, trim.mean_shaft_torque_Nm * trim.speed_rad_s * 8.0, 1e-9);
}

}  // namespace
