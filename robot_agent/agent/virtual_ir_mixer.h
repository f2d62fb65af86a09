// Mixed trials: a real e-puck also "senses" the simulated robots near it. The
// sim world publishes, on `sim/virtual_ir`, the raw IR values that the virtual
// robots would cause on this robot's sensors (VirtualProximity, keyed by
// robot id); the agent adds them to the hardware readings every tick.
//
// The combining rule, per sensor i:
//     combined[i] = min(4095, hardware[i] + max(0, virtual[i] - virtual_floor))
// i.e. a saturating sum. Why a sum: the e-puck's proximity value is the light
// of its own IR LED reflected back into the phototransistor (LED-on minus
// LED-off reading), and a photodiode adds the light it receives: two
// reflectors in the sensor's cone (a real wall and a virtual robot) return
// more light than either alone, so the reading rises above both. A per-sensor
// max would claim the nearer reflector hides the other completely; the sum
// is what the sensor physically does, and where one reflector is much nearer
// (the common case, the response falls steeply with distance) the sum is
// within noise of the max anyway. Why saturating: the 12-bit ADC cannot read
// above 4095. `virtual_floor` is what the sim reports with nothing in range
// (its no-reflector baseline, 0 for a sim that reports pure reflection); it
// is subtracted so the hardware's own baseline is not counted twice.
//
// Staleness: a virtual reading older than `max_age_ns` (receive time on the
// robot's own clock, not the sim's t_ns) is dropped: if the sim stops
// publishing, the virtual robots vanish instead of freezing in place.
//
// Only bodies that are not simulated mix virtual IR (MixesVirtualIr in
// agent_loop.h): a sim body's world already contains the other sim robots.
//
// Use (DdsVirtualIrInput and AgentLoop do this):
//   on each sim/virtual_ir sample: mixer.Update(sample, now_ns)  (other ids ignored)
//   each tick, after body->Exchange(): frame.ir = mixer.Apply(frame.ir, now_ns)
// with now_ns from the loop's monotonic clock on both sides.
//
// (Moved from body/epuck_spi_virtual_ir.h, issue 9, so that the agent core
// links it without the e-puck body library.)
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "idl/wire_types.h"

namespace swarm::agent {

using IrReadings = std::array<uint16_t, 8>;

inline constexpr uint16_t kIrSaturation = 4095;  // e-puck 12-bit ADC maximum

// The pure rule above.
IrReadings CombineIr(const IrReadings& hardware, const IrReadings& virtual_ir, uint16_t virtual_floor = 0);

struct VirtualIrOptions {
  int64_t max_age_ns = 200'000'000;  // 0.2 s: the sim publishes at the 10 ms tick (or faster)
  uint16_t virtual_floor = 0;
};

// Holds the latest virtual reading for one robot; thread-safe (Update runs
// on a DDS callback thread, Apply on the control loop).
class VirtualIrMixer {
 public:
  // `robot_id`: this robot; samples for any other robot are ignored.
  explicit VirtualIrMixer(std::string robot_id, const VirtualIrOptions& options = {});
  // Keeps the sample if it is for this robot (returns true); `receive_ns` on
  // the same clock as Apply's `now_ns`.
  bool Update(const wire::VirtualProximity& sample, int64_t receive_ns);
  // hardware readings combined with the latest virtual reading, if it is no
  // older than max_age_ns at now_ns; hardware unchanged otherwise.
  IrReadings Apply(const IrReadings& hardware, int64_t now_ns) const;

 private:
  std::string robot_id_;
  VirtualIrOptions options_;
  mutable std::mutex mutex_;
  std::optional<IrReadings> latest_;
  int64_t latest_receive_ns_ = 0;
};

}  // namespace swarm::agent
