// One test per bug found fuzzing the readers (deploy/fuzz.sh, fuzz/) or reviewing them for it,
// each against what the contract promises, the input kept as fuzz/corpus/<target>/regression-*:
//  - a JSON number beyond double ("1e999") escaped load_file as nlohmann's out_of_range, with a
//    message that did not name the file;
//  - an integer beyond long long wrapped in ConfigNode::integer (2^64 - 1 read as -1);
//  - a 96-byte MCAP file whose chunk and zstd frame claim 1 GiB made the reader allocate 1 GiB.
#include "flight/json_config.hpp"
#include "flight/scenario.hpp"
#include "flight/vehicle.hpp"
#include "mcap/reader.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;
const fs::path corpus = FLIGHT_FUZZ_CORPUS_DIR;

TEST(FuzzFindings, AJsonNumberBeyondDoubleIsRefusedNamingTheFile) {
  const std::string path = (corpus / "json" / "regression-number-beyond-double.json").string();
  try {
    flight::load_scenario(path);
    FAIL() << "1e999 was read as a number";
  } catch (const flight::ConfigError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": not valid JSON", 0), 0u) << message;
    EXPECT_NE(message.find("1e999"), std::string::npos) << message;
  }
}

TEST(FuzzFindings, AnIntegerBeyondLongLongIsRefusedNotWrappedIntoRange) {
  // 2^64 - 1 wraps to -1 in two's complement: inside [-1, 1], so a wrap would be accepted.
  flight::ConfigNode node = flight::ConfigNode::from_json(
      nlohmann::json::parse(R"({"spin": 18446744073709551615, "count": 9223372036854775807})"), "test.json");
  EXPECT_THROW(node.integer("spin", -1, 1), flight::ConfigError);
  EXPECT_EQ(node.integer("count", 0, std::numeric_limits<long long>::max()), std::numeric_limits<long long>::max());
  const std::string vehicle = (corpus / "json" / "regression-integer-beyond-long-long.json").string();
  try {
    flight::load_vehicle(vehicle);
    FAIL() << "a rotor with spin 2^64 - 1 was accepted";
  } catch (const flight::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(vehicle + ": rotors[0].spin"), std::string::npos) << e.what();
  }
}

TEST(FuzzFindings, AZstdChunkClaimingAGibibyteIsRefusedWithoutAllocatingIt) {
  const auto bytes = flight::mcap::read_whole_file((corpus / "mcap" / "regression-zstd-frame-claims-1GiB.mcap").string());
  ASSERT_LT(bytes.size(), 200u);
  EXPECT_THROW(flight::mcap::read_bytes(bytes), flight::mcap::FormatError);
  const flight::mcap::Salvage salvage = flight::mcap::salvage_bytes(bytes);
  EXPECT_NE(salvage.why_stopped.find("zstd"), std::string::npos) << salvage.why_stopped;
  // The reader zeroed the 1 GiB it allocated, so it was resident; this process (one test, as
  // gtest_discover_tests runs them) now never holds more than a small fraction of it.
  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_SELF, &usage), 0);
  const double peak_resident_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss [KiB]
  EXPECT_LT(peak_resident_mib, 256.0);
}

}  // namespace
