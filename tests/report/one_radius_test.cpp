// One flight, one radius (issue 15): the monitor (live, with the external autopilot's rule
// --no-autopilot-status) and the report (from the recorder's file) are fed the same messages
// of a synthetic spiral on the in-process bus, with and without an AutopilotStatus publisher,
// and must use the status the same way. The spiral's radius grows, and the status puts the
// turn's start later than the state's bank does, so using it or not gives radii metres apart.
#include "flight/frames.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "flight_log/flight_log.hpp"
#include "monitor/monitor.hpp"
#include "recorder/recorder.hpp"
#include "report/flight_report.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

namespace {

using namespace flight;
using namespace std::chrono_literals;

const std::string scenario_path = std::string(FLIGHT_SOURCE_DIR) + "/scenarios/turn.json";
const std::string vehicle_path = std::string(FLIGHT_SOURCE_DIR) + "/vehicles/sd03.json";
const double mass_kg = load_vehicle(vehicle_path).mass_kg;  // what the monitor reads
constexpr double dt_s = 0.01;
constexpr std::uint64_t last_step = 600;
constexpr std::uint64_t status_turn_step = 300;  // the status's turn phase starts here

struct Step {
  msg::VehicleState state;
  msg::RotorCommand command;
  msg::AutopilotStatus status;
  msg::BodyLoads loads;
  msg::FluidStatus fluid;
};

// A right spiral about (0, 40 m) at 30 degrees of bank: r = 40 m + 10 m/s t, 0.3 rad/s.
Step spiral_step(std::uint64_t k, double bank_rad) {
  const double t = static_cast<double>(k) * dt_s;
  const double omega = 0.3, r = 40.0 + 10.0 * t, r_dot = 10.0, angle = omega * t;
  Step s;
  s.state.step = s.command.step = s.status.step = s.loads.step = s.fluid.step = k;
  s.state.time = s.command.time = s.status.time = s.loads.time = s.fluid.time = t;
  s.state.position = {r * std::sin(angle), 50.0, 40.0 - r * std::cos(angle)};
  s.state.velocity = {r_dot * std::sin(angle) + r * omega * std::cos(angle), 0.0,
                      -r_dot * std::cos(angle) + r * omega * std::sin(angle)};
  const Eigen::Quaterniond q = quaternion_from_euler({bank_rad, 0.0, -angle});
  s.state.orientation = {q.w(), q.x(), q.y(), q.z()};
  s.state.last = k == last_step;
  s.command.rotor_speed.fill(210.0);
  s.status.phase = k >= status_turn_step ? 1 : 0;
  s.status.roll = bank_rad;
  s.status.target_roll = bank_rad;
  s.status.forward_speed = r * omega;
  s.status.throttle = 0.5;
  s.loads.force = {0.0, 3923.0, 0.0};
  s.fluid.fidelity = "bemt";
  return s;
}

// What a summary of these steps must say, with the status or with the one derived from the state.
double expected_radius(bool with_status, const Scenario& scenario) {
  std::vector<analysis::TrajectorySample> samples;
  for (std::uint64_t k = 0; k <= last_step; ++k) {
    const Step s = spiral_step(k, scenario.plan.bank_rad);
    flight_log::StepRecord r{s.state, s.command, std::nullopt, s.loads};
    if (with_status) r.status = s.status;
    samples.push_back(flight_log::trajectory_sample(s.state, flight_log::status_of(r, scenario.plan.bank_rad), s.loads));
  }
  return analysis::summarize(samples, flight_log::summary_inputs(scenario, mass_kg)).turning_radius_m;
}

// The built-in roles' writers, one participant; AutopilotStatus only if the autopilot publishes it.
struct Publishers {
  Publishers(int domain, bool with_status) {
    bus::BusOptions options;
    options.vendor = "inproc";
    options.domain_id = domain;
    participant = bus::make_participant(options);
    info = std::make_unique<bus::Writer<msg::RunInfo>>(*participant, bus::QosProfile::latched);
    state = std::make_unique<bus::Writer<msg::VehicleState>>(*participant, bus::QosProfile::step_stream);
    command = std::make_unique<bus::Writer<msg::RotorCommand>>(*participant, bus::QosProfile::step_stream);
    loads = std::make_unique<bus::Writer<msg::BodyLoads>>(*participant, bus::QosProfile::step_stream);
    fluid = std::make_unique<bus::Writer<msg::FluidStatus>>(*participant, bus::QosProfile::step_stream);
    if (with_status)
      status = std::make_unique<bus::Writer<msg::AutopilotStatus>>(*participant, bus::QosProfile::step_stream);
  }
  void fly(double bank_rad) {
    msg::RunInfo run;
    run.run_id = "spiral";
    run.scenario = "turn";
    run.time_step = dt_s;
    run.step_count = last_step;
    info->write(run);
    while (state->matched_readers() < 2 || fluid->matched_readers() < 2) std::this_thread::sleep_for(1ms);
    for (std::uint64_t k = 0; k <= last_step; ++k) {
      const Step s = spiral_step(k, bank_rad);
      state->write(s.state);
      command->write(s.command);
      if (status) status->write(s.status);
      loads->write(s.loads);
      fluid->write(s.fluid);
    }
  }
  std::unique_ptr<bus::Participant> participant;
  std::unique_ptr<bus::Writer<msg::RunInfo>> info;
  std::unique_ptr<bus::Writer<msg::VehicleState>> state;
  std::unique_ptr<bus::Writer<msg::RotorCommand>> command;
  std::unique_ptr<bus::Writer<msg::AutopilotStatus>> status;
  std::unique_ptr<bus::Writer<msg::BodyLoads>> loads;
  std::unique_ptr<bus::Writer<msg::FluidStatus>> fluid;
};

std::vector<std::string> history_column(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::size_t column = 0, at = 0;
  for (std::size_t comma; (comma = line.find(',', at)) != std::string::npos && line.substr(at, comma - at) != name;
       at = comma + 1)
    ++column;
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    std::size_t from = 0;
    for (std::size_t c = 0; c < column; ++c) from = line.find(',', from) + 1;
    values.push_back(line.substr(from, line.find(',', from) - from));
  }
  return values;
}

class OneFlightOneRadius : public testing::TestWithParam<bool> {};

TEST_P(OneFlightOneRadius, MonitorAndReportUseTheExternalAutopilotsStatusAlike) {
  const bool with_status = GetParam();
  const int domain = with_status ? 166 : 167;
  const Scenario scenario = load_scenario(scenario_path);
  const double bank_rad = scenario.plan.bank_rad;
  const double radius_with = expected_radius(true, scenario), radius_without = expected_radius(false, scenario);
  ASSERT_GT(std::abs(radius_with - radius_without), 1.0) << "the test must tell the two rules apart";

  const auto dir = std::filesystem::temp_directory_path() / ("one_radius_" + std::to_string(::getpid()) +
                                                             (with_status ? "_status" : "_none"));
  std::filesystem::remove_all(dir);
  monitor::MonitorOptions m;
  m.service.bus.vendor = "inproc";
  m.service.bus.domain_id = domain;
  m.service.scenario_path = scenario_path;
  m.service.vehicle_path = vehicle_path;
  m.out_dir = dir.string();
  m.progress = false;
  m.autopilot_status = false;  // as flight.sh --external-autopilot runs it
  recorder::RecorderOptions r;
  r.service.bus = m.service.bus;
  r.out_path = (dir / "flight.mcap").string();
  auto live = std::async(std::launch::async, [&] {
    auto p = bus::make_participant(m.service.bus);
    return monitor::run(m, *p);
  });
  auto recording = std::async(std::launch::async, [&] {
    auto p = bus::make_participant(r.service.bus);
    return recorder::run(r, *p);
  });
  Publishers autopilot_and_others(domain, with_status);
  autopilot_and_others.fly(bank_rad);
  const analysis::FlightSummary from_monitor = live.get();
  (void)recording.get();

  const report::RecordedFlight flight = report::read_flight(r.out_path, bank_rad);
  EXPECT_EQ(flight.autopilot_status_recorded, with_status);
  const analysis::FlightSummary from_report =
      analysis::summarize(report::trajectory(flight), flight_log::summary_inputs(scenario, mass_kg));
  EXPECT_EQ(from_monitor.turning_radius_m, from_report.turning_radius_m);
  // The force balance too, bit for bit: the same samples through the same rule.
  ASSERT_TRUE(from_monitor.force_balance && from_report.force_balance);
  EXPECT_EQ(from_monitor.force_balance->centripetal_mean_n, from_report.force_balance->centripetal_mean_n);
  EXPECT_EQ(from_monitor.force_balance->terms.sum(), from_report.force_balance->terms.sum());
  EXPECT_EQ(from_monitor.section_samples, from_report.section_samples);
  EXPECT_NEAR(from_monitor.turning_radius_m, with_status ? radius_with : radius_without, 1e-9);

  std::ifstream summary(dir / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary).at("autopilot_status_used").get<bool>(), with_status);
  // The history shows the status's targets when it is used (they were 0 before issue 15).
  const auto target_roll = history_column((dir / "history.csv").string(), "target_roll_deg");
  ASSERT_EQ(target_roll.size(), last_step + 1);
  EXPECT_EQ(std::stod(target_roll.back()), with_status ? rad_to_deg(bank_rad) : 0.0);
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutAnAutopilotStatusWriter, OneFlightOneRadius, testing::Bool(),
                         [](const auto& test) { return test.param ? "Published" : "NotPublished"; });

}  // namespace
