// The lock-step checks of DESIGN.md section 3, on the in-process bus: steps in order, exact
// duplicates ignored, a gap or a reordering refused, a silent or vanished producer named.
#include "bus/lockstep.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace flight;
using namespace std::chrono_literals;

bus::BusOptions inproc(int domain) {
  bus::BusOptions o;
  o.vendor = "inproc";
  o.domain_id = domain;
  return o;
}

msg::RotorCommand command(std::uint64_t step, double speed = 200.0) {
  msg::RotorCommand m;
  m.step = step;
  m.time = 1e-3 * static_cast<double>(step);
  m.rotor_speed.fill(speed);
  return m;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const bus::LockstepError& e) {
    return e.what();
  }
  return "";
}

bus::RoleTimeouts short_timeouts() {
  bus::RoleTimeouts t;
  t.step = 300ms;
  t.match = 300ms;
  return t;
}

TEST(Lockstep, StepsAreTakenInOrder) {
  auto p = bus::make_participant(inproc(11));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  for (std::uint64_t k = 0; k < 5; ++k) out.write(command(k));
  for (std::uint64_t k = 0; k < 5; ++k) EXPECT_EQ(in.wait_for(k).step, k);
}

TEST(Lockstep, ExactDuplicateIsIgnored) {
  auto p = bus::make_participant(inproc(12));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  out.write(command(0));
  out.write(command(0));
  out.write(command(1));
  EXPECT_EQ(in.wait_for(0).step, 0u);
  EXPECT_EQ(in.wait_for(1).step, 1u);
}

TEST(Lockstep, GapStopsWithTheRoleAndTheSteps) {
  auto p = bus::make_participant(inproc(13));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  out.write(command(0));
  out.write(command(2));
  in.wait_for(0);
  const std::string e = error_of([&] { in.wait_for(1); });
  EXPECT_NE(e.find("autopilot"), std::string::npos) << e;
  EXPECT_NE(e.find("expected step 1, received step 2"), std::string::npos) << e;
  EXPECT_NE(e.find("gap"), std::string::npos) << e;
}

TEST(Lockstep, RepeatedStepWithOtherContentIsRefused) {
  auto p = bus::make_participant(inproc(14));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  out.write(command(0, 200.0));
  out.write(command(0, 201.0));
  in.wait_for(0);
  const std::string e = error_of([&] { in.wait_for(1); });
  EXPECT_NE(e.find("out of order or repeated"), std::string::npos) << e;
}

TEST(Lockstep, MessageWithANonFiniteValueIsRefusedNamingTheField) {
  auto p = bus::make_participant(inproc(19));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  auto bad = command(0);
  bad.rotor_speed[3] = std::nan("");
  out.write(bad);
  const std::string e = error_of([&] { in.wait_for(0); });
  EXPECT_NE(e.find("RotorCommand from the autopilot role, step 0: rotor_speed[3] is not a finite number"),
            std::string::npos) << e;
  auto infinite = command(0);
  infinite.time = INFINITY;
  EXPECT_EQ(bus::first_non_finite_field(infinite).value_or(""), "time");
  EXPECT_FALSE(bus::first_non_finite_field(command(0)).has_value());
}

TEST(Lockstep, SilentRoleStopsTheFlightAfterItsTimeout) {
  auto p = bus::make_participant(inproc(15));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  out.write(command(0));
  in.wait_for(0);
  const std::string e = error_of([&] { in.wait_for(1); });
  EXPECT_NE(e.find("the autopilot role fell silent"), std::string::npos) << e;
  EXPECT_NE(e.find("300 ms"), std::string::npos) << e;
}

TEST(Lockstep, FirstStepAlsoWaitsForTheSlowestRoleToJoin) {
  auto p = bus::make_participant(inproc(18));
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::StepReader<msg::RotorCommand> in(*p, "autopilot", short_timeouts());
  const std::string e = error_of([&] { in.wait_for(0); });
  EXPECT_NE(e.find("600 ms"), std::string::npos) << "match + step timeouts: " << e;
}

TEST(Lockstep, VanishedRoleIsNamed) {
  auto p = bus::make_participant(inproc(16));
  bus::StepReader<msg::BodyLoads> in(*p, "fluid", short_timeouts());
  {
    bus::Writer<msg::BodyLoads> out(*p, bus::QosProfile::step_stream);
    msg::BodyLoads l;
    out.write(l);
    in.wait_for(0);
  }
  const std::string e = error_of([&] { in.wait_for(1); });
  EXPECT_NE(e.find("the fluid role left"), std::string::npos) << e;
}

TEST(Lockstep, StartWaitsForEveryRoleAndListsTheMissingOnes) {
  auto p = bus::make_participant(inproc(17));
  bus::Writer<msg::VehicleState> out(*p, bus::QosProfile::step_stream);
  bus::Reader<msg::VehicleState> autopilot(*p, bus::QosProfile::step_stream);
  const std::string e = error_of([&] {
    bus::wait_for_matches({{[&] { return out.matched_readers(); }, 2, "VehicleState readers (autopilot, fluid)"}},
                          200ms, "dynamics");
  });
  EXPECT_NE(e.find("VehicleState readers (autopilot, fluid): 1 of 2 matched"), std::string::npos) << e;
  bus::Reader<msg::VehicleState> fluid(*p, bus::QosProfile::step_stream);
  EXPECT_NO_THROW(bus::wait_for_matches(
      {{[&] { return out.matched_readers(); }, 2, "VehicleState readers"}}, 200ms, "dynamics"));
}

}  // namespace
