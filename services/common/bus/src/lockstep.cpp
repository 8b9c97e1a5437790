#include "bus/lockstep.hpp"

#include <thread>

namespace flight::bus {

void wait_for_matches(const std::vector<MatchRequirement>& requirements,
                      std::chrono::milliseconds timeout, const std::string& who) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    std::string missing;
    for (const auto& r : requirements) {
      const int have = r.matched();
      if (have < r.required)
        missing += (missing.empty() ? "" : "; ") + r.description + ": " + std::to_string(have) +
                   " of " + std::to_string(r.required) + " matched";
    }
    if (missing.empty()) return;
    if (std::chrono::steady_clock::now() >= deadline)
      throw LockstepError(who + ": the flight cannot start, roles missing after " +
                          std::to_string(timeout.count()) + " ms: " + missing);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace flight::bus
