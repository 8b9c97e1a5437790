// Writes a small sound flight recording with the project's MCAP writer for
// damaged_recording_test.sh: VehicleState, BodyLoads and RotorCommand of 21 steps of 1 ms, in
// chunks of 10 messages.  make_test_recording OUT.mcap [--bad-payload]
// --bad-payload: the file is sound MCAP, but one VehicleState holds 3 bytes that are not CDR.
#include "flight/cdr.hpp"
#include "flight/messages.hpp"
#include "mcap/writer.hpp"

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace flight;
  if (argc < 2) {
    std::cerr << "usage: make_test_recording OUT.mcap [--bad-payload]\n";
    return 2;
  }
  const bool bad_payload = argc > 2 && std::string(argv[2]) == "--bad-payload";
  try {
    mcap::WriterOptions options;
    options.chunk_messages = 10;
    mcap::Writer writer(argv[1], options);
    const char* topics[] = {"VehicleState", "BodyLoads", "RotorCommand"};
    for (std::uint16_t id = 1; id <= 3; ++id) {
      writer.add_schema({id, std::string("flight::") + topics[id - 1], "omgidl", "(test)"});
      writer.add_channel({id, id, topics[id - 1], "cdr", {{"qos_profile", "step_stream"}}});
    }
    for (std::uint64_t k = 0; k <= 20; ++k) {
      const double t = 0.001 * static_cast<double>(k);  // [s]
      const auto sequence = static_cast<std::uint32_t>(k);
      const std::uint64_t log_time = 1'000'000 * k;  // [ns]
      msg::VehicleState state;
      state.step = k; state.time = t; state.velocity = {10.0, 0.0, 0.0}; state.last = k == 20;
      msg::BodyLoads loads;
      loads.step = k; loads.time = t; loads.force = {0.0, 0.0, -3900.0};
      msg::RotorCommand command;
      command.step = k; command.time = t; command.rotor_speed.fill(200.0);
      std::vector<std::uint8_t> state_bytes = cdr::encode(state);
      if (bad_payload && k == 10) state_bytes = {0x00, 0x01, 0x02};
      writer.write({1, sequence, log_time, log_time, state_bytes});
      writer.write({2, sequence, log_time, log_time, cdr::encode(loads)});
      writer.write({3, sequence, log_time, log_time, cdr::encode(command)});
    }
    writer.close();
  } catch (const std::exception& e) {
    std::cerr << "make_test_recording: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
