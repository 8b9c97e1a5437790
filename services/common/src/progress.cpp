// Progress of a long task on terminals and in logs; see flight/progress.hpp.
#include "flight/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace flight {
namespace {

constexpr double terminal_interval_s = 0.5;  // a terminal's line is redrawn at most this often
constexpr double log_interval_s = 30.0;      // a log gets a line at least this often
constexpr int log_parts = 10;                // ... and one every tenth of the work

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The whole text with as many write(2) calls as it takes; a progress line that cannot be
// written (a closed terminal, a full disk) is dropped: it must never stop the work it reports.
void write_all(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    written += static_cast<std::size_t>(n);
  }
}

std::string count_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", value);
  return buffer;
}

}  // namespace

ProgressMode progress_mode_of(int fd, bool quiet) {
  if (quiet) return ProgressMode::quiet;
  const char* term = std::getenv("TERM");
  const bool dumb = term != nullptr && std::strcmp(term, "dumb") == 0;  // no "\033[K"
  return ::isatty(fd) && !dumb ? ProgressMode::terminal : ProgressMode::lines;
}

ProgressOutput progress_output(int fd, bool quiet) { return {fd, progress_mode_of(fd, quiet)}; }

std::string format_duration(double seconds) {
  const long long s = seconds > 0.0 ? std::llround(seconds) : 0;
  char buffer[48];
  if (s < 60)
    std::snprintf(buffer, sizeof buffer, "%lld s", s);
  else if (s < 3600)
    std::snprintf(buffer, sizeof buffer, "%lld min %02lld s", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  return buffer;
}

std::optional<double> time_left_s(double elapsed_s, double done, double total, double first) {
  if (!(done > first)) return std::nullopt;
  return std::max(0.0, elapsed_s * (total - done) / (done - first));
}

Progress::Progress(ProgressTask task, std::vector<ProgressOutput> outputs, Clock clock)
    : task_(std::move(task)), clock_(clock ? std::move(clock) : Clock(steady_seconds)), done_(task_.first) {
  for (const ProgressOutput& o : outputs) {
    if (o.mode == ProgressMode::quiet) continue;
    Output out;
    out.where = o;
    outputs_.push_back(out);
  }
  start_s_ = clock_();
}

Progress::~Progress() {
  for (const Output& o : outputs_)
    if (o.line_open) write_all(o.where.fd, "\n");
}

std::string Progress::line(double done, double elapsed_s, std::string_view detail) const {
  std::string text = "[";
  text += task_.name + "] " + task_.unit + " " + count_text(done) + " of " + count_text(task_.total);
  char percent[16];
  std::snprintf(percent, sizeof percent, "  %3.0f %%", task_.total > 0 ? 100.0 * done / task_.total : 100.0);
  text += percent;
  if (done >= task_.total) {
    text += "  took " + format_duration(elapsed_s);
  } else {
    const auto left = time_left_s(elapsed_s, done, task_.total, task_.first);
    text += "  elapsed " + format_duration(elapsed_s) + "  left ";
    text += left ? std::string(1, '~') + format_duration(*left) : std::string(1, '?');
  }
  if (!detail.empty()) text += "  |  " + std::string(detail);
  return text;
}

void Progress::update(double done, std::string_view detail) {
  done_ = done;
  detail_ = detail;
  show(false);
}

void Progress::tick() { show(false); }

void Progress::finish(std::string_view detail) {
  if (!detail.empty()) detail_ = detail;
  show(true);
}

void Progress::show(bool final) {
  if (outputs_.empty()) return;
  const double now_s = clock_();
  for (Output& o : outputs_) emit(o, now_s, final);
}

void Progress::emit(Output& o, double now_s, bool final) {
  const bool first = o.last_tenth < 0;
  const int tenth = task_.total > 0 ? static_cast<int>(std::floor(log_parts * done_ / task_.total)) : log_parts;
  if (o.where.mode == ProgressMode::terminal) {
    if (!final && !first && now_s - o.last_s < terminal_interval_s) return;
    std::string text(1, '\r');  // back to the line's start, the line, then clear what is left of it
    text += line(done_, now_s - start_s_, detail_);
    text += final ? "\033[K\n" : "\033[K";
    write_all(o.where.fd, text);
    o.line_open = !final;
  } else {
    const std::string key = count_text(done_) + " " + detail_;
    if (final ? key == o.last_text : !first && tenth <= o.last_tenth && now_s - o.last_s < log_interval_s) return;
    write_all(o.where.fd, line(done_, now_s - start_s_, detail_) + "\n");
    o.last_text = key;
  }
  o.last_s = now_s;
  o.last_tenth = std::max(tenth, 0);
}

}  // namespace flight
