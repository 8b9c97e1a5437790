#pragma once
// The flight report (issue 5, item 4): reads a recording (flight.mcap), rebuilds the flight's
// per-step history from the recorded CDR bytes, and writes series.csv, summary.json and
// summary.md; the figures are drawn by plot_report.py from those two files. The steps go
// through the monitor's rules (flight_log/: the status used, the samples, summary.json's
// document), so the report and the monitor's summary.json agree. No DDS.
//   in:  flight.mcap
//   out: OUT/series.csv, OUT/summary.json, OUT/summary.md
#include "analysis/flight_summary.hpp"
#include "flight/messages.hpp"
#include "flight_log/flight_log.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace flight::report {

// How much of the flight the recording covers: its steps from 0 while every needed topic has
// them, up to the state marked last (the flight's end, planned or on a stop request).
struct Coverage {
  bool complete = false;                           // the recording reaches the state marked last
  std::optional<std::uint64_t> first_missing_step;  // the first step some needed topic lacks
  std::string missing_topic;                       // that topic
  std::optional<std::uint64_t> steps_planned;      // RunInfo's step_count, when recorded
};

struct RecordedFlight {
  std::string path;
  std::optional<msg::RunInfo> run_info;
  bool autopilot_status_recorded = false;
  double bank_rad = 0.0;  // [rad] the plan's bank, for flight_log::status_of
  std::vector<flight_log::StepRecord> steps;  // k = 0 .. the step marked last (or the last complete step)
  Coverage coverage;
};

// "" when the recording covers the flight; else one line that says what is missing.
std::string coverage_warning(const RecordedFlight& flight);

// Thrown for anything that makes a report impossible; what() names the file and the problem.
class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and decodes the recording; bank_rad is the plan's bank, used only when the recording
// has no AutopilotStatus (flight_log::status_of, the monitor's rule for an external autopilot).
RecordedFlight read_flight(const std::string& path, double bank_rad);

std::vector<analysis::TrajectorySample> trajectory(const RecordedFlight& flight);

// One row of the comparison table (report/data/paper_table.json): a summary.json key (a.b for
// a nested one), its printf format, and the paper's number (none where it gives none).
struct PaperRow {
  std::string key, label, format;
  std::optional<double> paper_value;
  std::string paper_text, source;
};
struct PaperTable {
  std::string reference;
  std::vector<PaperRow> rows;
};
// Throws flight::ConfigError naming the file and key.
PaperTable load_paper_table(const std::string& path);

// The value of a dotted key in a summary document ("force_balance.centripetal_mean_N"); none
// when absent, null or not a number.
std::optional<double> summary_value(const nlohmann::json& summary, const std::string& dotted_key);

struct ReportInputs {
  analysis::SummaryInputs summary;
  std::string scenario_path;
  std::string vehicle_path;
  PaperTable paper;
};

// series.csv: per step the figures' series; the centripetal force (fig. 6(b)) is the
// aerodynamic force towards the centre of the summary's fitted circle (0 without one).
void write_series_csv(const RecordedFlight& flight, const analysis::FlightSummary& summary,
                      const ReportInputs& inputs, const std::string& path);
// summary.json's document: flight_log::summary_json, the recording's coverage, the fit's
// centre and the paper's numbers.
nlohmann::json summary_document(const RecordedFlight& flight, const analysis::FlightSummary& summary,
                                const ReportInputs& inputs);
void write_summary_json(const nlohmann::json& document, const std::string& path);
// summary.md: the table of paper_table.json's rows, this flight beside the paper.
void write_summary_md(const RecordedFlight& flight, const nlohmann::json& document, const ReportInputs& inputs,
                      const std::string& path);

}  // namespace flight::report
