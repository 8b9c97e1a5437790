// The default vehicle file's propeller meets its design point (DESIGN.md section 4).

#include <gtest/gtest.h>

#include <bemt/bemt_model.hpp>
#include <flight/frames.hpp>
#include <flight/vehicle.hpp>

namespace {

TEST(DefaultVehicle, HoversNear2000RpmWithRoomToControlBelowTheMotorLimit) {
  const flight::Vehicle vehicle = flight::load_vehicle(FLIGHT_SOURCE_DIR "/vehicles/sd03.json");
  const bemt::BemtModel model(vehicle, 1.2);
  const bemt::HoverTrim trim = bemt::hover_trim(model, vehicle.mass_kg * flight::standard_gravity);
  const double rpm = trim.speed_rad_s * 60.0 / (2.0 * flight::pi);
  EXPECT_NEAR(rpm, 2000.0, 50.0);
  for (const flight::Rotor& rotor : vehicle.rotors) {
    const flight::Propeller& propeller = vehicle.propeller_of(rotor);
    EXPECT_LT(trim.speed_rad_s, 0.8 * propeller.max_speed_rad_s) << rotor.name;
    EXPECT_GT(trim.speed_rad_s, 2.0 * propeller.min_speed_rad_s) << rotor.name;
  }
  // Coaxial loss: every lower rotor carries less than its upper rotor at the common speed.
  for (std::size_t k = 0; k + 1 < vehicle.rotors.size(); k += 2) {
    ASSERT_EQ(vehicle.rotors[k].level, 0);
    EXPECT_LT(trim.rotor_thrust_N[k + 1], trim.rotor_thrust_N[k]);
  }
}

}  // namespace
