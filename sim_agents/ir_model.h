// IR proximity response of an e-puck sensor: raw value against the distance
// from the sensor to the reflecting surface, from the calibration table of
// docs/epuck.md (linear interpolation), with its relative noise.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim_agents/rng.h"

namespace swarm::sim {

// e-puck IR bearings from the heading, counter-clockwise positive, radians
// (docs/epuck.md: -17.2, -45.8, -90, -151.5, 151.5, 90, 45.8, 17.2 deg).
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

// The `thesis` IR profile: the proximity response of the thesis's robot
// (§3.2, Figure 3-5: sensor 0 reads "around 2700" at 3 cm from a wall in
// normal light, and the threshold 200 is met much farther out), as
//   value(d) = min(4095, gain(lux) * value_at_3cm * exp(-(d - 3 cm) / decay))
// with d the distance from the sensor along a ray; 0 beyond the distance
// where the full-light value falls under 20. "The sensor's performance can be
// very poor with insufficient light": gain(lux) = min(1, lux / lux_ref)^exponent.
// A sensor is a cone of rays: its reading is the weighted sum of its rays'
// values (weights cos^2 of the ray's offset, normalised to 1), so surfaces
// that fill more of the beam, as the two walls of a concave corner do, read
// more than one wall at the same nearest distance. On top, relative Gaussian
// noise and, per sensor and tick, a spike over the threshold with probability
// spike_prob ("values ... can have a sudden rise over 200").
struct ThesisIrParams {
  double value_at_3cm = 2700.0;  // full light, flat wall on the sensor's axis
  double decay_m = 0.012;        // e-folding distance: 200 at about 6.1 cm
  double lux_ref = 310.0;        // full gain at and above this illuminance (Table 4-2's bright case)
  double lux_exponent = 1.0;
  int cone_rays = 5;             // rays per sensor, odd: one on the axis
  double cone_half_angle_rad = 20.0 * 3.14159265358979323846 / 180.0;
  double noise_rel = 0.03;       // relative noise standard deviation
  double spike_prob = 0.002;     // per sensor and tick
  double spike_min = 200.0;      // a spike reads U(spike_min, spike_max)
  double spike_max = 1200.0;
};

class ThesisIrModel {
 public:
  ThesisIrModel(const ThesisIrParams& params, double lux, double noise_scale);

  // Mean value of one ray at `distance_m` from the sensor (gain included).
  double RayValue(double distance_m) const;
  // Farthest ray distance with a nonzero value, metres.
  double max_range_m() const { return max_range_m_; }
  // Cone offsets of the rays from the sensor's axis (rad) and their weights (sum 1).
  const std::vector<double>& ray_offsets_rad() const { return offsets_; }
  const std::vector<double>& ray_weights() const { return weights_; }
  // The reading of a sensor whose rays hit at `ray_distance_m` (kNoHit or
  // farther than max_range_m(): nothing), one per ray: the weighted sum
  // with noise, rounded and clamped to [0, 4095]; one draw from `rng`.
  uint16_t Sample(const double* ray_distance_m, Rng& rng) const;
  // The same without noise.
  double Mean(const double* ray_distance_m) const;
  // Spikes, every tick whatever the sensors see: each of the 8 readings is
  // raised to U(spike_min, spike_max) with probability spike_prob (8 draws).
  void AddSpikes(std::array<uint16_t, 8>& ir, Rng& rng) const;

 private:
  ThesisIrParams params_;
  double gain_;
  double noise_sd_;
  double max_range_m_;
  std::vector<double> offsets_;
  std::vector<double> weights_;
};

}  // namespace swarm::sim
