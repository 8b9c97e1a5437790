// Cyclone DDS 0.10 backend. Messages travel as opaque CDR bytes through a "sertype" of our
// own (Cyclone's hook for custom type support, the same mechanism its C++ binding and ROS 2's
// rmw use), so the services' neutral types need no conversion to idlc's C structs. The type
// name on the wire is the IDL's, so Fast DDS and idlc-typed Cyclone peers match; tests/bus
// checks the bytes against a participant that uses idlc's own descriptors and serializer.
#include "../src/backends.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

namespace flight::bus {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::string dds_error(dds_return_t rc) { return dds_strretcode(rc); }

// ---- the raw-bytes serdata: a ddsi_serdata header followed by the CDR bytes ----

struct RawSerdata {
  ddsi_serdata header;  // must stay first: Cyclone sees a RawSerdata as a ddsi_serdata
  Bytes bytes;
};

RawSerdata* as_raw(ddsi_serdata* d) { return reinterpret_cast<RawSerdata*>(d); }
const RawSerdata* as_raw(const ddsi_serdata* d) { return reinterpret_cast<const RawSerdata*>(d); }

RawSerdata* new_serdata(const ddsi_sertype* type, ddsi_serdata_kind kind) {
  auto* d = new RawSerdata();
  ddsi_serdata_init(&d->header, type, kind);
  d->header.hash = type ? type->serdata_basehash : 0;  // keyless: every sample is one instance
  return d;
}

bool serdata_eqkey(const ddsi_serdata*, const ddsi_serdata*) { return true; }
uint32_t serdata_size(const ddsi_serdata* d) {
  return static_cast<uint32_t>(as_raw(d)->bytes.size());
}

ddsi_serdata* serdata_from_ser(const ddsi_sertype* type, ddsi_serdata_kind kind,
                               const nn_rdata* fragchain, size_t size) {
  RawSerdata* d = new_serdata(type, kind);
  d->bytes.resize(size);
  uint32_t offset = 0;
  for (const nn_rdata* frag = fragchain; frag; frag = frag->nextfrag) {
    if (frag->maxp1 <= offset) continue;  // fragments may overlap; copy only what is new
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(frag->rmsg, NN_RDATA_PAYLOAD_OFF(frag));
    std::memcpy(d->bytes.data() + offset, payload + (offset - frag->min), frag->maxp1 - offset);
    offset = frag->maxp1;
  }
  return &d->header;
}

ddsi_serdata* serdata_from_ser_iov(const ddsi_sertype* type, ddsi_serdata_kind kind,
                                   ddsrt_msg_iovlen_t niov, const ddsrt_iovec_t* iov, size_t size) {
  RawSerdata* d = new_serdata(type, kind);
  d->bytes.reserve(size);
  for (ddsrt_msg_iovlen_t i = 0; i < niov; ++i) {
    const auto* base = static_cast<const std::uint8_t*>(iov[i].iov_base);
    d->bytes.insert(d->bytes.end(), base, base + iov[i].iov_len);
  }
  return &d->header;
}

ddsi_serdata* serdata_from_keyhash(const ddsi_sertype* type, const ddsi_keyhash*) {
  return &new_serdata(type, SDK_KEY)->header;
}

// A "sample" of this type is a Bytes object holding CDR.
ddsi_serdata* serdata_from_sample(const ddsi_sertype* type, ddsi_serdata_kind kind,
                                  const void* sample) {
  RawSerdata* d = new_serdata(type, kind);
  if (kind == SDK_DATA) d->bytes = *static_cast<const Bytes*>(sample);
  return &d->header;
}

void serdata_to_ser(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, as_raw(d)->bytes.data() + off, sz);
}

ddsi_serdata* serdata_to_ser_ref(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = const_cast<std::uint8_t*>(as_raw(d)->bytes.data() + off);
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void serdata_to_ser_unref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool serdata_to_sample(const ddsi_serdata* d, void* sample, void**, void*) {
  *static_cast<Bytes*>(sample) = as_raw(d)->bytes;
  return true;
}

ddsi_serdata* serdata_to_untyped(const ddsi_serdata* d) {
  RawSerdata* u = new_serdata(d->type, SDK_KEY);
  u->header.type = nullptr;  // untyped serdata carry only the (empty) key
  u->header.hash = d->hash;
  return &u->header;
}

bool serdata_untyped_to_sample(const ddsi_sertype*, const ddsi_serdata*, void*, void**, void*) {
  return true;  // no key fields to fill
}

void serdata_free(ddsi_serdata* d) { delete as_raw(d); }

size_t serdata_print(const ddsi_sertype* type, const ddsi_serdata* d, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "%s: %zu bytes of CDR",
                                           type ? type->type_name : "(untyped)",
                                           as_raw(d)->bytes.size()));
}

void serdata_get_keyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) {
  std::memset(buf, 0, sizeof(*buf));
}

const ddsi_serdata_ops raw_serdata_ops = {
    serdata_eqkey,        serdata_size,          serdata_from_ser,   serdata_from_ser_iov,
    serdata_from_keyhash, serdata_from_sample,   serdata_to_ser,     serdata_to_ser_ref,
    serdata_to_ser_unref, serdata_to_sample,     serdata_to_untyped, serdata_untyped_to_sample,
    serdata_free,         serdata_print,         serdata_get_keyhash,
#ifdef DDS_HAS_SHM
    nullptr,  // get_sample_size: no shared-memory (iceoryx) exchange for raw bytes
    nullptr,  // from_iox_buffer
#endif
};

// ---- the raw-bytes sertype ----

void sertype_free(ddsi_sertype* type) {
  ddsi_sertype_fini(type);
  delete type;
}
void sertype_zero_samples(const ddsi_sertype*, void* samples, size_t count) {
  auto* b = static_cast<Bytes*>(samples);
  for (size_t i = 0; i < count; ++i) b[i].clear();
}
void sertype_realloc_samples(void** ptrs, const ddsi_sertype*, void* old, size_t oldcount,
                             size_t count) {
  // Only used by the sample-based read/take API, which this backend never calls.
  auto* fresh = new Bytes[count];
  auto* previous = static_cast<Bytes*>(old);
  for (size_t i = 0; i < std::min(oldcount, count); ++i) fresh[i] = std::move(previous[i]);
  delete[] previous;
  for (size_t i = 0; i < count; ++i) ptrs[i] = &fresh[i];
}
void sertype_free_samples(const ddsi_sertype*, void** ptrs, size_t count, dds_free_op_t op) {
  if (count == 0) return;
  auto* samples = static_cast<Bytes*>(ptrs[0]);
  for (size_t i = 0; i < count; ++i) samples[i].clear();
  if (op & DDS_FREE_ALL_BIT) delete[] samples;
}
bool sertype_equal(const ddsi_sertype* a, const ddsi_sertype* b) {
  return std::strcmp(a->type_name, b->type_name) == 0;
}
uint32_t sertype_hash(const ddsi_sertype* type) {
  uint32_t h = 2166136261u;  // FNV-1a of the type name
  for (const char* c = type->type_name; *c; ++c) h = (h ^ static_cast<uint8_t>(*c)) * 16777619u;
  return h;
}
size_t sertype_serialized_size(const ddsi_sertype*, const void* sample) {
  return static_cast<const Bytes*>(sample)->size();
}
bool sertype_serialize_into(const ddsi_sertype*, const void* sample, void* dst, size_t size) {
  const auto& bytes = *static_cast<const Bytes*>(sample);
  if (size < bytes.size()) return false;
  std::memcpy(dst, bytes.data(), bytes.size());
  return true;
}

const ddsi_sertype_ops raw_sertype_ops = {
    ddsi_sertype_v0,
    nullptr,                  // arg
    sertype_free,
    sertype_zero_samples,
    sertype_realloc_samples,
    sertype_free_samples,
    sertype_equal,
    sertype_hash,
    nullptr,                  // type_id: no XTypes type information is sent
    nullptr,                  // type_map
    nullptr,                  // type_info
    nullptr,                  // derive_sertype: one data representation (XCDR1) only
    sertype_serialized_size,
    sertype_serialize_into,
};

ddsi_sertype* new_raw_sertype(const std::string& type_name) {
  auto* type = new ddsi_sertype();
  ddsi_sertype_init(type, type_name.c_str(), &raw_sertype_ops, &raw_serdata_ops,
                    /*topickind_no_key=*/true);
  return type;
}

// ---- QoS (mirrors deploy/dds/fastdds_profiles.xml; Cyclone 0.10 reads no QoS from XML) ----

// step_stream: keep-all within step_stream_depth samples, writes that block up to
// step_stream_max_blocking for unacknowledged samples (bus.hpp); latched: keep-last 1.
dds_qos_t* make_qos(QosProfile profile) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE,
                       DDS_SECS(static_cast<std::int64_t>(step_stream_max_blocking.count())));
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  if (profile == QosProfile::latched) {
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  } else {
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_resource_limits(qos, step_stream_depth, 1, step_stream_depth);
  }
  return qos;
}

std::string read_config(const BusOptions& options) {
  std::string path = options.cyclone_config;
  if (path.empty()) path = FLIGHT_DEFAULT_CYCLONE_CONFIG;  // deploy/dds/cyclonedds.xml
  std::ifstream in(path);
  if (!in)
    throw BusError("Cyclone DDS config file not found: " + path +
                   " (set FLIGHT_CYCLONE_CONFIG or --cyclone-config)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// One Cyclone domain per domain id and process, created with our XML on first use and
// deleted with its last participant: a domain left to Cyclone's exit handler still runs its
// threads while the process unloads the security plugins, which crashed secured services.
struct DomainUse {
  dds_entity_t domain = 0;  // < 0: created by someone else, not ours to delete
  int participants = 0;
};
std::mutex domains_mutex;
std::map<int, DomainUse> domains;

void acquire_domain(const BusOptions& options) {
  std::lock_guard lock(domains_mutex);
  DomainUse& use = domains[options.domain_id];
  if (use.participants++ > 0) return;
  const std::string config = read_config(options);
  use.domain = dds_create_domain(static_cast<dds_domainid_t>(options.domain_id), config.c_str());
  if (use.domain < 0 && use.domain != DDS_RETCODE_PRECONDITION_NOT_MET) {  // not met: exists
    const dds_entity_t failed = use.domain;
    domains.erase(options.domain_id);
    throw BusError("Cyclone DDS: cannot create domain " + std::to_string(options.domain_id) +
                   ": " + dds_error(failed));
  }
}

void release_domain(int domain_id) {
  std::lock_guard lock(domains_mutex);
  auto it = domains.find(domain_id);
  if (it == domains.end() || --it->second.participants > 0) return;
  if (it->second.domain > 0) dds_delete(it->second.domain);
  domains.erase(it);
}

// DDS Security: the built-in plugins (Debian's libddsc finds them in its libddsc0debian/
// folder by these names), configured by participant properties (file: URIs).
void add_security_properties(const BusOptions& options, dds_qos_t* qos) {
  const SecurityFiles files = security_files(options);
  const struct { const char* name; std::string value; } properties[] = {
      {"dds.sec.auth.library.path", "dds_security_auth"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", "dds_security_crypto"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", "dds_security_ac"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", "file:" + files.identity_ca},
      {"dds.sec.auth.identity_certificate", "file:" + files.identity_certificate},
      {"dds.sec.auth.private_key", "file:" + files.private_key},
      {"dds.sec.access.permissions_ca", "file:" + files.permissions_ca},
      {"dds.sec.access.governance", "file:" + files.governance},
      {"dds.sec.access.permissions", "file:" + files.permissions},
  };
  for (const auto& property : properties) dds_qset_prop(qos, property.name, property.value.c_str());
}

class CycloneWriter final : public RawWriter {
 public:
  CycloneWriter(dds_entity_t writer, std::string topic) : writer_(writer), topic_(std::move(topic)) {}
  ~CycloneWriter() override { dds_delete(writer_); }
  void write(std::span<const std::uint8_t> bytes) override {
    sample_.assign(bytes.begin(), bytes.end());
    const dds_return_t rc = dds_write(writer_, &sample_);  // serdata_from_sample copies it
    if (rc == DDS_RETCODE_TIMEOUT)
      throw BusError("Cyclone DDS: write on topic " + topic_ + " blocked for " +
                     std::to_string(step_stream_max_blocking.count()) +
                     " s: a matched reader has not acknowledged its samples (a stopped or stalled observer?)");
    if (rc < 0) throw BusError("Cyclone DDS: write failed on topic " + topic_ + ": " + dds_error(rc));
  }
  int matched_readers() const override {
    dds_publication_matched_status_t status;
    if (dds_get_publication_matched_status(writer_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) override {
    return dds_wait_for_acks(writer_, timeout.count()) == DDS_RETCODE_OK;
  }

 private:
  dds_entity_t writer_;
  std::string topic_;
  Bytes sample_;
};

class CycloneReader final : public RawReader {
 public:
  explicit CycloneReader(dds_entity_t participant, dds_entity_t reader) : reader_(reader) {
    waitset_ = dds_create_waitset(participant);
    condition_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
    if (waitset_ < 0 || condition_ < 0 || dds_waitset_attach(waitset_, condition_, 0) < 0)
      throw BusError("Cyclone DDS: cannot set up a waitset for a reader");
  }
  ~CycloneReader() override {
    dds_delete(waitset_);
    dds_delete(condition_);
    dds_delete(reader_);
  }
  bool take(Sample& sample) override {
    for (;;) {
      ddsi_serdata* data = nullptr;
      dds_sample_info_t info;
      const dds_return_t n = dds_takecdr(reader_, &data, 1, &info, DDS_ANY_STATE);
      if (n <= 0) return false;
      const bool valid = info.valid_data;
      if (valid) {
        sample.bytes = as_raw(data)->bytes;
        sample.source_time_ns = info.source_timestamp;
        sample.receive_time_ns = wall_clock_ns();
      }
      ddsi_serdata_unref(data);
      if (valid) return true;
    }
  }
  bool wait_for_data(std::chrono::nanoseconds timeout) override {
    const dds_return_t n = dds_waitset_wait(waitset_, nullptr, 0, timeout.count());
    return n > 0;
  }
  int matched_writers() const override {
    dds_subscription_matched_status_t status;
    if (dds_get_subscription_matched_status(reader_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  dds_entity_t reader_;
  dds_entity_t waitset_ = 0;
  dds_entity_t condition_ = 0;
};

class CycloneParticipant final : public Participant {
 public:
  explicit CycloneParticipant(const BusOptions& options) : options_(options) {
    acquire_domain(options);
    dds_qos_t* qos = dds_create_qos();
    try {
      if (!options.security_dir.empty()) add_security_properties(options, qos);
    } catch (...) {
      dds_delete_qos(qos);
      release_domain(options.domain_id);
      throw;
    }
    participant_ =
        dds_create_participant(static_cast<dds_domainid_t>(options.domain_id), qos, nullptr);
    dds_delete_qos(qos);
    if (participant_ < 0) {
      release_domain(options.domain_id);
      throw BusError("Cyclone DDS: cannot create a participant on domain " +
                     std::to_string(options.domain_id) + ": " + dds_error(participant_) +
                     security_hint(options, "it to join (certificate, key and signatures valid)"));
    }
  }
  ~CycloneParticipant() override {
    dds_delete(participant_);
    release_domain(options_.domain_id);
  }

  std::unique_ptr<RawWriter> create_writer(const TopicDescription& topic,
                                           QosProfile profile) override {
    const dds_entity_t writer = create_endpoint(dds_create_writer, "writer", topic, profile);
    return std::make_unique<CycloneWriter>(writer, std::string(topic.topic_name));
  }

  std::unique_ptr<RawReader> create_reader(const TopicDescription& topic,
                                           QosProfile profile) override {
    const dds_entity_t reader = create_endpoint(dds_create_reader, "reader", topic, profile);
    return std::make_unique<CycloneReader>(participant_, reader);
  }

  std::string vendor() const override { return "cyclone"; }

 private:
  // dds_create_writer or dds_create_reader on the topic with the profile's QoS.
  template <class Create>
  dds_entity_t create_endpoint(Create create, const char* kind, const TopicDescription& topic,
                               QosProfile profile) {
    dds_qos_t* qos = make_qos(profile);
    const dds_entity_t endpoint = create(participant_, topic_for(topic), qos, nullptr);
    dds_delete_qos(qos);
    if (endpoint < 0)
      throw BusError(std::string("Cyclone DDS: cannot create a ") + kind + " on " +
                     std::string(topic.topic_name) + ": " + dds_error(endpoint) +
                     security_hint(options_, (std::string(kind) == "writer" ? "publishing "
                                                                            : "subscribing to ") +
                                                 std::string(topic.topic_name)));
    return endpoint;
  }

  dds_entity_t topic_for(const TopicDescription& description) {
    const std::string name(description.topic_name);
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    ddsi_sertype* type = new_raw_sertype(std::string(description.type_name));
    dds_qos_t* qos = make_qos(QosProfile::step_stream);
    const dds_entity_t topic =
        dds_create_topic_sertype(participant_, name.c_str(), &type, qos, nullptr, nullptr);
    dds_delete_qos(qos);
    if (topic < 0) {
      sertype_free(type);
      throw BusError("Cyclone DDS: cannot create topic " + name + ": " + dds_error(topic));
    }
    topics_[name] = topic;
    return topic;
  }

  BusOptions options_;
  dds_entity_t participant_;
  std::map<std::string, dds_entity_t> topics_;
};

}  // namespace

std::unique_ptr<Participant> make_cyclone_participant(const BusOptions& options) {
  return std::make_unique<CycloneParticipant>(options);
}

}  // namespace flight::bus
