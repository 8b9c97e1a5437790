// flight_monitor: observes a flight, writes history.csv and summary.json into --out, and
// shows progress. See include/monitor/monitor.hpp.
#include "monitor/monitor.hpp"

#include "flight/frames.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  using namespace flight;
  CLI::App app{"flight monitor: time history, progress and summary of a Digital Flight"};
  monitor::MonitorOptions options;
  service::add_service_flags(app, options.service);
  app.add_option("--out", options.out_dir, "output folder")->capture_default_str();
  app.add_flag("!--no-progress", options.progress, "do not show progress");
  app.add_flag("!--no-autopilot-status", options.autopilot_status,
               "the autopilot may publish no AutopilotStatus (an external one): use it if it does, "
               "else derive the attitude and speed from the state (as flight_report does)");
  CLI11_PARSE(app, argc, argv);
  service::install_stop_handlers({"monitor", service::stop_grace(options.service.timeouts)});
  return service::run("monitor", [&] {
    auto participant = bus::make_participant(options.service.bus);
    const auto s = monitor::run(options, *participant);
    std::printf("time to 60 km/h      %8.2f s\n", s.time_to_target_speed_s);
    std::printf("peak roll            %8.2f deg\n", s.peak_roll_deg);
    std::printf("distance in x        %8.1f m\n", s.distance_x_m);
    std::printf("turning radius (fit) %8.2f m  (theory %.1f m at the target; %.2f m at the flown "
                "%.1f km/h and %.2f deg)\n",
                s.turning_radius_m, s.theory_radius_m, s.theory_radius_flown_m,
                ms_to_kmh(s.section_mean_speed_m_s), s.section_mean_roll_deg);
    std::printf("altitude             %8.2f .. %.2f m\n", s.altitude_min_m, s.altitude_max_m);
    if (s.force_balance)
      std::printf("centripetal force    %8.0f N  (std %.0f N; m g tan(bank) %.0f N); r = m v^2 / F_c = %.2f m\n",
                  s.force_balance->centripetal_mean_n, s.force_balance->centripetal_std_n,
                  s.force_balance->coordinated_n, s.force_balance->predicted_radius_m);
  });
}
