// The bus carries every message reliably and in order, for each backend and across vendors,
// and transient-local configuration reaches late joiners. Each test has its own domain id.
#include "bus/bus.hpp"
#include "test_messages.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace {

using namespace flight;
using namespace std::chrono_literals;

bus::BusOptions options(const std::string& vendor, int domain) {
  bus::BusOptions o;
  o.vendor = vendor;
  o.domain_id = domain;
  return o;
}

template <class Predicate>
bool eventually(Predicate p, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (p()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return p();
}

// Publishes n states from `from` and checks that `to` receives all, in order, unchanged.
void expect_stream_delivered(bus::Participant& from, bus::Participant& to, int n) {
  bus::Writer<msg::VehicleState> writer(from, bus::QosProfile::step_stream);
  bus::Reader<msg::VehicleState> reader(to, bus::QosProfile::step_stream);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() >= 1 && reader.matched_writers() >= 1; }))
      << from.vendor() << " -> " << to.vendor() << " never matched";
  for (int i = 0; i < n; ++i) writer.write(test::sample_state(static_cast<std::uint64_t>(i)));
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(reader.wait_for_data(5s)) << "message " << i << " never arrived";
    auto m = reader.take();
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(*m, test::sample_state(static_cast<std::uint64_t>(i)));
  }
  EXPECT_FALSE(reader.take().has_value());
}

TEST(Bus, InprocDeliversEveryMessageInOrder) {
  auto a = bus::make_participant(options("inproc", 1));
  auto b = bus::make_participant(options("inproc", 1));
  expect_stream_delivered(*a, *b, 500);
}

TEST(Bus, FastddsDeliversEveryMessageInOrderBetweenParticipants) {
  auto a = bus::make_participant(options("fastdds", 101));
  auto b = bus::make_participant(options("fastdds", 101));
  expect_stream_delivered(*a, *b, 900);  // within the keep-last depth of 1000
}

TEST(Bus, CycloneDeliversEveryMessageInOrderBetweenParticipants) {
  auto a = bus::make_participant(options("cyclone", 102));
  auto b = bus::make_participant(options("cyclone", 102));
  expect_stream_delivered(*a, *b, 900);  // within the keep-last depth of 1000
}

TEST(Bus, FastddsWriterReachesCycloneReader) {
  auto a = bus::make_participant(options("fastdds", 103));
  auto b = bus::make_participant(options("cyclone", 103));
  expect_stream_delivered(*a, *b, 500);
}

TEST(Bus, CycloneWriterReachesFastddsReader) {
  auto a = bus::make_participant(options("cyclone", 104));
  auto b = bus::make_participant(options("fastdds", 104));
  expect_stream_delivered(*a, *b, 500);
}

void expect_late_joiner_sees_latched(const std::string& writer_vendor,
                                     const std::string& reader_vendor, int domain) {
  auto a = bus::make_participant(options(writer_vendor, domain));
  bus::Writer<msg::RunInfo> writer(*a, bus::QosProfile::latched);
  auto first = test::sample_run_info();
  first.scenario = "superseded";
  writer.write(first);
  writer.write(test::sample_run_info());
  auto b = bus::make_participant(options(reader_vendor, domain));
  bus::Reader<msg::RunInfo> reader(*b, bus::QosProfile::latched);
  ASSERT_TRUE(reader.wait_for_data(10s)) << writer_vendor << " -> " << reader_vendor;
  auto m = reader.take();
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(*m, test::sample_run_info()) << "a late joiner gets the last sample only";
  EXPECT_FALSE(reader.take().has_value());
}

TEST(Bus, LateJoinerSeesLatchedConfigurationOnEveryBackend) {
  expect_late_joiner_sees_latched("inproc", "inproc", 2);
  expect_late_joiner_sees_latched("fastdds", "fastdds", 105);
  expect_late_joiner_sees_latched("cyclone", "cyclone", 106);
  expect_late_joiner_sees_latched("fastdds", "cyclone", 107);
  expect_late_joiner_sees_latched("cyclone", "fastdds", 108);
}

TEST(Bus, UnknownVendorIsRefusedByName) {
  try {
    (void)bus::make_participant(options("opensplice", 1));
    FAIL();
  } catch (const bus::BusError& error) {
    EXPECT_NE(std::string(error.what()).find("opensplice"), std::string::npos);
  }
}

TEST(Bus, WriterLeavingIsSeenByTheReader) {
  for (const std::string vendor : {"inproc", "fastdds", "cyclone"}) {
    const int domain = vendor == "inproc" ? 3 : (vendor == "fastdds" ? 109 : 110);
    auto b = bus::make_participant(options(vendor, domain));
    bus::Reader<msg::VehicleState> reader(*b, bus::QosProfile::step_stream);
    {
      auto a = bus::make_participant(options(vendor, domain));
      bus::Writer<msg::VehicleState> writer(*a, bus::QosProfile::step_stream);
      ASSERT_TRUE(eventually([&] { return reader.matched_writers() == 1; })) << vendor;
    }
    EXPECT_TRUE(eventually([&] { return reader.matched_writers() == 0; })) << vendor;
  }
}

}  // namespace
