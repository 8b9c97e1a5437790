#pragma once
// Slope limiters for MUSCL on unstructured meshes, applied per cell and per variable in the
// Barth-Jespersen way: the cell's gradient is scaled by phi = min over its faces of psi(y_f),
// where y_f = (allowed increment) / (reconstructed increment at face f), and the allowed
// increment is (max or min of the cell and its face neighbours) - (cell value). Any psi with
// psi(y) <= min(1, y) keeps the face values within the neighbours' range (a local maximum
// principle).
//
// The paper uses Hishida's van-Leer-like limiter, whose formula we do not have. Our default,
// van_albada_smooth, is the rational function psi(y) = (y^2 + 2y) / (y^2 + y + 2): it is
// Venkatakrishnan's (1995) limiter function without its threshold, a van-Albada-type smooth
// version of Barth-Jespersen's min(1, y): differentiable (so steady residuals keep falling
// rather than limit-cycling as with min), psi(1) = 3/4, psi(y) -> 1 for large y, and
// psi(y) <= y. (Van Albada's own psi = (y^2 + y)/(y^2 + 1) exceeds y for y < 1 and would
// break the maximum principle in this per-cell form.) Venkatakrishnan's limiter proper adds
// eps^2 = (K h)^3 to the numerator and denominator, which switches limiting off in smooth
// regions where the variations are below eps; it is the option for smooth problems.
//
// Stability: the unlimited reconstruction (LimiterKind::none), and Venkatakrishnan's with a
// large K, blew up in our tests on tetrahedral tubes one to four cells thick (an isentropic
// simple wave, explicitly and with converged dual time steps alike) and on the sphere. On the
// tubes that was the slip walls' mirror ghosts in the gradients (residual.hpp,
// WallGradientGhost): with the tangential ghosts the unlimited tube runs converge at second
// order. The sphere still diverges unlimited. Haider, Croisille and Courbet (Numer. Math. 2009)
// show that cell-centred MUSCL on unstructured meshes needs the slope limitation for stability;
// use none only for analysis, not for runs.
//
// gradients.cpp evaluates min_f psi(y_f) without a division per face: every psi here, clipped
// to 1, is non-increasing in |increment| for a fixed allowed increment, so the minimum is taken
// at the largest positive and the most negative face increment.

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>

namespace cfd {

enum class LimiterKind {
  none,               // unlimited least-squares MUSCL (smooth problems, order studies)
  barth_jespersen,    // psi = min(1, y)
  van_albada_smooth,  // psi = (y^2 + 2y) / (y^2 + y + 2), the default
  venkatakrishnan,    // the same with eps^2 = (K h)^3, h = cube root of the cell volume
  michalak_ollivier_gooch,  // cubic psi reaching 1 at y = 3/2
  // The same psi with Michalak and Ollivier-Gooch's smooth-region switch, every variable's
  // factor capped by density's and pressure's (below): the limiter for smooth flows.
  michalak_ollivier_gooch_switched,
};

// Michalak and Ollivier-Gooch's limiter function (J. Comput. Phys. 228 (2009) 8693, eq. for
// P(y) with y_t = 3/2): psi = y + (3 - 2 y_t) y^2 / y_t^2 + (y_t - 2) y^3 / y_t^3 below y_t,
// 1 above, i.e. psi = y - 4/27 y^3 for y < 3/2. It is C1, psi <= min(1, y), and, unlike the
// van Albada type, it is exactly 1 for y >= 3/2: on tetrahedra a linear field has face
// increments with y between about 1 and 3, which psi = (y^2 + 2y)/(y^2 + y + 2) (3/4 at y = 1)
// clips everywhere, and which this psi leaves mostly alone. Not the default: on the tubes of
// the tests it gave Sod a lower L1 (0.49 h against 0.53 h at 200 cells) but more wiggles
// (spurious variation 0.10 against 0.07), the simple wave orders 1.78/1.84 against 1.60/1.55,
// and the steady sphere diverged with it (M 0.05, CFL 1 and 2.5), where van_albada_smooth,
// which limits a little everywhere, runs. (Those runs had the slip walls' mirror ghosts in
// the gradients, see michalak_ollivier_gooch_switched.) With LU-SGS at CFL 100 (2000
// iterations, mirror ghosts) the sphere runs with it, its residual stalling near 1e-3 of the
// first (van_albada_smooth: 2e-4): h0 = 0.1 and 0.05 at M 0.3, front-half Cp rms 0.154 and
// 0.088, C_D 0.179 and 0.114, against van_albada_smooth's 0.158 and 0.091, 0.214 and 0.135.
inline constexpr double michalak_ollivier_gooch_threshold = 1.5;  // y_t

// michalak_ollivier_gooch_switched: psi as above, then, per variable, Michalak and
// Ollivier-Gooch's smooth-region switch (the same paper): with R = max - min of the cell
// and its neighbours and T = (K h)^3, h the cube root of the cell volume,
//   sigma = 1 for R^2 <= T,  2 x^3 - 3 x^2 + 1 with x = (R^2 - T) / T between,  0 for R^2 >= 2T,
// and the factor becomes sigma + (1 - sigma) phi. Near a smooth extremum R ~ h^2 (the curvature
// times h^2), so R^2 ~ h^4 falls below T ~ h^3 and the extremum is not clipped; across a
// discontinuity R stays the jump and the limiter acts. Our addition: every variable's factor
// is then capped by min(phi_rho, phi_p). At a contact the velocity and the pressure do not
// jump, so their own range is small and the switch would free them next to the density jump;
// their wiggles there were most of what the switch added to Sod's spurious variation (200
// cells: 0.099 for psi alone, 0.115 with the switch, 0.089 with the switch and the cap).
//
// Measured (tests/cfd/solver_verification_test.cpp, K = 3, WallGradientGhost::tangential,
// converged LU-SGS steps at physical CFL 0.25): the smooth simple wave converges at orders
// 2.12, 2.19 and 2.14 (50 to 400 cells; the default van_albada_smooth with mirror ghosts:
// 1.54, 1.25, 1.03), Sod's L1 is 0.449 h and 0.488 h, its spurious variation 0.083 and 0.089.
// With the mirror ghosts (WallGradientGhost::mirror) every limiter that leaves smooth slopes
// alone, the unlimited one too, let transverse velocity grow at the walls of the tubes until
// it diverged: the switch needs WallGradientGhost::tangential.
//
// Not for general runs yet: the steady sphere (tests/cfd/sphere_flow.hpp) diverges with it,
// with LU-SGS at CFL 100 (h0 = 0.1 and 0.05, M 0.3 and 0.05), at CFL 10 and with the explicit
// march at CFL 1 (h0 = 0.1, M 0.3), from the free stream and from the converged
// van_albada_smooth solution alike (both wall ghosts), and still with the switch kept off in
// every cell with a boundary face. From the converged solution (LU-SGS, CFL 5) the growth starts next to the body
// (r 0.5-0.9, theta 30-110 degrees from the front stagnation point) and runs out into the
// large outer cells (r 1.3, then 3). K carries the mesh's length unit (T has dimension L^3
// against the squared range of a variable scaled by rho, c and rho c^2): in the outer cells
// (h ~ 0.5, T ~ 3) the switch frees every variation, so there the scheme is the unlimited one,
// which diverges on the sphere too. Capping T by (0.02)^2 (tried with the mirror ghosts)
// stopped the divergence but not the unsteadiness: the residual stalls at 6e-3 of the first,
// C_D (0.14-0.15) and the front-half Cp rms error (0.16-0.18) wander.
inline constexpr double smooth_region_switch_k = 3.0;  // K of T = (K h)^3

// sigma(R^2, T) above.
inline double smooth_region_switch(double range_squared, double threshold) {
  if (range_squared <= threshold) return 1.0;
  if (range_squared >= 2.0 * threshold) return 0.0;
  const double x = (range_squared - threshold) / threshold;
  return (2.0 * x - 3.0) * x * x + 1.0;
}


// psi(y) with y = allowed / increment, written on the two increments to avoid the division
// by a tiny increment. eps2 = 0 except for Venkatakrishnan. Returns the factor in [0, 1].
inline double limiter_factor(LimiterKind kind, double allowed, double increment, double eps2) {
  switch (kind) {
    case LimiterKind::none:
      return 1.0;
    case LimiterKind::barth_jespersen:
      return std::min(1.0, allowed / increment);
    case LimiterKind::van_albada_smooth:
    case LimiterKind::venkatakrishnan: {
      const double a2 = allowed * allowed, ad = allowed * increment, d2 = increment * increment;
      // The rational form slightly exceeds 1 for 2 < y (at most 1.06); clip it.
      return std::min(1.0, (a2 + eps2 + 2.0 * ad) / (a2 + 2.0 * d2 + ad + eps2));
    }
    case LimiterKind::michalak_ollivier_gooch:
    case LimiterKind::michalak_ollivier_gooch_switched: {
      constexpr double y_t = michalak_ollivier_gooch_threshold;
      if (allowed * increment <= 0.0) return 0.0;  // the cell is the extremum of its neighbourhood
      if (std::abs(allowed) >= y_t * std::abs(increment)) return 1.0;
      const double y = allowed / increment;
      return y + (3.0 - 2.0 * y_t) / (y_t * y_t) * y * y + (y_t - 2.0) / (y_t * y_t * y_t) * y * y * y;
    }
  }
  return 1.0;
}

// The limiters' names on command lines, in study scripts and in result files (the
// enumerators' names).
inline constexpr std::pair<std::string_view, LimiterKind> limiter_names[] = {
    {"none", LimiterKind::none},
    {"barth_jespersen", LimiterKind::barth_jespersen},
    {"van_albada_smooth", LimiterKind::van_albada_smooth},
    {"venkatakrishnan", LimiterKind::venkatakrishnan},
    {"michalak_ollivier_gooch", LimiterKind::michalak_ollivier_gooch},
    {"michalak_ollivier_gooch_switched", LimiterKind::michalak_ollivier_gooch_switched},
};

// The kind of the limiter called `name`; false for another name.
inline bool limiter_from_name(std::string_view name, LimiterKind& kind) {
  for (const auto& [n, k] : limiter_names)
    if (n == name) {
      kind = k;
      return true;
    }
  return false;
}

inline std::string_view limiter_name(LimiterKind kind) {
  for (const auto& [n, k] : limiter_names)
    if (k == kind) return n;
  return "unknown";
}

}  // namespace cfd
