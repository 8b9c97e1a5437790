#include "analysis/turn_forces.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace analysis {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The unit horizontal normal of the horizontal direction (dx, dz) on the side s (+1: to its
// right, towards +z of a heading +x). Zero for a vertical direction.
Vec3 horizontal_normal(double dx, double dz, double side) {
  const double length = std::hypot(dx, dz);
  if (length <= 0.0) return {0.0, 0.0, 0.0};
  return {-side * dz / length, 0.0, side * dx / length};
}

// The unit horizontal vector from the sample to the centre.
Vec3 towards_centre(const ForceSample& p, double cx, double cz) {
  const double dx = cx - p.x_m, dz = cz - p.z_m;
  const double length = std::hypot(dx, dz);
  if (length <= 0.0) return {0.0, 0.0, 0.0};
  return {dx / length, 0.0, dz / length};
}

}  // namespace

double force_towards(const ForceSample& p, double cx, double cz) {
  return dot(p.force_n, towards_centre(p, cx, cz));
}

double ShortfallTerms::sum() const {
  return roll + pitch + sideslip + path + rotor_in_plane + airframe + altitude_change + residual;
}

ShortfallTerms shortfall_terms(const ForceSample& p, double cx, double cz, const BalanceInputs& in) {
  const double side = in.bank_rad < 0.0 ? -1.0 : 1.0;
  const double weight = in.mass_kg * in.gravity_m_s2;
  const Vec3 c = towards_centre(p, cx, cz);
  const Vec3 n_h = horizontal_normal(p.body_x[0], p.body_x[2], side);
  const Vec3 n_v = horizontal_normal(p.velocity_m_s[0], p.velocity_m_s[2], side);
  const double tan_roll = std::tan(side * p.roll_rad);
  const double rho = tan_roll / std::cos(p.pitch_rad);  // (b . n_h) / (b . y)
  const double thrust = p.thrust_n;
  // H = rotors' force - T b: their in-plane part.
  const Vec3 h = {p.rotor_force_n[0] - thrust * p.body_y[0], p.rotor_force_n[1] - thrust * p.body_y[1],
                  p.rotor_force_n[2] - thrust * p.body_y[2]};
  const Vec3& a = p.airframe_force_n;
  ShortfallTerms t;
  t.roll = weight * (std::tan(std::abs(in.bank_rad)) - tan_roll);
  t.pitch = weight * (tan_roll - rho);
  t.sideslip = thrust * (dot(p.body_y, n_h) - dot(p.body_y, n_v));
  t.path = thrust * (dot(p.body_y, n_v) - dot(p.body_y, c));
  t.rotor_in_plane = h[1] * rho - dot(h, c);
  t.airframe = a[1] * rho - dot(a, c);
  t.altitude_change = -(p.force_n[1] - weight) * rho;
  // What the named terms do not hold: the whole shortfall less their sum (zero when
  // F = T b + H + A, that is when the bus's total is the airframe's plus the rotors' forces,
  // and b . n_h / b . y = rho, the Euler convention).
  const double shortfall = weight * std::tan(std::abs(in.bank_rad)) - dot(p.force_n, c);
  t.residual = shortfall - t.sum();
  return t;
}

TurnForceBalance turn_force_balance(const std::vector<ForceSample>& section, double cx, double cz,
                                    double fitted_radius_m, const BalanceInputs& in) {
  if (section.empty()) throw std::invalid_argument("the force balance needs a section of the turn");
  if (!(in.mass_kg > 0.0)) throw std::invalid_argument("the force balance needs the vehicle's mass");
  const double side = in.bank_rad < 0.0 ? -1.0 : 1.0;
  const double weight = in.mass_kg * in.gravity_m_s2;
  TurnForceBalance b;
  b.samples = section.size();
  const auto n = static_cast<double>(section.size());
  double sum = 0.0, sum_sq = 0.0, speed_sq = 0.0, tan_roll = 0.0;
  b.centripetal_min_n = b.centripetal_max_n = force_towards(section.front(), cx, cz);
  ShortfallTerms& m = b.terms;
  for (const ForceSample& p : section) {
    const double f = force_towards(p, cx, cz);
    sum += f;
    sum_sq += f * f;
    b.centripetal_min_n = std::min(b.centripetal_min_n, f);
    b.centripetal_max_n = std::max(b.centripetal_max_n, f);
    speed_sq += p.velocity_m_s[0] * p.velocity_m_s[0] + p.velocity_m_s[2] * p.velocity_m_s[2];
    tan_roll += std::tan(side * p.roll_rad);
    const ShortfallTerms t = shortfall_terms(p, cx, cz, in);
    m.roll += t.roll, m.pitch += t.pitch, m.sideslip += t.sideslip, m.path += t.path;
    m.rotor_in_plane += t.rotor_in_plane, m.airframe += t.airframe;
    m.altitude_change += t.altitude_change, m.residual += t.residual;
  }
  for (double* term : {&m.roll, &m.pitch, &m.sideslip, &m.path, &m.rotor_in_plane, &m.airframe,
                       &m.altitude_change, &m.residual})
    *term /= n;
  b.centripetal_mean_n = sum / n;
  b.centripetal_std_n = std::sqrt(std::max(0.0, sum_sq / n - b.centripetal_mean_n * b.centripetal_mean_n));
  b.mean_square_speed_m2_s2 = speed_sq / n;
  b.mv2_over_r_mean_n = fitted_radius_m > 0.0 ? in.mass_kg * b.mean_square_speed_m2_s2 / fitted_radius_m : 0.0;
  b.coordinated_n = weight * std::tan(std::abs(in.bank_rad));
  b.coordinated_flown_n = weight * tan_roll / n;
  b.predicted_radius_m =
      b.centripetal_mean_n > 0.0 ? in.mass_kg * b.mean_square_speed_m2_s2 / b.centripetal_mean_n : -1.0;
  b.shortfall_n = b.coordinated_n - b.centripetal_mean_n;
  return b;
}

}  // namespace analysis
