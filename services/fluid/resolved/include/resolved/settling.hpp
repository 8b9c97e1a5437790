#pragma once
// When a started rotor's loads have settled (issue 10 item 5): from the means of its thrust (or
// torque) over successive revolutions, the value they approach and how well that value is
// known. A wake that develops behind a started rotor makes the revolution means approach their
// limit about geometrically, x_k = x_inf + a r^k with 0 < r < 1 per revolution: the plant file's
// 190 rad/s run fell from 1630 N to 373.6 N in 26 revolutions and was still falling 0.8 % a
// revolution when a "changed by under 1 % from the last revolution" rule stopped it. Here a
// run is settled when the limit x_inf itself is known to a tolerance, not when the means have
// slowed down. fluid_rig stops on it and reports x_inf; the resolved flow's spin-up logs it.
//   in:  the revolution means [any unit], oldest first (RevolutionMeans makes them from each
//        step's values); SettlingOptions
//   out: Asymptote: x_inf, its uncertainty (same unit), r, the last mean
//
// The fit, over the last `window` means y_0..y_{N-1} (differences d_k = y_{k+1} - y_k):
//   r     = sum d_{k+1} d_k / sum d_k^2   (a geometric approach has d_{k+1} = r d_k exactly),
//   x_inf, a: linear least squares of y_k = x_inf + a r^k at that r.
// Both are exact, to round-off, for an exact geometric sequence (and for a constant one).
// Its uncertainty combines three parts (root of the sum of squares):
//   - noise: `coverage` standard errors of x_inf from the scatter of the means about the fitted
//     curve (N - 3 degrees of freedom) and of the differences about d_{k+1} = r d_k (delta
//     method through dx_inf/dr). Noise of the means is thus averaged over the window, and a
//     noisy plateau (r about -0.5, the differences of white noise) gives x_inf at about the
//     noise over sqrt(N), while noise as large as the tolerance is never settled;
//   - model: how far x_inf moved when the last mean was added (the fit on the window one
//     revolution earlier against this one): zero for a truly geometric approach, large when
//     the approach has more than one time scale, as a wake's has;
//   - extrapolation: `extrapolation_trust` times the distance from the last mean to x_inf. A
//     fit on a few revolutions is trusted only so far: with the default 1/2 and a tolerance of
//     1 %, the last mean must be within 2 % of the limit.
// No fit (uncertainty infinite, x_inf = the last mean): fewer than window + 1 means, or
// r >= largest_ratio (a drift too slow, or no approach at all, to extrapolate). A ratio below
// -largest_ratio (differences alternating without decay: noise about a plateau) is taken as
// -largest_ratio, which puts x_inf in the middle of the alternation.

#include <cstddef>
#include <span>
#include <vector>

namespace flight::resolved {

struct SettlingOptions {
  int window = 6;                    // [-] last revolution means in a fit (>= 4: 3 parameters + 1)
  double tolerance = 0.01;           // [-] settled: uncertainty <= tolerance * |x_inf|
  double largest_ratio = 0.95;       // [-] |r| per revolution beyond which nothing is extrapolated
  double coverage = 2.0;             // [-] standard errors in the noise part (about 95 %)
  double extrapolation_trust = 0.5;  // [-] fraction of |x_inf - last mean| counted as uncertain
};

struct Asymptote {
  double value = 0.0;        // x_inf, or the last mean when there is no fit
  double uncertainty = 0.0;  // [same unit] infinite when there is no fit
  double ratio = 0.0;        // [-] r per revolution (0 for a constant sequence)
  double last = 0.0;         // the last mean
  int means = 0;             // [-] means given
  bool settled = false;      // uncertainty <= tolerance * |value|
};

// Time steps of dt_s in one revolution at speed_rad_s, rounded, at least 1: the length of the
// revolutions whose means are fitted (the rig's runs and the spin-up's hold).
long steps_per_revolution(double speed_rad_s, double dt_s);

// The revolution means of a few signals (the rig's thrusts and torques per rotor, the spin-up's
// lift): each step's values summed, and every steps_per_revolution steps the revolution closed,
// each signal's sum over it divided by the steps and appended to its means.
class RevolutionMeans {
 public:
  // Throws std::invalid_argument for no signals or steps_per_revolution < 1.
  RevolutionMeans(std::size_t signals, long steps_per_revolution);
  // One step's values, one per signal (std::invalid_argument for another count); true when the
  // step closed a revolution.
  bool add(std::span<const double> values);
  long revolutions() const { return static_cast<long>(means_.front().size()); }
  // The signal's means of the revolutions closed so far, oldest first.
  const std::vector<double>& means(std::size_t signal) const { return means_.at(signal); }
  // Continues from earlier revolutions (a checkpoint's): means[signal][revolution], one row per
  // signal, all of one length, in place of those so far. Only between revolutions
  // (std::logic_error with a revolution under way; std::invalid_argument for another signal
  // count or rows of different lengths).
  void restore(std::vector<std::vector<double>> means);

 private:
  long steps_per_revolution_;
  long steps_ = 0;                          // in the revolution under way
  std::vector<double> sums_;                // per signal, over the revolution under way
  std::vector<std::vector<double>> means_;  // [signal][revolution]
};

// Throws std::invalid_argument for options out of range (window < 4, tolerance <= 0, ...).
Asymptote estimate_asymptote(std::span<const double> means, const SettlingOptions& options = {});

}  // namespace flight::resolved
