#include "autopilot/plant_coefficients.hpp"

#include <stdexcept>
#include <string>

namespace autopilot {

PlantCoefficients linearise_at_hover(const std::function<UniformRotorLoads(double)>& loads,
                                     double weight_N, std::size_t rotor_count, double min_speed_rad_s,
                                     double max_speed_rad_s, double relative_step) {
  if (rotor_count == 0 || !(min_speed_rad_s < max_speed_rad_s) || !(relative_step > 0.0))
    throw std::invalid_argument("linearise_at_hover: needs rotors, a speed range and a step > 0");
  const double surplus_low = loads(min_speed_rad_s).total_thrust_N - weight_N;
  const double surplus_high = loads(max_speed_rad_s).total_thrust_N - weight_N;
  if (surplus_low > 0.0 || surplus_high < 0.0)
    throw std::invalid_argument("linearise_at_hover: the rotors cannot carry " +
                                std::to_string(weight_N) + " N between " +
                                std::to_string(min_speed_rad_s) + " and " +
                                std::to_string(max_speed_rad_s) + " rad/s");
  double low = min_speed_rad_s, high = max_speed_rad_s;
  for (int i = 0; i < 100 && high - low > 1e-12 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (loads(middle).total_thrust_N < weight_N ? low : high) = middle;
  }
  PlantCoefficients result;
  result.hover_speed_rad_s = 0.5 * (low + high);
  const double h = relative_step * result.hover_speed_rad_s;
  const UniformRotorLoads up = loads(result.hover_speed_rad_s + h);
  const UniformRotorLoads down = loads(result.hover_speed_rad_s - h);
  result.thrust_per_speed_N_per_rad_s =
      (up.total_thrust_N - down.total_thrust_N) / (2.0 * h) / static_cast<double>(rotor_count);
  result.torque_per_speed_Nm_per_rad_s = (up.mean_torque_Nm - down.mean_torque_Nm) / (2.0 * h);
  return result;
}

}  // namespace autopilot
