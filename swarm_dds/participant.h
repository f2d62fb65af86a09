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

#include "swarm_dds/topics.h"
#include "idl/wire_types.h"

namespace swarm::dds {

enum class Vendor { kFastDds, kCycloneDds };

// "fastdds" / "cyclonedds". Throws std::invalid_argument naming the bad value.
Vendor ParseVendor(std::string_view name);
std::string_view VendorName(Vendor vendor);

struct ParticipantOptions {
  Vendor vendor = Vendor::kFastDds;
  int domain_id = 0;           // 0..232
  std::string name;            // participant name shown by DDS tools
  std::string config_file;     // optional vendor XML (Fast DDS profiles / Cyclone config); empty = env/defaults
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
  virtual std::unique_ptr<RawReader> CreateRawReader(TopicId topic, RawReaderCallbacks callbacks) = 0;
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

 private:
  std::unique_ptr<RawWriter> raw_;
};

template <typename T>
class Reader {
 public:
  Reader(Participant& participant, ReaderCallbacks<T> callbacks) {
    RawReaderCallbacks raw;
    if (callbacks.on_sample) {
      raw.on_sample = [cb = std::move(callbacks.on_sample)](const void* s, const SampleInfo& info) {
        cb(*static_cast<const T*>(s), info);
      };
    }
    raw.on_instance_lost = std::move(callbacks.on_instance_lost);
    raw.on_liveliness = std::move(callbacks.on_liveliness);
    raw_ = participant.CreateRawReader(TopicOf<T>::kId, std::move(raw));
  }
  int MatchedWriters() const { return raw_->MatchedWriters(); }

 private:
  std::unique_ptr<RawReader> raw_;
};

}  // namespace swarm::dds
