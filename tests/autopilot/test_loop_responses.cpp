// Each loop's step response: the discrete PID at the lock-step dt on the exact plant it was
// tuned on (b/s, integrated exactly per step under the held output), against the continuous
// closed loop of the linear model.
//
// Tolerance: the discrete loop holds each output for dt and integrates the error with the
// backward rectangle, so it behaves like the continuous loop with a small extra delay (half a
// step from the hold, up to half a step from the integral's sampling), at most dt. A curve
// delayed by dt differs from itself by at most max|y'| dt, and max|y'| <= 1.2 wn for these
// dampings and beta <= 1. We allow 1.5 wn dt; measured: 0.33 (beta 0) to 0.53 (beta 1) wn dt.

#include "test_support.hpp"

#include <autopilot/config.hpp>
#include <autopilot/gain_design.hpp>
#include <autopilot/mixer.hpp>
#include <autopilot/pid.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string>
#include <vector>

namespace {

using autopilot::LoopDesign;
using autopilot::Pid;
using autopilot::PidGains;
using autopilot::PidSettings;
using autopilot::PidState;

constexpr double dt_s = 1e-3;  // [s] the typical lock-step

struct Loop {
  std::string name;
  double plant_gain;   // b of b/s
  PidGains gains;
  LoopDesign design;
};

std::vector<Loop> designed_loops() {
  const flight::Vehicle vehicle = autopilot_test::make_x8();
  const autopilot::X8Mixer mixer(vehicle, autopilot_test::hover_speed_rad_s);
  const auto plants = autopilot::siso_plants(mixer, vehicle, autopilot_test::test_plant(), 9.80665);
  const auto g = autopilot::design_gains(autopilot::default_autopilot_config(), plants);
  return {{"roll_rate", plants.roll_rate, g.roll_rate, g.roll_rate_design},
          {"pitch_rate", plants.pitch_rate, g.pitch_rate, g.pitch_rate_design},
          {"yaw_rate", plants.yaw_rate, g.yaw_rate, g.yaw_rate_design},
          {"vertical_speed", plants.vertical_speed, g.vertical_speed, g.vertical_speed_design},
          {"forward_speed", plants.forward_speed, g.forward_speed, g.forward_speed_design},
          {"lateral_speed", plants.lateral_speed, g.lateral_speed, g.lateral_speed_design}};
}

// y(k dt) of the loop for a unit set-point step, exact plant y' = b u with u held.
std::vector<double> simulate(const Loop& loop, double beta, double duration_s, double low = -1e300,
                             double high = 1e300) {
  const Pid pid(PidSettings{loop.gains, beta, low, high, 0.0}, dt_s);
  PidState state;
  double y = 0.0;
  std::vector<double> history;
  const auto steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int k = 0; k <= steps; ++k) {
    history.push_back(y);
    const double u = pid.update(state, 1.0, y);
    y += loop.plant_gain * u * dt_s;
  }
  return history;
}

double peak(const std::vector<double>& y) { return *std::max_element(y.begin(), y.end()); }

class EachDesignedLoop : public ::testing::TestWithParam<double> {};

TEST_P(EachDesignedLoop, StepResponseOnItsLinearPlantFollowsTheContinuousSecondOrderDesign) {
  const double beta = GetParam();
  for (const Loop& loop : designed_loops()) {
    const double wn = loop.design.bandwidth_rad_s, zeta = loop.design.damping;
    const double duration = 10.0 / (zeta * wn);  // ten time constants of the envelope
    const std::vector<double> y = simulate(loop, beta, duration);
    double worst = 0.0;
    std::vector<double> continuous;
    for (std::size_t k = 0; k < y.size(); ++k) {
      continuous.push_back(autopilot_test::second_order_step(k * dt_s, wn, zeta, beta));
      worst = std::max(worst, std::abs(y[k] - continuous.back()));
    }
    SCOPED_TRACE(loop.name + " beta " + std::to_string(beta));
    std::printf("%s beta %.1f: max |discrete - continuous| = %.3g = %.2f wn dt\n", loop.name.c_str(),
                beta, worst, worst / (wn * dt_s));
    EXPECT_LT(worst, 1.5 * wn * dt_s);
    EXPECT_NEAR(peak(y), peak(continuous), 1.5 * wn * dt_s);
    EXPECT_NEAR(y.back(), 1.0, 1e-3);  // the integrator removes the steady error
  }
}

INSTANTIATE_TEST_SUITE_P(SetpointWeights, EachDesignedLoop, ::testing::Values(0.0, 0.5, 1.0));

TEST(PolePlacement, DiscreteClosedLoopPolesSitAtTheDesignPoles) {
  // The discrete loop x+ = x + b dt u, I+ = I + ki dt (r - x), u = kp (beta r - x) + I+ has
  // the state matrix below. Its eigenvalues z, mapped back by s = ln(z) / dt, must be the
  // roots of s^2 + 2 zeta wn s + wn^2. Against z = exp(s dt), its trace and determinant are
  // both off by 2 zeta^2 (wn dt)^2, which moves a root by about
  // zeta^2 / sqrt(1 - zeta^2) * wn * (wn dt) (first-order perturbation): below 2 wn (wn dt)
  // for zeta <= 0.9.
  for (const Loop& loop : designed_loops()) {
    const double b = loop.plant_gain, kp = loop.gains.kp, ki = loop.gains.ki;
    Eigen::Matrix2d a;
    a << 1.0 - b * dt_s * (kp + ki * dt_s), b * dt_s, -ki * dt_s, 1.0;
    const Eigen::Vector2cd z = a.eigenvalues();
    const double wn = loop.design.bandwidth_rad_s, zeta = loop.design.damping;
    const std::complex<double> designed(-zeta * wn, wn * std::sqrt(1.0 - zeta * zeta));
    double miss = 1e300;
    for (int i = 0; i < 2; ++i) miss = std::min(miss, std::abs(std::log(z(i)) / dt_s - designed));
    SCOPED_TRACE(loop.name);
    EXPECT_LT(miss, 2.0 * wn * (wn * dt_s));
    EXPECT_DOUBLE_EQ(loop.gains.kd, 0.0);
  }
}

TEST(AntiWindup, SaturatedIntegratorRecoversWithoutTheOvershootOfAPlainPid) {
  // Roll-rate loop with an output limit that the unit step saturates for a long while.
  const Loop loop = designed_loops().front();
  const double limit = 0.25 * loop.gains.kp;  // the step asks for 4x this at first
  const std::vector<double> guarded = simulate(loop, 1.0, 4.0, -limit, limit);

  // A plain PID (second implementation): integrates always, then clips.
  double y = 0.0, integral = 0.0;
  std::vector<double> plain;
  for (std::size_t k = 0; k < guarded.size(); ++k) {
    plain.push_back(y);
    const double e = 1.0 - y;
    integral += loop.gains.ki * e * dt_s;
    const double u = std::clamp(loop.gains.kp * e + integral, -limit, limit);
    y += loop.plant_gain * u * dt_s;
  }
  const double unsaturated_overshoot =
      peak(simulate(loop, 1.0, 4.0)) - 1.0;  // the design's own overshoot (closed-loop zero)
  std::printf("anti-windup: overshoot plain %.3f, conditional integration %.3f, unsaturated design %.3f\n",
              peak(plain) - 1.0, peak(guarded) - 1.0, unsaturated_overshoot);
  EXPECT_GT(peak(plain) - 1.0, 2.0 * unsaturated_overshoot);  // windup overshoots badly
  EXPECT_LE(peak(guarded) - 1.0, unsaturated_overshoot);      // anti-windup does not
  EXPECT_NEAR(guarded.back(), 1.0, 1e-3);
}

TEST(Pid, DerivativeActsOnTheMeasurementSoASetpointStepGivesNoKick) {
  const PidGains gains{2.0, 3.0, 5.0};
  const Pid pid(PidSettings{gains, 1.0, -1e9, 1e9, 0.0}, dt_s);
  PidState state;
  EXPECT_DOUBLE_EQ(pid.update(state, 0.0, 0.0), 0.0);
  // Set-point jumps, measurement still: only P and I answer (kd/dt = 5000 would dominate).
  EXPECT_DOUBLE_EQ(pid.update(state, 1.0, 0.0), 2.0 * 1.0 + 3.0 * 1.0 * dt_s);
  // Measurement moves by 1e-3 in one step: derivative -kd * 1 [1/s].
  const double expected = 2.0 * (1.0 - 1e-3) + 3.0 * dt_s * (1.0 + (1.0 - 1e-3)) - 5.0 * 1.0;
  EXPECT_NEAR(pid.update(state, 1.0, 1e-3), expected, 1e-12);
}

TEST(Pid, FilteredDerivativeFollowsAFirstOrderLag) {
  // A measurement ramp of slope 1: the filtered derivative approaches 1 as 1 - exp(-t/tau).
  const double tau = 0.02;
  const Pid pid(PidSettings{{0.0, 0.0, 1.0}, 1.0, -1e9, 1e9, tau}, dt_s);
  PidState state;
  pid.update(state, 0.0, 0.0);
  for (int k = 1; k <= 20; ++k) {
    const double out = pid.update(state, 0.0, k * dt_s);
    EXPECT_NEAR(-out, 1.0 - std::exp(-k * dt_s / tau), 1e-12);
  }
}

}  // namespace

namespace {

TEST(Pid, ConditionalIntegrationFillsExactlyUpToTheLimitAndLeavesItAtOnce) {
  const Pid integrator(PidSettings{{0.0, 1.0, 0.0}, 1.0, -0.5, 0.5, 0.0}, dt_s);
  PidState state;
  double out = 0.0;
  for (int k = 0; k < 2000; ++k) out = integrator.update(state, 1.0, 0.0);  // asks for 2.0
  EXPECT_DOUBLE_EQ(out, 0.5);
  EXPECT_DOUBLE_EQ(state.integral_term, 0.5);  // not 2.0: no windup
  EXPECT_NEAR(integrator.update(state, -1.0, 0.0), 0.5 - dt_s, 1e-15);  // reverses at once
}

TEST(Pid, ALimitReportedByTheMixerFreezesIntegrationTowardsItOnly) {
  const Pid integrator(PidSettings{{0.0, 1.0, 0.0}, 1.0, -10.0, 10.0, 0.0}, dt_s);
  PidState state;
  integrator.update(state, 1.0, 0.0);
  const double held = state.integral_term;
  Pid::note_applied(state, 1.0, 0.8);  // the mixer cut it from above
  integrator.update(state, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(state.integral_term, held);
  Pid::note_applied(state, 1.0, 0.8);
  integrator.update(state, -1.0, 0.0);  // away from the limit: integrates
  EXPECT_DOUBLE_EQ(state.integral_term, held - dt_s);
}

}  // namespace
