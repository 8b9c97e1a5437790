// libFuzzer harness of the MCAP reader: any bytes must give a recording or a FormatError from
// read_bytes, and a salvage from salvage_bytes (mcap_target.hpp); ASan/UBSan catch the rest.
#include "mcap_target.hpp"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  const std::string problem = flight::fuzz::mcap_problem(bytes);
  if (!problem.empty()) {
    std::fprintf(stderr, "mcap_fuzz: %s\n", problem.c_str());
    std::abort();  // libFuzzer saves the input as a crash
  }
  return 0;
}
