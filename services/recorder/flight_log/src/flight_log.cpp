#include "flight_log/flight_log.hpp"

#include "flight/frames.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace flight::flight_log {

msg::AutopilotStatus status_from_state(const msg::VehicleState& s, double bank_rad) {
  msg::AutopilotStatus a;
  a.step = s.step;
  a.time = s.time;
  const Eigen::Quaterniond q(s.orientation[0], s.orientation[1], s.orientation[2], s.orientation[3]);
  const EulerAngles e = euler_from_quaternion(q);
  a.roll = e.roll;
  a.pitch = e.pitch;
  a.yaw = e.yaw;
  a.forward_speed = s.velocity[0] * std::cos(e.yaw) - s.velocity[2] * std::sin(e.yaw);
  a.phase = bank_rad != 0.0 && std::abs(e.roll) > 0.5 * std::abs(bank_rad) ? 1 : 0;
  return a;
}

msg::AutopilotStatus status_of(const StepRecord& step, double bank_rad) {
  return step.status ? *step.status : status_from_state(step.state, bank_rad);
}

namespace {

analysis::Vec3 vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The attitude and loads of the force balance. Every rotor's axis of the vehicles here is body
// y (vehicles/*.json); a rotor canted off it would put its thrust's off-axis part into the
// balance's rotor in-plane term, where it still sums correctly.
analysis::ForceSample force_sample(const msg::VehicleState& s, const msg::BodyLoads& l) {
  analysis::ForceSample f;
  const Eigen::Quaterniond q = Eigen::Quaterniond(s.orientation[0], s.orientation[1], s.orientation[2],
                                                  s.orientation[3]).normalized();
  const EulerAngles e = euler_from_quaternion(q);
  f.x_m = s.position[0];
  f.z_m = s.position[2];
  f.velocity_m_s = s.velocity;
  f.body_x = vec3(q * Eigen::Vector3d::UnitX());
  f.body_y = vec3(q * Eigen::Vector3d::UnitY());
  f.roll_rad = e.roll;
  f.pitch_rad = e.pitch;
  f.force_n = l.force;
  f.airframe_force_n = l.fuselage_force;
  for (std::size_t i = 0; i < l.rotor_force.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) f.rotor_force_n[axis] += l.rotor_force[i][axis];
    f.thrust_n += l.rotor_thrust[i];
  }
  return f;
}

}  // namespace

analysis::TrajectorySample trajectory_sample(const msg::VehicleState& s, const msg::AutopilotStatus& a,
                                             const msg::BodyLoads& l) {
  analysis::TrajectorySample t;
  t.forces = force_sample(s, l);
  t.time_s = s.time;
  t.x_m = s.position[0];
  t.y_m = s.position[1];
  t.z_m = s.position[2];
  t.forward_speed_m_s = a.forward_speed;
  t.horizontal_speed_m_s = std::hypot(s.velocity[0], s.velocity[2]);
  t.roll_rad = a.roll;
  t.phase = a.phase;
  return t;
}

analysis::SummaryInputs summary_inputs(const Scenario& scenario, double mass_kg) {
  analysis::SummaryInputs in;
  in.mass_kg = mass_kg;
  in.target_speed_m_s = scenario.plan.target_speed_m_s;
  in.speed_tolerance_m_s = scenario.plan.speed_tolerance_m_s;
  in.bank_rad = scenario.plan.bank_rad;
  in.gravity_m_s2 = scenario.gravity_m_s2;
  return in;
}

double percent_over(double value, double reference) {
  return reference > 0.0 && value > 0.0 ? 100.0 * (value / reference - 1.0) : 0.0;
}

nlohmann::json force_balance_json(const analysis::TurnForceBalance& b, double fitted_radius_m, double theory_radius_m) {
  const analysis::ShortfallTerms& t = b.terms;
  // r_fit / r_theory = (<v^2> / v_target^2) (W tan(bank) / <F_c>) (r_fit / r_pred), with
  // m <v^2> = r_pred <F_c> and m v_target^2 = r_theory W tan(bank).
  const bool factors = b.predicted_radius_m > 0.0 && theory_radius_m > 0.0 && fitted_radius_m > 0.0;
  const nlohmann::json radius_factors =
      factors ? nlohmann::json{{"speed", b.predicted_radius_m * b.centripetal_mean_n / (theory_radius_m * b.coordinated_n)},
                               {"force", b.coordinated_n / b.centripetal_mean_n},
                               {"path", fitted_radius_m / b.predicted_radius_m},
                               {"product", fitted_radius_m / theory_radius_m}}
              : nlohmann::json();
  return {
      {"definition", "analysis/turn_forces.hpp: F_c = F . c (c: to the fitted centre), r_pred = m <v^2> / <F_c>, "
                     "shortfall = m g tan(bank) - <F_c> = the sum of the terms (section means); radius_factors: "
                     "r_fit / r_theory = speed (<v^2> / v_target^2) x force (m g tan(bank) / <F_c>) x path (r_fit / r_pred)"},
      {"samples", b.samples},
      {"centripetal_mean_N", b.centripetal_mean_n},
      {"centripetal_std_N", b.centripetal_std_n},
      {"centripetal_fluctuation_percent", b.centripetal_mean_n != 0.0 ? 100.0 * b.centripetal_std_n / b.centripetal_mean_n : 0.0},
      {"centripetal_min_N", b.centripetal_min_n},
      {"centripetal_max_N", b.centripetal_max_n},
      {"mv2_over_r_mean_N", b.mv2_over_r_mean_n},
      {"coordinated_N", b.coordinated_n},
      {"coordinated_flown_roll_N", b.coordinated_flown_n},
      {"mean_square_speed_m2_s2", b.mean_square_speed_m2_s2},
      {"predicted_radius_m", b.predicted_radius_m},
      {"fitted_radius_m", fitted_radius_m},
      {"fitted_vs_predicted_percent", percent_over(fitted_radius_m, b.predicted_radius_m)},
      {"shortfall_N", b.shortfall_n},
      {"radius_factors", radius_factors},
      {"shortfall_terms_N",
       {{"roll", t.roll},
        {"pitch", t.pitch},
        {"sideslip", t.sideslip},
        {"path_off_circle", t.path},
        {"rotor_in_plane", t.rotor_in_plane},
        {"airframe", t.airframe},
        {"altitude_change", t.altitude_change},
        {"residual", t.residual}}},
  };
}

nlohmann::json summary_json(const FlightIdentity& flight, const analysis::FlightSummary& s) {
  nlohmann::json j = {
      {"steps", flight.steps},
      {"flight_time_s", flight.flight_time_s},
      {"autopilot_status_used", flight.autopilot_status},
      {"time_to_target_speed_s", s.time_to_target_speed_s},
      {"peak_roll_deg", s.peak_roll_deg},
      {"distance_x_m", s.distance_x_m},
      {"turning_radius_m", s.turning_radius_m},
      {"fit_rms_m", s.fit_rms_m},
      {"theory_radius_m", s.theory_radius_m},
      {"theory_radius_flown_m", s.theory_radius_flown_m},
      {"radius_vs_theory_percent", percent_over(s.turning_radius_m, s.theory_radius_m)},
      {"radius_vs_flown_theory_percent", percent_over(s.turning_radius_m, s.theory_radius_flown_m)},
      {"section_mean_speed_kmh", ms_to_kmh(s.section_mean_speed_m_s)},
      {"section_mean_roll_deg", s.section_mean_roll_deg},
      {"section_samples", s.section_samples},
      {"altitude_min_m", s.altitude_min_m},
      {"altitude_max_m", s.altitude_max_m},
      {"altitude_loss_m", s.altitude_loss_m},
      {"altitude_loss_time_s", s.altitude_loss_time_s},
      {"turn_end_time_s", s.turn_end_time_s},
      {"roll_overshoot_after_turn_deg", s.roll_overshoot_after_turn_deg},
      {"roll_overshoot_time_s", s.roll_overshoot_time_s},
      {"force_balance", s.force_balance ? force_balance_json(*s.force_balance, s.turning_radius_m, s.theory_radius_m) : nlohmann::json()},
  };
  if (flight.run_info) {
    const msg::RunInfo& info = *flight.run_info;
    j["run_id"] = info.run_id;
    j["scenario"] = info.scenario;
    j["vehicle"] = info.vehicle;
    j["fidelity"] = info.fidelity;
    j["config_hash"] = info.config_hash;
    j["time_step_s"] = info.time_step;
  }
  return j;
}

}  // namespace flight::flight_log
