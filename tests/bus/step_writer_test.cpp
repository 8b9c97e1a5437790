// A StepWriter does not run ahead of a matched reader that has not yet acknowledged the first
// step: a reader process stopped (SIGSTOP) right after matching still receives every step
// once it resumes, although the writer publishes more steps than its keep-last history holds
// while it is stopped. Domains 111-114.
#include "bus/lockstep.hpp"
#include "test_messages.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace {

using namespace flight;
using namespace std::chrono_literals;

// The step_peer process with its stdout on a pipe; killed by pid if the test ends early.
class Peer {
 public:
  Peer(const std::string& vendor, int domain, long count) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    const std::string domain_text = std::to_string(domain), count_text = std::to_string(count);
    char* argv[] = {const_cast<char*>(STEP_PEER), const_cast<char*>(vendor.c_str()),
                    const_cast<char*>(domain_text.c_str()), const_cast<char*>(count_text.c_str()),
                    nullptr};
    const int spawned = posix_spawn(&pid_, STEP_PEER, &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (spawned != 0) throw std::runtime_error("cannot start " + std::string(STEP_PEER));
    out_ = fdopen(fds[0], "r");
  }
  ~Peer() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_) std::fclose(out_);
  }
  std::string line() {
    char buffer[256] = {};
    if (!std::fgets(buffer, sizeof buffer, out_)) return "";
    std::string s(buffer);
    if (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  }
  void signal(int sig) const { kill(pid_, sig); }
  // kill() returns before every thread of the peer has stopped (one may still answer the
  // writer), so wait until the kernel reports the whole process stopped.
  void stop() const {
    kill(pid_, SIGSTOP);
    int status = 0;
    while (waitpid(pid_, &status, WUNTRACED) == pid_ && !WIFSTOPPED(status)) {
    }
  }
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_ = -1;
  std::FILE* out_ = nullptr;
};

bus::BusOptions options(const std::string& vendor, int domain) {
  bus::BusOptions o;
  o.vendor = vendor;
  o.domain_id = domain;
  return o;
}

void wait_until_matched(const bus::StepWriter<msg::VehicleState>& writer) {
  bus::wait_for_matches({{[&] { return writer.matched_readers(); }, 1, "VehicleState reader (peer)"}},
                        10s, "test");
}

class StepWriterAgainstAStoppedReader : public ::testing::TestWithParam<std::pair<std::string, int>> {};

TEST_P(StepWriterAgainstAStoppedReader, DeliversEveryStepOnceTheReaderResumes) {
  const auto [vendor, domain] = GetParam();
  const long steps = 1500;  // more than the keep-last depth of 1000
  Peer peer(vendor, domain, steps);
  ASSERT_EQ(peer.line(), "ready");
  auto participant = bus::make_participant(options(vendor, domain));
  bus::StepWriter<msg::VehicleState> writer(*participant, "dynamics", bus::RoleTimeouts{});
  wait_until_matched(writer);
  peer.stop();
  std::thread resume([&] {
    std::this_thread::sleep_for(1s);  // long enough for all steps to go out ungated
    peer.signal(SIGCONT);
  });
  for (long i = 0; i < steps; ++i) {
    writer.write(test::sample_state(static_cast<std::uint64_t>(i)));
    std::this_thread::sleep_for(200us);  // a steady producer that the resumed reader keeps up with
  }
  resume.join();
  EXPECT_EQ(peer.line(), "first 0 received " + std::to_string(steps));
  EXPECT_EQ(peer.wait(), 0);
}

TEST_P(StepWriterAgainstAStoppedReader, RefusesToGoOnWhenTheReaderNeverAcknowledgesNamingItsRole) {
  const auto [vendor, domain] = GetParam();
  Peer peer(vendor, domain + 2, 10);
  ASSERT_EQ(peer.line(), "ready");
  auto participant = bus::make_participant(options(vendor, domain + 2));
  bus::RoleTimeouts timeouts;
  timeouts.match = 500ms;
  bus::StepWriter<msg::VehicleState> writer(*participant, "dynamics", timeouts);
  wait_until_matched(writer);
  // Stopped at once, maybe before it has discovered the writer at all.
  peer.stop();
  try {
    writer.write(test::sample_state(0));
    FAIL() << "the first step went out unacknowledged";
  } catch (const bus::LockstepError& e) {
    EXPECT_STREQ(e.what(),
                 "dynamics: the first VehicleState (step 0) was not acknowledged by its 1 matched "
                 "readers within 500 ms");
  }
}

INSTANTIATE_TEST_SUITE_P(Vendors, StepWriterAgainstAStoppedReader,
                         ::testing::Values(std::pair<std::string, int>{"fastdds", 111},
                                           std::pair<std::string, int>{"cyclone", 112}),
                         [](const auto& vendor_case) { return vendor_case.param.first; });

}  // namespace
