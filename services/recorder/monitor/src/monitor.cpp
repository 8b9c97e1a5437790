#include "monitor/monitor.hpp"

#include "flight/frames.hpp"
#include "flight/json_config.hpp"
#include "flight/progress.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "flight_log/flight_log.hpp"
#include "flight_log/history.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

namespace flight::monitor {
namespace {

// What the flight's progress line (flight/progress.hpp) says beside the step count.
std::string flight_detail(const msg::VehicleState& s, const msg::AutopilotStatus& a) {
  char text[160];
  std::snprintf(text, sizeof text, "t = %.2f s, %.1f km/h, roll %.1f deg, altitude %.1f m, phase %u", s.time,
                std::hypot(s.velocity[0], s.velocity[2]) * 3.6, rad_to_deg(a.roll), s.position[1], a.phase);
  return text;
}

// Whether the autopilot publishes AutopilotStatus, decided once the first step's command has
// come: its participant is then discovered, and a status writer of it would be matched with
// the command writer or within moments of it.
bool status_published(const bus::StepReader<msg::AutopilotStatus>& status_in, std::chrono::milliseconds grace) {
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (status_in.matched_writers() == 0) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// The lock-step topics the monitor reads, matched before the first step.
struct Inputs {
  Inputs(const MonitorOptions& o, bus::Participant& participant, const bus::RoleTimeouts& timeouts)
      : info(participant, bus::QosProfile::latched),
        state(participant, "dynamics", timeouts),
        command(participant, "autopilot", timeouts),
        status(participant, "autopilot", timeouts),
        loads(participant, "fluid", timeouts),
        fluid(participant, "fluid", timeouts) {
    bus::wait_for_matches(
        {{[&] { return state.matched_writers(); }, 1, "VehicleState writer (dynamics)"},
         {[&] { return command.matched_writers(); }, 1, "RotorCommand writer (autopilot)"},
         {[&] { return status.matched_writers(); }, o.autopilot_status ? 1 : 0, "AutopilotStatus writer (autopilot)"},
         {[&] { return loads.matched_writers(); }, 1, "BodyLoads writer (fluid)"},
         {[&] { return fluid.matched_writers(); }, 1, "FluidStatus writer (fluid)"}},
        o.service.timeouts.match, "monitor");
  }
  bus::Reader<msg::RunInfo> info;
  bus::StepReader<msg::VehicleState> state;
  bus::StepReader<msg::RotorCommand> command;
  bus::StepReader<msg::AutopilotStatus> status;
  bus::StepReader<msg::BodyLoads> loads;
  bus::StepReader<msg::FluidStatus> fluid;
};

// The points of the summary's fitted section, appended to a file beside the checkpoints so
// that a checkpoint holds only their count: O(1) bytes per checkpoint whatever the flight's
// length. A resumed flight reads back the points its checkpoint counts and drops the rest.
class SectionFile {
 public:
  using Point = analysis::SummaryAccumulator::SectionPoint;
  explicit SectionFile(std::string path) : path_(std::move(path)) {}
  std::vector<Point> resume(std::uint64_t count) {
    std::vector<Point> points(count);
    std::ifstream in(path_, std::ios::binary);
    if (count > 0 && !in.read(reinterpret_cast<char*>(points.data()), static_cast<std::streamsize>(count * sizeof(Point))))
      throw ConfigError(path_ + ": the turn's section to resume holds fewer than the checkpoint's " +
                        std::to_string(count) + " points");
    in.close();
    std::filesystem::resize_file(path_, count * sizeof(Point));
    written_ = count;
    return points;
  }
  // Appends the points not yet on disk and flushes; returns how many the file holds.
  std::uint64_t save(const std::vector<Point>& points) {
    if (written_ == 0) std::filesystem::create_directories(std::filesystem::path(path_).parent_path());
    std::ofstream out(path_, written_ == 0 ? std::ios::binary | std::ios::trunc : std::ios::binary | std::ios::app);
    out.write(reinterpret_cast<const char*>(points.data() + written_),
              static_cast<std::streamsize>((points.size() - written_) * sizeof(Point)));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path_);
    written_ = points.size();
    return written_;
  }

 private:
  std::string path_;
  std::uint64_t written_ = 0;
};

// What the monitor makes of the steps: the history, the summary's sufficient state, and the
// figures beside it. Checkpoint k: the history's rows before step k and that state.
class Log {
 public:
  Log(const MonitorOptions& o, const service::Checkpoints& checkpoints, const Scenario& scenario, double mass_kg)
      : checkpoints_(checkpoints),
        bank_rad_(scenario.plan.bank_rad),
        saved_(checkpoints.resume()),
        history_(saved_ ? flight_log::HistoryWriter(o.out_dir + "/history.csv",
                                                    saved_->at("history_bytes").get<std::uint64_t>())
                        : flight_log::HistoryWriter(o.out_dir + "/history.csv")),
        section_file_(o.service.checkpoint.dir + "/monitor/section.bin"),
        summary_(flight_log::summary_inputs(scenario, mass_kg)) {
    if (o.autopilot_status) use_status = true;
    if (!saved_) return;
    const std::string where = checkpoints.path(checkpoints.first_step());
    summary_ = analysis::SummaryAccumulator(
        flight_log::summary_inputs(scenario, mass_kg),
        service::from_hex<analysis::SummaryAccumulator::Scalars>(saved_->at("summary").get<std::string>(), where),
        section_file_.resume(saved_->at("section_points").get<std::uint64_t>()));
    fluid_compute_s = saved_->at("fluid_compute_s").get<double>();
    earlier_wall_s_ = saved_->at("wall_s").get<double>();
    if (!o.autopilot_status) use_status = saved_->at("autopilot_status_used").get<bool>();
  }

  void save(std::uint64_t k) {
    checkpoints_.save(k, {{"history_bytes", history_.flush()},
                          {"summary", service::to_hex(summary_.scalars())},
                          {"section_points", section_file_.save(summary_.section())},
                          {"autopilot_status_used", use_status.value_or(false)},
                          {"fluid_compute_s", fluid_compute_s},
                          {"wall_s", wall_s()}});
  }
  // Logs a step; returns the status it was logged with.
  msg::AutopilotStatus add(const flight_log::StepRecord& step) {
    const msg::AutopilotStatus status = flight_log::status_of(step, bank_rad_);
    history_.write(step.state, step.command, status, step.loads);
    summary_.add(flight_log::trajectory_sample(step.state, status, step.loads));
    return status;
  }
  void close() { history_.close(); }
  analysis::FlightSummary summary() const { return summary_.result(); }
  double wall_s() const {
    return earlier_wall_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }

  std::optional<bool> use_status;  // the autopilot's AutopilotStatus is used (decided at the first step)
  double fluid_compute_s = 0.0;    // [s] the fluid's wall time over the steps

 private:
  const service::Checkpoints& checkpoints_;
  double bank_rad_;
  std::optional<nlohmann::json> saved_;
  flight_log::HistoryWriter history_;
  SectionFile section_file_;
  analysis::SummaryAccumulator summary_;
  double earlier_wall_s_ = 0.0;  // [s] of the flight before the resumed part
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
};

}  // namespace

analysis::FlightSummary run(const MonitorOptions& o, bus::Participant& participant) {
  const Scenario scenario = load_scenario(o.service.scenario_path);
  const double mass_kg = load_vehicle(o.service.vehicle_path).mass_kg;  // the force balance's m
  std::filesystem::create_directories(o.out_dir);

  // An observer: take messages in batches instead of waking for each (lock-step overhead).
  bus::RoleTimeouts timeouts = o.service.timeouts;
  timeouts.observer_poll = std::chrono::milliseconds(5);
  Inputs in(o, participant, timeouts);
  if (!in.info.wait_for_data(o.service.timeouts.match))
    throw bus::LockstepError("the dynamics role published no RunInfo");
  const msg::RunInfo info = *in.info.take();

  const service::Checkpoints checkpoints(o.service.checkpoint, "monitor");
  Log log(o, checkpoints, scenario, mass_kg);
  // On stderr, flight.sh's terminal or log; the time left from this run's steps (a resumed
  // flight's estimate counts only its own), timed from the end of this run's second step: the
  // first exchange of every topic takes seconds more than any step after it (3 to 4 s on
  // 2026-12-21, bemt or resolved), which would make the first estimates hours long.
  std::optional<Progress> progress;
  flight_log::StepRecord step;
  for (std::uint64_t k = checkpoints.first_step();; ++k) {
    if (checkpoints.due(k)) log.save(k);
    step.state = in.state.wait_for(k);
    step.command = in.command.wait_for(k);
    if (!log.use_status) log.use_status = status_published(in.status, o.status_discovery);
    if (*log.use_status) step.status = in.status.wait_for(k);
    step.loads = in.loads.wait_for(k);
    log.fluid_compute_s += in.fluid.wait_for(k).wall_time;
    const msg::AutopilotStatus status = log.add(step);
    if (!progress && (k > checkpoints.first_step() || step.state.last))
      progress.emplace(ProgressTask{"flight", "step", static_cast<double>(info.step_count), static_cast<double>(k)},
                       std::vector{progress_output(2, !o.progress)});
    if (progress) progress->update(static_cast<double>(step.state.step), flight_detail(step.state, status));
    if (step.state.last) break;
  }
  if (progress) progress->finish();
  log.close();
  const double wall_s = log.wall_s();

  const analysis::FlightSummary s = log.summary();
  nlohmann::json j = flight_log::summary_json({info, step.state.step, step.state.time, *log.use_status}, s);
  j["wall_time_s"] = wall_s;
  j["fluid_compute_s"] = log.fluid_compute_s;
  service::write_json_atomically(o.out_dir + "/summary.json", j);
  return s;
}

}  // namespace flight::monitor
