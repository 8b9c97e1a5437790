// The turn's force balance (analysis/turn_forces.hpp) on a synthetic history whose forces are
// known by construction: a vehicle on a circle, rolled less than the plan's bank, pitched,
// sideslipping, its velocity off the circle's tangent, with a known airframe force, known
// rotor in-plane forces and a known vertical imbalance. Each term of the shortfall must come
// back as the closed form of the construction (trigonometry of the angles, not the code's dot
// products), and a force the bus's split leaves out must come back as the residual.
#include "analysis/flight_summary.hpp"
#include "analysis/turn_forces.hpp"
#include "flight/frames.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace {

using namespace flight;

constexpr double mass_kg = 400.0, gravity = 9.80665, weight = mass_kg * gravity;
constexpr double bank = 30.0 * pi / 180.0;
constexpr double center_x = 10.0, center_z = 60.0, radius = 55.0, speed = 16.0;

// What one synthetic step is made of, in the angles and force components of the construction.
struct Construction {
  double roll, pitch, yaw, sideslip, path_angle;  // [rad]
  double airframe_c, airframe_y, airframe_t;      // [N] towards the centre, up, along the tangent
  double rotor_c, rotor_y, rotor_t;                // [N] the rotors' in-plane force, likewise
  double vertical_imbalance;                       // [N] F_y - W
};

analysis::Vec3 vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The step of a construction, and the closed forms of its shortfall's terms.
struct Built {
  analysis::ForceSample sample;
  analysis::ShortfallTerms expected;
  double centripetal;  // [N] F . c
};

Built build(const Construction& k, double unsplit_towards_centre_n = 0.0) {
  const double sf = std::sin(k.roll), cf = std::cos(k.roll), st = std::sin(k.pitch), ct = std::cos(k.pitch);
  const double sb = std::sin(k.sideslip), cb = std::cos(k.sideslip), sg = std::sin(k.path_angle),
               cg = std::cos(k.path_angle);
  const Eigen::Quaterniond q = quaternion_from_euler({k.roll, k.pitch, k.yaw});
  const Eigen::Vector3d b = q * Eigen::Vector3d::UnitY(), up = Eigen::Vector3d::UnitY();
  // Horizontal: the heading e_h and its right normal n_h; the velocity turned by the sideslip
  // towards n_h; the direction to the centre turned from the velocity's normal by the path angle.
  const Eigen::Vector3d e_h(std::cos(k.yaw), 0.0, -std::sin(k.yaw)), n_h(std::sin(k.yaw), 0.0, std::cos(k.yaw));
  const Eigen::Vector3d d_v = cb * e_h + sb * n_h, n_v = -sb * e_h + cb * n_h;
  const Eigen::Vector3d c = cg * n_v - sg * d_v, t = c.cross(up);
  const Eigen::Vector3d position = Eigen::Vector3d(center_x, 50.0, center_z) - radius * c;
  // The vertical balance fixes the thrust: T cos(theta) cos(phi) + H_y + A_y = W + imbalance.
  const double thrust = (weight + k.vertical_imbalance - k.rotor_y - k.airframe_y) / (ct * cf);
  const Eigen::Vector3d airframe = k.airframe_c * c + k.airframe_y * up + k.airframe_t * t;
  const Eigen::Vector3d in_plane = k.rotor_c * c + k.rotor_y * up + k.rotor_t * t;
  const Eigen::Vector3d rotors = thrust * b + in_plane;
  Built out;
  analysis::ForceSample& s = out.sample;
  s.x_m = position.x();
  s.z_m = position.z();
  s.velocity_m_s = vec(speed * d_v + Eigen::Vector3d(0.0, -0.3, 0.0));
  s.body_x = vec(q * Eigen::Vector3d::UnitX());
  s.body_y = vec(b);
  s.roll_rad = k.roll;
  s.pitch_rad = k.pitch;
  s.force_n = vec(airframe + rotors + unsplit_towards_centre_n * c);
  s.airframe_force_n = vec(airframe);
  s.rotor_force_n = vec(rotors);
  s.thrust_n = thrust;
  // The closed forms: b . n_h = sin(phi), b . e_h = -sin(theta) cos(phi), rho = tan(phi) / cos(theta).
  const double b_n_h = sf, b_e_h = -st * cf;
  const double b_n_v = cb * b_n_h - sb * b_e_h, b_d_v = cb * b_e_h + sb * b_n_h;
  const double b_c = cg * b_n_v - sg * b_d_v;
  const double rho = std::tan(k.roll) / ct;
  analysis::ShortfallTerms& e = out.expected;
  e.roll = weight * (std::tan(bank) - std::tan(k.roll));
  e.pitch = weight * std::tan(k.roll) * (1.0 - 1.0 / ct);
  e.sideslip = thrust * (b_n_h - b_n_v);
  e.path = thrust * (b_n_v - b_c);
  e.rotor_in_plane = k.rotor_y * rho - k.rotor_c;
  e.airframe = k.airframe_y * rho - k.airframe_c;
  e.altitude_change = -k.vertical_imbalance * rho;
  e.residual = -unsplit_towards_centre_n;
  out.centripetal = thrust * b_c + k.rotor_c + k.airframe_c + unsplit_towards_centre_n;
  return out;
}

// A quarter turn whose angles and forces vary along it, as a flown one's do.
std::vector<Construction> quarter_turn() {
  std::vector<Construction> steps;
  for (int i = 0; i < 200; ++i) {
    const double u = i / 199.0, wave = std::sin(6.0 * pi * u);
    steps.push_back({deg_to_rad(28.0 + 1.5 * wave), deg_to_rad(4.0 + wave), -u * pi / 2.0, deg_to_rad(2.0 - wave),
                     deg_to_rad(1.0 + 0.5 * wave), -35.0 + 10.0 * wave, 20.0, -150.0, 40.0 * wave, -15.0, 8.0,
                     -60.0 + 30.0 * wave});
  }
  return steps;
}

const analysis::BalanceInputs inputs{mass_kg, gravity, bank};

TEST(TurnForces, EachTermOfTheShortfallIsTheConstructionsKnownForce) {
  for (const Construction& k : quarter_turn()) {
    const Built built = build(k);
    const analysis::ShortfallTerms t = analysis::shortfall_terms(built.sample, center_x, center_z, inputs);
    const analysis::ShortfallTerms& e = built.expected;
    EXPECT_NEAR(t.roll, e.roll, 1e-9);
    EXPECT_NEAR(t.pitch, e.pitch, 1e-9);
    EXPECT_NEAR(t.sideslip, e.sideslip, 1e-9);
    EXPECT_NEAR(t.path, e.path, 1e-9);
    EXPECT_NEAR(t.rotor_in_plane, e.rotor_in_plane, 1e-9);
    EXPECT_NEAR(t.airframe, e.airframe, 1e-9);
    EXPECT_NEAR(t.altitude_change, e.altitude_change, 1e-9);
    EXPECT_NEAR(t.residual, 0.0, 1e-9);
    EXPECT_NEAR(analysis::force_towards(built.sample, center_x, center_z), built.centripetal, 1e-9);
    EXPECT_NEAR(t.sum(), weight * std::tan(bank) - built.centripetal, 1e-9);
  }
}

TEST(TurnForces, AForceTheBusDoesNotSplitIsTheResidual) {
  const Built built = build(quarter_turn()[17], 50.0);
  const analysis::ShortfallTerms t = analysis::shortfall_terms(built.sample, center_x, center_z, inputs);
  EXPECT_NEAR(t.residual, -50.0, 1e-9);
  EXPECT_NEAR(t.airframe, built.expected.airframe, 1e-9);
  EXPECT_NEAR(t.sum(), weight * std::tan(bank) - built.centripetal, 1e-9);
}

TEST(TurnForces, SectionMeansGiveThePredictedRadiusAndTheFluctuation) {
  std::vector<analysis::ForceSample> section;
  double f_sum = 0.0, f_sq = 0.0, v_sq = 0.0, roll_term = 0.0, airframe_term = 0.0;
  for (const Construction& k : quarter_turn()) {
    const Built built = build(k);
    section.push_back(built.sample);
    f_sum += built.centripetal;
    f_sq += built.centripetal * built.centripetal;
    v_sq += speed * speed;
    roll_term += built.expected.roll;
    airframe_term += built.expected.airframe;
  }
  const double n = static_cast<double>(section.size()), mean = f_sum / n;
  const analysis::TurnForceBalance b = analysis::turn_force_balance(section, center_x, center_z, radius, inputs);
  EXPECT_EQ(b.samples, section.size());
  EXPECT_NEAR(b.centripetal_mean_n, mean, 1e-9);
  EXPECT_NEAR(b.centripetal_std_n, std::sqrt(f_sq / n - mean * mean), 1e-6);
  EXPECT_GT(b.centripetal_std_n, 1.0);  // the construction does fluctuate
  EXPECT_NEAR(b.mean_square_speed_m2_s2, v_sq / n, 1e-9);
  EXPECT_NEAR(b.predicted_radius_m, mass_kg * speed * speed / mean, 1e-9);
  EXPECT_NEAR(b.mv2_over_r_mean_n, mass_kg * speed * speed / radius, 1e-9);
  EXPECT_NEAR(b.coordinated_n, weight * std::tan(bank), 1e-9);
  EXPECT_NEAR(b.shortfall_n, weight * std::tan(bank) - mean, 1e-9);
  EXPECT_NEAR(b.terms.roll, roll_term / n, 1e-9);
  EXPECT_NEAR(b.terms.airframe, airframe_term / n, 1e-9);
  EXPECT_NEAR(b.terms.sum(), b.shortfall_n, 1e-9);
  EXPECT_THROW((void)analysis::turn_force_balance({}, center_x, center_z, radius, inputs), std::invalid_argument);
  EXPECT_THROW((void)analysis::turn_force_balance(section, center_x, center_z, radius, {0.0, gravity, bank}),
               std::invalid_argument);
}

// A left turn (negative bank) is the mirror image of the right one: the same terms.
TEST(TurnForces, ALeftTurnMirrorsARightOne) {
  const Construction k = quarter_turn()[40];
  const Built right = build(k);
  analysis::ForceSample left = right.sample;
  const double mirrored_center_z = 2.0 * 50.0 - center_z;  // mirror the plane z -> 100 - z
  left.z_m = 100.0 - left.z_m;
  for (analysis::Vec3* v : {&left.velocity_m_s, &left.force_n, &left.airframe_force_n, &left.rotor_force_n})
    (*v)[2] = -(*v)[2];
  // Mirroring z flips the body z axis: heading and rotor axis mirror, roll changes sign.
  left.body_x[2] = -left.body_x[2];
  left.body_y[2] = -left.body_y[2];
  left.roll_rad = -left.roll_rad;
  const analysis::ShortfallTerms r = analysis::shortfall_terms(right.sample, center_x, center_z, inputs);
  const analysis::ShortfallTerms l =
      analysis::shortfall_terms(left, center_x, mirrored_center_z, {mass_kg, gravity, -bank});
  EXPECT_NEAR(l.roll, r.roll, 1e-9);
  EXPECT_NEAR(l.sideslip, r.sideslip, 1e-9);
  EXPECT_NEAR(l.path, r.path, 1e-9);
  EXPECT_NEAR(l.airframe, r.airframe, 1e-9);
  EXPECT_NEAR(l.residual, 0.0, 1e-9);
}

// The table's rows after the turn: the roll past level once the turn phase ends, and the
// fall below the start altitude, each with its time.
TEST(TurnForces, SummaryGivesTheRollOvershootAfterTheTurnAndTheAltitudeLoss) {
  analysis::SummaryInputs in;
  in.target_speed_m_s = speed;
  in.speed_tolerance_m_s = 0.5;
  in.bank_rad = bank;
  in.mass_kg = mass_kg;
  std::vector<analysis::TrajectorySample> samples;
  for (int i = 0; i <= 300; ++i) {
    analysis::TrajectorySample p;
    p.time_s = 0.05 * i;
    const double angle = std::min(i, 200) * 0.05 * speed / radius;
    p.x_m = radius * std::sin(angle);
    p.z_m = radius * (1.0 - std::cos(angle));
    p.y_m = 50.0 - (p.time_s > 11.0 ? 0.4 * std::sin(pi * (p.time_s - 11.0) / 4.0) : 0.0);  // lowest at 13 s
    p.forward_speed_m_s = p.horizontal_speed_m_s = speed;
    p.phase = i < 20 ? 0 : i < 200 ? 1 : 2;  // the turn from 1 s to 10 s
    // Level after the turn with one swing past level to -6 deg at 10.5 s.
    p.roll_rad = p.phase == 1 ? bank : p.phase == 2 ? -deg_to_rad(6.0) * std::exp(-std::pow((p.time_s - 10.5) / 0.3, 2)) : 0.0;
    p.forces.velocity_m_s = {speed * std::cos(angle), 0.0, speed * std::sin(angle)};
    samples.push_back(p);
  }
  const analysis::FlightSummary s = analysis::summarize(samples, in);
  EXPECT_NEAR(s.turn_end_time_s, 10.0, 1e-9);
  EXPECT_NEAR(s.roll_overshoot_after_turn_deg, 6.0, 1e-9);
  EXPECT_NEAR(s.roll_overshoot_time_s, 10.5, 1e-9);
  EXPECT_NEAR(s.altitude_loss_m, 0.4, 1e-9);
  EXPECT_NEAR(s.altitude_loss_time_s, 13.0, 1e-9);
  EXPECT_NEAR(s.turning_radius_m, radius, 1e-6);
  ASSERT_TRUE(s.force_balance.has_value());  // the mass was given
  EXPECT_EQ(s.force_balance->samples, s.section_samples);
}

}  // namespace
