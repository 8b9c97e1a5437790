// Fast DDS 2.9 backend. Messages travel as opaque CDR bytes through a TopicDataType that
// copies them (RawBytesType), so no generated Fast DDS type is needed at run time; the type
// name on the wire is the IDL's ("flight::VehicleState"), as fastddsgen and idlc register it,
// so both vendors match. QoS and transports come from the XML profiles in deploy/dds/.
// With BusOptions::security_dir set, the participant gets the DDS Security built-in plugins.
#include "../src/backends.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

namespace flight::bus {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::rtps::InstanceHandle_t;

using Bytes = std::vector<std::uint8_t>;

class RawBytesType final : public dds::TopicDataType {
 public:
  RawBytesType(const std::string& type_name, std::size_t max_size) {
    setName(type_name.c_str());
    m_typeSize = static_cast<std::uint32_t>(max_size + 4);  // room for alignment padding
    m_isGetKeyDefined = false;
    auto_fill_type_information(false);
    auto_fill_type_object(false);
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<const Bytes*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto& bytes = *static_cast<Bytes*>(data);
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<std::uint32_t>(static_cast<const Bytes*>(data)->size());
    return [size] { return size; };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, InstanceHandle_t*, bool) override { return false; }
};

std::string check_profiles_file(const BusOptions& options) {
  std::string path = options.fastdds_profiles;
  if (path.empty()) path = FLIGHT_DEFAULT_FASTDDS_PROFILES;  // deploy/dds/fastdds_profiles.xml
  if (!std::filesystem::exists(path))
    throw BusError("Fast DDS profiles file not found: " + path +
                   " (set FLIGHT_FASTDDS_PROFILES or --fastdds-profiles)");
  return path;
}

// Profiles are loaded once per process; Fast DDS keeps them in a process-wide table.
void load_profiles(const std::string& path) {
  static std::mutex mutex;
  static std::string loaded;
  std::lock_guard lock(mutex);
  if (loaded == path) return;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) !=
      ReturnCode_t::RETCODE_OK)
    throw BusError("Fast DDS could not load the XML profiles in " + path);
  loaded = path;
}

// step_stream's history: keep-all within step_stream_depth, writes that wait for the readers
// (bus.hpp); the XML profile gives the rest (reliability, durability, publish mode, memory).
template <class Qos>
void bound_step_stream(Qos& qos) {
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  qos.resource_limits().max_samples = step_stream_depth;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = step_stream_depth;
  qos.resource_limits().allocated_samples = 100;
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(
      static_cast<std::int32_t>(step_stream_max_blocking.count()), 0);
}

// DDS Security: the built-in plugins, configured by participant properties (file:// URIs).
void add_security_properties(const BusOptions& options, dds::DomainParticipantQos& qos) {
  const SecurityFiles files = security_files(options);
  auto& properties = qos.properties().properties();
  auto add = [&](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add(auth + "identity_ca", "file://" + files.identity_ca);
  add(auth + "identity_certificate", "file://" + files.identity_certificate);
  add(auth + "private_key", "file://" + files.private_key);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add(access + "permissions_ca", "file://" + files.permissions_ca);
  add(access + "governance", "file://" + files.governance);
  add(access + "permissions", "file://" + files.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

class FastddsWriter final : public RawWriter {
 public:
  FastddsWriter(dds::Publisher* publisher, dds::DataWriter* writer, std::string topic)
      : publisher_(publisher), writer_(writer), topic_(std::move(topic)) {}
  ~FastddsWriter() override { publisher_->delete_datawriter(writer_); }
  void write(std::span<const std::uint8_t> bytes) override {
    buffer_.assign(bytes.begin(), bytes.end());
    const ReturnCode_t rc = writer_->write(&buffer_, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
    if (rc == ReturnCode_t::RETCODE_TIMEOUT)
      throw BusError("Fast DDS: write on topic " + topic_ + " blocked for " +
                     std::to_string(step_stream_max_blocking.count()) + " s: a matched reader has not acknowledged " +
                     std::to_string(step_stream_depth) + " samples (a stopped or stalled observer?)");
    if (rc != ReturnCode_t::RETCODE_OK) throw BusError("Fast DDS: write failed on topic " + topic_);
  }
  int matched_readers() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) override {
    const auto ns = timeout.count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(ns / 1'000'000'000),
               static_cast<std::uint32_t>(ns % 1'000'000'000))) == ReturnCode_t::RETCODE_OK;
  }

 private:
  dds::Publisher* publisher_;
  dds::DataWriter* writer_;
  std::string topic_;
  Bytes buffer_;
};

class FastddsReader final : public RawReader {
 public:
  FastddsReader(dds::Subscriber* subscriber, dds::DataReader* reader)
      : subscriber_(subscriber), reader_(reader) {}
  ~FastddsReader() override { subscriber_->delete_datareader(reader_); }
  bool take(Sample& sample) override {
    dds::SampleInfo info;
    while (reader_->take_next_sample(&sample.bytes, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // instance state changes carry no data
      sample.source_time_ns = info.source_timestamp.to_ns();
      sample.receive_time_ns = wall_clock_ns();
      return true;
    }
    return false;
  }
  bool wait_for_data(std::chrono::nanoseconds timeout) override {
    if (reader_->get_unread_count() > 0) return true;
    const auto ns = timeout.count();
    return reader_->wait_for_unread_message(
        eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1'000'000'000),
                                       static_cast<std::uint32_t>(ns % 1'000'000'000)));
  }
  int matched_writers() const override {
    dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  dds::Subscriber* subscriber_;
  dds::DataReader* reader_;
};

class FastddsParticipant final : public Participant {
 public:
  explicit FastddsParticipant(const BusOptions& options) : options_(options) {
    load_profiles(check_profiles_file(options));
    auto* factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile("flight_participant", qos) !=
        ReturnCode_t::RETCODE_OK)
      throw BusError("Fast DDS: no participant profile flight_participant in the XML profiles");
    if (!options.security_dir.empty()) add_security_properties(options, qos);
    participant_ =
        factory->create_participant(static_cast<dds::DomainId_t>(options.domain_id), qos);
    if (!participant_)
      throw BusError("Fast DDS: cannot create a participant on domain " +
                     std::to_string(options.domain_id) + " with profile flight_participant" +
                     security_hint(options, "it to join (certificate, key and signatures valid)"));
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (!publisher_ || !subscriber_) throw BusError("Fast DDS: cannot create publisher/subscriber");
  }
  ~FastddsParticipant() override {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  std::unique_ptr<RawWriter> create_writer(const TopicDescription& topic,
                                           QosProfile profile) override {
    dds::DataWriterQos qos;
    if (publisher_->get_datawriter_qos_from_profile(profile_name(profile), qos) != ReturnCode_t::RETCODE_OK)
      throw BusError(std::string("Fast DDS: no data_writer profile ") + profile_name(profile) + " in the XML profiles");
    if (profile == QosProfile::step_stream) bound_step_stream(qos);
    auto* writer = publisher_->create_datawriter(topic_for(topic), qos);
    if (!writer)
      throw BusError("Fast DDS: cannot create a writer on " + std::string(topic.topic_name) +
                     " with profile " + profile_name(profile) +
                     security_hint(options_, "publishing " + std::string(topic.topic_name)));
    return std::make_unique<FastddsWriter>(publisher_, writer, std::string(topic.topic_name));
  }

  std::unique_ptr<RawReader> create_reader(const TopicDescription& topic,
                                           QosProfile profile) override {
    dds::DataReaderQos qos;
    if (subscriber_->get_datareader_qos_from_profile(profile_name(profile), qos) != ReturnCode_t::RETCODE_OK)
      throw BusError(std::string("Fast DDS: no data_reader profile ") + profile_name(profile) + " in the XML profiles");
    if (profile == QosProfile::step_stream) bound_step_stream(qos);
    auto* reader = subscriber_->create_datareader(topic_for(topic), qos);
    if (!reader)
      throw BusError("Fast DDS: cannot create a reader on " + std::string(topic.topic_name) +
                     " with profile " + profile_name(profile) +
                     security_hint(options_, "subscribing to " + std::string(topic.topic_name)));
    return std::make_unique<FastddsReader>(subscriber_, reader);
  }

  std::string vendor() const override { return "fastdds"; }

 private:
  dds::Topic* topic_for(const TopicDescription& description) {
    const std::string name(description.topic_name);
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    dds::TypeSupport type(
        new RawBytesType(std::string(description.type_name), description.max_serialized_size));
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw BusError("Fast DDS: cannot register type " + std::string(description.type_name));
    dds::Topic* topic = participant_->create_topic(name, std::string(description.type_name),
                                                   dds::TOPIC_QOS_DEFAULT);
    if (!topic) throw BusError("Fast DDS: cannot create topic " + name);
    topics_[name] = topic;
    return topic;
  }

  BusOptions options_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, dds::Topic*> topics_;
};

}  // namespace

std::unique_ptr<Participant> make_fastdds_participant(const BusOptions& options) {
  return std::make_unique<FastddsParticipant>(options);
}

}  // namespace flight::bus
