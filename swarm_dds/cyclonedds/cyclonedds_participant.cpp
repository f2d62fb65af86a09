// Cyclone DDS backend of the swarm_dds interface.
//
// Configuration: CYCLONEDDS_URI as usual, or ParticipantOptions::config_file
// (a file path, a file:// URI or an inline <CycloneDDS> XML string), applied
// to the domain with dds_create_domain before the participant joins, after a
// fragment holding the options' receive buffer and write batching (so a
// user's file that sets them wins). A Cyclone domain is per process: the
// first participant on a domain id configures it, later ones share it.
#include <dds/dds.h>

#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "common/clock.h"
#include "swarm_dds/backend.h"
#include "swarm_dds/cyclonedds/convert.h"
#include "swarm_dds/security.h"

namespace swarm::dds::detail {
namespace {

std::string Reason(dds_return_t rc) { return dds_strretcode(rc); }

// Owns a dds_qos_t built from a QosSpec.
class CycloneQos {
 public:
  explicit CycloneQos(const QosSpec& spec) : qos_(dds_create_qos()) {
    dds_qset_reliability(qos_,
                         spec.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                    : DDS_RELIABILITY_BEST_EFFORT,
                         spec.max_blocking_ns);
    dds_qset_durability(qos_, spec.durability == Durability::kTransientLocal ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                             : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos_, spec.history == History::kKeepAll ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                     spec.depth);
    dds_qset_resource_limits(qos_, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    if (spec.liveliness_lease_ns > 0) {
      dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, spec.liveliness_lease_ns);
    }
    // A transient-local writer serves late readers from the durability
    // service's history, keep-last 1 per instance by default: without this a
    // late recorder would get only each robot's newest event.
    if (spec.durability == Durability::kTransientLocal && spec.durable_depth > 0) {
      dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, spec.durable_depth, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    }
  }
  ~CycloneQos() { dds_delete_qos(qos_); }
  CycloneQos(const CycloneQos&) = delete;
  CycloneQos& operator=(const CycloneQos&) = delete;
  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

template <typename Plain>
class CycloneWriter final : public RawWriter {
  using Gen = typename cyclone::GenOf<Plain>::Type;

 public:
  // `publisher`: the participant, or with security its publisher (partition).
  CycloneWriter(dds_entity_t publisher, dds_entity_t topic, const QosSpec& spec, const std::string& name,
                bool batching)
      : batching_(batching) {
    CycloneQos qos(spec);
    writer_ = dds_create_writer(publisher, topic, qos.get(), nullptr);
    if (writer_ < 0) {
      throw std::runtime_error("cyclonedds: cannot create writer on " + name + ": " + Reason(writer_) +
                               (writer_ == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY
                                    ? " (this identity's permissions do not allow it)"
                                    : ""));
    }
  }
  ~CycloneWriter() override { dds_delete(writer_); }

  bool Write(const void* sample) override {
    Gen gen{};
    cyclone::Scratch scratch;
    cyclone::ToGen(*static_cast<const Plain*>(sample), gen, scratch);
    const bool ok = dds_write(writer_, &gen) == DDS_RETCODE_OK;
    // The domain may batch (another participant of this process asked for
    // it): a writer that does not batch sends at once anyway.
    if (!batching_) dds_write_flush(writer_);
    return ok;
  }

  void Flush() override { dds_write_flush(writer_); }

  void Unregister(const void* sample) override {
    Gen gen{};
    cyclone::Scratch scratch;
    cyclone::ToGen(*static_cast<const Plain*>(sample), gen, scratch);
    dds_unregister_instance(writer_, &gen);
    dds_write_flush(writer_);
  }

  int MatchedReaders() const override {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(writer_, &status) != DDS_RETCODE_OK) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  bool batching_;
  dds_entity_t writer_ = 0;
};

template <typename Plain>
class CycloneReader final : public RawReader {
  using Gen = typename cyclone::GenOf<Plain>::Type;

 public:
  // `subscriber`: the participant, or with security its subscriber
  // (partition "*"); with `check_writers`, samples of a robot-keyed topic
  // are checked against their writer's partition.
  CycloneReader(dds_entity_t subscriber, dds_entity_t topic, const QosSpec& spec, RawReaderCallbacks callbacks,
                const std::string& name, bool check_writers)
      : callbacks_(std::move(callbacks)), check_writers_(check_writers) {
    CycloneQos qos(spec);
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneReader::OnDataAvailable);
    dds_lset_liveliness_changed(listener, &CycloneReader::OnLivelinessChanged);
    dds_lset_subscription_matched(listener, &CycloneReader::OnSubscriptionMatched);
    reader_ = dds_create_reader(subscriber, topic, qos.get(), listener);
    dds_delete_listener(listener);
    if (reader_ < 0) throw std::runtime_error("cyclonedds: cannot create reader on " + name + ": " + Reason(reader_));
    // Samples may have arrived (transient-local) before the listener could run.
    Drain(reader_);
  }
  // dds_delete waits for a listener callback in progress to return.
  ~CycloneReader() override { dds_delete(reader_); }

  int MatchedWriters() const override { return matched_.load(); }

 private:
  static void OnDataAvailable(dds_entity_t reader, void* arg) { static_cast<CycloneReader*>(arg)->Drain(reader); }

  static void OnLivelinessChanged(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    if (self->callbacks_.on_liveliness) {
      LivelinessChange change;
      change.alive_count = static_cast<int>(status.alive_count);
      change.not_alive_count = static_cast<int>(status.not_alive_count);
      change.alive_delta = status.alive_count_change;
      self->callbacks_.on_liveliness(change);
    }
  }

  static void OnSubscriptionMatched(dds_entity_t, const dds_subscription_matched_status_t status, void* arg) {
    static_cast<CycloneReader*>(arg)->matched_.store(static_cast<int>(status.current_count));
  }

  void Drain(dds_entity_t reader) {
    std::lock_guard<std::mutex> lock(take_mutex_);  // constructor and listener may race
    constexpr int kBatch = 64;
    void* samples[kBatch] = {};
    dds_sample_info_t infos[kBatch];
    for (;;) {
      const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);  // loaned
      if (n <= 0) return;
      for (int i = 0; i < n; ++i) {
        const Gen& gen = *static_cast<const Gen*>(samples[i]);
        if (infos[i].valid_data) {
          Plain plain;
          cyclone::FromGen(gen, plain);
          if (check_writers_ && !MayClaim(reader, infos[i].publication_handle, KeyOf(plain))) {
            WarnRefused(KeyOf(plain));
            continue;
          }
          auto it = keys_.find(infos[i].instance_handle);
          if (it == keys_.end()) keys_.emplace(infos[i].instance_handle, KeyOf(plain));
          if (callbacks_.on_sample) {
            SampleInfo out;
            out.source_timestamp_ns = infos[i].source_timestamp;
            out.receive_ns = common::RealtimeNowNs();
            callbacks_.on_sample(&plain, out);
          }
        } else if (infos[i].instance_state != DDS_IST_ALIVE) {
          ReportLost(infos[i].instance_handle);
        }
      }
      dds_return_loan(reader, samples, n);
      if (n < kBatch) return;
    }
  }

  // Whether the writer of a sample may claim `key`: its (single) partition,
  // cached per publication, by WriterMayClaim. A writer whose partition is
  // not known (not matched any more) may not: nothing is accepted unchecked.
  bool MayClaim(dds_entity_t reader, dds_instance_handle_t publication, const std::string& key) {
    auto it = writer_partitions_.find(publication);
    if (it == writer_partitions_.end()) {
      dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, publication);
      if (ep == nullptr) return false;
      uint32_t n = 0;
      char** names = nullptr;
      std::string partition;
      if (ep->qos != nullptr && dds_qget_partition(ep->qos, &n, &names)) {
        if (n == 1) partition = names[0];
        for (uint32_t k = 0; k < n; ++k) dds_free(names[k]);
        dds_free(names);
      }
      dds_builtintopic_free_endpoint(ep);
      it = writer_partitions_.emplace(publication, partition).first;
    }
    return WriterMayClaim(it->second, key);
  }

  void WarnRefused(const std::string& key) {
    if (refused_++ % 1000 == 0) {
      spdlog::warn("cyclonedds: {} sample(s) for '{}' dropped: the writer's identity may not speak for it", refused_,
                   key);
    }
  }

  void ReportLost(dds_instance_handle_t handle) {
    auto it = keys_.find(handle);
    if (it == keys_.end()) return;  // never saw data for it: nothing to report
    const std::string key = it->second;
    keys_.erase(it);
    if (callbacks_.on_instance_lost) callbacks_.on_instance_lost(key);
  }

  RawReaderCallbacks callbacks_;
  bool check_writers_;
  dds_entity_t reader_ = 0;
  std::atomic<int> matched_{0};
  std::mutex take_mutex_;
  std::map<dds_instance_handle_t, std::string> keys_;  // guarded by take_mutex_
  std::map<dds_instance_handle_t, std::string> writer_partitions_;  // guarded by take_mutex_
  int64_t refused_ = 0;                                            // guarded by take_mutex_
};

// Turns ParticipantOptions::config_file into a config string entry.
std::string ConfigString(const std::string& config) {
  if (config.empty() || config.front() == '<' || config.find("://") != std::string::npos) return config;
  if (!std::filesystem::exists(config)) {
    throw std::runtime_error("cyclonedds: --dds-config file '" + config + "' does not exist");
  }
  return "file://" + std::filesystem::absolute(config).string();
}

// The config string of dds_create_domain: the options' fragment first, then
// the user's configuration (config_file, else CYCLONEDDS_URI), whose
// settings override the fragment's.
std::string DomainConfig(const ParticipantOptions& options) {
  std::string internal;
  const int64_t rcvbuf = ReceiveBufferBytes(options.socket_receive_buffer_bytes);
  if (rcvbuf > 0) internal += "<SocketReceiveBufferSize min=\"" + std::to_string(rcvbuf) + "B\"/>";
  if (options.write_batching) internal += "<WriteBatch>true</WriteBatch>";
  // The participant lease is what a Fast DDS 2.9 reader goes by to see a
  // Cyclone writer of a killed process go (it does not time out the
  // writer's own 1 s liveliness lease across hosts): Cyclone's default is
  // 10 s. 1 s, as Fast DDS's own (fastdds_participant.cpp), with SPDP every
  // 100 ms so that only 10 lost announcements in a row end it (Cyclone would
  // otherwise announce at 80 % of the lease). Equal leases matter in mixed
  // trials: with the robot's longer than the station's, a cut between the two
  // ended the match on one side only, and it never re-formed after the heal.
  // A user configuration that sets them wins (it comes after).
  const std::string discovery =
      "<Discovery><LeaseDuration>1s</LeaseDuration><SPDPInterval>100ms</SPDPInterval></Discovery>";
  std::string config = "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\">" + discovery +
                       (internal.empty() ? "" : "<Internal>" + internal + "</Internal>") + "</Domain></CycloneDDS>";
  std::string user = ConfigString(options.config_file);
  if (user.empty()) {
    const char* env = std::getenv("CYCLONEDDS_URI");
    if (env != nullptr) user = env;
  }
  if (!user.empty()) config += (config.empty() ? "" : ",") + user;
  return config;
}

// The Cyclone domains this backend created in this process. dds_delete on a
// domain deletes every participant in it, so a domain is deleted when the
// last participant that uses it leaves, not by the first one to go.
class Domains {
 public:
  static Domains& Get() {
    static Domains domains;
    return domains;
  }

  // Creates the domain with `config` unless this process already runs it
  // (then its configuration stays in force). Throws naming the reason.
  void Acquire(dds_domainid_t id, const std::string& config, const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = entries_[id];
    if (e.users++ > 0 || config.empty()) return;  // empty: Cyclone creates it implicitly
    const dds_entity_t domain = dds_create_domain(id, config.c_str());
    // PRECONDITION_NOT_MET: the domain exists already (created implicitly).
    if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
      --e.users;
      throw std::runtime_error("cyclonedds: cannot create domain " + std::to_string(id) + " with config '" + what +
                               "': " + Reason(domain));
    }
    e.handle = domain > 0 ? domain : 0;
  }

  void Release(dds_domainid_t id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(id);
    if (it == entries_.end() || --it->second.users > 0) return;
    if (it->second.handle > 0) dds_delete(it->second.handle);
    entries_.erase(it);
  }

 private:
  struct Entry {
    int users = 0;
    dds_entity_t handle = 0;  // 0: not ours to delete
  };
  std::mutex mutex_;
  std::map<dds_domainid_t, Entry> entries_;
};

class CycloneParticipant final : public Participant {
 public:
  explicit CycloneParticipant(const ParticipantOptions& options)
      : domain_id_(options.domain_id), batching_(options.write_batching) {
    const auto domain = static_cast<dds_domainid_t>(options.domain_id);
    Domains::Get().Acquire(domain, DomainConfig(options),
                           options.config_file.empty() ? std::string("CYCLONEDDS_URI") : options.config_file);
    dds_qos_t* qos = dds_create_qos();
    if (!options.name.empty()) dds_qset_entity_name(qos, options.name.c_str());
    if (!options.security_dir.empty()) {
      try {
        const SecurityIdentity identity = LoadSecurityIdentity(options.security_dir);
        for (const auto& [name, value] : SecurityProperties(Vendor::kCycloneDds, identity)) {
          dds_qset_prop(qos, name.c_str(), value.c_str());
        }
        writer_partition_ = identity.partition;
      } catch (...) {
        dds_delete_qos(qos);
        Domains::Get().Release(domain);
        throw;
      }
    }
    participant_ = dds_create_participant(domain, qos, nullptr);
    dds_delete_qos(qos);
    if (participant_ < 0) {
      Domains::Get().Release(domain);
      throw std::runtime_error("cyclonedds: cannot create a participant on domain " +
                               std::to_string(options.domain_id) + ": " + Reason(participant_) +
                               (options.security_dir.empty()
                                    ? " (check CYCLONEDDS_URI / --dds-config; a process whose other participant on "
                                      "this domain is secured cannot add an unsecured one)"
                                    : " (security identity " + options.security_dir +
                                          ": certificate, governance or permissions refused, see the log above)"));
    }
    publisher_ = subscriber_ = participant_;
    if (!writer_partition_.empty()) {
      // Partitions are publisher / subscriber QoS; access control checks a
      // writer's against its permissions.
      publisher_ = WithPartition(dds_create_publisher, writer_partition_.c_str());
      subscriber_ = WithPartition(dds_create_subscriber, std::string(kReaderPartition).c_str());
    }
  }

  ~CycloneParticipant() override {
    dds_delete(participant_);  // and its publisher, subscriber, readers, writers
    Domains::Get().Release(static_cast<dds_domainid_t>(domain_id_));
  }

  Vendor vendor() const override { return Vendor::kCycloneDds; }
  int domain_id() const override { return domain_id_; }

  std::unique_ptr<RawWriter> CreateRawWriter(TopicId id) override {
    return VisitTopic(id, [&](auto tag) -> std::unique_ptr<RawWriter> {
      using Plain = typename decltype(tag)::type;
      return std::make_unique<CycloneWriter<Plain>>(publisher_, GetTopic<Plain>(id), WriterQos(id, batching_),
                                                    std::string(Topic(id).name), batching_);
    });
  }

  std::unique_ptr<RawReader> CreateRawReader(TopicId id, RawReaderCallbacks callbacks,
                                             const ReaderOptions& options) override {
    return VisitTopic(id, [&](auto tag) -> std::unique_ptr<RawReader> {
      using Plain = typename decltype(tag)::type;
      return std::make_unique<CycloneReader<Plain>>(subscriber_, GetTopic<Plain>(id),
                                                    ReaderQos(id, options),
                                                    std::move(callbacks), std::string(Topic(id).name),
                                                    !writer_partition_.empty() && IsRobotKeyed(id));
    });
  }

 private:
  // A publisher or subscriber of the participant in one partition.
  dds_entity_t WithPartition(dds_entity_t (*create)(dds_entity_t, const dds_qos_t*, const dds_listener_t*),
                             const char* partition) {
    dds_qos_t* qos = dds_create_qos();
    dds_qset_partition1(qos, partition);
    const dds_entity_t entity = create(participant_, qos, nullptr);
    dds_delete_qos(qos);
    if (entity < 0) {
      dds_delete(participant_);
      Domains::Get().Release(static_cast<dds_domainid_t>(domain_id_));
      throw std::runtime_error("cyclonedds: cannot create a publisher/subscriber in partition " +
                               std::string(partition) + ": " + Reason(entity));
    }
    return entity;
  }

  template <typename Plain>
  dds_entity_t GetTopic(TopicId id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(id);
    if (it != topics_.end()) return it->second;
    const TopicInfo& info = Topic(id);
    const dds_topic_descriptor_t* desc = cyclone::GenOf<Plain>::Desc();
    if (info.type_name != desc->m_typename) {
      throw std::logic_error("cyclonedds: generated type name " + std::string(desc->m_typename) +
                             " != " + std::string(info.type_name));
    }
    CycloneQos qos(info.qos);
    const dds_entity_t topic = dds_create_topic(participant_, desc, std::string(info.name).c_str(), qos.get(), nullptr);
    if (topic < 0) {
      throw std::runtime_error("cyclonedds: cannot create topic " + std::string(info.name) + ": " + Reason(topic));
    }
    topics_.emplace(id, topic);
    return topic;
  }

  int domain_id_;
  bool batching_;
  std::string writer_partition_;  // with security: the identity's; else empty (default partition)
  dds_entity_t participant_ = 0;
  dds_entity_t publisher_ = 0;   // parent of the writers: participant_, or with security one in writer_partition_
  dds_entity_t subscriber_ = 0;  // parent of the readers: participant_, or with security one in "*"
  std::mutex mutex_;
  std::map<TopicId, dds_entity_t> topics_;
};

}  // namespace

std::unique_ptr<Participant> CreateCycloneDdsParticipant(const ParticipantOptions& options) {
  return std::make_unique<CycloneParticipant>(options);
}

}  // namespace swarm::dds::detail
