#include "analysis/flight_summary.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace analysis {

Circle fit_circle(const std::vector<double>& x, const std::vector<double>& z) {
  const std::size_t n = x.size();
  if (n < 3 || z.size() != n) throw std::invalid_argument("circle fit needs at least 3 points");
  // Centre the data for conditioning.
  double mx = 0.0, mz = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], mz += z[i];
  mx /= static_cast<double>(n);
  mz /= static_cast<double>(n);
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = x[i] - mx, w = z[i] - mz;
    a(i, 0) = u;
    a(i, 1) = w;
    a(i, 2) = 1.0;
    b(i) = -(u * u + w * w);
  }
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  double cu = -def(0) / 2.0, cw = -def(1) / 2.0;
  const double r2 = cu * cu + cw * cw - def(2);
  if (!(r2 > 0.0) || !std::isfinite(r2)) throw std::invalid_argument("points are collinear");
  double r = std::sqrt(r2);
  // Gauss-Newton on d_i = |p_i - c| - r.
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::MatrixXd j(n, 3);
    Eigen::VectorXd d(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double du = x[i] - mx - cu, dw = z[i] - mz - cw;
      const double dist = std::hypot(du, dw);
      d(i) = dist - r;
      j(i, 0) = -du / dist;
      j(i, 1) = -dw / dist;
      j(i, 2) = -1.0;
    }
    const Eigen::Vector3d step = j.colPivHouseholderQr().solve(-d);
    cu += step(0);
    cw += step(1);
    r += step(2);
    if (step.norm() < 1e-12 * (1.0 + r)) break;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = std::hypot(x[i] - mx - cu, z[i] - mz - cw) - r;
    sum += e * e;
  }
  return {cu + mx, cw + mz, r, std::sqrt(sum / static_cast<double>(n))};
}

double coordinated_turn_radius(double speed_m_s, double bank_rad, double gravity_m_s2) {
  return speed_m_s * speed_m_s / (gravity_m_s2 * std::tan(std::abs(bank_rad)));
}

namespace {
constexpr double deg_per_rad = 180.0 / 3.14159265358979323846;
constexpr std::uint32_t turn_phase = 1;

// The sample's forces at the sample's position (one position for the fit and the balance).
ForceSample with_position(const TrajectorySample& p) {
  ForceSample f = p.forces;
  f.x_m = p.x_m;
  f.z_m = p.z_m;
  return f;
}
}  // namespace

void SummaryAccumulator::add(const TrajectorySample& p) {
  Scalars& s = scalars_;
  if (s.samples == 0) {
    s.altitude_min_m = s.altitude_max_m = s.altitude_start_m = p.y_m;
    s.first_x_m = p.x_m;
  }
  ++s.samples;
  if (s.time_to_target_speed_s < 0.0 &&
      std::abs(p.forward_speed_m_s - inputs_.target_speed_m_s) < inputs_.speed_tolerance_m_s)
    s.time_to_target_speed_s = p.time_s;
  s.peak_roll_rad = std::max(s.peak_roll_rad, std::abs(p.roll_rad));
  if (p.y_m < s.altitude_min_m) {
    s.altitude_min_m = p.y_m;
    s.altitude_min_time_s = p.time_s;
  }
  s.altitude_max_m = std::max(s.altitude_max_m, p.y_m);
  if (s.turn_ended) {
    // Past level, away from the turn's side.
    const double past_level = (inputs_.bank_rad < 0.0 ? 1.0 : -1.0) * p.roll_rad;
    if (past_level > s.overshoot_after_rad) {
      s.overshoot_after_rad = past_level;
      s.overshoot_time_s = p.time_s;
    }
    return;
  }
  if (p.phase == turn_phase) s.turned = true;
  // The distance in x runs to the first sample after the turn (or the last one).
  s.distance_end_x_m = p.x_m;
  if (s.turned && p.phase != turn_phase) {
    s.turn_ended = true;
    s.turn_end_time_s = p.time_s;
    return;
  }
  // The banked section of the turn phase.
  if (p.phase != turn_phase) return;
  if (!s.banked && std::abs(p.roll_rad) >= inputs_.section_roll_fraction * std::abs(inputs_.bank_rad)) s.banked = true;
  if (s.banked) section_.push_back({with_position(p), p.horizontal_speed_m_s, std::abs(p.roll_rad)});
}

FlightSummary SummaryAccumulator::result() const {
  const Scalars& sc = scalars_;
  FlightSummary s;
  s.theory_radius_m = coordinated_turn_radius(inputs_.target_speed_m_s, inputs_.bank_rad, inputs_.gravity_m_s2);
  if (sc.samples == 0) return s;
  s.time_to_target_speed_s = sc.time_to_target_speed_s;
  s.peak_roll_deg = sc.peak_roll_rad * deg_per_rad;
  s.altitude_min_m = sc.altitude_min_m;
  s.altitude_max_m = sc.altitude_max_m;
  s.distance_x_m = sc.distance_end_x_m - sc.first_x_m;
  s.altitude_loss_m = sc.altitude_start_m - sc.altitude_min_m;
  s.altitude_loss_time_s = sc.altitude_min_time_s;
  s.turn_end_time_s = sc.turn_end_time_s;
  s.roll_overshoot_after_turn_deg = sc.overshoot_after_rad * deg_per_rad;
  s.roll_overshoot_time_s = sc.overshoot_time_s;
  s.section_samples = section_.size();
  if (section_.size() < 3) return s;
  std::vector<double> xs, zs;
  double speed_sum = 0.0, roll_sum = 0.0;
  for (const SectionPoint& p : section_) {
    xs.push_back(p.forces.x_m);
    zs.push_back(p.forces.z_m);
    speed_sum += p.horizontal_speed_m_s;
    roll_sum += p.abs_roll_rad;
  }
  const Circle c = fit_circle(xs, zs);
  s.turning_radius_m = c.radius;
  s.fit_rms_m = c.rms_residual;
  s.fit_center_x_m = c.center_x;
  s.fit_center_z_m = c.center_z;
  const auto n = static_cast<double>(section_.size());
  s.section_mean_speed_m_s = speed_sum / n;
  const double mean_roll = roll_sum / n;
  s.section_mean_roll_deg = mean_roll * deg_per_rad;
  s.theory_radius_flown_m = coordinated_turn_radius(s.section_mean_speed_m_s, mean_roll, inputs_.gravity_m_s2);
  if (inputs_.mass_kg > 0.0) {
    std::vector<ForceSample> forces;
    forces.reserve(section_.size());
    for (const SectionPoint& p : section_) forces.push_back(p.forces);
    s.force_balance = turn_force_balance(forces, c.center_x, c.center_z, c.radius,
                                         {inputs_.mass_kg, inputs_.gravity_m_s2, inputs_.bank_rad});
  }
  return s;
}

FlightSummary summarize(const std::vector<TrajectorySample>& samples, const SummaryInputs& in) {
  SummaryAccumulator accumulator(in);
  for (const TrajectorySample& p : samples) accumulator.add(p);
  return accumulator.result();
}

}  // namespace analysis
