// Round-trip latency of the bus between two processes (the building block of the lock-step:
// each step is three one-way hops). Forks a pong process; prints one JSON line:
//   {"bench":"bus_pingpong","vendor":...,"round_trips":...,"median_us":...,"mean_us":...,"p90_us":...,"p99_us":...}
//   bus_pingpong [fastdds|cyclone] [round trips] [domain]
#include "bus/bus.hpp"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace flight;
using namespace std::chrono_literals;

namespace {

int spin_us = 0;  // poll take() this long before blocking (FLIGHT_SPIN_US)

template <class R>
auto wait_take(R& in) {
  const auto spin_end = std::chrono::steady_clock::now() + std::chrono::microseconds(spin_us);
  for (;;) {
    if (auto m = in.take()) return *m;
    if (std::chrono::steady_clock::now() < spin_end) {
      std::this_thread::yield();
      continue;
    }
    in.wait_for_data(1s);
  }
}

void pong(const bus::BusOptions& options, int n) {
  auto p = bus::make_participant(options);
  bus::Reader<msg::RotorCommand> in(*p, bus::QosProfile::step_stream);
  bus::Writer<msg::BodyLoads> out(*p, bus::QosProfile::step_stream);
  for (int i = 0; i < n; ++i) {
    const msg::RotorCommand c = wait_take(in);
    msg::BodyLoads l;
    l.step = c.step;
    out.write(l);
  }
  out.wait_for_acknowledgments(5s);
}

}  // namespace

int main(int argc, char** argv) {
  bus::BusOptions options = bus::BusOptions::from_environment();
  if (const char* spin = std::getenv("FLIGHT_SPIN_US")) spin_us = std::stoi(spin);
  options.vendor = argc > 1 ? argv[1] : "fastdds";
  const int n = argc > 2 ? std::stoi(argv[2]) : 5000;
  options.domain_id = argc > 3 ? std::stoi(argv[3]) : 160;
  const pid_t child = fork();
  if (child == 0) {
    pong(options, n);
    _exit(0);
  }
  auto p = bus::make_participant(options);
  bus::Writer<msg::RotorCommand> out(*p, bus::QosProfile::step_stream);
  bus::Reader<msg::BodyLoads> in(*p, bus::QosProfile::step_stream);
  while (out.matched_readers() < 1 || in.matched_writers() < 1) std::this_thread::sleep_for(1ms);
  std::this_thread::sleep_for(200ms);
  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    msg::RotorCommand c;
    c.step = static_cast<std::uint64_t>(i);
    const auto start = std::chrono::steady_clock::now();
    out.write(c);
    (void)wait_take(in);
    rtt_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  int status = 0;
  waitpid(child, &status, 0);
  std::sort(rtt_us.begin(), rtt_us.end());
  // The mean is what a lock-step of many steps pays; the median hides a tail of slow trips.
  double sum_us = 0.0;
  for (const double t : rtt_us) sum_us += t;
  std::printf("{\"bench\":\"bus_pingpong\",\"vendor\":\"%s\",\"round_trips\":%d,\"median_us\":%.1f,"
              "\"mean_us\":%.1f,\"p90_us\":%.1f,\"p99_us\":%.1f}\n",
              options.vendor.c_str(), n, rtt_us[rtt_us.size() / 2], sum_us / n, rtt_us[rtt_us.size() * 9 / 10],
              rtt_us[rtt_us.size() * 99 / 100]);
  return 0;
}
