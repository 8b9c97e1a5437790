#include "report/flight_report.hpp"

#include "flight/frames.hpp"
#include "flight/json_config.hpp"
#include "mcap/reader.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace flight::report {
namespace {

// Per topic, the decoded message of each step (the first one, should a step repeat).
template <class T>
using ByStep = std::map<std::uint64_t, T>;

struct DecodedTopics {
  std::optional<msg::RunInfo> run_info;
  ByStep<msg::VehicleState> states;
  ByStep<msg::AutopilotStatus> statuses;
  ByStep<msg::BodyLoads> loads;
  ByStep<msg::RotorCommand> commands;
};

template <class T>
void decode_into(ByStep<T>& by_step, const mcap::Message& m) {
  T message = cdr::decode<T>(m.data);
  by_step.try_emplace(message.step, std::move(message));
}

template <class T>
bool is_topic(const std::string& topic) {
  return topic == TopicTraits<T>::topic_name;
}

DecodedTopics decode_topics(const mcap::Recording& recording, const std::string& path) {
  DecodedTopics d;
  for (const mcap::Message& m : recording.messages) {
    const mcap::Channel* channel = recording.channel(m.channel_id);
    if (!channel) throw ReportError(path + ": a message on unknown channel " + std::to_string(m.channel_id));
    const std::string& topic = channel->topic;
    try {
      if (is_topic<msg::VehicleState>(topic)) decode_into(d.states, m);
      else if (is_topic<msg::AutopilotStatus>(topic)) decode_into(d.statuses, m);
      else if (is_topic<msg::BodyLoads>(topic)) decode_into(d.loads, m);
      else if (is_topic<msg::RotorCommand>(topic)) decode_into(d.commands, m);
      else if (is_topic<msg::RunInfo>(topic) && !d.run_info) d.run_info = cdr::decode<msg::RunInfo>(m.data);
    } catch (const std::exception& e) {
      throw ReportError(path + ": cannot decode a " + topic + " message (sequence " +
                        std::to_string(m.sequence) + "): " + e.what());
    }
  }
  return d;
}

// The steps 0, 1, ... for which every needed topic is recorded, up to the one marked last.
std::vector<flight_log::StepRecord> assemble_steps(const DecodedTopics& d, bool with_status, Coverage& coverage) {
  std::vector<flight_log::StepRecord> steps;
  for (std::uint64_t k = 0;; ++k) {
    const auto state = d.states.find(k);
    const auto loads = d.loads.find(k);
    const auto command = d.commands.find(k);
    const auto status = d.statuses.find(k);
    const char* missing = state == d.states.end()                  ? "VehicleState"
                          : command == d.commands.end()            ? "RotorCommand"
                          : with_status && status == d.statuses.end() ? "AutopilotStatus"
                          : loads == d.loads.end()                 ? "BodyLoads"
                                                                   : nullptr;
    if (missing) {
      coverage.first_missing_step = k;
      coverage.missing_topic = missing;
      break;
    }
    flight_log::StepRecord r{state->second, command->second, std::nullopt, loads->second};
    if (with_status) r.status = status->second;
    steps.push_back(r);
    if (r.state.last) {
      coverage.complete = true;
      break;
    }
  }
  return steps;
}

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw ReportError(path + ": cannot open for writing");
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw ReportError(path + ": write failed");
}

}  // namespace

PaperTable load_paper_table(const std::string& path) {
  ConfigNode root = ConfigNode::load_file(path);
  PaperTable table;
  (void)root.string("description");
  table.reference = root.string("reference");
  for (ConfigNode row : root.objects("rows", 1, 200)) {
    PaperRow r;
    r.key = row.string("key");
    r.label = row.string("label");
    r.format = row.string("format");
    if (r.format.size() < 2 || r.format[0] != '%' || r.format.find('%', 1) != std::string::npos ||
        std::string("fgeFGE").find(r.format.back()) == std::string::npos)
      row.fail("format", "expected one printf conversion of a double (%.2f, %+.1f, %.2g), got \"" + r.format + "\"");
    if (row.has("paper_value")) r.paper_value = row.number("paper_value", -1e12, 1e12);  // absent: no number
    r.paper_text = row.string("paper_text");
    r.source = row.string("source");
    row.finish();
    table.rows.push_back(std::move(r));
  }
  root.finish();
  return table;
}

std::optional<double> summary_value(const nlohmann::json& summary, const std::string& dotted_key) {
  const nlohmann::json* node = &summary;
  for (std::size_t start = 0;;) {
    const std::size_t dot = dotted_key.find('.', start);
    const std::string key = dotted_key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &node->at(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

RecordedFlight read_flight(const std::string& path, double bank_rad) {
  if (!std::filesystem::is_regular_file(path)) throw ReportError(path + ": no such recording");
  mcap::Recording recording;
  try {
    recording = mcap::read_file(path);
  } catch (const std::exception& e) {
    throw ReportError(path + ": not a sound MCAP recording: " + e.what());
  }
  const DecodedTopics decoded = decode_topics(recording, path);
  RecordedFlight flight;
  flight.path = path;
  flight.run_info = decoded.run_info;
  flight.autopilot_status_recorded = !decoded.statuses.empty();
  flight.bank_rad = bank_rad;
  flight.steps = assemble_steps(decoded, flight.autopilot_status_recorded, flight.coverage);
  if (flight.run_info) flight.coverage.steps_planned = flight.run_info->step_count;
  if (flight.steps.empty())
    throw ReportError(path + ": holds no complete step (VehicleState, BodyLoads and RotorCommand of step 0)");
  return flight;
}

std::string coverage_warning(const RecordedFlight& flight) {
  const Coverage& c = flight.coverage;
  if (c.complete) return "";
  return flight.path + " does not cover the flight: step " + std::to_string(c.first_missing_step.value_or(0)) +
         " of " + c.missing_topic + " is missing and no state marked last was reached" +
         (c.steps_planned ? " (" + std::to_string(*c.steps_planned) + " steps planned)" : std::string()) +
         "; the figures and numbers cover steps 0 to " + std::to_string(flight.steps.size() - 1) + " only";
}

std::vector<analysis::TrajectorySample> trajectory(const RecordedFlight& flight) {
  std::vector<analysis::TrajectorySample> samples;
  samples.reserve(flight.steps.size());
  for (const flight_log::StepRecord& r : flight.steps)
    samples.push_back(flight_log::trajectory_sample(r.state, flight_log::status_of(r, flight.bank_rad), r.loads));
  return samples;
}

void write_series_csv(const RecordedFlight& flight, const analysis::FlightSummary& summary,
                      const ReportInputs& in, const std::string& path) {
  std::ofstream out = open_for_writing(path);
  out << "time_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,forward_speed_kmh,throttle_rad_s,"
         "aileron_rad_s,elevator_rad_s,rudder_rad_s,centripetal_force_N,mv2_over_r_N,mg_tan_roll_N,"
         "lift_tan_roll_N,fx_N,fy_N,fz_N,phase\n";
  const bool fitted = summary.turning_radius_m > 0.0;
  const double side = in.summary.bank_rad < 0.0 ? -1.0 : 1.0;
  const double mass = in.summary.mass_kg, weight = mass * in.summary.gravity_m_s2;
  char line[640];
  for (const flight_log::StepRecord& r : flight.steps) {
    const auto& s = r.state;
    const msg::AutopilotStatus a = flight_log::status_of(r, flight.bank_rad);
    const analysis::TrajectorySample sample = flight_log::trajectory_sample(s, a, r.loads);
    const double centripetal =
        fitted ? analysis::force_towards(sample.forces, summary.fit_center_x_m, summary.fit_center_z_m) : 0.0;
    const double speed = sample.horizontal_speed_m_s;
    const double mv2_over_r = fitted ? mass * speed * speed / summary.turning_radius_m : 0.0;
    // What a coordinated turn at this roll needs: W tan(roll), and the vertical force times tan(roll).
    const double mg_tan_roll = weight * std::tan(side * sample.forces.roll_rad);
    const double lift_tan_roll = r.loads.force[1] * std::tan(side * sample.forces.roll_rad);
    std::snprintf(line, sizeof line,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                  "%.17g,%.17g,%.17g,%.17g,%u\n",
                  s.time, s.position[0], s.position[1], s.position[2], rad_to_deg(a.roll),
                  rad_to_deg(a.pitch), rad_to_deg(a.yaw), ms_to_kmh(a.forward_speed), a.throttle,
                  a.aileron, a.elevator, a.rudder, centripetal, mv2_over_r, mg_tan_roll, lift_tan_roll,
                  r.loads.force[0], r.loads.force[1], r.loads.force[2], a.phase);
    out << line;
  }
  finish(out, path);
}

nlohmann::json summary_document(const RecordedFlight& flight, const analysis::FlightSummary& s,
                                const ReportInputs& in) {
  const msg::VehicleState& last = flight.steps.back().state;
  nlohmann::json j = flight_log::summary_json({flight.run_info, last.step, last.time, flight.autopilot_status_recorded}, s);
  j["recording"] = flight.path;
  j["scenario_file"] = in.scenario_path;
  j["vehicle_file"] = in.vehicle_path;
  j["mass_kg"] = in.summary.mass_kg;
  const Coverage& c = flight.coverage;
  j["coverage"] = {{"complete", c.complete},
                   {"steps_recorded", flight.steps.size()},
                   {"first_missing_step", c.first_missing_step ? nlohmann::json(*c.first_missing_step) : nlohmann::json()},
                   {"missing_topic", c.missing_topic.empty() ? nlohmann::json() : nlohmann::json(c.missing_topic)},
                   {"steps_planned", c.steps_planned ? nlohmann::json(*c.steps_planned) : nlohmann::json()},
                   {"warning", coverage_warning(flight)}};
  j["fit_center_x_m"] = s.fit_center_x_m;
  j["fit_center_z_m"] = s.fit_center_z_m;
  j["target_speed_kmh"] = ms_to_kmh(in.summary.target_speed_m_s);
  j["bank_deg"] = rad_to_deg(in.summary.bank_rad);
  nlohmann::json paper = {{"reference", in.paper.reference}};
  for (const PaperRow& row : in.paper.rows)
    if (row.paper_value) paper[row.key] = *row.paper_value;
  j["paper"] = paper;
  return j;
}

void write_summary_json(const nlohmann::json& document, const std::string& path) {
  std::ofstream out = open_for_writing(path);
  out << document.dump(2) << "\n";
  finish(out, path);
}

void write_summary_md(const RecordedFlight& flight, const nlohmann::json& j, const ReportInputs& in,
                      const std::string& path) {
  std::ofstream out = open_for_writing(path);
  out << "# Flight report\n\n";
  if (flight.run_info)
    out << "Scenario `" << flight.run_info->scenario << "`, vehicle `" << flight.run_info->vehicle
        << "`, fidelity `" << flight.run_info->fidelity << "`, run `" << flight.run_info->run_id << "`.\n";
  out << "Recording `" << flight.path << "`, " << flight.steps.size() - 1 << " steps to t = "
      << flight.steps.back().state.time << " s; scenario file `" << in.scenario_path << "`, vehicle file `"
      << in.vehicle_path << "`.\n\n"
      << "Turning radius: least-squares circle through the x-z trajectory over the banked section (the turn "
         "phase once |roll| reached 95 % of the bank), against r = v^2 / (g tan(bank)). Centripetal force F_c: "
         "the aerodynamic force towards the fitted centre; its shortfall from m g tan(bank) split into its "
         "causes as analysis/turn_forces.hpp defines them (the terms sum to the shortfall; the residual is what "
         "the bus's split of the force leaves).\n\n";
  out << "| quantity | this flight | paper | paper's source |\n| --- | --- | --- | --- |\n";
  for (const PaperRow& row : in.paper.rows) {
    const std::optional<double> value = summary_value(j, row.key);
    char cell[64] = "-";
    // -1 is the summary's "never" (no target speed, no fit, no loss).
    if (value && *value != -1.0) std::snprintf(cell, sizeof cell, row.format.c_str(), *value);
    out << "| " << row.label << " | " << cell << " | " << row.paper_text << " | " << row.source << " |\n";
  }
  out << "\nPaper: " << in.paper.reference << ".\n\n"
      << "Figures: fig4_trajectory.png, fig5a_attitude_speed.png, fig5b_handling_altitude.png, "
         "fig6_turn_fit.png ((a) the fitted circle, (b) the centripetal force; (b) alone: fig6b_centripetal_force.png), fig6c_force_balance.png; "
         "time series in series.csv.\n";
  finish(out, path);
}

}  // namespace flight::report
