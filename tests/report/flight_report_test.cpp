// The flight report's reading of a recording, on synthetic MCAP files whose flight is known
// exactly: a level circle of known radius flown at a known bank.
#include "report/flight_report.hpp"

#include "flight/frames.hpp"
#include "flight/json_config.hpp"
#include "mcap/writer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

namespace {

using namespace flight;

constexpr double circle_radius_m = 40.0;
constexpr double speed_m_s = 15.0;
constexpr double bank_rad = 30.0 * pi / 180.0;
constexpr double mass_kg = 400.0;
constexpr double time_step_s = 0.01;
constexpr std::uint64_t last_step = 400;  // 4 s: 1.5 rad of the circle

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("flight_report_test_" + name)).string();
}

// A right turn (towards +z) about the centre (0, R) starting at the origin heading +x.
struct CirclePoint {
  msg::VehicleState state;
  msg::BodyLoads loads;
};

CirclePoint circle_point(std::uint64_t k) {
  const double t = static_cast<double>(k) * time_step_s;
  const double angle = speed_m_s * t / circle_radius_m;  // [rad] turned
  CirclePoint p;
  p.state.step = p.loads.step = k;
  p.state.time = p.loads.time = t;
  p.state.position = {circle_radius_m * std::sin(angle), 50.0, circle_radius_m * (1.0 - std::cos(angle))};
  p.state.velocity = {speed_m_s * std::cos(angle), 0.0, speed_m_s * std::sin(angle)};
  // Yaw about y turns +x towards -z for positive angles, so a right turn has yaw = -angle.
  const Eigen::Quaterniond q = quaternion_from_euler({bank_rad, 0.0, -angle});
  p.state.orientation = {q.w(), q.x(), q.y(), q.z()};
  p.state.last = k == last_step;
  // Towards the centre: m v^2 / R horizontally, plus a drag along -v that must not count.
  const double centripetal_n = mass_kg * speed_m_s * speed_m_s / circle_radius_m;
  const double drag_n = 123.0;
  p.loads.force = {-centripetal_n * std::sin(angle) - drag_n * std::cos(angle), mass_kg * 9.80665,
                   centripetal_n * std::cos(angle) - drag_n * std::sin(angle)};
  // The split: the airframe takes the drag, the eight rotors the rest, an eighth each; their
  // thrust is its part along the rotor axis, the remainder is in-plane (the circle needs
  // m v^2 / R sideways, a 30 deg tilt of the thrust that carries m g gives m g tan 30 deg).
  p.loads.fuselage_force = {-drag_n * std::cos(angle), 0.0, -drag_n * std::sin(angle)};
  const Eigen::Vector3d rotors(p.loads.force[0] - p.loads.fuselage_force[0], p.loads.force[1],
                               p.loads.force[2] - p.loads.fuselage_force[2]);
  const Eigen::Vector3d axis = q * Eigen::Vector3d::UnitY();
  for (std::size_t i = 0; i < 8; ++i) {
    p.loads.rotor_force[i] = {rotors.x() / 8.0, rotors.y() / 8.0, rotors.z() / 8.0};
    p.loads.rotor_thrust[i] = rotors.dot(axis) / 8.0;
  }
  return p;
}

msg::AutopilotStatus status_at(const CirclePoint& p) {
  msg::AutopilotStatus a;
  a.step = p.state.step;
  a.time = p.state.time;
  a.phase = 1;
  a.roll = bank_rad;
  a.forward_speed = speed_m_s;
  return a;
}

template <class T>
mcap::Message message_of(std::uint16_t channel, const T& m, std::uint32_t sequence) {
  return {channel, sequence, m.step * 1000, m.step * 1000, cdr::encode(m)};
}

// Each topic written in a block of its own, so file order differs from step order across topics.
void write_circle_recording(const std::string& path, bool with_status,
                            std::optional<std::uint64_t> lost_loads_step = std::nullopt) {
  mcap::Writer writer(path);
  const std::vector<std::string> topics = {"VehicleState", "BodyLoads", "RotorCommand", "AutopilotStatus"};
  for (std::uint16_t id = 1; id <= topics.size(); ++id) {
    writer.add_schema({id, "flight::" + topics[id - 1], "omgidl", "(test)"});
    writer.add_channel({id, id, topics[id - 1], "cdr", {}});
  }
  for (std::uint16_t channel = 1; channel <= (with_status ? 4 : 3); ++channel) {
    for (std::uint64_t k = 0; k <= last_step; ++k) {
      const CirclePoint p = circle_point(k);
      const auto sequence = static_cast<std::uint32_t>(k);
      if (channel == 1) writer.write(message_of(channel, p.state, sequence));
      if (channel == 2 && k != lost_loads_step) writer.write(message_of(channel, p.loads, sequence));
      if (channel == 3) writer.write(message_of(channel, msg::RotorCommand{k, p.state.time, {}}, sequence));
      if (channel == 4) writer.write(message_of(channel, status_at(p), sequence));
    }
  }
  writer.close();
}

analysis::SummaryInputs turn_inputs() {
  analysis::SummaryInputs in;
  in.target_speed_m_s = speed_m_s;
  in.speed_tolerance_m_s = 0.5;
  in.bank_rad = bank_rad;
  return in;
}

// On the level circle flown at the bank, the force towards the centre is m v^2 / R (the drag
// along -v does not count), it predicts R, and of the shortfall from m g tan(bank) only the
// rotors' in-plane part is left: no roll, pitch, sideslip, path, airframe or altitude term.
TEST(FlightReport, ForceBalanceOfARecordedCircleFindsItsRadiusAndNoOtherCause) {
  const std::string path = temp_path("balance.mcap");
  write_circle_recording(path, true);
  const report::RecordedFlight flight = report::read_flight(path, bank_rad);
  analysis::SummaryInputs in = turn_inputs();
  in.mass_kg = mass_kg;
  const analysis::FlightSummary s = analysis::summarize(report::trajectory(flight), in);
  ASSERT_TRUE(s.force_balance.has_value());
  const analysis::TurnForceBalance& b = *s.force_balance;
  const double centripetal = mass_kg * speed_m_s * speed_m_s / circle_radius_m;
  EXPECT_NEAR(b.centripetal_mean_n, centripetal, 1e-6);
  EXPECT_NEAR(b.centripetal_std_n, 0.0, 1e-3);
  EXPECT_NEAR(b.predicted_radius_m, circle_radius_m, 1e-6);
  EXPECT_NEAR(b.mv2_over_r_mean_n, centripetal, 1e-6);
  for (double term : {b.terms.roll, b.terms.pitch, b.terms.sideslip, b.terms.path, b.terms.airframe,
                      b.terms.altitude_change, b.terms.residual})
    EXPECT_NEAR(term, 0.0, 1e-6);
  EXPECT_NEAR(b.terms.rotor_in_plane, mass_kg * 9.80665 * std::tan(bank_rad) - centripetal, 1e-6);

  // summary.json carries it, and summary.md's table reads it by its key.
  report::ReportInputs inputs;
  inputs.summary = in;
  inputs.paper = report::load_paper_table(FLIGHT_REPORT_PAPER_TABLE);
  const nlohmann::json document = report::summary_document(flight, s, inputs);
  EXPECT_NEAR(report::summary_value(document, "force_balance.predicted_radius_m").value(), circle_radius_m, 1e-6);
  EXPECT_FALSE(report::summary_value(document, "force_balance.no_such_key").has_value());
  EXPECT_EQ(document.at("paper").at("turning_radius_m").get<double>(), 59.8);
  const std::string md = temp_path("summary.md");
  report::write_summary_md(flight, document, inputs, md);
  std::ifstream in_md(md);
  const std::string text((std::istreambuf_iterator<char>(in_md)), std::istreambuf_iterator<char>());
  char row[128];
  std::snprintf(row, sizeof row, "| r_pred = m <v^2> / <F_c> [m] | %.2f |", circle_radius_m);
  EXPECT_NE(text.find(row), std::string::npos) << text;
  EXPECT_NE(text.find("| turning radius, least-squares fit [m] | 40.00 | 59.8 | sec. 4, fig. 6(a) |"), std::string::npos)
      << text;
  std::filesystem::remove(path);
  std::filesystem::remove(md);
}

TEST(FlightReport, PaperTableWithABadFormatIsRefusedNamingFileAndKey) {
  const std::string path = temp_path("table.json");
  std::ofstream(path) << R"({"description": "", "reference": "r", "rows": [
      {"key": "k", "label": "l", "format": "%d", "paper_text": "-", "source": ""}]})";
  try {
    (void)report::load_paper_table(path);
    FAIL() << "a %d format was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("format"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

class RecordedCircle : public testing::TestWithParam<bool> {};

TEST_P(RecordedCircle, GivesTheCircleRadiusAndEveryStepInOrder) {
  const bool with_status = GetParam();
  const std::string path = temp_path(with_status ? "status.mcap" : "no_status.mcap");
  write_circle_recording(path, with_status);
  const report::RecordedFlight flight = report::read_flight(path, bank_rad);
  EXPECT_EQ(flight.autopilot_status_recorded, with_status);
  ASSERT_EQ(flight.steps.size(), last_step + 1);
  for (std::uint64_t k = 0; k <= last_step; ++k) ASSERT_EQ(flight.steps[k].state.step, k);
  const analysis::FlightSummary s = analysis::summarize(report::trajectory(flight), turn_inputs());
  EXPECT_NEAR(s.turning_radius_m, circle_radius_m, 1e-9 * circle_radius_m);
  EXPECT_NEAR(s.fit_center_x_m, 0.0, 1e-9);
  EXPECT_NEAR(s.fit_center_z_m, circle_radius_m, 1e-9);
  EXPECT_NEAR(s.peak_roll_deg, 30.0, 1e-9);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutAutopilotStatus, RecordedCircle, testing::Bool());

TEST(FlightReport, ARecordingWithALostStepSaysItDoesNotCoverTheFlight) {
  const std::string whole = temp_path("covered.mcap"), gap = temp_path("gap.mcap");
  write_circle_recording(whole, true);
  write_circle_recording(gap, true, 200);
  const report::RecordedFlight covered = report::read_flight(whole, bank_rad);
  EXPECT_TRUE(covered.coverage.complete);
  EXPECT_EQ(report::coverage_warning(covered), "");
  const report::RecordedFlight flight = report::read_flight(gap, bank_rad);
  EXPECT_FALSE(flight.coverage.complete);
  EXPECT_EQ(flight.coverage.first_missing_step, 200u);
  EXPECT_EQ(flight.coverage.missing_topic, "BodyLoads");
  EXPECT_EQ(flight.steps.size(), 200u);
  const std::string warning = report::coverage_warning(flight);
  EXPECT_NE(warning.find(gap + " does not cover the flight: step 200 of BodyLoads is missing"), std::string::npos)
      << warning;
  std::filesystem::remove(whole);
  std::filesystem::remove(gap);
}

TEST(FlightReport, TruncatedRecordingIsRefusedNamingTheFile) {
  const std::string path = temp_path("whole.mcap"), cut = temp_path("cut.mcap");
  write_circle_recording(path, true);
  const auto bytes = std::filesystem::file_size(path);
  std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, bytes - 100);
  try {
    (void)report::read_flight(cut, bank_rad);
    FAIL() << "a truncated recording was read";
  } catch (const report::ReportError& e) {
    EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)report::read_flight(temp_path("missing.mcap"), bank_rad), report::ReportError);
  std::filesystem::remove(path);
  std::filesystem::remove(cut);
}

}  // namespace
