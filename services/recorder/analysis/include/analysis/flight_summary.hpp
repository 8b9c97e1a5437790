#pragma once
// The paper's numbers from a flown trajectory (its section 4): time to reach the target
// speed, peak roll, distance travelled in x, and the turning radius from a least-squares
// circle fit of the x-z trajectory over the banked section, against r = v^2 / (g tan(bank)).
// With the vehicle's mass, also the turn's force balance (turn_forces.hpp) over that section.
// Pure numerics on plain samples: the monitor, the report and the tests all use it.
#include "analysis/turn_forces.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace analysis {

struct Circle {
  double center_x = 0.0;  // [m]
  double center_z = 0.0;  // [m]
  double radius = 0.0;    // [m]
  double rms_residual = 0.0;  // [m] rms of (distance to centre - radius)
};

// Least squares: the algebraic (Kasa) fit of x^2 + z^2 + D x + E z + F = 0, refined by
// Gauss-Newton on the geometric distances. Throws std::invalid_argument for fewer than 3
// points or collinear points.
Circle fit_circle(const std::vector<double>& x, const std::vector<double>& z);

// r = v^2 / (g tan(bank)) [m].
double coordinated_turn_radius(double speed_m_s, double bank_rad, double gravity_m_s2);

struct TrajectorySample {
  double time_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;   // world
  double forward_speed_m_s = 0.0;           // horizontal, along the heading
  double horizontal_speed_m_s = 0.0;        // |(vx, vz)|
  double roll_rad = 0.0;
  std::uint32_t phase = 0;                  // AutopilotStatus phase
  ForceSample forces;                       // attitude and loads (zeros when not known)
};

struct FlightSummary {
  double time_to_target_speed_s = -1.0;   // [s] first time within the tolerance (-1: never)
  double peak_roll_deg = 0.0;             // [deg] largest |roll|
  double distance_x_m = 0.0;              // [m] x travelled from start to the end of the turn (or flight)
  double turning_radius_m = -1.0;         // [m] fitted (-1: no banked section)
  double fit_rms_m = 0.0;                 // [m]
  double fit_center_x_m = 0.0, fit_center_z_m = 0.0;  // [m] centre of the fitted circle (figures)
  double theory_radius_m = 0.0;           // [m] at the target speed and bank
  double theory_radius_flown_m = 0.0;     // [m] at the section's mean speed and roll
  double section_mean_speed_m_s = 0.0;    // [m/s]
  double section_mean_roll_deg = 0.0;     // [deg]
  std::size_t section_samples = 0;
  double altitude_min_m = 0.0, altitude_max_m = 0.0;  // [m] world y over the flight
  double heading_change_deg = 0.0;        // [deg] from the velocity direction, start to end
  // After the turn (phase 1 ended): the largest roll past level, away from the turn's side
  // (the paper's overshoot at the end of the turn, fig. 5(a)), and when. 0 / -1: none, or no end.
  double roll_overshoot_after_turn_deg = 0.0;   // [deg] >= 0
  double roll_overshoot_time_s = -1.0;          // [s]
  double turn_end_time_s = -1.0;                // [s] the first sample after the turn phase
  // The largest fall below the start altitude, and when (the paper: near 14 s, fig. 5(b)).
  double altitude_loss_m = 0.0;                 // [m] start altitude - lowest altitude, >= 0
  double altitude_loss_time_s = -1.0;           // [s] time of the lowest altitude (-1: never below the start)
  // Over the fitted section, with SummaryInputs::mass_kg > 0 and a fitted circle.
  std::optional<TurnForceBalance> force_balance;
};

struct SummaryInputs {
  double target_speed_m_s = 0.0;
  double speed_tolerance_m_s = 0.0;
  double bank_rad = 0.0;
  double gravity_m_s2 = 9.80665;
  // The fitted section: turn-phase samples once |roll| first reached this fraction of the bank.
  double section_roll_fraction = 0.95;
  double mass_kg = 0.0;  // [kg] the vehicle's; 0: no force balance
};

FlightSummary summarize(const std::vector<TrajectorySample>& samples, const SummaryInputs& inputs);

// The same summary built one sample at a time, holding only what it needs: a few numbers and
// the points of the fitted section (the turn), not the trajectory, so that a flight of any
// length costs the same memory and its checkpoint the same bytes. summarize() is this over
// every sample, so both give the same bits.
class SummaryAccumulator {
 public:
  // One point of the fitted section.
  struct SectionPoint {
    ForceSample forces;  // its position, attitude and loads
    double horizontal_speed_m_s = 0.0;
    double abs_roll_rad = 0.0;
  };
  // Everything but the section's points (plain data, for checkpoints).
  struct Scalars {
    std::uint64_t samples = 0;
    double time_to_target_speed_s = -1.0;
    double peak_roll_rad = 0.0;
    double altitude_min_m = 0.0, altitude_max_m = 0.0;
    double first_x_m = 0.0, distance_end_x_m = 0.0;  // x at the start, and at the turn's end (or now)
    double altitude_start_m = 0.0, altitude_min_time_s = -1.0;
    double overshoot_after_rad = 0.0, overshoot_time_s = -1.0, turn_end_time_s = -1.0;
    bool turned = false, turn_ended = false, banked = false;
  };

  explicit SummaryAccumulator(const SummaryInputs& inputs) : inputs_(inputs) {}
  SummaryAccumulator(const SummaryInputs& inputs, const Scalars& scalars, std::vector<SectionPoint> section)
      : inputs_(inputs), scalars_(scalars), section_(std::move(section)) {}

  void add(const TrajectorySample& sample);
  FlightSummary result() const;

  const Scalars& scalars() const { return scalars_; }
  const std::vector<SectionPoint>& section() const { return section_; }

 private:
  SummaryInputs inputs_;
  Scalars scalars_;
  std::vector<SectionPoint> section_;
};

}  // namespace analysis
