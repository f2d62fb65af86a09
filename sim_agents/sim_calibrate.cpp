// sim_calibrate: prints the self-scale error the default error model gives
// in the thesis's Table 4-3 scene (1..5 robots, 0.75 m x 1 m, 8 minutes,
// time-based dead reckoning), median and quartiles over seeds. The numbers
// in sim_agents/README.md ("Calibration") come from this tool.
//   sim_calibrate [--seeds N] [--duration S] [--encoder] [--set FIELD=MEAN[,SD]]...
// FIELD is one of the OdometryErrorSpec distributions (distance_scale,
// turn_scale, wheel_diameter_ratio, wheelbase_ratio, battery_fade_per_min,
// loop_period_ratio) or slip_variance_m / loop_jitter_sd (MEAN only).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sim_agents/self_scale.h"

namespace {
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
bool Apply(swarm::sim::OdometryErrorSpec& o, const std::string& kv) {
  const size_t eq = kv.find('=');
  if (eq == std::string::npos) return false;
  const std::string key = kv.substr(0, eq);
  double mean = 0.0, sd = -1.0;
  if (std::sscanf(kv.c_str() + eq + 1, "%lf,%lf", &mean, &sd) < 1) return false;
  swarm::sim::Normal* n = nullptr;
  if (key == "distance_scale") n = &o.distance_scale;
  else if (key == "turn_scale") n = &o.turn_scale;
  else if (key == "wheel_diameter_ratio") n = &o.wheel_diameter_ratio;
  else if (key == "wheelbase_ratio") n = &o.wheelbase_ratio;
  else if (key == "battery_fade_per_min") n = &o.battery_fade_per_min;
  else if (key == "loop_period_ratio") n = &o.loop_period_ratio;
  else if (key == "slip_variance_m") o.slip_variance_m = mean;
  else if (key == "loop_jitter_sd") o.loop_jitter_sd = mean;
  else return false;
  if (n != nullptr) {
    n->mean = mean;
    if (sd >= 0.0) n->sd = sd;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  double duration_s = 480.0;
  bool encoder = false;
  std::vector<std::string> sets;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--seeds") && a + 1 < argc) seeds = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--duration") && a + 1 < argc) duration_s = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--encoder")) encoder = true;
    else if (!std::strcmp(argv[a], "--set") && a + 1 < argc) sets.push_back(argv[++a]);
    else {
      std::fprintf(stderr, "usage: sim_calibrate [--seeds N] [--duration S] [--encoder] [--set FIELD=MEAN[,SD]]\n");
      return 2;
    }
  }
  std::printf("robots scale_med scale_q1 scale_q3 extent_x_med extent_y_med extent_xy_med ate_med_m n\n");
  for (int robots = 1; robots <= 5; ++robots) {
    std::vector<double> scale, ex, ey, exy, ate;
    for (int s = 0; s < seeds; ++s) {
      swarm::sim::SimSpec spec = swarm::sim::Table43Spec(robots, 1000 + s, duration_s);
      if (encoder) spec.controller.odometry = swarm::wire::OdometryMode::kEncoder;
      for (const std::string& kv : sets) {
        if (!Apply(spec.odometry_error, kv)) {
          std::fprintf(stderr, "sim_calibrate: bad --set '%s'\n", kv.c_str());
          return 2;
        }
      }
      for (const auto& r : swarm::sim::MeasureSelfScale(spec)) {
        if (!r.ok) continue;
        scale.push_back(r.scale);
        ex.push_back(r.extent_ratio_x);
        ey.push_back(r.extent_ratio_y);
        exy.push_back(r.extent_ratio_x * r.extent_ratio_y);
        ate.push_back(r.ate_rmse_m);
      }
    }
    std::printf("%d %.3f %.3f %.3f %.3f %.3f %.3f %.3f %zu\n", robots, Quantile(scale, 0.5), Quantile(scale, 0.25),
                Quantile(scale, 0.75), Quantile(ex, 0.5), Quantile(ey, 0.5), Quantile(exy, 0.5), Quantile(ate, 0.5),
                scale.size());
  }
  return 0;
}
