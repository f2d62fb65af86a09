// Fast DDS backend of the swarm_dds interface.
//
// Transports: Fast DDS's defaults (shared memory + UDPv4) unless a profiles
// file says otherwise. Shared memory only reaches other Fast DDS processes;
// Cyclone DDS peers on the same host are reached over UDPv4, which stays on.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <spdlog/spdlog.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/clock.h"
#include "swarm_dds/backend.h"
#include "swarm_dds/fastdds/convert.h"
#include "swarm_dds/security.h"

namespace swarm::dds::detail {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

Duration_t ToDuration(int64_t ns) {
  return Duration_t(static_cast<int32_t>(ns / 1'000'000'000), static_cast<uint32_t>(ns % 1'000'000'000));
}

// Applies the vendor-neutral QosSpec to a writer or reader QoS (same fields).
constexpr int64_t kHeartbeatPeriodNs = 100'000'000;

template <typename Qos>
void ApplyQos(const QosSpec& spec, Qos& qos) {
  qos.reliability().kind = spec.reliability == Reliability::kReliable ? fdds::RELIABLE_RELIABILITY_QOS
                                                                      : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = ToDuration(spec.max_blocking_ns);
  qos.durability().kind = spec.durability == Durability::kTransientLocal ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                         : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = spec.history == History::kKeepAll ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = spec.depth;
  // Fast DDS defaults to 10 instances, which a swarm of robots exceeds. In
  // Fast DDS 2.9, 0 means unlimited here; LENGTH_UNLIMITED (-1) makes every
  // write of a keyed type fail.
  qos.resource_limits().max_samples = 0;
  qos.resource_limits().max_instances = 0;
  qos.resource_limits().max_samples_per_instance = 0;
  if (spec.liveliness_lease_ns > 0) {
    qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = ToDuration(spec.liveliness_lease_ns);
    // Fast DDS asserts automatic liveliness at this period (must be < lease).
    // A tenth of the lease: on a link losing 20 % of its frames, a quarter
    // (4 assertions per lease) loses a healthy writer's liveliness in 0.2^4 =
    // 0.16 % of lease windows, i.e. about once per robot-minute.
    qos.liveliness().announcement_period = ToDuration(spec.liveliness_lease_ns / 10);
  }
}

// A transient-local writer serves late readers from its history. Fast DDS
// keeps a keep-all transient-local history forever (acknowledged samples are
// dropped only by volatile writers), so a long-lived agent's events writer
// would grow without bound across trials, and a keep-all per-instance limit
// would make writes fail once reached. Keep-last durable_depth keeps the
// newest samples for late readers and lets the oldest go: a sample is lost
// to a reader only if that reader is durable_depth samples of one instance
// behind.
void ApplyDurableDepth(const QosSpec& spec, fdds::DataWriterQos& qos) {
  if (spec.durability != Durability::kTransientLocal || spec.history != History::kKeepAll || spec.durable_depth <= 0) {
    return;
  }
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = spec.durable_depth;
}

// Fast DDS 2.9 reports an AUTOMATIC-liveliness writer of a killed process
// (kill -9, cable pulled) as not alive only when its participant's lease
// expires: 20 s by default, whatever the writer's own 1 s lease says (seen in
// the virtual lab: 20 s for Fast DDS, 1.0 s for Cyclone), because any other
// participant's liveliness message asserts it too (FastReader's
// on_liveliness_changed says more). So the participant
// lease is the agent-loss deadline, and is set to the status topic's: 1 s,
// announced every 100 ms, so a lease runs out only after 10 announcements in
// a row are lost (at 20 % loss per frame: 1e-7 per 100 ms window). A
// profile that sets its own lease keeps it. Discovery-server clients ping
// their server at the same period.
constexpr int64_t kParticipantLeaseNs = 1'000'000'000;
constexpr int64_t kParticipantAnnounceNs = 100'000'000;

void ApplyParticipantLease(fdds::DomainParticipantQos& qos) {
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  const fdds::DomainParticipantQos defaults;
  if (discovery.leaseDuration != defaults.wire_protocol().builtin.discovery_config.leaseDuration) return;
  discovery.leaseDuration = ToDuration(kParticipantLeaseNs);
  discovery.leaseDuration_announcementperiod = ToDuration(kParticipantAnnounceNs);
  discovery.discoveryServer_client_syncperiod = ToDuration(kParticipantAnnounceNs);
}

// With security: the partition of every remote writer, from discovery, so
// that readers can check a sample's key against its writer's partition
// (security.h, WriterMayClaim). Fast DDS 2.9 has no
// get_matched_publication_data, so the participant listener records each
// writer's discovery; a sample from a writer not recorded yet is dropped,
// never accepted unchecked.
class WriterPartitions final : public fdds::DomainParticipantListener {
 public:
  // Whether the writer of a sample (its publication handle) may claim `key`.
  // An unknown writer may not: a sample is never accepted unchecked.
  bool MayClaim(const fdds::InstanceHandle_t& writer, const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = partitions_.find(writer);
    return it != partitions_.end() && WriterMayClaim(it->second, key);
  }

 private:
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    const fdds::InstanceHandle_t handle(info.info.guid());
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
      partitions_.erase(handle);
      return;
    }
    const auto& names = info.info.m_qos.m_partition.getNames();
    partitions_[handle] = names.size() == 1 ? names.front() : std::string();
  }

  std::mutex mutex_;
  std::map<fdds::InstanceHandle_t, std::string> partitions_;
};

template <typename Plain>
class FastWriter final : public RawWriter {
  using Gen = typename fast::GenOf<Plain>::Type;

 public:
  FastWriter(fdds::Publisher* publisher, fdds::Topic* topic, const QosSpec& spec, bool batching)
      : publisher_(publisher) {
    fdds::DataWriterQos qos = publisher->get_default_datawriter_qos();
    ApplyQos(spec, qos);
    ApplyDurableDepth(spec, qos);
    // Write batching: the publisher's send thread sends what Write() queued,
    // packing consecutive samples of this writer into one datagram.
    if (batching) qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
    // Fast DDS heartbeats every 3 s by default: a sample that reached a reader
    // before that reader matched the writer would wait up to 3 s for repair
    // (Cyclone drops data from writers it has not matched yet).
    qos.reliable_writer_qos().times.heartbeatPeriod = ToDuration(kHeartbeatPeriodNs);
    writer_ = publisher->create_datawriter(topic, qos);
    if (writer_ == nullptr) {
      throw std::runtime_error("fastdds: cannot create writer on " + topic->get_name() +
                               (publisher->get_qos().partition().empty()
                                    ? std::string()
                                    : " (refused by this identity's permissions? see the Fast DDS log above)"));
    }
  }
  // Empties the history before deleting the writer. Fast DDS 2.9's
  // RTPSWriter::deinit returns each sample of a non-empty history to its
  // pool (zeroing its sequence number) one mutex hold at a time and clears
  // the history only afterwards; a periodic heartbeat that takes the mutex
  // in between sees sequence numbers 0 after valid ones and counts the "gap"
  // through the whole 64-bit space in add_gaps_for_holes_in_history_ (100 %
  // CPU, delete_datawriter waiting for the mutex for ever). clear_history
  // removes every sample in one hold of the mutex, updating the reader
  // proxies, so deinit finds nothing to release. The samples it drops are
  // ones no reader acknowledged, which deleting the writer would lose anyway.
  // (writer_teardown_test.cpp reproduces the spin.)
  ~FastWriter() override {
    size_t removed = 0;
    writer_->clear_history(&removed);  // RETCODE_ERROR just means it was empty
    publisher_->delete_datawriter(writer_);
  }

  bool Write(const void* sample) override {
    Gen gen;
    fast::ToGen(*static_cast<const Plain*>(sample), gen);
    return writer_->write(&gen);
  }

  void Unregister(const void* sample) override {
    Gen gen;
    fast::ToGen(*static_cast<const Plain*>(sample), gen);
    writer_->unregister_instance(&gen, fdds::HANDLE_NIL);
  }

  int MatchedReaders() const override {
    fdds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  fdds::Publisher* publisher_;
  fdds::DataWriter* writer_ = nullptr;
};

template <typename Plain>
class FastReader final : public RawReader, private fdds::DataReaderListener {
  using Gen = typename fast::GenOf<Plain>::Type;

 public:
  // `partitions`: with security, where the writers' partitions are known
  // (samples on robot-keyed topics are checked); null without.
  FastReader(fdds::Subscriber* subscriber, fdds::Topic* topic, const QosSpec& spec, RawReaderCallbacks callbacks,
             WriterPartitions* partitions)
      : subscriber_(subscriber), callbacks_(std::move(callbacks)), partitions_(partitions) {
    fdds::DataReaderQos qos = subscriber->get_default_datareader_qos();
    ApplyQos(spec, qos);
    reader_ = subscriber->create_datareader(topic, qos, this, fdds::StatusMask::all());
    if (reader_ == nullptr) {
      throw std::runtime_error("fastdds: cannot create reader on " + topic->get_name());
    }
  }
  // Deleting the reader with the listener still attached: a callback that is
  // running meanwhile still finds every member alive (the body runs before
  // members are destroyed), and none starts after the reader is gone.
  ~FastReader() override { subscriber_->delete_datareader(reader_); }

  int MatchedWriters() const override { return matched_.load(); }

 private:
  void on_data_available(fdds::DataReader* reader) override {
    Gen gen;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&gen, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        Plain plain;
        fast::FromGen(gen, plain);
        if (partitions_ != nullptr && !partitions_->MayClaim(info.publication_handle, KeyOf(plain))) {
          WarnRefused(KeyOf(plain));
          continue;
        }
        {
          // Looked up first: a copy of the key per sample costs at high rates.
          std::lock_guard<std::mutex> lock(instances_mutex_);
          auto it = instances_.find(info.instance_handle);
          if (it == instances_.end()) {
            instances_.emplace(info.instance_handle, Instance{KeyOf(plain), info.publication_handle});
          } else if (!(it->second.writer == info.publication_handle)) {
            it->second.writer = info.publication_handle;
          }
        }
        if (callbacks_.on_sample) {
          SampleInfo out;
          out.source_timestamp_ns = info.source_timestamp.to_ns();
          out.receive_ns = common::RealtimeNowNs();
          callbacks_.on_sample(&plain, out);
        }
      } else if (info.instance_state != fdds::ALIVE_INSTANCE_STATE) {
        ReportLost([&](const fdds::InstanceHandle_t& instance, const Instance&) {
          return instance == info.instance_handle;
        });
      }
    }
  }

  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) override {
    matched_.store(status.current_count);
    if (status.current_count_change < 0) ReportLostOfWriter(status.last_publication_handle);
  }

  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) override {
    if (callbacks_.on_liveliness) {
      LivelinessChange change;
      change.alive_count = status.alive_count;
      change.not_alive_count = status.not_alive_count;
      change.alive_delta = status.alive_count_change;
      callbacks_.on_liveliness(change);
    }
    // Not a loss: Fast DDS 2.9 asserts every remote AUTOMATIC writer together
    // whenever any participant's liveliness message arrives (LivelinessManager::
    // assert_liveliness), so all writers' leases run in step and one stall of
    // that traffic lapses every writer in the same millisecond, healthy ones
    // included, and a dead writer stays "alive" while any other participant
    // speaks. The writer's removal (its participant's lease, or the writer
    // going away: on_subscription_matched) is the loss.
  }

  void WarnRefused(const std::string& key) {
    if (refused_++ % 1000 == 0) {
      spdlog::warn("fastdds: {} sample(s) for '{}' on {} dropped: the writer's identity may not speak for it",
                   refused_, key, reader_->get_topicdescription()->get_name());
    }
  }

  // Fast DDS 2.9 marks instances NOT_ALIVE_NO_WRITERS when their writer
  // goes away, but delivers no sample for it (Cyclone does). So the reader
  // remembers each instance's last writer and reports the writer's instances
  // itself.
  void ReportLostOfWriter(const fdds::InstanceHandle_t& writer) {
    ReportLost([&](const fdds::InstanceHandle_t&, const Instance& i) { return i.writer == writer; });
  }

  template <typename Pred>
  void ReportLost(Pred pred) {
    std::vector<std::string> lost;
    {
      std::lock_guard<std::mutex> lock(instances_mutex_);
      for (auto it = instances_.begin(); it != instances_.end();) {
        if (pred(it->first, it->second)) {
          lost.push_back(it->second.key);
          it = instances_.erase(it);
        } else {
          ++it;
        }
      }
    }
    if (callbacks_.on_instance_lost) {
      for (const std::string& key : lost) callbacks_.on_instance_lost(key);
    }
  }

  struct Instance {
    std::string key;
    fdds::InstanceHandle_t writer;  // publication handle of the last sample's writer
  };

  fdds::Subscriber* subscriber_;
  RawReaderCallbacks callbacks_;
  WriterPartitions* partitions_;
  int64_t refused_ = 0;  // samples dropped by the partition check (listener thread only)
  fdds::DataReader* reader_ = nullptr;
  std::atomic<int> matched_{0};
  std::mutex instances_mutex_;
  std::map<fdds::InstanceHandle_t, Instance> instances_;  // instances seen alive
};

class FastParticipant final : public Participant {
 public:
  explicit FastParticipant(const ParticipantOptions& options)
      : domain_id_(options.domain_id), batching_(options.write_batching) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    factory->load_profiles();  // FASTRTPS_DEFAULT_PROFILES_FILE, once per process
    if (!options.config_file.empty()) {
      if (!std::filesystem::exists(options.config_file)) {
        throw std::runtime_error("fastdds: --dds-config file '" + options.config_file + "' does not exist");
      }
      if (factory->load_XML_profiles_file(options.config_file) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("fastdds: cannot load XML profiles file '" + options.config_file + "'");
      }
    }
    // Re-reads the default participant profile (is_default_profile="true")
    // of the files loaded so far; without this Fast DDS 2.9 ignores them.
    factory->set_default_participant_qos(fdds::PARTICIPANT_QOS_DEFAULT);
    fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
    if (!options.name.empty()) qos.name(options.name);
    // The builtin UDP transport's receive buffer (a profile that sets
    // listenSocketBufferSize keeps its value).
    if (qos.transport().listen_socket_buffer_size == 0) {
      qos.transport().listen_socket_buffer_size =
          static_cast<uint32_t>(ReceiveBufferBytes(options.socket_receive_buffer_bytes));
    }
    ApplyParticipantLease(qos);
    fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
    fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    if (!options.security_dir.empty()) {
      const SecurityIdentity identity = LoadSecurityIdentity(options.security_dir);
      for (const auto& [name, value] : SecurityProperties(Vendor::kFastDds, identity)) {
        qos.properties().properties().emplace_back(name, value);
      }
      publisher_qos.partition().push_back(identity.partition.c_str());
      subscriber_qos.partition().push_back(std::string(kReaderPartition).c_str());
      partitions_ = std::make_unique<WriterPartitions>();
    }
    participant_ = factory->create_participant(options.domain_id, qos, partitions_.get(), fdds::StatusMask::none());
    if (participant_ == nullptr) {
      throw std::runtime_error("fastdds: cannot create a participant on domain " + std::to_string(options.domain_id) +
                               (options.security_dir.empty() ? std::string()
                                                             : " with the security identity " + options.security_dir) +
                               " (see the Fast DDS log above)");
    }
    publisher_ = participant_->create_publisher(publisher_qos);
    subscriber_ = participant_->create_subscriber(subscriber_qos);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      participant_->delete_contained_entities();
      factory->delete_participant(participant_);
      throw std::runtime_error("fastdds: cannot create publisher/subscriber");
    }
  }

  ~FastParticipant() override {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  Vendor vendor() const override { return Vendor::kFastDds; }
  int domain_id() const override { return domain_id_; }

  std::unique_ptr<RawWriter> CreateRawWriter(TopicId id) override {
    return VisitTopic(id, [&](auto tag) -> std::unique_ptr<RawWriter> {
      using Plain = typename decltype(tag)::type;
      return std::make_unique<FastWriter<Plain>>(publisher_, GetTopic<Plain>(id), WriterQos(id, batching_), batching_);
    });
  }

  std::unique_ptr<RawReader> CreateRawReader(TopicId id, RawReaderCallbacks callbacks,
                                             const ReaderOptions& options) override {
    return VisitTopic(id, [&](auto tag) -> std::unique_ptr<RawReader> {
      using Plain = typename decltype(tag)::type;
      return std::make_unique<FastReader<Plain>>(subscriber_, GetTopic<Plain>(id),
                                                 ReaderQos(id, options),
                                                 std::move(callbacks), IsRobotKeyed(id) ? partitions_.get() : nullptr);
    });
  }

 private:
  // One fdds::Topic per topic and participant, shared by its writers/readers.
  template <typename Plain>
  fdds::Topic* GetTopic(TopicId id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(id);
    if (it != topics_.end()) return it->second;
    const TopicInfo& info = Topic(id);
    fdds::TypeSupport type(new typename fast::GenOf<Plain>::PubSub());
    if (type.get_type_name() != info.type_name) {
      throw std::logic_error("fastdds: generated type name " + type.get_type_name() + " != " +
                             std::string(info.type_name));
    }
    type.register_type(participant_);
    fdds::Topic* topic =
        participant_->create_topic(std::string(info.name), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw std::runtime_error("fastdds: cannot create topic " + std::string(info.name));
    topics_.emplace(id, topic);
    return topic;
  }

  int domain_id_;
  bool batching_;
  std::unique_ptr<WriterPartitions> partitions_;  // with security; outlives participant_
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<TopicId, fdds::Topic*> topics_;
};

}  // namespace

std::unique_ptr<Participant> CreateFastDdsParticipant(const ParticipantOptions& options) {
  return std::make_unique<FastParticipant>(options);
}

}  // namespace swarm::dds::detail
