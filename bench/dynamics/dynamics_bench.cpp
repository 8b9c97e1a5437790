// Prints one JSON line per figure: the sd03 mass properties computed from its airframe
// solids, and the CPU time of one 6-DOF step at the flight's dt. Never fails on speed.
// Usage: dynamics_bench [vehicle.json]

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "dynamics/rigid_body.hpp"
#include "flight/frames.hpp"
#include "flight/vehicle.hpp"

namespace {

void print_mass_properties(const flight::Vehicle& vehicle) {
  const flight::MassProperties& p = vehicle.mass_properties;
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p.inertia_kg_m2).eigenvalues();
  const Eigen::Matrix3d& i = p.inertia_kg_m2;
  std::printf(
      "{\"bench\":\"vehicle_mass_properties\",\"vehicle\":\"%s\",\"mass_kg\":%.1f,\"volume_m3\":%."
      "5f,"
      "\"center_of_mass_m\":[%.5f,%.5f,%.5f],\"inertia_diagonal_kg_m2\":[%.3f,%.3f,%.3f],"
      "\"largest_product_of_inertia_kg_m2\":%.3g,\"principal_kg_m2\":[%.3f,%.3f,%.3f]}\n",
      vehicle.name.c_str(), p.mass_kg, p.volume_m3, p.center_of_mass_m.x(), p.center_of_mass_m.y(),
      p.center_of_mass_m.z(), i(0, 0), i(1, 1), i(2, 2),
      std::max({std::abs(i(0, 1)), std::abs(i(0, 2)), std::abs(i(1, 2))}), principal(0),
      principal(1), principal(2));
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void print_step_cost(const flight::Vehicle& vehicle) {
  const dynamics::RigidBody body(vehicle.mass_properties.mass_kg,
                                 vehicle.mass_properties.inertia_kg_m2,
                                 Eigen::Vector3d(0.0, -flight::standard_gravity, 0.0));
  dynamics::RigidBodyState state;
  state.angular_velocity_rad_s = Eigen::Vector3d(0.3, -0.2, 1.0);
  const Eigen::Vector3d hover_force(0.0, vehicle.mass_kg * flight::standard_gravity, 0.0);  // [N]
  const Eigen::Vector3d torque(5.0, -2.0, 1.0);                                             // [N m]
  const int steps = 1'000'000;
  const double dt_s = 1e-3;
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  for (int k = 0; k < steps; ++k) state = body.step(state, hover_force, torque, dt_s);
  const double cpu_s = cpu_seconds() - cpu_start;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  // The final state is printed so that the loop cannot be optimised away.
  std::printf(
      "{\"bench\":\"rigid_body_step\",\"integrator\":\"%s\",\"steps\":%d,\"cpu_ns_per_step\":%.1f,"
      "\"wall_ns_per_step\":%.1f,\"final_rate_norm_rad_s\":%.6f}\n",
      dynamics::RigidBody::integrator_name, steps, 1e9 * cpu_s / steps, 1e9 * wall_s / steps,
      state.angular_velocity_rad_s.norm());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : FLIGHT_SOURCE_DIR "/vehicles/sd03.json";
  try {
    const flight::Vehicle vehicle = flight::load_vehicle(path);
    print_mass_properties(vehicle);
    print_step_cost(vehicle);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "dynamics_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
