// Our generated CDR codec against Cyclone's own serializer driven by idlc's descriptor of
// the same IDL (see cdr_conformance_test.cpp for fastddsgen).
#include "test_messages.hpp"

#include <gtest/gtest.h>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "flight.h"  // idlc

#include <cstring>

namespace {

using namespace flight;

// Cyclone's serializer, driven by idlc's descriptor of the same IDL.
TEST(CdrConformance, VehicleStateEncodesByteForByteAsCycloneIdlc) {
  const auto m = test::sample_state(42);
  ::flight_VehicleState c{};
  c.step = m.step;
  c.time = m.time;
  std::memcpy(c.position, m.position.data(), sizeof c.position);
  std::memcpy(c.orientation, m.orientation.data(), sizeof c.orientation);
  std::memcpy(c.velocity, m.velocity.data(), sizeof c.velocity);
  std::memcpy(c.angular_velocity, m.angular_velocity.data(), sizeof c.angular_velocity);
  std::memcpy(c.acceleration, m.acceleration.data(), sizeof c.acceleration);
  std::memcpy(c.angular_acceleration, m.angular_acceleration.data(), sizeof c.angular_acceleration);
  c.last = m.last;

  // Serialize through a Cyclone topic made from the idlc descriptor: write the C sample
  // with a local reader attached, take it back as CDR.
  const dds_entity_t participant = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
  ASSERT_GT(participant, 0);
  const dds_entity_t topic = dds_create_topic(participant, &flight_VehicleState_desc,
                                              "ConformanceVehicleState", nullptr, nullptr);
  ASSERT_GT(topic, 0);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(reader, 0);
  ASSERT_GT(writer, 0);
  ASSERT_EQ(dds_write(writer, &c), DDS_RETCODE_OK);
  ddsi_serdata* data = nullptr;
  dds_sample_info_t info;
  ASSERT_EQ(dds_takecdr(reader, &data, 1, &info, DDS_ANY_STATE), 1);
  std::vector<std::uint8_t> bytes(ddsi_serdata_size(data));
  ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
  ddsi_serdata_unref(data);
  dds_delete(participant);

  const auto ours = cdr::encode(m);
  ASSERT_GE(bytes.size(), ours.size());
  // Cyclone pads the payload to a multiple of 4 and records the padding in the options.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 4, bytes.begin() + ours.size()),
            std::vector<std::uint8_t>(ours.begin() + 4, ours.end()));
  EXPECT_EQ(bytes[1], 0x01) << "Cyclone should write plain little-endian CDR";
  EXPECT_EQ(cdr::decode<msg::VehicleState>(bytes), m);
}

}  // namespace
