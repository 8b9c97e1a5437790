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

FlightSummary summarize(const std::vector<TrajectorySample>& samples, const SummaryInputs& in) {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  constexpr std::uint32_t turn_phase = 1;
  FlightSummary s;
  s.theory_radius_m = coordinated_turn_radius(in.target_speed_m_s, in.bank_rad, in.gravity_m_s2);
  if (samples.empty()) return s;
  s.altitude_min_m = s.altitude_max_m = samples.front().y_m;
  std::size_t turn_end = samples.size();
  bool turned = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& p = samples[i];
    if (s.time_to_target_speed_s < 0.0 &&
        std::abs(p.forward_speed_m_s - in.target_speed_m_s) < in.speed_tolerance_m_s)
      s.time_to_target_speed_s = p.time_s;
    s.peak_roll_deg = std::max(s.peak_roll_deg, std::abs(p.roll_rad) * deg);
    s.altitude_min_m = std::min(s.altitude_min_m, p.y_m);
    s.altitude_max_m = std::max(s.altitude_max_m, p.y_m);
    if (p.phase == turn_phase) turned = true;
    if (turned && p.phase != turn_phase && turn_end == samples.size()) turn_end = i;
  }
  const std::size_t distance_end = std::min(turn_end, samples.size() - 1);
  s.distance_x_m = samples[distance_end].x_m - samples.front().x_m;

  // The banked section of the turn phase.
  std::vector<double> xs, zs;
  double speed_sum = 0.0, roll_sum = 0.0;
  bool banked = false;
  for (std::size_t i = 0; i < turn_end; ++i) {
    const auto& p = samples[i];
    if (p.phase != turn_phase) continue;
    if (!banked && std::abs(p.roll_rad) >= in.section_roll_fraction * std::abs(in.bank_rad)) banked = true;
    if (!banked) continue;
    xs.push_back(p.x_m);
    zs.push_back(p.z_m);
    speed_sum += p.horizontal_speed_m_s;
    roll_sum += std::abs(p.roll_rad);
  }
  s.section_samples = xs.size();
  if (xs.size() >= 3) {
    const Circle c = fit_circle(xs, zs);
    s.turning_radius_m = c.radius;
    s.fit_rms_m = c.rms_residual;
    s.fit_center_x_m = c.center_x;
    s.fit_center_z_m = c.center_z;
    s.section_mean_speed_m_s = speed_sum / static_cast<double>(xs.size());
    const double mean_roll = roll_sum / static_cast<double>(xs.size());
    s.section_mean_roll_deg = mean_roll * deg;
    s.theory_radius_flown_m = coordinated_turn_radius(s.section_mean_speed_m_s, mean_roll, in.gravity_m_s2);
  }
  return s;
}

}  // namespace analysis
