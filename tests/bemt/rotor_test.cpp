// One rotor and one coaxial unit against momentum theory and blade-element closed forms.

#include <gtest/gtest.h>

#include <bemt/bemt_model.hpp>
#include <bemt/inflow.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "test_vehicles.hpp"

namespace {

constexpr double rho = 1.2;  // [kg/m^3]
constexpr double pi = std::numbers::pi;

fluid::BodyMotion moving(const Eigen::Vector3d& velocity_world) {
  fluid::BodyMotion m;
  m.velocity_world = velocity_world;
  return m;
}

bemt::RotorSolution solve_single(const bemt::BemtModel& model, const fluid::BodyMotion& motion,
                                 double speed) {
  const std::vector<double> speeds{speed};
  return model.solve_rotors(motion, speeds).front();
}

// The inflow converged to round-off, for checks of the model's momentum equations.
bemt::BemtSettings tight_settings() {
  bemt::BemtSettings settings;
  settings.inflow_tolerance = 1e-13;
  return settings;
}

// A drag-free, never-stalling symmetric section, so that the blade element reduces to thin
// lifting theory and the shaft power is all induced power.
bemt::BemtSettings inviscid_settings() {
  bemt::BemtSettings settings = tight_settings();
  settings.section.drag_at_zero_lift = 0.0;
  settings.section.drag_due_to_lift = 0.0;
  settings.section.normal_plate_drag = 0.0;
  settings.section.max_lift_coefficient = 4.0;
  return settings;
}

TEST(HoveringRotor, InducedVelocityAndPowerAreThoseOfIdealMomentumTheory) {
  flight::Propeller p = bemt_test::test_propeller();
  p.section = "0012";
  p.root_chord_m = p.tip_chord_m = 0.1;
  p.hub_radius_m = 0.14;
  p.collective_deg = 4.0;
  p.root_twist_deg = 4.0;  // pitch 8 deg at the hub, 4 deg at the tip
  p.tip_twist_deg = 0.0;
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(p), rho, inviscid_settings());
  const double speed = 200.0;  // [rad/s]
  const bemt::RotorSolution hover = solve_single(model, fluid::BodyMotion{}, speed);
  const double area = pi * p.radius_m * p.radius_m;

  // Momentum theory: v_i = sqrt(T / (2 rho A)) and, without profile drag, P = Q Omega = T v_i.
  EXPECT_NEAR(hover.induced_velocity_m_s, std::sqrt(hover.thrust_N / (2.0 * rho * area)),
              1e-7 * hover.induced_velocity_m_s);
  EXPECT_NEAR(hover.shaft_torque_Nm * speed, hover.thrust_N * hover.induced_velocity_m_s,
              1e-9 * hover.thrust_N);

  // Small-angle blade-element momentum theory in closed form (Leishman, Principles of
  // Helicopter Aerodynamics, ch. 3): C_T = sigma a / 2 (int theta x^2 dx - lambda (1 - x_h^2) / 2)
  // with lambda = sqrt(C_T / 2), linear twist theta = theta_h + k (x - x_h).
  const double a = bemt::SectionConstants{}.lift_slope_per_rad;
  const double solidity = p.blade_count * p.root_chord_m / (pi * p.radius_m);
  const double xh = p.hub_radius_m / p.radius_m;
  const double theta_h = 8.0 * pi / 180.0, theta_t = 4.0 * pi / 180.0;
  const double k = (theta_t - theta_h) / (1.0 - xh);
  const double pitch_moment = theta_h * (1.0 - xh * xh * xh) / 3.0 +
                              k * ((1.0 - std::pow(xh, 4)) / 4.0 - xh * (1.0 - xh * xh * xh) / 3.0);
  const double alpha = 0.5 * solidity * a * pitch_moment;  // C_T = alpha - beta lambda
  const double beta = 0.5 * solidity * a * 0.5 * (1.0 - xh * xh);
  const double lambda = (-beta + std::sqrt(beta * beta + 8.0 * alpha)) / 4.0;
  const double tip_speed = speed * p.radius_m;
  const double closed_form_thrust = 2.0 * lambda * lambda * rho * area * tip_speed * tip_speed;
  // The model keeps the exact inflow angles; the small-angle form differs by O(phi^2) ~ 1 %.
  EXPECT_NEAR(hover.thrust_N / closed_form_thrust, 1.0, 0.015);
}

TEST(HoveringRotor, ThrustAndTorqueScaleWithTheSquareOfRotorSpeed) {
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(bemt_test::test_propeller()), rho);
  const bemt::RotorSolution reference = solve_single(model, fluid::BodyMotion{}, 150.0);
  for (const double speed : {75.0, 211.7, 300.0}) {
    const double ratio = speed / 150.0;
    const bemt::RotorSolution scaled = solve_single(model, fluid::BodyMotion{}, speed);
    EXPECT_NEAR(scaled.thrust_N / (reference.thrust_N * ratio * ratio), 1.0, 1e-9) << speed;
    EXPECT_NEAR(scaled.shaft_torque_Nm / (reference.shaft_torque_Nm * ratio * ratio), 1.0, 1e-9)
        << speed;
    EXPECT_NEAR(scaled.induced_velocity_m_s / (reference.induced_velocity_m_s * ratio), 1.0, 1e-9)
        << speed;
  }
}

TEST(DefaultInflowTolerance, GivesLoadsWithinTenPpmOfTheFullyConvergedInflow) {
  const flight::Vehicle unit = bemt_test::coaxial_unit_vehicle(bemt_test::test_propeller(), 0.3);
  const bemt::BemtModel fast(unit, rho);
  const bemt::BemtModel converged(unit, rho, tight_settings());
  const std::vector<double> speeds{210.0, 205.0};
  const Eigen::Vector3d flows[] = {
      {0.0, 0.0, 0.0}, {16.7, 0.0, 0.0}, {8.0, 3.0, -2.0}, {2.0, -9.0, 0.0}};
  for (const Eigen::Vector3d& velocity : flows) {
    const std::vector<bemt::RotorSolution> a = fast.solve_rotors(moving(velocity), speeds);
    const std::vector<bemt::RotorSolution> b = converged.solve_rotors(moving(velocity), speeds);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(a[k].thrust_N, b[k].thrust_N, 1e-5 * std::abs(b[k].thrust_N))
          << velocity.transpose();
      EXPECT_NEAR(a[k].shaft_torque_Nm, b[k].shaft_torque_Nm, 1e-5 * std::abs(b[k].shaft_torque_Nm))
          << velocity.transpose();
    }
  }
}

TEST(ClimbingRotor, LosesThrustWithClimbRateAndObeysClimbMomentumTheory) {
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(bemt_test::test_propeller()), rho,
                              tight_settings());
  const double area = model.disk_area_m2(0);
  double previous_thrust = solve_single(model, fluid::BodyMotion{}, 200.0).thrust_N;
  for (const double climb : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
    const bemt::RotorSolution s = solve_single(model, moving({0.0, climb, 0.0}), 200.0);
    EXPECT_LT(s.thrust_N, previous_thrust) << climb;
    EXPECT_NEAR(s.axial_velocity_m_s, climb, 1e-12);
    // T = 2 rho A v_i (V_c + v_i).
    EXPECT_NEAR(2.0 * rho * area * s.induced_velocity_m_s * (climb + s.induced_velocity_m_s),
                s.thrust_N, 1e-6 * s.thrust_N)
        << climb;
    previous_thrust = s.thrust_N;
  }
}

TEST(EdgewiseRotor, InducedVelocityFallsTowardsGlauertsHighSpeedLimit) {
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(bemt_test::test_propeller()), rho,
                              tight_settings());
  const double area = model.disk_area_m2(0);
  const double hover_induced = solve_single(model, fluid::BodyMotion{}, 200.0).induced_velocity_m_s;
  double previous_gap = 1.0;
  for (const double speed : {5.0, 10.0, 20.0, 40.0, 80.0}) {
    const bemt::RotorSolution s = solve_single(model, moving({speed, 0.0, 0.0}), 200.0);
    EXPECT_LT(s.induced_velocity_m_s, hover_induced);
    // Glauert: T = 2 rho A v_i sqrt(V^2 + v_i^2); at high speed v_i -> T / (2 rho A V).
    EXPECT_NEAR(
        2.0 * rho * area * s.induced_velocity_m_s * std::hypot(speed, s.induced_velocity_m_s),
        s.thrust_N, 1e-6 * s.thrust_N);
    const double high_speed_limit = s.thrust_N / (2.0 * rho * area * speed);
    const double gap = 1.0 - s.induced_velocity_m_s / high_speed_limit;
    EXPECT_GT(gap, 0.0);
    EXPECT_LT(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 0.002);
}

// Thrust and torque of every rotor at vertical speed `vertical` [m/s] (edgewise fixed).
std::vector<double> rotor_loads_at(const bemt::BemtModel& model, double edgewise, double vertical,
                                   const std::vector<double>& speeds) {
  std::vector<double> loads;
  for (const bemt::RotorSolution& s :
       model.solve_rotors(moving({edgewise, vertical, 0.0}), speeds)) {
    loads.push_back(s.thrust_N);
    loads.push_back(s.shaft_torque_Nm);
  }
  return loads;
}

// Change of load `index` across [from, to] after halving the interval `halvings` times,
// always keeping the half where that load changes most: a continuous load's change shrinks
// with the interval, a jump does not.
double change_after_refinement(const bemt::BemtModel& model, double edgewise, double from,
                               double to, const std::vector<double>& speeds, std::size_t index,
                               int halvings) {
  double low = from, high = to;
  for (int h = 0; h < halvings; ++h) {
    const double middle = 0.5 * (low + high);
    const double at_low = rotor_loads_at(model, edgewise, low, speeds)[index];
    const double at_middle = rotor_loads_at(model, edgewise, middle, speeds)[index];
    const double at_high = rotor_loads_at(model, edgewise, high, speeds)[index];
    (std::abs(at_middle - at_low) >= std::abs(at_high - at_middle) ? high : low) = middle;
  }
  return std::abs(rotor_loads_at(model, edgewise, high, speeds)[index] -
                  rotor_loads_at(model, edgewise, low, speeds)[index]);
}

TEST(AnyRotorState, GivesFiniteConvergedContinuousLoadsThroughTheVortexRingAndWindmillStates) {
  const bemt::BemtSettings settings;
  for (const bool coaxial : {false, true}) {
    const flight::Vehicle vehicle =
        coaxial ? bemt_test::coaxial_unit_vehicle(bemt_test::test_propeller(), 0.3)
                : bemt_test::single_rotor_vehicle(bemt_test::test_propeller());
    const bemt::BemtModel model(vehicle, rho, settings);
    const std::vector<double> speeds(model.rotor_count(), 200.0);
    const std::vector<double> hover = rotor_loads_at(model, 0.0, 0.0, speeds);
    for (const double edgewise : {0.0, 2.0, 6.0, 15.0}) {
      // Climb at 15 m/s down to a 45 m/s descent, in 5 cm/s steps.
      const double step = 0.05;  // [m/s]
      std::vector<double> previous = rotor_loads_at(model, edgewise, 15.0, speeds);
      for (double vertical = 15.0 - step; vertical >= -45.0; vertical -= step) {
        for (const bemt::RotorSolution& s :
             model.solve_rotors(moving({edgewise, vertical, 0.0}), speeds)) {
          ASSERT_TRUE(std::isfinite(s.thrust_N) && std::isfinite(s.shaft_torque_Nm) &&
                      std::isfinite(s.induced_velocity_m_s) && s.in_plane_force_body.allFinite() &&
                      s.hub_moment_body.allFinite())
              << "edgewise " << edgewise << " vertical " << vertical;
          EXPECT_LT(s.inflow_iterations, settings.max_inflow_iterations) << vertical;
        }
        const std::vector<double> now = rotor_loads_at(model, edgewise, vertical, speeds);
        for (std::size_t i = 0; i < now.size(); ++i) {
          // A step that changes a load by more than 0.5 % of its hover value is refined
          // 14 times (to 3 um/s); a continuous load then changes by far less than 0.1 %.
          if (std::abs(now[i] - previous[i]) <= 0.005 * hover[i]) continue;
          EXPECT_LT(
              change_after_refinement(model, edgewise, vertical + step, vertical, speeds, i, 14),
              0.001 * hover[i])
              << "load " << i << " edgewise " << edgewise << " vertical " << vertical;
        }
        previous = now;
      }
    }
  }
}

TEST(AnyRotorState, StaysFiniteAndConvergedAtExtremeSpeedsAndFlows) {
  const bemt::BemtSettings settings;
  const bemt::BemtModel model(bemt_test::coaxial_unit_vehicle(bemt_test::test_propeller(), 0.3),
                              rho, settings);
  const Eigen::Vector3d flows[] = {{60.0, 0.0, 0.0},    {0.0, -80.0, 0.0}, {0.0, 80.0, 0.0},
                                   {-30.0, 30.0, 10.0}, {5.0, -12.6, 0.0}, {0.0, 1e-9, 0.0}};
  for (const double speed : {-100.0, 0.0, 1e-3, 50.0, 400.0}) {
    for (const Eigen::Vector3d& velocity : flows) {
      fluid::BodyMotion m = moving(velocity);
      m.angular_velocity_body = Eigen::Vector3d(0.3, -2.0, 1.0);
      const fluid::AeroLoads loads = model.compute(m, std::vector<double>{speed, speed});
      EXPECT_TRUE(loads.force_world.allFinite() && loads.torque_body.allFinite())
          << "speed " << speed << " velocity " << velocity.transpose();
      for (const bemt::RotorSolution& s :
           model.solve_rotors(m, std::vector<double>{speed, speed})) {
        EXPECT_LT(s.inflow_iterations, settings.max_inflow_iterations)
            << "speed " << speed << " velocity " << velocity.transpose();
      }
    }
  }
}

TEST(DescendingRotor, InducedVelocityRisesInTheVortexRingStateAndJoinsTheWindmillBranch) {
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(bemt_test::test_propeller()), rho);
  const double area = model.disk_area_m2(0);
  const bemt::RotorSolution hover = solve_single(model, fluid::BodyMotion{}, 200.0);
  // Vortex ring state near V_n = -v_h: measured induced velocities exceed the hover value
  // (Leishman, Principles of Helicopter Aerodynamics, fig. 2.17).
  const double hover_induced = hover.induced_velocity_m_s;
  const bemt::RotorSolution ring = solve_single(model, moving({0.0, -hover_induced, 0.0}), 200.0);
  const double ring_hover_induced = std::sqrt(ring.thrust_N / (2.0 * rho * area));
  EXPECT_GT(ring.induced_velocity_m_s / ring_hover_induced, 1.2);
  EXPECT_LT(ring.induced_velocity_m_s / ring_hover_induced, 2.0);
  // Windmill brake state, V_n = -4 v_h: momentum theory holds again, v_i = -V/2 - sqrt(V^2/4 -
  // v_h^2); the model's vortex-ring floor keeps it within 10 % below (README.md).
  const bemt::RotorSolution windmill = solve_single(model, moving({0.0, -60.0, 0.0}), 200.0);
  const double vh = std::sqrt(windmill.thrust_N / (2.0 * rho * area));
  const double descent = 60.0;
  ASSERT_GT(descent, 2.0 * vh);
  const double momentum = 0.5 * descent - std::sqrt(0.25 * descent * descent - vh * vh);
  EXPECT_LT(windmill.induced_velocity_m_s, momentum);
  EXPECT_GT(windmill.induced_velocity_m_s, 0.9 * momentum);
}

TEST(ParkedRotor, HasNoLoadsInStillAirAndOnlyDragInWind) {
  const bemt::BemtModel model(bemt_test::single_rotor_vehicle(bemt_test::test_propeller()), rho);
  const bemt::RotorSolution still = solve_single(model, fluid::BodyMotion{}, 0.0);
  EXPECT_EQ(still.thrust_N, 0.0);
  EXPECT_EQ(still.shaft_torque_Nm, 0.0);
  const bemt::RotorSolution windy = solve_single(model, moving({10.0, 0.0, 0.0}), 0.0);
  EXPECT_TRUE(std::isfinite(windy.thrust_N));
  // Air moving along -x relative to the hub pushes the parked blades along -x.
  EXPECT_LT(windy.in_plane_force_body.x(), 0.0);
}

TEST(CoaxialUnit, LowerRotorGivesLessThrustThanTheUpperInHoverAsTheClimbAnalogyPredicts) {
  const flight::Propeller p = bemt_test::test_propeller();
  const bemt::BemtModel unit(bemt_test::coaxial_unit_vehicle(p, 0.3), rho, tight_settings());
  const bemt::BemtModel solo(bemt_test::single_rotor_vehicle(p), rho, tight_settings());
  const std::vector<double> speeds{200.0, 200.0};
  const std::vector<bemt::RotorSolution> s = unit.solve_rotors(fluid::BodyMotion{}, speeds);
  const bemt::RotorSolution& upper = s[0];
  const bemt::RotorSolution& lower = s[1];
  EXPECT_LT(lower.thrust_N, 0.9 * upper.thrust_N);
  // No effect of the lower rotor on the upper one.
  EXPECT_DOUBLE_EQ(upper.thrust_N, solve_single(solo, fluid::BodyMotion{}, 200.0).thrust_N);
  // The contracted upper wake (area A/2, velocity 2 v_u) covers half the lower disk in hover,
  // so the lower rotor climbs through v_u on average: T_l = 2 rho A v_l (v_u + v_l).
  EXPECT_NEAR(lower.overlap_fraction, 0.5, 1e-12);
  EXPECT_NEAR(lower.slipstream_velocity_m_s, upper.induced_velocity_m_s, 1e-12);
  const double area = unit.disk_area_m2(1);
  EXPECT_NEAR(2.0 * rho * area * lower.induced_velocity_m_s *
                  (upper.induced_velocity_m_s + lower.induced_velocity_m_s),
              lower.thrust_N, 1e-6 * lower.thrust_N);
}

TEST(CoaxialUnit, EqualThrustHoverCostsTheMomentumTheoryInterferenceFactor) {
  // Drag-free blades: shaft power is induced power. With the upper wake contracted to A/2 at
  // 2 v_u over the lower disk, equal thrusts T give v_u = v_h, v_l (v_l + v_h) = v_h^2, so
  // v_l = (sqrt 5 - 1)/2 v_h and P = T v_h (1 + (1 + sqrt 5)/2): kappa_int = (3 + sqrt 5)/4 of
  // two isolated rotors (Leishman's exact slipstream analysis gives 1.2808; README.md).
  const bemt::BemtModel unit(bemt_test::coaxial_unit_vehicle(bemt_test::test_propeller(), 0.3), rho,
                             inviscid_settings());
  const double upper_speed = 200.0;
  auto solve_at = [&](double lower_speed) {
    return unit.solve_rotors(fluid::BodyMotion{}, std::vector<double>{upper_speed, lower_speed});
  };
  const double target = solve_at(upper_speed)[0].thrust_N;
  double speed_a = upper_speed, speed_b = 1.2 * upper_speed;
  double gap_a = solve_at(speed_a)[1].thrust_N - target,
         gap_b = solve_at(speed_b)[1].thrust_N - target;
  for (int i = 0; i < 30 && std::abs(gap_b) > 1e-10 * target; ++i) {  // secant on the lower speed
    const double next = speed_b - gap_b * (speed_b - speed_a) / (gap_b - gap_a);
    speed_a = speed_b, gap_a = gap_b;
    speed_b = next, gap_b = solve_at(speed_b)[1].thrust_N - target;
  }
  const std::vector<bemt::RotorSolution> s = solve_at(speed_b);
  ASSERT_NEAR(s[1].thrust_N, target, 1e-8 * target);
  const double vh = std::sqrt(target / (2.0 * rho * unit.disk_area_m2(0)));
  EXPECT_NEAR(s[1].induced_velocity_m_s / vh, (std::sqrt(5.0) - 1.0) / 2.0, 1e-6);
  const double power = s[0].shaft_torque_Nm * upper_speed + s[1].shaft_torque_Nm * speed_b;
  EXPECT_NEAR(power / (2.0 * target * vh), (3.0 + std::sqrt(5.0)) / 4.0, 1e-6);
}

TEST(CoaxialUnit, WithoutInterferenceTheLowerRotorActsAlone) {
  bemt::BemtSettings settings;
  settings.coaxial_interference = false;
  const bemt::BemtModel unit(bemt_test::coaxial_unit_vehicle(bemt_test::test_propeller(), 0.3), rho,
                             settings);
  const std::vector<bemt::RotorSolution> s =
      unit.solve_rotors(fluid::BodyMotion{}, std::vector<double>{200.0, 200.0});
  EXPECT_DOUBLE_EQ(s[1].thrust_N, s[0].thrust_N);
  EXPECT_EQ(s[1].slipstream_velocity_m_s, 0.0);
}

TEST(CoaxialUnit, InterferenceFadesWithForwardSpeedAsTheUpperWakeSkewsAway) {
  const flight::Propeller p = bemt_test::test_propeller();
  const double spacing = 0.3;  // [m]
  const bemt::BemtModel unit(bemt_test::coaxial_unit_vehicle(p, spacing), rho);
  // The lower rotor alone (same spin, same place) is the interference-free reference.
  const bemt::BemtModel alone(bemt_test::single_rotor_vehicle(p, Eigen::Vector3d::Zero(), -1), rho);
  const std::vector<double> speeds{200.0, 200.0};
  double previous_loss = 1.0;
  for (const double speed : {0.0, 3.0, 6.0, 12.0, 24.0, 48.0}) {
    const fluid::BodyMotion m = moving({speed, 0.0, 0.0});
    const std::vector<bemt::RotorSolution> s = unit.solve_rotors(m, speeds);
    const double isolated = solve_single(alone, m, 200.0).thrust_N;
    const double loss = 1.0 - s[1].thrust_N / isolated;
    EXPECT_LE(loss, previous_loss) << speed;
    EXPECT_GE(loss, 0.0) << speed;
    // The skewed wake sits spacing * tan(chi) downstream, chi = atan(V / v_u).
    const double displacement = spacing * speed / s[0].induced_velocity_m_s;
    const double wake_radius = p.radius_m / std::sqrt(2.0);
    if (displacement >= p.radius_m + wake_radius) {
      EXPECT_EQ(s[1].overlap_fraction, 0.0);
      EXPECT_NEAR(loss, 0.0, 1e-12) << speed;
    }
    previous_loss = loss;
  }
  EXPECT_EQ(previous_loss, 0.0);  // at 48 m/s the wake misses the lower disk
}

TEST(CircleOverlap, MatchesTheLensAreaOfEqualCirclesAndTheLimits) {
  const double r = 0.7;
  EXPECT_NEAR(bemt::circle_overlap_area(r, r, 0.0), pi * r * r, 1e-15);
  EXPECT_EQ(bemt::circle_overlap_area(r, 0.5, 1.2), 0.0);
  EXPECT_NEAR(bemt::circle_overlap_area(0.3, r, 0.2), pi * 0.09, 1e-15);  // small one inside
  for (const double d : {0.1, 0.35, 0.7, 1.1, 1.39}) {
    // Two equal circles: A = 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2).
    const double lens =
        2.0 * r * r * std::acos(d / (2.0 * r)) - 0.5 * d * std::sqrt(4.0 * r * r - d * d);
    EXPECT_NEAR(bemt::circle_overlap_area(r, r, d), lens, 1e-12) << d;
  }
}

}  // namespace
