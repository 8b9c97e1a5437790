// flight_report RECORDING.mcap --out DIR [--scenario FILE] [--vehicle FILE]: the paper's numbers
// and figures from a recording. Writes series.csv, summary.json and summary.md (with the turn's
// force balance, whose mass comes from the vehicle file), then runs plot_report.py for the
// PNG figures. See include/report/flight_report.hpp. Exit status 3 (after writing everything)
// when the recording does not cover the flight (summary.json's coverage says what is missing).
#include "report/flight_report.hpp"

#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using flight::report::ReportError;

void make_output_folder(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw ReportError(dir + ": cannot create the output folder: " + error.message());
  if (access(dir.c_str(), W_OK) != 0) throw ReportError(dir + ": the output folder is not writable");
}

// Runs python script args... and waits; throws unless it exits with 0.
void run_plot_script(const std::string& python, const std::string& script, const std::string& dir) {
  const pid_t child = fork();
  if (child < 0) throw ReportError("cannot start " + python);
  if (child == 0) {
    execl(python.c_str(), python.c_str(), script.c_str(), dir.c_str(), static_cast<char*>(nullptr));
    std::perror(("flight_report: cannot run " + python).c_str());
    _exit(127);
  }
  int status = 0;
  if (waitpid(child, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw ReportError(script + ": drawing the figures failed (see its message above)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flight report: the paper's figures and numbers from a recording (flight.mcap)"};
  std::string recording, out_dir, scenario_path = FLIGHT_REPORT_DEFAULT_SCENARIO;
  std::string vehicle_path = FLIGHT_REPORT_DEFAULT_VEHICLE, paper_table = FLIGHT_REPORT_PAPER_TABLE;
  std::string python = "/usr/bin/python3", plot_script = FLIGHT_REPORT_PLOT_SCRIPT;
  bool figures = true;
  app.add_option("recording", recording, "the recorded flight (MCAP)")->required();
  app.add_option("--out", out_dir, "output folder")->required();
  app.add_option("--scenario", scenario_path, "the scenario the flight flew (RunInfo names it, not its file)")
      ->capture_default_str();
  app.add_option("--vehicle", vehicle_path, "the vehicle the flight flew (its mass for the force balance)")
      ->capture_default_str();
  app.add_option("--paper-table", paper_table, "the comparison table's rows and the paper's numbers")
      ->capture_default_str();
  app.add_option("--python", python, "Python with matplotlib")->capture_default_str();
  app.add_option("--plot-script", plot_script, "the figure script")->capture_default_str();
  app.add_flag("!--no-figures", figures, "write the numbers only");
  CLI11_PARSE(app, argc, argv);
  try {
    const flight::Scenario scenario = flight::load_scenario(scenario_path);
    flight::report::ReportInputs inputs;
    inputs.scenario_path = scenario_path;
    inputs.vehicle_path = vehicle_path;
    const flight::Vehicle vehicle = flight::load_vehicle(vehicle_path);
    inputs.summary = flight::flight_log::summary_inputs(scenario, vehicle.mass_kg);
    inputs.paper = flight::report::load_paper_table(paper_table);

    const auto flight = flight::report::read_flight(recording, scenario.plan.bank_rad);
    // A force balance with another vehicle's mass would be wrong without saying so.
    if (flight.run_info && flight.run_info->vehicle != vehicle.name.substr(0, 64))
      throw ReportError(recording + ": flown with vehicle \"" + flight.run_info->vehicle + "\", but " + vehicle_path +
                        " is \"" + vehicle.name + "\" (give the flight's file with --vehicle)");
    const auto summary = analysis::summarize(flight::report::trajectory(flight), inputs.summary);
    make_output_folder(out_dir);
    const nlohmann::json document = flight::report::summary_document(flight, summary, inputs);
    flight::report::write_series_csv(flight, summary, inputs, out_dir + "/series.csv");
    flight::report::write_summary_json(document, out_dir + "/summary.json");
    flight::report::write_summary_md(flight, document, inputs, out_dir + "/summary.md");
    if (figures) run_plot_script(python, plot_script, out_dir);
    std::printf("flight_report: radius %.2f m (theory %.1f m, %.2f m at the flown speed and roll); "
                "wrote %s/{series.csv,summary.json,summary.md%s}\n",
                summary.turning_radius_m, summary.theory_radius_m, summary.theory_radius_flown_m,
                out_dir.c_str(), figures ? ",fig*.png" : "");
    // A recording that does not reach the flight's end is never a report of the whole flight.
    if (const std::string warning = flight::report::coverage_warning(flight); !warning.empty()) {
      std::fprintf(stderr, "flight_report: warning: %s (summary.json: coverage)\n", warning.c_str());
      return 3;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flight_report: %s\n", e.what());
    return 1;
  }
}
