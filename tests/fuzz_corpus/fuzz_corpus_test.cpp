// Replays the committed fuzz corpus (fuzz/corpus/, written by deploy/fuzz.sh) in CI: each input
// must keep the contract the fuzzer checked (fuzz/mcap_target.hpp, fuzz/json_target.hpp): the
// MCAP reader returns or throws FormatError and salvage always returns; each JSON loader returns
// or throws a message naming the file. A crash kills this test. The corpus must hold both
// accepted and refused inputs, so that neither path goes untested.
#include "json_target.hpp"
#include "mcap_target.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus_files(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(FLIGHT_FUZZ_CORPUS_DIR) / target))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzCorpus, EveryMcapInputIsReadOrRefusedWithAFormatErrorAndSalvaged) {
  const auto files = corpus_files("mcap");
  ASSERT_GE(files.size(), 5u) << "the MCAP corpus has lost its seeds";
  std::size_t finished = 0, refused = 0;
  for (const fs::path& file : files) {
    const std::vector<std::uint8_t> bytes = flight::mcap::read_whole_file(file.string());
    EXPECT_EQ(flight::fuzz::mcap_problem(bytes), "") << file;
    try {
      flight::mcap::read_bytes(bytes);
      ++finished;
    } catch (const flight::mcap::FormatError&) {
      ++refused;
    }
  }
  EXPECT_GT(finished, 0u) << "no input of the corpus is a sound recording";
  EXPECT_GT(refused, 0u) << "no input of the corpus is a damaged recording";
}

TEST(FuzzCorpus, EveryJsonInputIsLoadedOrRefusedWithAMessageNamingTheFile) {
  const auto files = corpus_files("json");
  ASSERT_GE(files.size(), 5u) << "the JSON corpus has lost its seeds";
  int accepted = 0, refused = 0;
  for (const fs::path& file : files) {
    const flight::fuzz::JsonOutcome outcome = flight::fuzz::json_outcome(file.string());
    EXPECT_EQ(outcome.problem, "") << file;
    accepted += outcome.accepted;
    refused += outcome.refused;
  }
  EXPECT_GT(accepted, 0) << "no input of the corpus is a valid scenario, vehicle or autopilot file";
  EXPECT_GT(refused, 0) << "no input of the corpus is refused";
}

}  // namespace
