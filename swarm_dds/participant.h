// The one vendor-neutral DDS interface of swarm harness.
//
// A Participant joins one DDS domain with one vendor (Fast DDS or Cyclone DDS,
// chosen at run time). Typed Writer<T> / Reader<T> exchange the plain value
// types of idl/wire_types.h on the topics of swarm_dds/topics.h, with the QoS
// fixed there. No vendor header is visible through this file.
//
// Threading: Write() may be called from any thread. Reader callbacks run on a
// vendor thread; keep them short (copy the sample, signal, return). A Reader
// must be destroyed before its Participant.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "idl/enum_names.h"
#include "idl/wire_types.h"
#include "swarm_dds/topics.h"

namespace swarm::dds {

enum class Vendor { kFastDds, kCycloneDds };
inline constexpr auto kVendorNames = MakeEnumNames<Vendor>("fastdds", "cyclonedds");

// "fastdds" / "cyclonedds". Throws std::invalid_argument naming the bad value.
Vendor ParseVendor(std::string_view name);
std::string_view VendorName(Vendor vendor);

struct ParticipantOptions {
  Vendor vendor = Vendor::kFastDds;
  int domain_id = 0;           // 0..232
  std::string name;            // participant name shown by DDS tools
  std::string config_file;     // optional vendor XML (Fast DDS profiles / Cyclone config); empty = env/defaults
  // DDS Security: an identity folder made by `swarm-gs keys add`
  // (swarm_dds/security.h: files, checks, partitions); empty = unsecured.
  // A missing file, an expired certificate or one from another CA throws
  // naming the folder and the file. Secured participants only talk to
  // participants of the same trial CA on the topics the governance protects.
  std::string security_dir;
  // Kernel receive buffer asked for the participant's UDP sockets, bytes.
  // Samples that arrive while the receive thread is busy wait here; when it
  // is full the kernel drops datagrams (RcvbufErrors in /proc/net/snmp), so
  // a best-effort burst is lost. Linux caps it at net.core.rmem_max (raising
  // that needs root: `sysctl -w net.core.rmem_max=...`); a larger request is
  // clamped to the cap (logged: debug for this default, else a warning). A
  // vendor config that sets the buffer itself wins. 0 = the vendor default
  // (Fast DDS: net.core.rmem_default, ~208 KiB; Cyclone: 1 MiB).
  int64_t socket_receive_buffer_bytes = 4 << 20;
  // Write batching for processes that write many samples at once (a sim
  // tick for every robot, a mocap frame for every subject): Write() packs
  // the sample into the writer's outgoing message and Writer::Flush() sends
  // it, many samples per datagram. Without Flush() a sample waits until the
  // message is full. Cyclone: one flush per writer (Internal/WriteBatch;
  // applies to the process's domain when this participant creates it; a
  // non-batching participant's writers still send at once). Fast DDS 2.9
  // has no flush: the writers publish asynchronously and the send thread
  // packs each writer's queued samples into one datagram; Flush() does
  // nothing there. A batching writer keeps at least kBatchingWriterDepth
  // samples per instance (topics.h). Off: every Write() sends at once.
  bool write_batching = false;
};

// Metadata delivered with each sample.
struct SampleInfo {
  int64_t source_timestamp_ns = 0;  // writer's DDS source timestamp (its wall clock)
  int64_t receive_ns = 0;           // local CLOCK_REALTIME when the callback ran
};

// Delivered when the liveliness of matched writers changes.
struct LivelinessChange {
  int alive_count = 0;       // writers currently alive
  int not_alive_count = 0;   // writers that lost liveliness
  int alive_delta = 0;       // change of alive_count that caused this call
};

template <typename T>
struct ReaderCallbacks {
  std::function<void(const T&, const SampleInfo&)> on_sample;
  // The writer(s) of an instance are gone or lost liveliness. `key` is the
  // instance key (robot_id, subject, trial_id) of the topic.
  std::function<void(const std::string& key)> on_instance_lost;
  std::function<void(const LivelinessChange&)> on_liveliness;
};

// --- type-erased layer implemented by each backend -------------------------

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  // `sample` points to the plain value type of the writer's topic.
  virtual bool Write(const void* sample) = 0;
  // Unregister the instance with this key (readers see it as lost).
  virtual void Unregister(const void* sample) = 0;
  virtual int MatchedReaders() const = 0;
  // Sends what write batching holds back (see ParticipantOptions); a no-op
  // otherwise.
  virtual void Flush() {}
};

struct RawReaderCallbacks {
  std::function<void(const void* sample, const SampleInfo&)> on_sample;
  std::function<void(const std::string& key)> on_instance_lost;
  std::function<void(const LivelinessChange&)> on_liveliness;
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  virtual int MatchedWriters() const = 0;
};

class Participant {
 public:
  // Throws std::runtime_error with the vendor's reason when the participant
  // cannot be created.
  static std::unique_ptr<Participant> Create(const ParticipantOptions& options);

  virtual ~Participant() = default;
  virtual Vendor vendor() const = 0;
  virtual int domain_id() const = 0;

  virtual std::unique_ptr<RawWriter> CreateRawWriter(TopicId topic) = 0;
  virtual std::unique_ptr<RawReader> CreateRawReader(TopicId topic, RawReaderCallbacks callbacks,
                                                     const ReaderOptions& options) = 0;
};

// --- typed wrappers: what application code uses ----------------------------

template <typename T>
class Writer {
 public:
  explicit Writer(Participant& participant)
      : raw_(participant.CreateRawWriter(TopicOf<T>::kId)) {}
  // Returns false if the sample could not be written (e.g. resources, timeout).
  bool Write(const T& sample) { return raw_->Write(&sample); }
  void Unregister(const T& key_holder) { raw_->Unregister(&key_holder); }
  int MatchedReaders() const { return raw_->MatchedReaders(); }
  // With ParticipantOptions::write_batching: sends the samples written since
  // the last Flush(). A no-op without batching.
  void Flush() { raw_->Flush(); }

 private:
  std::unique_ptr<RawWriter> raw_;
};

template <typename T>
class Reader {
 public:
  Reader(Participant& participant, ReaderCallbacks<T> callbacks, const ReaderOptions& options = {}) {
    RawReaderCallbacks raw;
    if (callbacks.on_sample) {
      raw.on_sample = [cb = std::move(callbacks.on_sample)](const void* s, const SampleInfo& info) {
        cb(*static_cast<const T*>(s), info);
      };
    }
    raw.on_instance_lost = std::move(callbacks.on_instance_lost);
    raw.on_liveliness = std::move(callbacks.on_liveliness);
    raw_ = participant.CreateRawReader(TopicOf<T>::kId, std::move(raw), options);
  }
  int MatchedWriters() const { return raw_->MatchedWriters(); }

 private:
  std::unique_ptr<RawReader> raw_;
};

}  // namespace swarm::dds
