#include "replay/replay.hpp"

#include "recording/flight_topics.hpp"
#include "flight/cdr.hpp"
#include "flight/progress.hpp"
#include "service/service.hpp"

#include <cstdio>
#include <thread>
#include <tuple>

namespace flight::replay {
namespace {

struct Publisher {
  std::unique_ptr<bus::RawWriter> writer;
  bus::QosProfile profile = bus::QosProfile::step_stream;
  std::uint64_t unacknowledged = 0;
};

constexpr std::uint64_t acknowledge_every = 500;  // [messages] half the history depth of 1000

std::map<std::uint16_t, Publisher> make_publishers(const mcap::Recording& r, bus::Participant& participant) {
  std::map<std::uint16_t, Publisher> publishers;
  for (const mcap::Channel& channel : r.channels) {
    const auto topic = recording::find_topic(channel.topic);
    if (!topic) throw std::runtime_error("the recording has topic " + channel.topic + ", which idl/flight.idl does not define");
    const auto qos = channel.metadata.find("qos_profile");
    const auto profile = qos == channel.metadata.end() ? std::optional(recording::profile_of(channel.topic))
                                                       : recording::profile_from_name(qos->second);
    if (!profile) throw std::runtime_error("channel " + channel.topic + " has an unknown qos_profile " + qos->second);
    publishers[channel.id] = {participant.create_writer(*topic, *profile), *profile};
  }
  return publishers;
}

// Waits until the readers of every writer with unacknowledged messages took them in; all at
// once, because acknowledgments come with the writers' heartbeats, which run side by side.
void wait_for_acknowledgments(std::map<std::uint16_t, Publisher>& publishers) {
  for (auto& [id, p] : publishers) {
    if (p.unacknowledged == 0) continue;
    p.writer->wait_for_acknowledgments(std::chrono::seconds(10));
    p.unacknowledged = 0;
  }
}

}  // namespace

std::vector<std::size_t> select_messages(const mcap::Recording& r, const ReplayOptions& o) {
  for (const auto& topic : o.topics)
    if (std::none_of(r.channels.begin(), r.channels.end(), [&](const mcap::Channel& c) { return c.topic == topic; }))
      throw std::runtime_error("--topics: the recording has no topic " + topic);
  std::vector<std::size_t> selected;
  double current_time = -std::numeric_limits<double>::infinity();  // [s] of the latest step message
  for (std::size_t i = 0; i < r.messages.size(); ++i) {
    const mcap::Message& m = r.messages[i];
    const mcap::Channel& channel = *r.channel(m.channel_id);
    if (!o.topics.empty() && !o.topics.count(channel.topic)) continue;
    const mcap::Schema* schema = r.schema(channel.schema_id);
    const auto time = schema ? recording::simulation_time(schema->name, m.data) : std::nullopt;
    if (time) current_time = *time;
    const bool configuration = recording::profile_of(channel.topic) == bus::QosProfile::latched && !time;
    if (configuration || (current_time >= o.start_s && current_time <= o.end_s)) selected.push_back(i);
  }
  return selected;
}

std::uint64_t run(const ReplayOptions& o, bus::Participant& participant) {
  const mcap::Recording r = mcap::read_file(o.in_path);
  std::vector<std::size_t> selected;
  try {
    selected = select_messages(r, o);
  } catch (const cdr::DecodeError& e) {
    // A sound MCAP file can still hold bytes that are not the message its schema names (damage
    // before it was written, another program's file): say which file, as for damage to the file.
    throw std::runtime_error(o.in_path + ": a message does not decode as its schema's type: " + e.what());
  }
  auto publishers = make_publishers(r, participant);

  if (o.subscribers > 0) {
    std::vector<bus::MatchRequirement> requirements;
    for (auto& [id, p] : publishers)
      requirements.push_back({[w = p.writer.get()] { return w->matched_readers(); }, o.subscribers,
                              r.channel(id)->topic + " readers"});
    bus::wait_for_matches(requirements, o.match_timeout, "replay");
  }

  std::uint64_t written = 0;
  do {
    // One task per pass over the recording (--loop replays it again), on stderr (flight/progress.hpp).
    Progress progress({"replay", "message", static_cast<double>(selected.size())}, {progress_output(2, !o.progress)});
    const auto wall_start = std::chrono::steady_clock::now();
    const std::uint64_t log_start = selected.empty() ? 0 : r.messages[selected.front()].log_time;
    double sim_time = 0.0;
    for (std::size_t n = 0; n < selected.size() && !service::stop_requested(); ++n) {
      const mcap::Message& m = r.messages[selected[n]];
      if (!o.as_fast_as_possible && m.log_time > log_start) {
        const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(m.log_time - log_start) / o.rate));
        std::this_thread::sleep_until(wall_start + offset);
      }
      Publisher& p = publishers.at(m.channel_id);
      p.writer->write(m.data);
      ++written;
      if (++p.unacknowledged >= acknowledge_every) wait_for_acknowledgments(publishers);
      const mcap::Schema* schema = r.schema(r.channel(m.channel_id)->schema_id);
      if (auto t = schema ? recording::simulation_time(schema->name, m.data) : std::nullopt) sim_time = *t;
      char detail[32];
      std::snprintf(detail, sizeof detail, "t = %.2f s", sim_time);
      progress.update(static_cast<double>(n + 1), detail);
    }
    if (!service::stop_requested()) progress.finish();
  } while (o.loop && !service::stop_requested());
  wait_for_acknowledgments(publishers);
  return written;
}

}  // namespace flight::replay
