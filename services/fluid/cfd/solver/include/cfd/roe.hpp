#pragma once
// Roe's flux-difference splitting (Roe 1981) for a face that may move, with Harten's entropy
// fix (Harten 1983) on the two acoustic waves and Rieper's low-Mach fix (LMRoe) of the
// acoustic waves' normal-velocity jump.
//
// One signature per Riemann solver family: roe_flux(wl, wr, n_unit, area, grid_speed_normal),
// with the left and right primitive states, the unit normal from left to right, the face
// area [L^2] and the normal speed of the face x_dot.n [c]. It returns the flux through the
// face, area * (F(q).n - (x_dot.n) q), and the largest wave speed relative to the face.
//
//   flux = area/2 * [ F_rel(wl) + F_rel(wr) - sum_k |lambda_k - x_dot.n| alpha_k r_k ]
//
// with the eigenvalues lambda of the Roe-averaged normal Jacobian (u_n - c, u_n x3, u_n + c),
// eigenvectors r_k and wave strengths alpha_k (Blazek, Computational Fluid Dynamics, 4.3.3).
// The grid speed shifts every eigenvalue and leaves the eigenvectors alone, so the dissipation
// uses the normal velocity relative to the face.
//
// Harten's entropy fix: an acoustic |lambda| below delta is replaced by
// (lambda^2 + delta^2) / (2 delta), with delta = entropy_fix * c~ (the Roe sound speed). It
// keeps expansion shocks out of sonic rarefactions. The entropy and shear waves are left
// unfixed, so a slip wall (a mirrored state, where those waves have zero strength anyway)
// sees a pure pressure flux.
//
// Low-Mach fix: F. Rieper, "A low-Mach number fix for Roe's approximate Riemann solver",
// J. Comput. Phys. 230 (2011) 5263-5287 (LMRoe; the fix is the replacement of the normal
// velocity jump Delta U by f(M) Delta U, f = min(M_loc, 1), in the wave strengths of its
// section 4; the equation number we could not check against the paper here). The acoustic
// wave strengths become
//
//   alpha_+- = (Delta p +- rho~ c~ z Delta u_n) / (2 c~^2),   z = min(1, M~),
//
// with M~ = |u~ - x_dot| / c~ the Mach number of the Roe-averaged velocity relative to the
// face. Why: Guillard and Viozat's asymptotics (Computers & Fluids 28, 1999), which Rieper makes
// discrete, show that Roe's term rho c Delta u_n in the momentum dissipation is O(1/M) larger
// than the convective terms; it makes the discrete pressure vary at O(M) in space where the
// continuous one varies at O(M^2), so the low-Mach solution is not the incompressible limit
// (on our sphere at M 0.05 it shows most plainly at the stagnation point: Cp 1.15 (1.70 on 16k cells) where
// the isentropic value is 1.0006; 1.00 with the fix). Scaled by z the term is rho |u| Delta u_n,
// of the convective order. Of the cures we considered, this one
//   - changes one factor in one term: the flux stays Roe's (conservative, consistent, exact for
//     isolated shocks and contacts), falls back to Roe's at M >= 1, and costs nothing;
//   - keeps the pressure-jump dissipation, so pressure checkerboards stay damped (Rieper shows
//     the fix does not bring them back, unlike Turkel-type preconditioning of the dissipation
//     alone, which also needs a cut-off Mach number as a parameter);
//   - works on the face states, whatever the reconstruction: Thornber's fix (J. Comput. Phys.
//     227, 2008) does the equivalent by blending the reconstructed velocities, which ties it to
//     the MUSCL step and the sliding interfaces' own face states; an all-speed flux such as
//     SLAU2 (Kitamura and Shima, J. Comput. Phys. 245, 2013) replaces the solver and its
//     validated wall and boundary behaviour.
// It does not cure the stiffness of the explicit pseudo-time march at low Mach (the time
// step is still acoustic): that is the implicit solver's (issue 10 item 3).
//
// Slip walls: z >= M of the free stream relative to the wall. At a wall the mirrored state's
// acoustic term, p + rho c u_n,rel, is the wall's piston response, what holds the wall's normal
// velocity at zero. With z = M~ of the wall's own tangential flow it vanished at stagnation
// points, and steady spheres with the fix diverged with both pseudo-time marches (the two-stage
// one at CFL 1 at M 0.3 and on the 16k-43k-cell meshes at M 0.05, LU-SGS at CFL 100 at M 0.3;
// at M 0.05 LU-SGS stalled at a residual drop of 2e-2 with a side force of 0.37, 2026-12-22).
// With the free stream's Mach number as the wall's least z (the problem's reference speed, as
// low-Mach preconditioners take a reference Mach number as their cut-off; the free stream
// relative to the wall, so a moving domain sees its airspeed and a blade its own speed) both
// converge and the stagnation pressure stays the incompressible one (Cp max 1.005 at M 0.05 on
// the 10k-cell sphere, Roe 1.10); interior faces keep Rieper's z = M~ unchanged. A wall where the
// free stream is at rest relative to it and the physical step is long (a steady hover without
// wind) has no such floor: there the instability may come back.
//
// Time-accurate runs: z >= (h / dt) / c~, h the face's cell size and dt the physical step, the
// unsteady cut-off of low-Mach preconditioning (Venkateswaran and Merkle's unsteady Mach number
// M_u ~ L / (c dt); Potsdam, Sankaran and Pandya, "Unsteady low Mach preconditioning with
// application to rotorcraft flows", AIAA 2007-4473, use it for rotors in dual time). Where the
// physical step resolves the acoustic waves (c dt <= h: the shock tube and simple wave of the
// tests) the fix is off and Roe's dissipation is whole; without the cut-off it damped those
// acoustic waves too little (simple-wave L1 error 2.2 times larger at 200 cells, Sod's L1
// above the test's 0.6 h). Where dt is long against h / c (steady runs, the flight's airframe
// cells at 1 ms) the fix acts down to the flow's own Mach number or to (h / dt) / c.
//
// The Mach number is that of the velocity relative to the face: grid_velocity is the face's
// full velocity x_dot (its normal part is grid_speed_normal; only the tangential part is read
// here), so a moving domain or a rotating zone sees the Mach number of its relative flow, and
// the scheme in the mesh's frame is the fixed-mesh scheme of the relative flow. A zero
// grid_velocity (the default) is right for a fixed mesh.
//
// At a slip wall (a mirrored state, zero relative normal velocity in the average) the fix
// turns the wall pressure p + rho c u_n,rel into p + rho |u_t| u_n,rel: the same linear
// piston response scaled to the flow's own speed.
#include "cfd/physics.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace cfd {

struct RiemannFlux {
  Conserved flux;         // through the face, [rho c L^2] etc.: already multiplied by the area
  double max_wave_speed;  // |u_n - x_dot.n| + c of the Roe average [c]
};

inline constexpr double default_entropy_fix = 0.1;

struct RoeOptions {
  double entropy_fix = default_entropy_fix;  // Harten's delta as a fraction of c~
  bool low_mach_fix = true;                  // Rieper's z = min(1, M~) on the acoustic Delta u_n
  // [c] z is at least this over c~ (see above): h / dt, the face's cell size over the physical
  // time step (0 in steady runs), and at a slip wall at least the free stream's speed
  // relative to the wall (compute_face_fluxes).
  double cutoff_speed = 0.0;
};

inline double harten_entropy_fix(double lambda_abs, double delta) {
  return lambda_abs < delta ? 0.5 * (lambda_abs * lambda_abs + delta * delta) / delta : lambda_abs;
}

// Always inlined into the face loop: a call would pass both states through memory.
[[gnu::always_inline]] inline RiemannFlux roe_flux(const Primitive& wl, const Primitive& wr, const Eigen::Vector3d& n_unit,
                            double area, double grid_speed_normal, const RoeOptions& options = {},
                            const Eigen::Vector3d& grid_velocity = Eigen::Vector3d::Zero()) {
  constexpr double g = heat_capacity_ratio;
  const double nx = n_unit.x(), ny = n_unit.y(), nz = n_unit.z();

  // Central part: the mean of the two relative normal fluxes.
  const Conserved fl = normal_flux(wl, n_unit, grid_speed_normal);
  const Conserved fr = normal_flux(wr, n_unit, grid_speed_normal);

  // Roe averages.
  const double sl = std::sqrt(wl[0]), sr = std::sqrt(wr[0]);
  const double inverse_sum = 1.0 / (sl + sr);
  const double rho = sl * sr;
  const double u = (sl * wl[1] + sr * wr[1]) * inverse_sum;
  const double v = (sl * wl[2] + sr * wr[2]) * inverse_sum;
  const double w = (sl * wl[3] + sr * wr[3]) * inverse_sum;
  const double h = (sl * total_enthalpy(wl) + sr * total_enthalpy(wr)) * inverse_sum;
  const double q2 = u * u + v * v + w * w;
  const double c = std::sqrt((g - 1.0) * (h - 0.5 * q2));
  const double un = u * nx + v * ny + w * nz;
  const double relative_un = un - grid_speed_normal;

  // Jumps.
  const double d_rho = wr[0] - wl[0];
  const double d_u = wr[1] - wl[1], d_v = wr[2] - wl[2], d_w = wr[3] - wl[3];
  const double d_p = wr[4] - wl[4];
  const double d_un = d_u * nx + d_v * ny + d_w * nz;

  // Eigenvalue magnitudes relative to the face, acoustic ones entropy-fixed.
  const double delta = options.entropy_fix * c;
  const double lambda_minus = harten_entropy_fix(std::abs(relative_un - c), delta);
  const double lambda_zero = std::abs(relative_un);
  const double lambda_plus = harten_entropy_fix(std::abs(relative_un + c), delta);

  // Rieper's z: the Mach number of the Roe-averaged velocity relative to the face, at most 1.
  double z = 1.0;
  if (options.low_mach_fix) {
    const double g_n = grid_velocity.x() * nx + grid_velocity.y() * ny + grid_velocity.z() * nz;
    const double rx = u - grid_velocity.x() - (un - g_n) * nx;  // tangential, relative
    const double ry = v - grid_velocity.y() - (un - g_n) * ny;
    const double rz = w - grid_velocity.z() - (un - g_n) * nz;
    const double relative_q2 = relative_un * relative_un + rx * rx + ry * ry + rz * rz;
    z = std::min(1.0, std::max(std::sqrt(relative_q2), options.cutoff_speed) / c);
  }

  // Wave strengths times |lambda|.
  const double inverse_c2 = 1.0 / (c * c);
  const double acoustic_d_un = z * d_un;
  const double acoustic_minus = lambda_minus * (d_p - rho * c * acoustic_d_un) * 0.5 * inverse_c2;
  const double acoustic_plus = lambda_plus * (d_p + rho * c * acoustic_d_un) * 0.5 * inverse_c2;
  const double entropy = lambda_zero * (d_rho - d_p * inverse_c2);
  const double shear = lambda_zero * rho;  // multiplies the tangential velocity jump
  const double dut = d_u - d_un * nx, dvt = d_v - d_un * ny, dwt = d_w - d_un * nz;

  Conserved dissipation;
  dissipation[0] = acoustic_minus + entropy + acoustic_plus;
  dissipation[1] = acoustic_minus * (u - c * nx) + entropy * u + shear * dut + acoustic_plus * (u + c * nx);
  dissipation[2] = acoustic_minus * (v - c * ny) + entropy * v + shear * dvt + acoustic_plus * (v + c * ny);
  dissipation[3] = acoustic_minus * (w - c * nz) + entropy * w + shear * dwt + acoustic_plus * (w + c * nz);
  dissipation[4] = acoustic_minus * (h - c * un) + entropy * 0.5 * q2 +
                   shear * (u * d_u + v * d_v + w * d_w - un * d_un) + acoustic_plus * (h + c * un);

  RiemannFlux result;
  const double half_area = 0.5 * area;
  for (int k = 0; k < variable_count; ++k) result.flux[k] = half_area * (fl[k] + fr[k] - dissipation[k]);
  result.max_wave_speed = std::abs(relative_un) + c;
  return result;
}

}  // namespace cfd
