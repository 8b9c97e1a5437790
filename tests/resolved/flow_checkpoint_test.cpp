// The flow file of a resolved checkpoint: what is saved is read back bit for bit (a resumed
// flight goes on identically), files of another mesh or cut short are refused naming the file,
// and on a full disk the save fails naming the file and the system's reason while the previous
// checkpoint stays as it was (issue 16).
#include "resolved/flow_checkpoint.hpp"

#include "flight/json_config.hpp"
#include "test_support/file_size_limit.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace flight::resolved {
namespace {

namespace fs = std::filesystem;

class FlowCheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("flow_checkpoint_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Values that no default or zero fill reproduces by accident.
  static FlowCheckpoint sample(std::size_t cells, std::size_t zones) {
    FlowCheckpoint c;
    c.flight_steps = 12345;
    c.state.time = 0.1 + 1e-17;
    c.state.previous_dt = 1.0 / 3.0;
    c.state.completed_steps = 77;
    for (std::size_t z = 0; z < zones; ++z) c.state.zone_angles.push_back(0.7 * static_cast<double>(z) + 1e-9);
    for (std::size_t i = 0; i < cells; ++i) {
      cfd::Conserved q{}, qn{};
      for (int k = 0; k < cfd::variable_count; ++k) {
        q[k] = 1.0 + 1e-3 * static_cast<double>(i * 5 + k) / 7.0;
        qn[k] = -q[k] / 3.0;
      }
      c.state.q.push_back(q);
      c.state.q_n.push_back(qn);
    }
    return c;
  }
  fs::path dir_;
};

TEST_F(FlowCheckpointTest, RoundTripIsBitExact) {
  const std::string path = (dir_ / "100.json.flow").string();
  const FlowCheckpoint saved = sample(50, 8);
  save_flow_checkpoint(path, saved);
  const FlowCheckpoint read = load_flow_checkpoint(path, 50, 8);
  EXPECT_EQ(read.flight_steps, saved.flight_steps);
  EXPECT_EQ(read.state.completed_steps, saved.state.completed_steps);
  EXPECT_EQ(std::memcmp(&read.state.time, &saved.state.time, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&read.state.previous_dt, &saved.state.previous_dt, sizeof(double)), 0);
  EXPECT_EQ(read.state.zone_angles, saved.state.zone_angles);
  EXPECT_EQ(read.state.q, saved.state.q);
  EXPECT_EQ(read.state.q_n, saved.state.q_n);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(FlowCheckpointTest, AnotherMeshOrACutFileIsRefusedNamingTheFile) {
  const std::string path = (dir_ / "100.json.flow").string();
  save_flow_checkpoint(path, sample(50, 8));
  EXPECT_THROW(load_flow_checkpoint(path, 51, 8), ConfigError);
  EXPECT_THROW(load_flow_checkpoint(path, 50, 7), ConfigError);
  fs::resize_file(path, fs::file_size(path) - 8);
  try {
    load_flow_checkpoint(path, 50, 8);
    FAIL() << "a flow file cut short was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(FlowCheckpointTest, FullDiskFailsNamingTheFileAndKeepsThePreviousCheckpoint) {
  const std::string path = (dir_ / "100.json.flow").string();
  save_flow_checkpoint(path, sample(10, 2));
  std::string error;
  {
    const test_support::FileSizeLimit full(16 * 1024);  // the next flow is ~80 kB
    try {
      save_flow_checkpoint(path, sample(1000, 2));
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  ASSERT_FALSE(error.empty()) << "a flow beyond the disk's limit passed for success";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_EQ(load_flow_checkpoint(path, 10, 2).state.q, sample(10, 2).state.q) << "the good checkpoint was replaced";
  EXPECT_FALSE(fs::exists(path + ".tmp")) << "the temporary file was left behind";
}

}  // namespace
}  // namespace flight::resolved
