// Files the services write when the disk is full: the write fails naming the file and the
// system's reason, the file it would have replaced is kept as it was, no temporary file is
// left, and a checkpoint that could not be saved does not rotate the good ones away. A full disk
// is played by RLIMIT_FSIZE (writes beyond it fail with EFBIG), which needs no root; the flight
// test Flight.full_disk_stops_the_flight_naming_the_file does it on a real 2 MiB tmpfs.
#include "service/checkpoint.hpp"
#include "service/service.hpp"
#include "test_support/file_size_limit.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace {

using namespace flight;
namespace fs = std::filesystem;

using test_support::FileSizeLimit;

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtomicWriteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("atomic_write_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

nlohmann::json big_document() { return {{"payload", std::string(4096, 'x')}}; }

TEST_F(AtomicWriteTest, FailedWriteNamesTheFileAndKeepsTheOldOne) {
  const std::string path = (dir_ / "summary.json").string();
  service::write_json_atomically(path, {{"steps", 1}});
  const std::string good = contents(path);
  std::string error;
  {
    const FileSizeLimit full(1024);
    try {
      service::write_json_atomically(path, big_document());
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
  }
  ASSERT_FALSE(error.empty()) << "a write beyond the limit passed for success";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_EQ(contents(path), good) << "the good file was replaced";
  EXPECT_FALSE(fs::exists(path + ".tmp")) << "the temporary file was left on the full disk";
}

TEST_F(AtomicWriteTest, WrittenFileHoldsTheWholeDocument) {
  const std::string path = (dir_ / "stats.json").string();
  service::write_json_atomically(path, big_document());
  EXPECT_EQ(nlohmann::json::parse(contents(path)), big_document());
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(AtomicWriteTest, CheckpointThatCannotBeSavedLeavesTheGoodOnesInPlace) {
  const service::Checkpoints checkpoints({dir_.string(), 100, {}}, "dynamics");
  for (std::uint64_t k : {100, 200, 300}) checkpoints.save(k, {{"small", k}});
  bool failed = false;
  {
    const FileSizeLimit full(1024);
    try {
      checkpoints.save(400, big_document());
    } catch (const std::runtime_error& e) {
      failed = true;
      EXPECT_NE(std::string(e.what()).find(checkpoints.path(400)), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(failed) << "a checkpoint beyond the limit passed for saved";
  EXPECT_FALSE(fs::exists(checkpoints.path(400)));
  for (std::uint64_t k : {100, 200, 300}) {
    ASSERT_TRUE(fs::exists(checkpoints.path(k))) << "checkpoint " << k << " was rotated away";
    EXPECT_EQ(nlohmann::json::parse(contents(checkpoints.path(k))).at("small"), k);
  }
}

TEST_F(AtomicWriteTest, SyncOfAMissingFileNamesIt) {
  const std::string path = (dir_ / "history.csv.partial").string();
  try {
    service::sync_file(path);
    FAIL() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
