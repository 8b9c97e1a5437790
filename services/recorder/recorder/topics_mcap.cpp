#include "topics_mcap.hpp"

namespace flight::recorder {

bus::QosProfile profile_of(std::string_view topic_name) {
  return topic_name == TopicTraits<msg::RunInfo>::topic_name ? bus::QosProfile::latched
                                                             : bus::QosProfile::step_stream;
}

std::optional<bus::QosProfile> profile_from_name(std::string_view name) {
  for (auto p : {bus::QosProfile::step_stream, bus::QosProfile::latched})
    if (name == bus::profile_name(p)) return p;
  return std::nullopt;
}

std::vector<mcap::Schema> flight_schemas() {
  std::vector<mcap::Schema> schemas;
  for (std::size_t i = 0; i < all_topics.size(); ++i)
    schemas.push_back({static_cast<std::uint16_t>(i + 1), std::string(all_topics[i].type_name), "omgidl",
                       std::string(idl_text_flight)});
  return schemas;
}

std::vector<TopicChannel> flight_channels() {
  std::vector<TopicChannel> channels;
  for (std::size_t i = 0; i < all_topics.size(); ++i) {
    const auto id = static_cast<std::uint16_t>(i + 1);
    const bus::QosProfile profile = profile_of(all_topics[i].topic_name);
    mcap::Channel channel{id, id, std::string(all_topics[i].topic_name), "cdr",
                          {{"qos_profile", bus::profile_name(profile)}}};
    channels.push_back({all_topics[i], profile, std::move(channel)});
  }
  return channels;
}

std::optional<TopicDescription> find_topic(std::string_view topic_name) {
  for (const auto& t : all_topics)
    if (t.topic_name == topic_name) return t;
  return std::nullopt;
}

}  // namespace flight::recorder
