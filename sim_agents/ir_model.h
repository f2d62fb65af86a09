// IR proximity response of an e-puck sensor: raw value against the distance
// from the sensor to the reflecting surface, from the calibration table of
// data/epuck.md (linear interpolation), with its relative noise.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim_agents/rng.h"

namespace swarm::sim {

// e-puck IR bearings from the heading, counter-clockwise positive, radians
// (data/epuck.md: -17.2, -45.8, -90, -151.5, 151.5, 90, 45.8, 17.2 deg).
extern const std::array<double, 8> kIrBearingRad;

class IrModel {
 public:
  // `noise_scale` multiplies the table's relative noise (0 = noise-free).
  explicit IrModel(double noise_scale = 1.0);

  // Mean raw value at `distance_m` from the sensor: the table, linearly
  // interpolated; beyond 7 cm the last segment's slope is continued to 0
  // (reached at about 8.8 cm).
  double MeanValue(double distance_m) const;
  // Relative noise standard deviation at `distance_m` (interpolated).
  double RelativeNoise(double distance_m) const;
  // Farthest distance with a nonzero value, metres.
  double max_range_m() const { return max_range_m_; }

  // A noisy raw reading, rounded and clamped to [0, 4095]; 0 at or beyond
  // max_range_m() (kNoHit included), without drawing from `rng`.
  uint16_t Sample(double distance_m, Rng& rng) const {
    return distance_m < max_range_m_ ? SampleInRange(distance_m, rng) : 0;
  }
  // The same for 0 <= distance_m < max_range_m() (one draw from `rng`).
  // Uses a look-up table at 0.05 mm steps (linear between steps: exact, since
  // every table distance is a step), and no branches: this runs for every
  // ray that hits.
  uint16_t SampleInRange(double distance_m, Rng& rng) const {
    const double u = distance_m * kLutPerM;
    const int k = static_cast<int>(u);  // in [0, table size - 2]
    const double mean = lut_mean_[k] + (u - static_cast<double>(k)) * (lut_mean_[k + 1] - lut_mean_[k]);
    double v = mean + mean * lut_rel_sd_[k] * rng.FastGaussian();  // lut_rel_sd_ holds the noise scale
    v = v > 0.0 ? v : 0.0;
    v = v < 4095.0 ? v : 4095.0;
    return static_cast<uint16_t>(static_cast<int>(v + 0.5));
  }
  // The same without noise (rounded).
  uint16_t Exact(double distance_m) const;

 private:
  static constexpr double kLutPerM = 20000.0;  // 0.05 mm bins
  double noise_scale_;
  double max_range_m_;
  std::vector<double> lut_mean_;   // at k / kLutPerM
  std::vector<float> lut_rel_sd_;  // over [k, k + 1) / kLutPerM
};

}  // namespace swarm::sim
