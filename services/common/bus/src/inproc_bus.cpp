// In-process backend: every participant of one domain id in this process shares a topic
// table. Same semantics as the DDS backends for what the services rely on (reliable, in
// order, transient-local keeps the last sample, match counts), so the lock-step can be unit
// tested with threads and without a network.
#include "backends.hpp"

#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>

namespace flight::bus {
namespace {

struct ReaderQueue {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<Sample> samples;
};

struct Topic {
  int writers = 0;
  std::vector<std::weak_ptr<ReaderQueue>> readers;
  std::optional<Sample> latched;  // last sample of a transient-local writer
};

struct Domain {
  std::mutex mutex;
  std::map<std::string, Topic, std::less<>> topics;
};

Domain& domain(int id) {
  static std::mutex registry_mutex;
  static std::map<int, Domain> registry;
  std::lock_guard lock(registry_mutex);
  return registry[id];
}

int live_readers(Topic& topic) {
  std::erase_if(topic.readers, [](const auto& r) { return r.expired(); });
  return static_cast<int>(topic.readers.size());
}

class InprocWriter final : public RawWriter {
 public:
  InprocWriter(Domain& d, std::string topic, QosProfile profile)
      : domain_(d), topic_(std::move(topic)), latched_(profile == QosProfile::latched) {
    std::lock_guard lock(domain_.mutex);
    ++domain_.topics[topic_].writers;
  }
  ~InprocWriter() override {
    std::lock_guard lock(domain_.mutex);
    --domain_.topics[topic_].writers;
  }
  void write(std::span<const std::uint8_t> bytes) override {
    Sample sample{{bytes.begin(), bytes.end()}, wall_clock_ns(), 0};
    std::lock_guard lock(domain_.mutex);
    Topic& topic = domain_.topics[topic_];
    if (latched_) topic.latched = sample;
    for (auto& weak : topic.readers)
      if (auto queue = weak.lock()) {
        std::lock_guard queue_lock(queue->mutex);
        queue->samples.push_back(sample);
        queue->ready.notify_all();
      }
  }
  int matched_readers() const override {
    std::lock_guard lock(domain_.mutex);
    return live_readers(domain_.topics[topic_]);
  }
  bool wait_for_acknowledgments(std::chrono::nanoseconds) override { return true; }  // delivery is synchronous

 private:
  Domain& domain_;
  std::string topic_;
  bool latched_;
};

class InprocReader final : public RawReader {
 public:
  InprocReader(Domain& d, std::string topic, QosProfile profile)
      : domain_(d), topic_(std::move(topic)), queue_(std::make_shared<ReaderQueue>()) {
    std::lock_guard lock(domain_.mutex);
    Topic& t = domain_.topics[topic_];
    t.readers.push_back(queue_);
    if (profile == QosProfile::latched && t.latched) queue_->samples.push_back(*t.latched);
  }
  bool take(Sample& sample) override {
    std::lock_guard lock(queue_->mutex);
    if (queue_->samples.empty()) return false;
    sample = std::move(queue_->samples.front());
    queue_->samples.pop_front();
    sample.receive_time_ns = wall_clock_ns();
    return true;
  }
  bool wait_for_data(std::chrono::nanoseconds timeout) override {
    std::unique_lock lock(queue_->mutex);
    return queue_->ready.wait_for(lock, timeout, [&] { return !queue_->samples.empty(); });
  }
  int matched_writers() const override {
    std::lock_guard lock(domain_.mutex);
    return domain_.topics[topic_].writers;
  }

 private:
  Domain& domain_;
  std::string topic_;
  std::shared_ptr<ReaderQueue> queue_;
};

class InprocParticipant final : public Participant {
 public:
  explicit InprocParticipant(int domain_id) : domain_(domain(domain_id)) {}
  std::unique_ptr<RawWriter> create_writer(const TopicDescription& topic,
                                           QosProfile profile) override {
    return std::make_unique<InprocWriter>(domain_, std::string(topic.topic_name), profile);
  }
  std::unique_ptr<RawReader> create_reader(const TopicDescription& topic,
                                           QosProfile profile) override {
    return std::make_unique<InprocReader>(domain_, std::string(topic.topic_name), profile);
  }
  std::string vendor() const override { return "inproc"; }

 private:
  Domain& domain_;
};

}  // namespace

std::unique_ptr<Participant> make_inproc_participant(const BusOptions& options) {
  return std::make_unique<InprocParticipant>(options.domain_id);
}

}  // namespace flight::bus
