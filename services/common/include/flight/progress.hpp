#pragma once
// Progress of one long task for the person who waits for it (issue 14 item 5): what is being
// done, how far (k of N), how long it has taken and how long it will still take. One helper
// for the three long waits of deploy/flight.sh: flight_mesh's zones, the resolved fluid's
// spin-up steps and the flight monitor's steps; and for replay's messages.
//   in:  the work done so far (in the task's units, of a known total) and a detail to show
//   out: lines on file descriptors, each in its own mode:
//        terminal  one line rewritten in place ("\r" text "\033[K"), at most every 0.5 s; the
//                  last one (finish) ends with a newline
//        lines     plain lines for a log file: the first update, then whenever another 10 % of
//                  the work is done or 30 s have passed since the last line, and the last one
//        quiet     nothing
//
// The time left assumes the rest goes at the mean rate of the work done so far in this run:
// left = elapsed * (total - done) / (done - first), with `first` the work already done before
// this run began (a resumed flight counts only its own steps). Before any work is done there
// is no estimate ("left ?").
//
// Lines go out with one write(2) each, unbuffered, so that a terminal shared by several
// programs (flight.sh runs the mesh tool, the fluid and the monitor one after the other) never
// gets half a line from one of them.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flight {

enum class ProgressMode { quiet, lines, terminal };

// terminal for a terminal (isatty) other than TERM=dumb, else lines; quiet if `quiet`.
ProgressMode progress_mode_of(int fd, bool quiet = false);

struct ProgressOutput {
  int fd = 2;
  ProgressMode mode = ProgressMode::lines;
};
// An output on `fd` in the mode that fits it (progress_mode_of).
ProgressOutput progress_output(int fd, bool quiet = false);

// "42 s", "3 min 05 s", "1 h 02 min" ([s], rounded to the second; negative: "0 s").
std::string format_duration(double seconds);

// [s] the time left at the mean rate so far (above); nullopt before any work is done.
std::optional<double> time_left_s(double elapsed_s, double done, double total, double first = 0.0);

struct ProgressTask {
  std::string name;   // shown in brackets: "mesh", "spin-up", "flight"
  std::string unit;   // what is counted: "zone", "step"
  double total = 0;   // [units] the whole task
  double first = 0;   // [units] done before this run began (a resumed flight)
};

class Progress {
 public:
  using Clock = std::function<double()>;  // [s] monotonic; steady_clock unless a test gives one

  Progress(ProgressTask task, std::vector<ProgressOutput> outputs, Clock clock = {});
  // Ends a terminal's line that finish() did not (the task failed): what follows, an error
  // most likely, starts on a line of its own.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `done` units of the total are done (first <= done <= total); shows it where due.
  void update(double done, std::string_view detail = {});
  // Nothing new is done, but time passes (a long zone): a terminal shows the elapsed time and
  // the estimate moving, a log gets a line every 30 s.
  void tick();
  // The last line, on every output that is not quiet (unless a log has just had this very line).
  void finish(std::string_view detail = {});

  // The text of the line at `done` after elapsed_s, e.g. "[flight] step 1200 of 20000   6 %
  // elapsed 3 min 20 s  left ~52 min 10 s  |  t = 1.20 s ...".
  std::string line(double done, double elapsed_s, std::string_view detail) const;

 private:
  struct Output {
    ProgressOutput where;
    double last_s = 0.0;       // [s] of the clock when it last got a line
    int last_tenth = -1;       // lines: the tenth of the work at its last line (-1: none yet)
    std::string last_text;     // lines: the detail and done of its last line, to skip repeats
    bool line_open = false;    // terminal: a line without its newline is showing
  };
  void show(bool final);
  void emit(Output& o, double now_s, bool final);

  ProgressTask task_;
  std::vector<Output> outputs_;
  Clock clock_;
  double start_s_;
  double done_;
  std::string detail_;
};

}  // namespace flight
