// A slow observer for record_test.sh: joins a flight's domain before the flight, reads
// VehicleState, RotorCommand and BodyLoads to the state marked last, sleeping DELAY_US after
// each message of the steps FROM .. TO-1 (an observer whose application is slow while its DDS
// threads keep up), and checks that each topic's steps come once each and in order from step 0
// (a topic whose first message is a later step lost its start: counted as a gap). Prints
//   "first <step> last <step> steps <n> gaps <g>"
// (exit 0 when no step was missing or repeated, 1 otherwise).
#include "bus/bus.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace {

using namespace flight;

// Takes the next message of one topic, waiting up to 20 s; counts a step that is not the one
// after the previous as a gap.
template <class T>
class Follower {
 public:
  explicit Follower(bus::Participant& p) : reader_(p, bus::QosProfile::step_stream) {}
  bool next(std::uint64_t& step, long& gaps, bool* last = nullptr) {
    for (;;) {
      if (auto m = reader_.take()) {
        if constexpr (requires { m->last; })
          if (last) *last = m->last;
        if (have_ ? m->step != previous_ + 1 : m->step != 0) {
          if (have_)
            std::fprintf(stderr, "slow_observer: %s: step %llu after %llu\n", std::string(TopicTraits<T>::topic_name).c_str(),
                         static_cast<unsigned long long>(m->step), static_cast<unsigned long long>(previous_));
          else
            std::fprintf(stderr, "slow_observer: %s: the first message is step %llu, not 0\n",
                         std::string(TopicTraits<T>::topic_name).c_str(), static_cast<unsigned long long>(m->step));
          ++gaps;
        }
        previous_ = step = m->step;
        have_ = true;
        return true;
      }
      if (!reader_.wait_for_data(std::chrono::seconds(20))) return false;
    }
  }

 private:
  bus::Reader<T> reader_;
  std::uint64_t previous_ = 0;
  bool have_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: slow_observer VENDOR DOMAIN DELAY_US FROM TO\n");
    return 2;
  }
  bus::BusOptions options = bus::BusOptions::from_environment();
  options.vendor = argv[1];
  options.domain_id = std::atoi(argv[2]);
  const auto delay = std::chrono::microseconds(std::atol(argv[3]));
  const auto from = static_cast<std::uint64_t>(std::atoll(argv[4])), to = static_cast<std::uint64_t>(std::atoll(argv[5]));
  auto participant = bus::make_participant(options);
  Follower<msg::VehicleState> states(*participant);
  Follower<msg::RotorCommand> commands(*participant);
  Follower<msg::BodyLoads> loads(*participant);
  std::printf("ready\n");
  std::fflush(stdout);
  long gaps = 0, n = 0;
  long long first = -1;
  std::uint64_t step = 0, other = 0;
  bool last = false;
  while (!last && states.next(step, gaps, &last)) {
    if (first < 0) first = static_cast<long long>(step);
    const bool slow = step >= from && step < to;
    if (slow) std::this_thread::sleep_for(delay);
    if (!commands.next(other, gaps) || !loads.next(other, gaps)) break;
    if (slow) std::this_thread::sleep_for(2 * delay);
    ++n;
  }
  std::printf("first %lld last %llu steps %ld gaps %ld\n", first, static_cast<unsigned long long>(step), n, gaps);
  return gaps == 0 && last && n == static_cast<long>(step) - first + 1 ? 0 : 1;
}
