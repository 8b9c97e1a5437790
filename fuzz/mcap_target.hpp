#pragma once
// What "behaved" means for one fuzz input, shared by the libFuzzer harnesses (fuzz/mcap_fuzz.cpp,
// which abort on a problem so libFuzzer keeps the input as a crash) and the CI replay of the
// corpus (tests/fuzz_corpus, which asserts there is none). Each returns "" when the code under
// test kept its contract, else what it broke. A real crash (out-of-bounds read, UB, abort)
// never returns: ASan/UBSan report it in the fuzz build, the test process dies in CI.

#include "mcap/reader.hpp"

#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace flight::fuzz {

// The MCAP reader's contract (mcap/reader.hpp): read_bytes returns a checked recording or
// throws FormatError; salvage_bytes always returns, and on a file read_bytes accepts it agrees
// with it (every message, nothing to say about why it stopped).
inline std::string mcap_problem(const std::vector<std::uint8_t>& bytes) {
  bool finished = false;
  std::size_t message_count = 0;
  try {
    const mcap::Recording recording = mcap::read_bytes(bytes);
    finished = true;
    message_count = recording.messages.size();
  } catch (const mcap::FormatError&) {
  } catch (const std::exception& e) {
    return std::string("read_bytes threw something else than a FormatError: ") + e.what();
  }
  try {
    const mcap::Salvage salvage = mcap::salvage_bytes(bytes);
    if (finished && !salvage.why_stopped.empty())
      return "salvage_bytes stopped (" + salvage.why_stopped + ") on a file read_bytes accepts";
    if (finished && salvage.recording.messages.size() != message_count)
      return "salvage_bytes found another number of messages than read_bytes";
  } catch (const std::exception& e) {
    return std::string("salvage_bytes threw: ") + e.what();
  }
  return "";
}

}  // namespace flight::fuzz
