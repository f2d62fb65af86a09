// Benchmark driver (bench/camera_classify.sh): classification time of one
// front-camera frame, per scene kind and light level, at the capture size
// the robot uses. Prints one key=value line per case; asserts nothing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "robot_agent/camera/calibrate.h"
#include "robot_agent/camera/color_classifier.h"
#include "robot_agent/camera/synthetic_frames.h"

int main(int argc, char** argv) {
  using namespace swarm::camera;
  const int iterations = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  const int width = argc > 2 ? std::atoi(argv[2]) : 640;
  const int process_width = argc > 3 ? std::atoi(argv[3]) : 160;
  cv::setNumThreads(1);  // as on the robot (MakeEpuckSpiBody): no OpenCV worker threads
  ClassifierConfig config;
  config.process_width_px = process_width;
  const ColorClassifier classifier(config);
  struct Case { const char* name; SceneKind kind; double d; double light; };
  const Case cases[] = {{"robot_0.10m_lab", SceneKind::kRobot, 0.10, 1.0},
                        {"boundary_0.20m_lab", SceneKind::kBoundary, 0.20, 1.0},
                        {"empty_lab", SceneKind::kEmpty, 0, 1.0},
                        {"robot_0.10m_dark", SceneKind::kRobot, 0.10, 0.12}};
  for (const Case& c : cases) {
    SceneSpec spec;
    spec.kind = c.kind;
    spec.distance_m = c.d;
    spec.light = c.light;
    spec.noise_sigma = std::min(25.0, 3.0 / c.light);
    spec.width_px = width;
    spec.height_px = width * 3 / 4;
    const cv::Mat frame = RenderScene(spec);
    std::vector<double> us;
    us.reserve(iterations);
    for (int i = 0; i < iterations; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      volatile auto cls = classifier.Classify(frame).camera_class;
      (void)cls;
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(us.begin(), us.end());
    double mean = 0;
    for (double v : us) mean += v;
    mean /= us.size();
    std::printf("case=%s frame_px=%dx%d process_width_px=%d iterations=%d mean_us=%.1f p50_us=%.1f p95_us=%.1f max_us=%.1f\n",
                c.name, spec.width_px, spec.height_px, process_width, iterations, mean, us[us.size() / 2],
                us[us.size() * 95 / 100], us.back());
  }
  // Misrecognition against illuminance (cf. thesis Table 4-2): the standard
  // synthetic set (robots 5-45 cm, boundary 5-40 cm, neither) at each light.
  for (double light : {1.0, 0.7, 0.45, 0.3, 0.2, 0.12, 0.08}) {
    const ConfusionMatrix m = Evaluate(classifier, StandardSet(light, 5, 77));
    using swarm::wire::CameraClass;
    const double boundary_total = m.at(CameraClass::kBoundary, CameraClass::kRobot) +
                                  m.at(CameraClass::kBoundary, CameraClass::kBoundary) +
                                  m.at(CameraClass::kBoundary, CameraClass::kNeither);
    std::printf("case=confusion process_width_px=%d light=%.2f frames=%d accuracy=%.3f robot_ok=%d/%d boundary_ok=%d/%d neither_ok=%d/%d "
                "boundary_as_neither=%d boundary_misrecognition=%.2f\n",
                process_width, light, m.total(), m.accuracy(), m.at(CameraClass::kRobot, CameraClass::kRobot), 25,
                m.at(CameraClass::kBoundary, CameraClass::kBoundary), 20,
                m.at(CameraClass::kNeither, CameraClass::kNeither), 15,
                m.at(CameraClass::kBoundary, CameraClass::kNeither),
                1.0 - m.at(CameraClass::kBoundary, CameraClass::kBoundary) / boundary_total);
  }
  return 0;
}
