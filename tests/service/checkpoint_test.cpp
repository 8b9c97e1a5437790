// Checkpoints: what is saved reads back to the same bits, only the newest few are kept, and a
// missing or foreign checkpoint is refused naming the file.
#include "service/checkpoint.hpp"

#include "flight/json_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

using namespace flight;
namespace fs = std::filesystem;

struct Plain {
  double value;
  std::uint32_t phase;
  bool flag;
};

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("checkpoint_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  service::CheckpointOptions options(std::uint64_t every, std::optional<std::uint64_t> resume = {}) const {
    return {dir_.string(), every, resume};
  }
  fs::path dir_;
};

TEST_F(CheckpointTest, DoublesAndPlainValuesReadBackToTheSameBits) {
  const double awkward[] = {0.1, 1.0 / 3.0, std::nextafter(1.0, 2.0), 6.02214076e23, -2.2250738585072014e-308,
                            std::numeric_limits<double>::denorm_min()};
  const Plain plain{std::nextafter(0.7, 0.0), 3, true};
  nlohmann::json saved = {{"doubles", awkward}, {"plain", service::to_hex(plain)}};
  service::Checkpoints(options(10), "dynamics").save(20, saved);

  const auto back = service::Checkpoints(options(10, 20), "dynamics").resume();
  ASSERT_TRUE(back.has_value());
  const auto doubles = back->at("doubles").get<std::vector<double>>();
  ASSERT_EQ(doubles.size(), std::size(awkward));
  for (std::size_t i = 0; i < doubles.size(); ++i) EXPECT_EQ(std::memcmp(&doubles[i], &awkward[i], sizeof(double)), 0) << i;
  const Plain p = service::from_hex<Plain>(back->at("plain").get<std::string>(), "plain");
  EXPECT_EQ(std::memcmp(&p.value, &plain.value, sizeof(double)), 0);
  EXPECT_EQ(p.phase, 3u);
  EXPECT_TRUE(p.flag);
}

TEST_F(CheckpointTest, IsDueAtMultiplesOfTheCadenceButNotAtTheStepItResumedFrom) {
  const service::Checkpoints fresh(options(500), "fluid");
  EXPECT_FALSE(fresh.due(0));
  EXPECT_FALSE(fresh.due(499));
  EXPECT_TRUE(fresh.due(500));
  EXPECT_TRUE(fresh.due(1000));
  fs::create_directories(dir_ / "fluid");
  fresh.save(1000, nlohmann::json::object());
  const service::Checkpoints resumed(options(500, 1000), "fluid");
  EXPECT_EQ(resumed.first_step(), 1000u);
  EXPECT_FALSE(resumed.due(1000));  // it holds that checkpoint already
  EXPECT_TRUE(resumed.due(1500));
  EXPECT_FALSE(service::Checkpoints(options(0), "fluid").due(1000));
}

TEST_F(CheckpointTest, KeepsOnlyTheNewestThree) {
  const service::Checkpoints c(options(1), "monitor");
  for (std::uint64_t k = 1; k <= 6; ++k) c.save(k, {{"k", k}});
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir_ / "monitor")) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"4.json", "5.json", "6.json"}));
}

TEST_F(CheckpointTest, AMissingCheckpointIsRefusedNamingTheFile) {
  try {
    (void)service::Checkpoints(options(10, 70), "autopilot").resume();
    FAIL() << "resumed from nothing";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "autopilot" / "70.json").string() + ": no checkpoint of autopilot for step 70");
  }
}

TEST_F(CheckpointTest, AnotherRolesOrStepsFileIsRefused) {
  service::Checkpoints(options(10), "dynamics").save(30, nlohmann::json::object());
  fs::create_directories(dir_ / "fluid");
  fs::copy_file(dir_ / "dynamics" / "30.json", dir_ / "fluid" / "30.json");
  EXPECT_THROW((void)service::Checkpoints(options(10, 30), "fluid").resume(), ConfigError);
}

TEST_F(CheckpointTest, PlainValuesOfAnotherSizeAreRefused) {
  const std::string three_bytes = service::bytes_to_hex("abc", 3);
  EXPECT_THROW((void)service::from_hex<Plain>(three_bytes, "plain"), ConfigError);
  EXPECT_THROW((void)service::vector_from_hex<double>(three_bytes, "doubles"), ConfigError);
  EXPECT_THROW((void)service::hex_to_bytes("0g", "bad"), ConfigError);
  const std::vector<double> values{1.5, -2.25};
  EXPECT_EQ(service::vector_from_hex<double>(service::vector_to_hex(values), "doubles"), values);
}

TEST_F(CheckpointTest, CheckpointingWithoutAFolderIsAConfigurationError) {
  EXPECT_THROW(service::Checkpoints({"", 100, std::nullopt}, "dynamics"), ConfigError);
  EXPECT_THROW(service::Checkpoints({"", 0, 5}, "dynamics"), ConfigError);
}

}  // namespace
