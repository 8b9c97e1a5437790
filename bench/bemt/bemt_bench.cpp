// Wall time of one whole-vehicle bemt evaluation (eight rotors and the fuselage) in the
// paper's cruise (60 km/h, nose down), with the rotors at the hover trim speed.
// Prints one JSON line; never fails on speed.

#include <bemt/bemt_model.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <flight/frames.hpp>
#include <flight/vehicle.hpp>
#include <vector>

namespace {

// [us] CPU time of this process: on a shared machine wall time also counts other people's work.
double process_cpu_us() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return now.tv_sec * 1e6 + now.tv_nsec * 1e-3;
}

}  // namespace

int main() {
  const flight::Vehicle vehicle = flight::load_vehicle(FLIGHT_SOURCE_DIR "/vehicles/sd03.json");
  const double air_density = 1.2;  // [kg/m^3] as the CFD's reference
  const bemt::BemtModel model(vehicle, air_density);
  const bemt::HoverTrim trim = bemt::hover_trim(model, vehicle.mass_kg * flight::standard_gravity);

  fluid::BodyMotion motion;
  motion.velocity_world = Eigen::Vector3d(flight::kmh_to_ms(60.0), 0.0, 0.0);
  motion.orientation = flight::quaternion_from_euler({0.0, flight::deg_to_rad(-5.0), 0.0});
  std::vector<double> speeds(model.rotor_count(), trim.speed_rad_s);

  const int evaluations = 4000;
  double checksum = 0.0;  // keeps the work observable
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_us();
  for (int n = 0; n < evaluations; ++n) {
    speeds[n % speeds.size()] = trim.speed_rad_s * (1.0 + 1e-3 * (n % 7));
    checksum += model.compute(motion, speeds).force_world.y();
  }
  const double cpu_us = process_cpu_us() - cpu_start;
  const std::chrono::duration<double, std::micro> elapsed =
      std::chrono::steady_clock::now() - start;
  std::printf(
      "{\"bench\":\"bemt_loads\",\"us_per_evaluation\":%.2f,\"wall_us_per_evaluation\":%.2f,"
      "\"rotors\":%zu,\"hover_speed_rad_s\":%.2f,\"mean_lift_N\":%.1f}\n",
      cpu_us / evaluations, elapsed.count() / evaluations, model.rotor_count(), trim.speed_rad_s,
      checksum / evaluations);
  return 0;
}
