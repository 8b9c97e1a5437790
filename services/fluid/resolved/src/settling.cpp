// When a started rotor's loads have settled; see resolved/settling.hpp.

#include "resolved/settling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace flight::resolved {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Least squares of y_k = x + a r^k at a given r: x and the (X^T X)^-1 entry of x, and the
// residual sum of squares.
struct LinearFit {
  double x = 0.0, x_variance_factor = 0.0, residual_squares = 0.0;
};

LinearFit fit_at(std::span<const double> y, double r) {
  const double n = static_cast<double>(y.size());
  double sp = 0.0, spp = 0.0, sy = 0.0, spy = 0.0, p = 1.0;
  for (const double v : y) {
    sp += p, spp += p * p, sy += v, spy += p * v;
    p *= r;
  }
  const double det = n * spp - sp * sp;
  LinearFit f;
  f.x = (spp * sy - sp * spy) / det;
  const double a = (n * spy - sp * sy) / det;
  f.x_variance_factor = spp / det;
  p = 1.0;
  for (const double v : y) {
    const double e = v - f.x - a * p;
    f.residual_squares += e * e;
    p *= r;
  }
  return f;
}

// One window's fit: x_inf, r and the noise part of the uncertainty (infinite: no fit).
struct WindowFit {
  double x = 0.0, ratio = 0.0, noise = infinity;
};

WindowFit fit_window(std::span<const double> y, const SettlingOptions& o) {
  const std::size_t n = y.size();
  std::vector<double> d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) d[k] = y[k + 1] - y[k];
  double dd = 0.0, d_next_d = 0.0;
  for (std::size_t k = 0; k + 2 < n; ++k) dd += d[k] * d[k], d_next_d += d[k + 1] * d[k];
  WindowFit w;
  if (dd == 0.0) {  // constant (up to the last difference, which one more mean would judge)
    w.x = y[n - 1];
    w.noise = std::abs(d[n - 2]);
    return w;
  }
  w.ratio = d_next_d / dd;
  if (!(w.ratio < o.largest_ratio)) {  // too slow a drift to extrapolate, or none at all
    w.x = y[n - 1];
    return w;
  }
  // Alternating differences without decay are noise about a plateau (white noise's differences
  // have r = -1/2 on average), not an approach: the fit at -largest_ratio finds its middle, and
  // the residuals of what does not alternate count in the noise part.
  w.ratio = std::max(w.ratio, -o.largest_ratio);
  const LinearFit f = fit_at(y, w.ratio);
  w.x = f.x;
  // Scatter of the means about the curve (3 parameters) and of the differences about
  // d_{k+1} = r d_k (1 parameter, n - 2 pairs).
  const double mean_variance = f.residual_squares / static_cast<double>(n - 3);
  double pair_squares = 0.0;
  for (std::size_t k = 0; k + 2 < n; ++k) pair_squares += std::pow(d[k + 1] - w.ratio * d[k], 2);
  const double ratio_variance = pair_squares / static_cast<double>(n - 3) / dd;
  const double h = 1e-6;
  const double dx_dr = (fit_at(y, w.ratio + h).x - fit_at(y, w.ratio - h).x) / (2.0 * h);
  w.noise = o.coverage * std::sqrt(mean_variance * f.x_variance_factor + dx_dr * dx_dr * ratio_variance);
  return w;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("settling options: " + what);
}

}  // namespace

long steps_per_revolution(double speed_rad_s, double dt_s) {
  return std::max(1L, std::lround(2.0 * std::numbers::pi / speed_rad_s / dt_s));
}

RevolutionMeans::RevolutionMeans(std::size_t signals, long steps_per_revolution)
    : steps_per_revolution_(steps_per_revolution), sums_(signals, 0.0), means_(signals) {
  if (signals < 1) throw std::invalid_argument("RevolutionMeans: expected at least one signal");
  if (steps_per_revolution < 1)
    throw std::invalid_argument("RevolutionMeans: expected at least 1 step per revolution, found " +
                                std::to_string(steps_per_revolution));
}

bool RevolutionMeans::add(std::span<const double> values) {
  if (values.size() != sums_.size())
    throw std::invalid_argument("RevolutionMeans::add: expected " + std::to_string(sums_.size()) +
                                " values (one per signal), found " + std::to_string(values.size()));
  for (std::size_t i = 0; i < sums_.size(); ++i) sums_[i] += values[i];
  if (++steps_ < steps_per_revolution_) return false;
  for (std::size_t i = 0; i < sums_.size(); ++i) {
    means_[i].push_back(sums_[i] / static_cast<double>(steps_per_revolution_));
    sums_[i] = 0.0;
  }
  steps_ = 0;
  return true;
}

void RevolutionMeans::restore(std::vector<std::vector<double>> means) {
  if (steps_ != 0) throw std::logic_error("RevolutionMeans::restore: a revolution is under way");
  if (means.size() != means_.size())
    throw std::invalid_argument("RevolutionMeans::restore: expected " + std::to_string(means_.size()) +
                                " signals, found " + std::to_string(means.size()));
  for (const auto& row : means)
    if (row.size() != means.front().size())
      throw std::invalid_argument("RevolutionMeans::restore: expected as many means for every signal");
  means_ = std::move(means);
}

Asymptote estimate_asymptote(std::span<const double> means, const SettlingOptions& o) {
  require(o.window >= 4, "window: expected at least 4 revolution means (3 fitted parameters and one more), found " +
                             std::to_string(o.window));
  require(o.tolerance > 0.0, "tolerance: expected > 0, found " + std::to_string(o.tolerance));
  require(o.largest_ratio > 0.0 && o.largest_ratio < 1.0,
          "largest_ratio: expected in (0, 1), found " + std::to_string(o.largest_ratio));
  require(o.coverage > 0.0, "coverage: expected > 0, found " + std::to_string(o.coverage));
  require(o.extrapolation_trust >= 0.0, "extrapolation_trust: expected >= 0, found " +
                                            std::to_string(o.extrapolation_trust));
  Asymptote a;
  a.means = static_cast<int>(means.size());
  if (means.empty()) {
    a.uncertainty = infinity;
    return a;
  }
  a.last = a.value = means.back();
  const std::size_t window = static_cast<std::size_t>(o.window);
  if (means.size() < window + 1) {  // the model part needs the window one revolution earlier
    a.uncertainty = infinity;
    return a;
  }
  const WindowFit now = fit_window(means.last(window), o);
  const WindowFit before = fit_window(means.first(means.size() - 1).last(window), o);
  a.value = now.x;
  a.ratio = now.ratio;
  const double model = before.x - now.x;
  const double extrapolation = o.extrapolation_trust * (now.x - a.last);
  a.uncertainty = std::sqrt(now.noise * now.noise + model * model + extrapolation * extrapolation);
  if (!std::isfinite(now.noise) || !std::isfinite(before.noise)) {  // the model part is then unknown
    a.value = a.last;
    a.uncertainty = infinity;
  }
  a.settled = a.uncertainty <= o.tolerance * std::abs(a.value);
  return a;
}

}  // namespace flight::resolved
