#include "sim_agents/ir_model.h"

#include <algorithm>
#include <cmath>

namespace swarm::sim {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
// docs/epuck.md "IR proximity sensors".
constexpr std::array<double, 10> kDistanceM = {0.0, 0.005, 0.01, 0.015, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07};
constexpr std::array<double, 10> kValue = {4095, 2133, 1466, 601, 384, 235, 158, 120, 104, 67};
constexpr std::array<double, 10> kNoise = {0.002, 0.003, 0.007, 0.041, 0.015, 0.024, 0.029, 0.042, 0.031, 0.049};
constexpr double kTailSlopePerM = (kValue[8] - kValue[9]) / (kDistanceM[9] - kDistanceM[8]);

double Interp(const std::array<double, 10>& y, double d) {
  if (d <= 0.0) return y[0];
  for (size_t i = 1; i < kDistanceM.size(); ++i) {
    if (d <= kDistanceM[i]) {
      const double t = (d - kDistanceM[i - 1]) / (kDistanceM[i] - kDistanceM[i - 1]);
      return y[i - 1] + t * (y[i] - y[i - 1]);
    }
  }
  return y.back();
}
}  // namespace

const std::array<double, 8> kIrBearingRad = {-17.2 * kDeg, -45.8 * kDeg, -90.0 * kDeg, -151.5 * kDeg,
                                             151.5 * kDeg,  90.0 * kDeg,  45.8 * kDeg,  17.2 * kDeg};

IrModel::IrModel(double noise_scale)
    : noise_scale_(noise_scale), max_range_m_(kDistanceM.back() + kValue.back() / kTailSlopePerM) {
  const size_t n = static_cast<size_t>(max_range_m_ * kLutPerM) + 2;
  lut_mean_.resize(n);
  lut_rel_sd_.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const double d = static_cast<double>(k) / kLutPerM;
    lut_mean_[k] = MeanValue(d);
    lut_rel_sd_[k] = static_cast<float>(noise_scale_ * RelativeNoise(d + 0.5 / kLutPerM));
  }
}

double IrModel::MeanValue(double d) const {
  if (d <= kDistanceM.back()) return Interp(kValue, d);
  return std::max(0.0, kValue.back() - kTailSlopePerM * (d - kDistanceM.back()));
}

double IrModel::RelativeNoise(double d) const { return Interp(kNoise, d); }

uint16_t IrModel::Exact(double distance_m) const {
  if (!(distance_m < max_range_m_)) return 0;
  const double v = MeanValue(distance_m);
  return static_cast<uint16_t>(std::lround(std::min(4095.0, v)));
}

ThesisIrModel::ThesisIrModel(const ThesisIrParams& params, double lux, double noise_scale)
    : params_(params),
      gain_(std::pow(std::min(1.0, lux / params.lux_ref), params.lux_exponent)),
      noise_sd_(params.noise_rel * noise_scale),
      max_range_m_(0.03 + params.decay_m * std::log(params.value_at_3cm / 20.0)) {
  const int n = params.cone_rays;
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    const double offset = n == 1 ? 0.0 : params.cone_half_angle_rad * (2.0 * j / (n - 1) - 1.0);
    offsets_.push_back(offset);
    weights_.push_back(std::cos(offset) * std::cos(offset));
    sum += weights_.back();
  }
  for (double& w : weights_) w /= sum;
}

double ThesisIrModel::RayValue(double distance_m) const {
  if (!(distance_m < max_range_m_)) return 0.0;
  const double v = gain_ * params_.value_at_3cm * std::exp(-(distance_m - 0.03) / params_.decay_m);
  return std::min(4095.0, v);
}

double ThesisIrModel::Mean(const double* ray_distance_m) const {
  double v = 0.0;
  for (size_t j = 0; j < weights_.size(); ++j) v += weights_[j] * RayValue(ray_distance_m[j]);
  return v;
}

uint16_t ThesisIrModel::Sample(const double* ray_distance_m, Rng& rng) const {
  const double mean = Mean(ray_distance_m);
  const double v = std::clamp(mean + mean * noise_sd_ * rng.FastGaussian(), 0.0, 4095.0);
  return static_cast<uint16_t>(static_cast<int>(v + 0.5));
}

void ThesisIrModel::AddSpikes(std::array<uint16_t, 8>& ir, Rng& rng) const {
  for (uint16_t& v : ir) {
    const double u = rng.Uniform();
    if (!(u < params_.spike_prob)) continue;
    // Given u < p, u / p is uniform on [0, 1): the spike's height without a second draw.
    const double spike = params_.spike_min + (params_.spike_max - params_.spike_min) * (u / params_.spike_prob);
    v = std::max<uint16_t>(v, static_cast<uint16_t>(std::min(4095.0, spike)));
  }
}

}  // namespace swarm::sim
