// Our generated CDR codec (idl/generate_messages.py) against the two vendors' own serializers:
// fastddsgen's C++ types here, Cyclone's idlc descriptors in
// cyclone_conformance_test.cpp (the two vendors' headers cannot share a translation unit). Byte-identical output means every
// peer reads what the services write, and the recorder stores what either vendor sends.
#include "test_messages.hpp"

#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "flightPubSubTypes.h"  // fastddsgen

#include <cstring>

namespace {

using namespace flight;

template <class FastType, class PubSub>
std::vector<std::uint8_t> fastdds_bytes(FastType& value) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&value, &payload));
  return {payload.data, payload.data + payload.length};
}

::flight::VehicleState to_fastdds(const msg::VehicleState& m) {
  ::flight::VehicleState v;
  v.step(m.step);
  v.time(m.time);
  v.position(m.position);
  v.orientation(m.orientation);
  v.velocity(m.velocity);
  v.angular_velocity(m.angular_velocity);
  v.acceleration(m.acceleration);
  v.angular_acceleration(m.angular_acceleration);
  v.last(m.last);
  return v;
}

::flight::BodyLoads to_fastdds(const msg::BodyLoads& m) {
  ::flight::BodyLoads v;
  v.step(m.step);
  v.time(m.time);
  v.force(m.force);
  v.torque(m.torque);
  v.fuselage_force(m.fuselage_force);
  v.fuselage_torque(m.fuselage_torque);
  v.rotor_force(m.rotor_force);
  v.rotor_torque(m.rotor_torque);
  v.rotor_thrust(m.rotor_thrust);
  v.rotor_shaft_torque(m.rotor_shaft_torque);
  return v;
}

::flight::RunInfo to_fastdds(const msg::RunInfo& m) {
  ::flight::RunInfo v;
  v.run_id(m.run_id);
  v.scenario(m.scenario);
  v.vehicle(m.vehicle);
  v.fidelity(m.fidelity);
  v.config_hash(m.config_hash);
  v.time_step(m.time_step);
  v.end_time(m.end_time);
  v.step_count(m.step_count);
  return v;
}

TEST(CdrConformance, VehicleStateEncodesByteForByteAsFastddsgen) {
  for (std::uint64_t step : {0u, 1u, 77u}) {
    const auto m = test::sample_state(step);
    auto v = to_fastdds(m);
    EXPECT_EQ(cdr::encode(m), (fastdds_bytes<::flight::VehicleState, ::flight::VehicleStatePubSubType>(v)));
  }
}

TEST(CdrConformance, BodyLoadsWithNestedArraysEncodesByteForByteAsFastddsgen) {
  const auto m = test::sample_loads(5);
  auto v = to_fastdds(m);
  EXPECT_EQ(cdr::encode(m), (fastdds_bytes<::flight::BodyLoads, ::flight::BodyLoadsPubSubType>(v)));
}

TEST(CdrConformance, RunInfoWithStringsEncodesByteForByteAsFastddsgen) {
  const auto m = test::sample_run_info();
  auto v = to_fastdds(m);
  EXPECT_EQ(cdr::encode(m), (fastdds_bytes<::flight::RunInfo, ::flight::RunInfoPubSubType>(v)));
}

TEST(CdrConformance, DecodingInvertsEncoding) {
  const auto state = test::sample_state(3);
  EXPECT_EQ(cdr::decode<msg::VehicleState>(cdr::encode(state)), state);
  const auto loads = test::sample_loads(9);
  EXPECT_EQ(cdr::decode<msg::BodyLoads>(cdr::encode(loads)), loads);
  const auto info = test::sample_run_info();
  EXPECT_EQ(cdr::decode<msg::RunInfo>(cdr::encode(info)), info);
}

TEST(CdrConformance, TruncatedMessageIsRefusedWithItsSize) {
  auto bytes = cdr::encode(test::sample_state(1));
  bytes.resize(bytes.size() - 9);
  try {
    (void)cdr::decode<msg::VehicleState>(bytes);
    FAIL() << "a truncated message was decoded";
  } catch (const cdr::DecodeError& error) {
    EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
  }
}

TEST(CdrConformance, StringBeyondItsIdlBoundIsRefused) {
  auto info = test::sample_run_info();
  info.fidelity = std::string(17, 'x');  // string<16>
  EXPECT_THROW((void)cdr::encode(info), std::length_error);
}

TEST(CdrConformance, MaxSerializedSizeBoundsTheLargestMessage) {
  auto info = test::sample_run_info();
  info.run_id = std::string(64, 'a');
  info.scenario = std::string(64, 'b');
  info.vehicle = std::string(64, 'c');
  info.fidelity = std::string(16, 'd');
  info.config_hash = std::string(80, 'e');
  EXPECT_EQ(cdr::encode(info).size(), TopicTraits<msg::RunInfo>::max_serialized_size);
  EXPECT_EQ(cdr::encode(test::sample_loads(1)).size(),
            TopicTraits<msg::BodyLoads>::max_serialized_size);
}

}  // namespace
