#include "exact_solutions.hpp"

#include <cmath>
#include <stdexcept>

namespace cfd_test {

ExactRiemann::ExactRiemann(State1D left, State1D right, double gamma)
    : left_(left), right_(right), gamma_(gamma),
      c_left_(std::sqrt(gamma * left.p / left.rho)), c_right_(std::sqrt(gamma * right.p / right.rho)) {
  if (2.0 / (gamma_ - 1.0) * (c_left_ + c_right_) <= right_.u - left_.u)
    throw std::invalid_argument("ExactRiemann: the data create a vacuum");
  // Newton on f_L(p) + f_R(p) + (u_R - u_L) = 0 from the two-rarefaction guess (Toro 4.46).
  const double z = (gamma_ - 1.0) / (2.0 * gamma_);
  double p = std::pow((c_left_ + c_right_ - 0.5 * (gamma_ - 1.0) * (right_.u - left_.u)) /
                          (c_left_ / std::pow(left_.p, z) + c_right_ / std::pow(right_.p, z)),
                      1.0 / z);
  for (int iteration = 0; iteration < 100; ++iteration) {
    double dl = 0.0, dr = 0.0;
    const double fl = pressure_function(p, left_, c_left_, dl);
    const double fr = pressure_function(p, right_, c_right_, dr);
    const double next = std::max(1e-14, p - (fl + fr + right_.u - left_.u) / (dl + dr));
    const bool done = std::abs(next - p) < 1e-15 * (next + p);
    p = next;
    if (done) break;
  }
  p_star_ = p;
  double dl = 0.0, dr = 0.0;
  u_star_ = 0.5 * (left_.u + right_.u) +
            0.5 * (pressure_function(p, right_, c_right_, dr) - pressure_function(p, left_, c_left_, dl));
}

double ExactRiemann::pressure_function(double p, const State1D& side, double c, double& derivative) const {
  if (p > side.p) {  // shock (Toro 4.6, 4.37)
    const double a = 2.0 / ((gamma_ + 1.0) * side.rho);
    const double b = (gamma_ - 1.0) / (gamma_ + 1.0) * side.p;
    const double root = std::sqrt(a / (p + b));
    derivative = root * (1.0 - 0.5 * (p - side.p) / (p + b));
    return (p - side.p) * root;
  }
  // rarefaction (Toro 4.7, 4.37)
  const double ratio = p / side.p;
  derivative = 1.0 / (side.rho * c) * std::pow(ratio, -(gamma_ + 1.0) / (2.0 * gamma_));
  return 2.0 * c / (gamma_ - 1.0) * (std::pow(ratio, (gamma_ - 1.0) / (2.0 * gamma_)) - 1.0);
}

State1D ExactRiemann::sample(double s) const {
  const double g = gamma_;
  const double gm = (g - 1.0) / (g + 1.0);
  if (s <= u_star_) {  // left of the contact
    const State1D& w = left_;
    const double c = c_left_;
    if (p_star_ > w.p) {  // left shock
      const double ratio = p_star_ / w.p;
      const double speed = w.u - c * std::sqrt((g + 1.0) / (2.0 * g) * ratio + (g - 1.0) / (2.0 * g));
      if (s <= speed) return w;
      return {w.rho * (ratio + gm) / (gm * ratio + 1.0), u_star_, p_star_};
    }
    const double head = w.u - c;
    const double c_star = c * std::pow(p_star_ / w.p, (g - 1.0) / (2.0 * g));
    const double tail = u_star_ - c_star;
    if (s <= head) return w;
    if (s >= tail) return {w.rho * std::pow(p_star_ / w.p, 1.0 / g), u_star_, p_star_};
    const double factor = 2.0 / (g + 1.0) + gm / c * (w.u - s);  // inside the fan (Toro 4.56)
    return {w.rho * std::pow(factor, 2.0 / (g - 1.0)), 2.0 / (g + 1.0) * (c + 0.5 * (g - 1.0) * w.u + s),
            w.p * std::pow(factor, 2.0 * g / (g - 1.0))};
  }
  const State1D& w = right_;
  const double c = c_right_;
  if (p_star_ > w.p) {  // right shock
    const double ratio = p_star_ / w.p;
    const double speed = w.u + c * std::sqrt((g + 1.0) / (2.0 * g) * ratio + (g - 1.0) / (2.0 * g));
    if (s >= speed) return w;
    return {w.rho * (ratio + gm) / (gm * ratio + 1.0), u_star_, p_star_};
  }
  const double head = w.u + c;
  const double c_star = c * std::pow(p_star_ / w.p, (g - 1.0) / (2.0 * g));
  const double tail = u_star_ + c_star;
  if (s >= head) return w;
  if (s <= tail) return {w.rho * std::pow(p_star_ / w.p, 1.0 / g), u_star_, p_star_};
  const double factor = 2.0 / (g + 1.0) - gm / c * (w.u - s);
  return {w.rho * std::pow(factor, 2.0 / (g - 1.0)), 2.0 / (g + 1.0) * (-c + 0.5 * (g - 1.0) * w.u + s),
          w.p * std::pow(factor, 2.0 * g / (g - 1.0))};
}

SimpleWave::SimpleWave(std::function<double(double)> initial_velocity, double gamma)
    : u0_(std::move(initial_velocity)), gamma_(gamma) {}

State1D SimpleWave::at(double x, double t) const {
  // Solve x = xi + (1 + (gamma+1)/2 u0(xi)) t for the foot xi of the characteristic by
  // bisection: the map is increasing in xi before the characteristics cross.
  const double k = 0.5 * (gamma_ + 1.0);
  auto position = [&](double xi) { return xi + (1.0 + k * u0_(xi)) * t; };
  double low = x - 2.0 * t - 1.0, high = x + 1.0;
  for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
    const double middle = 0.5 * (low + high);
    (position(middle) < x ? low : high) = middle;
  }
  const double u = u0_(0.5 * (low + high));
  const double c = 1.0 + 0.5 * (gamma_ - 1.0) * u;  // u - 2c/(gamma-1) = -2/(gamma-1)
  const double rho = std::pow(c, 2.0 / (gamma_ - 1.0));
  return {rho, u, std::pow(rho, gamma_) / gamma_};
}

}  // namespace cfd_test
