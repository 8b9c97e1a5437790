// A reader in its own process for tests/bus: joins a domain, reads VehicleState until `count`
// messages or 20 s of silence, then prints "first <step> received <n>" and exits. The test
// stops it (SIGSTOP) to play a reader that is matched but slow.
#include "bus/bus.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: step_peer VENDOR DOMAIN COUNT\n");
    return 2;
  }
  using namespace flight;
  bus::BusOptions options;
  options.vendor = argv[1];
  options.domain_id = std::atoi(argv[2]);
  const long count = std::atol(argv[3]);
  auto participant = bus::make_participant(options);
  bus::Reader<msg::VehicleState> reader(*participant, bus::QosProfile::step_stream);
  std::printf("ready\n");
  std::fflush(stdout);
  long received = 0;
  long long first = -1;
  while (received < count && reader.wait_for_data(std::chrono::seconds(20))) {
    while (auto m = reader.take()) {
      if (first < 0) first = static_cast<long long>(m->step);
      ++received;
    }
  }
  std::printf("first %lld received %ld\n", first, received);
  return 0;
}
