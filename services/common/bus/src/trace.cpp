#include "bus/trace.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <unistd.h>

namespace flight::bus::trace {
namespace {

struct Entry {
  std::int64_t time_ns;  // [ns] steady_clock
  const char* topic;
  std::uint64_t step;
  Event event;
};

const char* event_name(Event event) {
  switch (event) {
    case Event::wait_begin: return "wait_begin";
    case Event::wake: return "wake";
    case Event::taken: return "taken";
    case Event::write_begin: return "write_begin";
    case Event::write_end: return "write_end";
  }
  return "unknown";
}

// The events of this process, written to the folder when the process exits (a static
// object's destructor: services return from main; a killed process leaves no trace).
class Log {
 public:
  explicit Log(std::string folder) : folder_(std::move(folder)), entries_(new Entry[capacity]) {}
  ~Log() { write(); }
  void add(Event event, const char* topic, std::uint64_t step) {
    const std::uint32_t i = size_.fetch_add(1, std::memory_order_relaxed);
    if (i >= capacity) return;  // counted (size_ - capacity dropped), not kept
    entries_[i] = {std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::steady_clock::now().time_since_epoch()).count(),
                   topic, step, event};
  }

 private:
  void write() const {
    std::error_code ignored;
    std::filesystem::create_directories(folder_, ignored);
    char name[64] = "process";
    if (FILE* comm = std::fopen("/proc/self/comm", "r")) {
      if (std::fgets(name, sizeof name, comm)) name[std::strcspn(name, "\n")] = '\0';
      std::fclose(comm);
    }
    const std::string path = folder_ + "/" + name + "-" + std::to_string(getpid()) + ".csv";
    FILE* out = std::fopen(path.c_str(), "w");
    if (!out) {
      std::fprintf(stderr, "bus trace: cannot write %s\n", path.c_str());
      return;
    }
    const std::uint32_t size = size_.load();
    const std::uint32_t kept = size < capacity ? size : capacity;
    std::fprintf(out, "time_ns,event,topic,step\n");
    for (std::uint32_t i = 0; i < kept; ++i)
      std::fprintf(out, "%lld,%s,%s,%llu\n", static_cast<long long>(entries_[i].time_ns),
                   event_name(entries_[i].event), entries_[i].topic,
                   static_cast<unsigned long long>(entries_[i].step));
    if (size > kept) std::fprintf(stderr, "bus trace: %s: %u events dropped\n", path.c_str(), size - kept);
    std::fclose(out);
  }

  std::string folder_;
  std::unique_ptr<Entry[]> entries_;
  std::atomic<std::uint32_t> size_{0};
};

const char* folder() {
  const char* value = std::getenv("FLIGHT_BUS_TRACE");
  return value && *value ? value : nullptr;
}

}  // namespace

bool enabled_from_environment() { return folder() != nullptr; }

void record_event(Event event, const char* topic, std::uint64_t step) {
  static Log log(folder());
  log.add(event, topic, step);
}

}  // namespace flight::bus::trace
