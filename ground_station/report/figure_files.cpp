#include "ground_station/report/figure_files.h"

#include <atomic>
#include <cstdlib>
#include <exception>
#include <functional>
#include <stdexcept>
#include <thread>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include "ground_station/report/figures.h"

namespace swarm::report {
namespace {

using analysis::RobotResult;
using analysis::TrialAnalysis;

void WritePng(const std::filesystem::path& dir, const std::string& name, const cv::Mat& img) {
  const std::filesystem::path p = dir / name;
  bool ok = false;
  try {
    ok = cv::imwrite(p.string(), img, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + p.string() + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + p.string());
}

// The body radius the trial ran with (its controller parameters), else the e-puck's.
double RobotRadiusM(const spec::TrialInfo& trial) {
  for (const auto& [name, value] : trial.logged_params) {
    if (name == "robot_radius_m") return std::strtod(value.c_str(), nullptr);
  }
  return wire::ControllerParams{}.robot_radius_m;
}

using Figure = std::pair<std::string, std::function<cv::Mat()>>;  // file name, how to draw it

// Drawing and PNG encoding dominate the report's time; figures are
// independent, so two workers share them. The first error, in figure order,
// is rethrown once both are done.
void WriteInParallel(const std::filesystem::path& dir, const std::vector<Figure>& figures) {
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(figures.size());
  auto work = [&] {
    for (size_t i = next++; i < figures.size(); i = next++) {
      try {
        WritePng(dir, figures[i].first, figures[i].second());
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace

std::vector<std::string> WriteFigurePngs(const TrialAnalysis& a, const spec::TrialInfo& trial,
                                         const std::filesystem::path& dir, const ReportOptions& options,
                                         ReportFiles& files) {
  const int w = options.figure_width_px;
  std::vector<Figure> figures = {
      {"coverage.png", [&] { return DrawCoverageCurve(a, w); }},
      {"coverage_map.png", [&] { return DrawCoverageMap(a, w); }},
      {"errors.png", [&] { return DrawErrors(a, w); }},
  };
  std::vector<std::string> robot_pngs;
  for (const RobotResult& r : a.robots) {
    const std::string self_map = "self_map_" + FileSafe(r.agent.robot_id) + ".png";
    figures.emplace_back(self_map, [&r, w, radius = RobotRadiusM(trial)] { return DrawSelfMap(r, radius, w); });
    robot_pngs.push_back(self_map);
    const std::string name = "robot_" + FileSafe(r.agent.robot_id) + ".png";
    figures.emplace_back(name, [&a, &r, w] { return DrawRobot(a, r, w); });
    robot_pngs.push_back(name);
  }
  WriteInParallel(dir, figures);
  for (const Figure& f : figures) files.files.push_back(f.first);
  return robot_pngs;
}

}  // namespace swarm::report
