// libFuzzer harness of the JSON loaders (scenario, vehicle, autopilot config): the input is
// written to a file, as the services read it, and every loader must accept it or refuse it with
// a message naming that file (json_target.hpp); ASan/UBSan catch the rest.
#include "json_target.hpp"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace {

// One file per fuzzing process (libFuzzer's -jobs/-workers run several at once), removed after
// each input (libFuzzer may leave with _Exit, past any exit handler).
const char* input_path() {
  static char path[64];
  if (path[0] == '\0')
    std::snprintf(path, sizeof path, "/tmp/flight_json_fuzz_%d.json", static_cast<int>(::getpid()));
  return path;
}

void write_input(const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(input_path(), "wb");
  if (!file || std::fwrite(data, 1, size, file) != size || std::fclose(file) != 0) {
    std::perror(input_path());
    std::exit(2);  // not a finding: the harness cannot work
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  write_input(data, size);
  const flight::fuzz::JsonOutcome outcome = flight::fuzz::json_outcome(input_path());
  ::unlink(input_path());
  if (!outcome.problem.empty()) {
    std::fprintf(stderr, "json_fuzz: %s\n", outcome.problem.c_str());
    std::abort();  // libFuzzer saves the input as a crash
  }
  return 0;
}
