// Obstacle detection from the 8 raw IR values (thesis §3.2, state 3.a).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

namespace swarm::controller {

// IR numbers of the two back sensors, never used for detection (thesis: a
// robot passing behind must not interrupt the move).
inline constexpr int kBackSensorA = 3;
inline constexpr int kBackSensorB = 4;

// The sensor with the largest value >= threshold, back sensors excluded; ties
// go to the lower sensor number. nullopt if none reaches the threshold.
std::optional<int> WinningSensor(const std::array<uint16_t, 8>& ir, uint16_t threshold);

// A detection counts once the same winning sensor has been seen on
// `debounce_ticks` consecutive ticks (thesis: "another four loops" to reject
// sudden spikes). A different winner restarts the count with the new sensor;
// a tick with no winner resets it.
class IrDebouncer {
 public:
  IrDebouncer(uint16_t threshold, uint16_t debounce_ticks)
      : threshold_(threshold), debounce_ticks_(debounce_ticks) {}

  // Feeds one tick. Returns the sensor number on the tick the detection is
  // confirmed (then the count restarts), nullopt otherwise.
  std::optional<int> Update(const std::array<uint16_t, 8>& ir);
  void Reset() { candidate_ = -1; count_ = 0; }

  // Sensor being confirmed, -1 if none; consecutive ticks seen so far.
  int candidate() const { return candidate_; }
  int count() const { return count_; }

 private:
  uint16_t threshold_;
  uint16_t debounce_ticks_;
  int candidate_ = -1;
  int count_ = 0;
};

}  // namespace swarm::controller
