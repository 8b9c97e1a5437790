// The outer loops, each closed around its designed inner loops on the exact linear plant:
// the discrete controllers at the lock-step dt against the continuous linear cascade (solved
// exactly by the matrix exponential), and against the outer design itself.
//
//   altitude:      y  --kp_alt--> v_y target --PI--> throttle --b_vy/s--> v_y --1/s--> y
//   roll angle:    phi --kp_ang--> rate target --PI--> aileron --b_roll/s--> p --1/s--> phi
//   forward speed: v --PI--> pitch target --kp_ang--> rate target --PI--> elevator
//                  --b_pitch/s--> q --1/s--> pitch --(-g)/s--> v
//
// Tolerance against the continuous cascade: as for a single loop (test_loop_responses.cpp),
// sampling acts like a delay of about dt in each PI loop; the innermost loop is the fastest
// (wn_inner), so the curves differ by at most ~wn_inner dt. We allow 1.5 wn_inner dt.

#include "test_support.hpp"

#include <autopilot/config.hpp>
#include <autopilot/gain_design.hpp>
#include <autopilot/mixer.hpp>
#include <autopilot/pid.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using autopilot::Pid;
using autopilot::PidGains;
using autopilot::PidSettings;
using autopilot::PidState;

constexpr double dt_s = 1e-3;

struct Designed {
  autopilot::AutopilotConfig config = autopilot::default_autopilot_config();
  autopilot::SisoPlants plants;
  autopilot::AutopilotGains gains;
  Designed() {
    const flight::Vehicle v = autopilot_test::make_x8();
    const autopilot::X8Mixer mixer(v, autopilot_test::hover_speed_rad_s);
    plants = autopilot::siso_plants(mixer, v, autopilot_test::test_plant(), 9.80665);
    gains = autopilot::design_gains(config, plants);
  }
};

// Continuous P over PI over b/s with an integrator after it: x = [outer y, inner y, xi].
double continuous_p_over_pi(double b, double ka, const PidGains& pi, double beta, double t) {
  Eigen::MatrixXd a(3, 3);
  Eigen::VectorXd in(3);
  // inner set-point r_i = ka (r - y);  u = kp (beta r_i - y_i) + ki xi;  xi' = r_i - y_i
  a << 0, 1, 0,
      -b * pi.kp * beta * ka, -b * pi.kp, b * pi.ki,
      -ka, -1, 0;
  in << 0, b * pi.kp * beta * ka, ka;
  Eigen::RowVectorXd c(3);
  c << 1, 0, 0;
  return autopilot_test::linear_step(a, in, c, t);
}

// The same, discrete: library PI at dt, exact double-integrator plant under the held output.
std::vector<double> discrete_p_over_pi(double b, double ka, const PidGains& pi, double beta,
                                       double duration) {
  const Pid inner(PidSettings{pi, beta, -1e300, 1e300, 0.0}, dt_s);
  PidState state;
  double y = 0.0, y_inner = 0.0;
  std::vector<double> out;
  for (int k = 0; k * dt_s <= duration; ++k) {
    out.push_back(y);
    const double u = inner.update(state, ka * (1.0 - y), y_inner);
    y += y_inner * dt_s + 0.5 * b * u * dt_s * dt_s;
    y_inner += b * u * dt_s;
  }
  return out;
}

struct Comparison {
  double worst_vs_continuous = 0.0;  // max |discrete - continuous|
  double worst_vs_design = 0.0;      // max |continuous - outer design|
  double final_value = 0.0;
  double peak = 0.0;
  double rise_63_s = 0.0;            // [s] first time the discrete curve reaches 1 - 1/e
};

template <class Continuous, class Design>
Comparison compare(const std::vector<double>& discrete, Continuous continuous, Design design) {
  Comparison c;
  for (std::size_t k = 0; k < discrete.size(); k += 10) {  // every 10 ms: exp is not free
    const double t = k * dt_s, yc = continuous(t);
    c.worst_vs_continuous = std::max(c.worst_vs_continuous, std::abs(discrete[k] - yc));
    c.worst_vs_design = std::max(c.worst_vs_design, std::abs(yc - design(t)));
  }
  c.final_value = discrete.back();
  const auto crossing = std::find_if(discrete.begin(), discrete.end(),
                                     [](double y) { return y >= 1.0 - std::exp(-1.0); });
  c.rise_63_s = (crossing - discrete.begin()) * dt_s;
  c.peak = *std::max_element(discrete.begin(), discrete.end());
  return c;
}

// Bound on |cascade - outer design|: the outer design (first order at ka) neglects the inner
// closed loop, whose effect is of first order in its mean delay (1 - beta) 2 zeta / wn_inner
// (-T'(0) of (beta 2 zeta wn s + wn^2) / (s^2 + 2 zeta wn s + wn^2)) and its time scale
// 1 / wn_inner, each measured in outer time constants 1 / ka.
double neglected_inner_dynamics(double ka, const autopilot::LoopDesign& inner, double beta) {
  return ka * ((1.0 - beta) * 2.0 * inner.damping / inner.bandwidth_rad_s + 1.0 / inner.bandwidth_rad_s);
}

TEST(CascadeResponse, AltitudeStepFollowsTheContinuousCascadeAndItsFirstOrderDesign) {
  const Designed d;
  const double ka = d.gains.altitude_kp, beta = d.config.speed_setpoint_weight;
  const double duration = 8.0 / ka;
  const auto y = discrete_p_over_pi(d.plants.vertical_speed, ka, d.gains.vertical_speed, beta, duration);
  const Comparison c = compare(
      y, [&](double t) { return continuous_p_over_pi(d.plants.vertical_speed, ka, d.gains.vertical_speed, beta, t); },
      [&](double t) { return 1.0 - std::exp(-ka * t); });
  const double wn_inner = d.gains.vertical_speed_design.bandwidth_rad_s;
  EXPECT_LT(c.worst_vs_continuous, 1.5 * wn_inner * dt_s);
  EXPECT_LT(c.worst_vs_design, neglected_inner_dynamics(ka, d.gains.vertical_speed_design, beta));
  EXPECT_NEAR(c.final_value, 1.0, 2e-3);
  std::printf("altitude: vs continuous %.2e, vs first-order design %.3f, peak %.4f, rise*ka %.3f\n",
              c.worst_vs_continuous, c.worst_vs_design, c.peak, c.rise_63_s * ka);
}

TEST(CascadeResponse, RollAngleStepFollowsTheContinuousCascadeAndItsFirstOrderDesign) {
  const Designed d;
  const double ka = d.gains.roll_angle_kp, beta = d.config.rate_setpoint_weight;
  const double duration = 8.0 / ka;
  const auto y = discrete_p_over_pi(d.plants.roll_rate, ka, d.gains.roll_rate, beta, duration);
  const Comparison c = compare(
      y, [&](double t) { return continuous_p_over_pi(d.plants.roll_rate, ka, d.gains.roll_rate, beta, t); },
      [&](double t) { return 1.0 - std::exp(-ka * t); });
  const double wn_inner = d.gains.roll_rate_design.bandwidth_rad_s;
  EXPECT_LT(c.worst_vs_continuous, 1.5 * wn_inner * dt_s);
  EXPECT_LT(c.worst_vs_design, neglected_inner_dynamics(ka, d.gains.roll_rate_design, beta));
  EXPECT_NEAR(c.final_value, 1.0, 2e-3);
  std::printf("roll angle: vs continuous %.2e, vs first-order design %.3f, peak %.4f, rise*ka %.3f\n",
              c.worst_vs_continuous, c.worst_vs_design, c.peak, c.rise_63_s * ka);
}

TEST(CascadeResponse, ForwardSpeedStepFollowsTheContinuousCascadeAndItsSecondOrderDesign) {
  const Designed d;
  const double bv = d.plants.forward_speed, bp = d.plants.pitch_rate;
  const double ka = d.gains.pitch_angle_kp;
  const PidGains sv = d.gains.forward_speed, rq = d.gains.pitch_rate;
  const double beta_v = d.config.speed_setpoint_weight, beta_q = d.config.rate_setpoint_weight;
  // x = [v, theta, q, xi_q, xi_v]
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(5, 5);
  Eigen::VectorXd in = Eigen::VectorXd::Zero(5);
  // theta_t = kp_v (beta_v r - v) + ki_v xi_v;  q_t = ka (theta_t - theta);
  // h = kp_q (beta_q q_t - q) + ki_q xi_q;  xi_q' = q_t - q;  xi_v' = r - v
  Eigen::RowVectorXd theta_t(6);  // coefficients on [x, r]
  theta_t << -sv.kp, 0, 0, 0, sv.ki, sv.kp * beta_v;
  Eigen::RowVectorXd q_t = ka * theta_t;
  q_t(1) -= ka;
  Eigen::RowVectorXd h = rq.kp * beta_q * q_t;
  h(2) -= rq.kp;
  h(3) += rq.ki;
  Eigen::RowVectorXd xi_q = q_t;
  xi_q(2) -= 1.0;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(5, 6);
  full(0, 1) = bv;             // v' = b_v theta
  full(1, 2) = 1.0;            // theta' = q
  full.row(2) = bp * h;        // q' = b_p h
  full.row(3) = xi_q;
  full(4, 0) = -1.0;           // xi_v' = r - v
  full(4, 5) = 1.0;
  a = full.leftCols(5);
  in = full.col(5);
  Eigen::RowVectorXd c(5);
  c << 1, 0, 0, 0, 0;

  const Pid speed(PidSettings{sv, beta_v, -1e300, 1e300, 0.0}, dt_s);
  const Pid rate(PidSettings{rq, beta_q, -1e300, 1e300, 0.0}, dt_s);
  PidState speed_state, rate_state;
  double v = 0.0, theta = 0.0, q = 0.0;
  const double wn_v = d.gains.forward_speed_design.bandwidth_rad_s, zeta_v = d.gains.forward_speed_design.damping;
  std::vector<double> y;
  for (int k = 0; k * dt_s <= 10.0 / (zeta_v * wn_v); ++k) {
    y.push_back(v);
    const double target_theta = speed.update(speed_state, 1.0, v);
    const double u = rate.update(rate_state, ka * (target_theta - theta), q);
    const double acc = bp * u;
    v += bv * (theta * dt_s + q * dt_s * dt_s / 2 + acc * dt_s * dt_s * dt_s / 6);
    theta += q * dt_s + acc * dt_s * dt_s / 2;
    q += acc * dt_s;
  }
  const Comparison cmp = compare(
      y, [&](double t) { return autopilot_test::linear_step(a, in, c, t); },
      [&](double t) { return autopilot_test::second_order_step(t, wn_v, zeta_v, beta_v); });
  EXPECT_LT(cmp.worst_vs_continuous, 1.5 * d.gains.pitch_rate_design.bandwidth_rad_s * dt_s);
  // Two lags now (angle loop 1/ka and rate loop 2 zeta / wn_rate) against the speed loop's
  // 1/wn_v = N / ka: relative timing error (1 + 2 zeta / N) / N, amplitude at most that
  // times max|y'| / wn_v (~0.5 for this damping).
  const double n = d.config.bandwidth_separation;
  EXPECT_LT(cmp.worst_vs_design, 0.5 * (1.0 + 2.0 * d.gains.pitch_rate_design.damping / n) / n);
  EXPECT_NEAR(cmp.final_value, 1.0, 2e-3);
  std::printf("forward speed: vs continuous %.2e, vs second-order design %.3f, peak %.4f\n",
              cmp.worst_vs_continuous, cmp.worst_vs_design, cmp.peak);
}

}  // namespace
