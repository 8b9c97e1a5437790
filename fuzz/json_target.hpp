#pragma once
// What "behaved" means for one fuzz input, shared by the libFuzzer harnesses (fuzz/json_fuzz.cpp,
// which abort on a problem so libFuzzer keeps the input as a crash) and the CI replay of the
// corpus (tests/fuzz_corpus, which asserts there is none). Each returns "" when the code under
// test kept its contract, else what it broke. A real crash (out-of-bounds read, UB, abort)
// never returns: ASan/UBSan report it in the fuzz build, the test process dies in CI.

#include "autopilot/config.hpp"
#include "flight/json_config.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"

#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace flight::fuzz {

// Whether a loader accepted the file, and if it refused it, whether its message names the file.
struct JsonOutcome {
  int accepted = 0;  // loaders that returned
  int refused = 0;   // loaders that threw a message naming the file
  std::string problem;
};

// The loaders' contract (json_config.hpp): return, or throw one message that names the file.
inline JsonOutcome json_outcome(const std::string& path) {
  const std::vector<std::pair<const char*, std::function<void()>>> loaders = {
      {"load_scenario", [&] { load_scenario(path); }},
      {"load_vehicle", [&] { load_vehicle(path); }},
      {"load_vehicle(one_to_eight)", [&] { load_vehicle(path, RotorCountRule::one_to_eight); }},
      {"load_autopilot_config", [&] { autopilot::load_autopilot_config(path); }},
  };
  JsonOutcome outcome;
  for (const auto& [name, load] : loaders) {
    try {
      load();
      ++outcome.accepted;
    } catch (const std::exception& e) {
      const std::string message = e.what();
      if (message.find(path) == std::string::npos) {
        outcome.problem += std::string(name) + " threw a message that does not name the file: \"" + message + "\"; ";
        continue;
      }
      ++outcome.refused;
    }
  }
  return outcome;
}

}  // namespace flight::fuzz
