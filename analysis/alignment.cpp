#include "analysis/alignment.h"

// GCC 12 reports a false -Wstringop-overread inside Eigen::umeyama (SSE store
// into a 2-row block of the 3x3 result); the code is correct.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overread"
#include <Eigen/Dense>
#include <Eigen/Geometry>
#pragma GCC diagnostic pop
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/option_checks.h"

namespace swarm::analysis {

void AlignmentOptions::Validate() const {
  RequirePositive(max_gap_s, "alignment.max_gap_s");
  if (min_pairs < 3) throw std::invalid_argument("alignment.min_pairs must be >= 3");
  RequirePositive(min_extent_m, "alignment.min_extent_m");
  RequireNonNegative(scale_window_s, "alignment.scale_window_s");
}

const char* ToString(AlignmentStatus status) {
  switch (status) {
    case AlignmentStatus::kOk: return "ok";
    case AlignmentStatus::kNoOdometry: return "no_odometry";
    case AlignmentStatus::kNoTruth: return "no_truth";
    case AlignmentStatus::kTooFewPairs: return "too_few_pairs";
    case AlignmentStatus::kNotEnoughMotion: return "not_enough_motion";
  }
  return "unknown";
}

namespace {

Transform2 FromMatrix(const Eigen::Matrix3d& T) {
  Transform2 out;
  const Eigen::Matrix2d sR = T.topLeftCorner<2, 2>();
  out.scale = std::sqrt(std::abs(sR.determinant()));
  out.rotation_rad = std::atan2(sR(1, 0), sR(0, 0));
  out.tx_m = T(0, 2);
  out.ty_m = T(1, 2);
  return out;
}

bool Finite(const Eigen::Matrix3d& T) { return T.allFinite(); }

double Extent(const Eigen::VectorXd& v) { return v.size() ? v.maxCoeff() - v.minCoeff() : 0.0; }

double PathLength(const Eigen::Matrix2Xd& p) {
  double sum = 0.0;
  for (Eigen::Index i = 1; i < p.cols(); ++i) sum += (p.col(i) - p.col(i - 1)).norm();
  return sum;
}

// Degenerate motion: the truth must spread over both principal axes
// (2 sigma >= min_extent_m), else rotation or scale is not observable.
// Returns why not, or "" if it does.
std::string MotionProblem(const Eigen::Matrix2Xd& P, double min_extent_m) {
  const Eigen::Vector2d mean = P.rowwise().mean();
  const Eigen::Matrix2Xd Pc = P.colwise() - mean;
  const Eigen::Matrix2d cov = Pc * Pc.transpose() / static_cast<double>(P.cols());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double sigma_minor = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  const double sigma_major = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
  if (2.0 * sigma_major < min_extent_m) {
    return "not enough motion: the robot's true positions span less than " + std::to_string(min_extent_m) + " m";
  }
  if (2.0 * sigma_minor < min_extent_m) return "not enough motion: the robot's true path is (nearly) a straight line";
  return "";
}

// Median Sim(2) scale over consecutive windows of window_s (pairs at times
// t_s), windows with too few pairs or too little motion left out.
std::optional<double> WindowedScale(const Eigen::Matrix2Xd& P, const Eigen::Matrix2Xd& O,
                                    const std::vector<double>& t_s, const AlignmentOptions& options,
                                    size_t& windows) {
  windows = 0;
  if (options.scale_window_s <= 0.0 || t_s.empty()) return std::nullopt;
  std::vector<double> scales;
  size_t begin = 0;
  while (begin < t_s.size()) {
    size_t end = begin;
    while (end < t_s.size() && t_s[end] < t_s[begin] + options.scale_window_s) ++end;
    const auto first = static_cast<Eigen::Index>(begin);
    const auto count = static_cast<Eigen::Index>(end - begin);
    if (end - begin >= options.min_pairs) {
      const Eigen::Matrix2Xd Pw = P.middleCols(first, count);
      if (MotionProblem(Pw, options.min_extent_m).empty()) {
        const Eigen::Matrix3d T = Eigen::umeyama(Pw, O.middleCols(first, count), true);
        if (Finite(T)) scales.push_back(FromMatrix(T).scale);
      }
    }
    begin = end;
  }
  windows = scales.size();
  if (scales.empty()) return std::nullopt;
  const size_t mid = scales.size() / 2;
  std::nth_element(scales.begin(), scales.begin() + static_cast<std::ptrdiff_t>(mid), scales.end());
  if (scales.size() % 2 == 1) return scales[mid];
  const double upper = scales[mid];
  return 0.5 * (upper + *std::max_element(scales.begin(), scales.begin() + static_cast<std::ptrdiff_t>(mid)));
}

// Odometry samples paired with the truth interpolated at their times (no
// more than max_gap_s from a truth sample), in odometry order.
struct Pairs {
  std::vector<TimedPose> truth_at, odom_at;
};

Pairs Associate(const PoseTrack& odom, const PoseTrack& truth, const AlignmentOptions& options) {
  const auto max_gap_ns = static_cast<int64_t>(options.max_gap_s * 1e9);
  Pairs pairs;
  pairs.truth_at.reserve(odom.poses().size());
  pairs.odom_at.reserve(odom.poses().size());
  for (const TimedPose& o : odom.poses()) {
    if (auto p = truth.At(o.t_ns, max_gap_ns)) {
      pairs.truth_at.push_back(*p);
      pairs.odom_at.push_back(o);
    }
  }
  return pairs;
}

// The figures of the fitted transforms (odom ~= T * truth): ATE, the
// extents along the arena's axes and their ratios, path lengths, and every
// pair with the odometry mapped back into the mocap frame.
void AddFitFigures(const Eigen::Matrix2Xd& P, const Eigen::Matrix2Xd& O, const Eigen::Matrix3d& T_se2,
                   const Eigen::Matrix3d& T_sim2, const std::vector<double>& t_s, const AlignmentOptions& options,
                   RobotAlignment& out) {
  const Eigen::Matrix2d R = T_se2.topLeftCorner<2, 2>();
  const Eigen::Vector2d t = T_se2.topRightCorner<2, 1>();
  const Eigen::Matrix2d sR = T_sim2.topLeftCorner<2, 2>();
  const Eigen::Vector2d ts = T_sim2.topRightCorner<2, 1>();
  const Eigen::Matrix2Xd O_se2_in_arena = R.transpose() * (O.colwise() - t);
  const Eigen::Matrix2Xd O_sim2_in_arena = sR.inverse() * (O.colwise() - ts);

  out.ate_rmse_m = std::sqrt(((R * P).colwise() + t - O).colwise().squaredNorm().mean());
  out.ate_rmse_sim2_m = std::sqrt(((sR * P).colwise() + ts - O).colwise().squaredNorm().mean());

  out.truth_extent_x_m = Extent(P.row(0).transpose());
  out.truth_extent_y_m = Extent(P.row(1).transpose());
  out.odom_extent_x_m = Extent(O_se2_in_arena.row(0).transpose());
  out.odom_extent_y_m = Extent(O_se2_in_arena.row(1).transpose());
  if (out.truth_extent_x_m >= options.min_extent_m) out.extent_ratio_x = out.odom_extent_x_m / out.truth_extent_x_m;
  if (out.truth_extent_y_m >= options.min_extent_m) out.extent_ratio_y = out.odom_extent_y_m / out.truth_extent_y_m;

  out.truth_path_m = PathLength(P);
  out.odom_path_m = PathLength(O);

  out.aligned.resize(out.pairs);
  for (Eigen::Index i = 0; i < P.cols(); ++i) {
    AlignedPair& a = out.aligned[static_cast<size_t>(i)];
    a.t_s = t_s[static_cast<size_t>(i)];
    a.truth_x_m = P(0, i);
    a.truth_y_m = P(1, i);
    a.odom_x_m = O(0, i);
    a.odom_y_m = O(1, i);
    a.se2_x_m = O_se2_in_arena(0, i);
    a.se2_y_m = O_se2_in_arena(1, i);
    a.sim2_x_m = O_sim2_in_arena(0, i);
    a.sim2_y_m = O_sim2_in_arena(1, i);
  }
}

// Start-anchored error: replay the truth from the first pair in the odom
// frame (rotation by the heading difference dyaw of the first pair); the
// final error and the drift per metre travelled.
void AddStartAnchoredDrift(const Eigen::Matrix2Xd& P, const Eigen::Matrix2Xd& O, double dyaw,
                           const AlignmentOptions& options, RobotAlignment& out) {
  const Eigen::Matrix2d R0 = Eigen::Rotation2Dd(dyaw).toRotationMatrix();
  double sum_ed = 0.0, sum_dd = 0.0, d = 0.0, e = 0.0;
  for (Eigen::Index i = 0; i < P.cols(); ++i) {
    if (i > 0) d += (P.col(i) - P.col(i - 1)).norm();
    const Eigen::Vector2d predicted = O.col(0) + R0 * (P.col(i) - P.col(0));
    e = (O.col(i) - predicted).norm();
    sum_ed += e * d;
    sum_dd += d * d;
  }
  out.final_error_m = e;
  if (sum_dd > 0.0 && d >= options.min_extent_m) out.drift_per_m = sum_ed / sum_dd;
}

}  // namespace

RobotAlignment AlignRobot(const std::string& robot_id, const PoseTrack& odom, const PoseTrack& truth,
                          const AlignmentOptions& options) {
  options.Validate();
  RobotAlignment out;
  out.robot_id = robot_id;
  out.odom_samples = odom.poses().size();
  out.truth_samples = truth.poses().size();
  if (odom.empty()) {
    out.status = AlignmentStatus::kNoOdometry;
    out.detail = "no telemetry from this robot";
    return out;
  }
  if (truth.empty()) {
    out.status = AlignmentStatus::kNoTruth;
    out.detail = "no valid mocap pose of this robot's subject";
    return out;
  }
  const Pairs pairs = Associate(odom, truth, options);
  out.pairs = pairs.truth_at.size();
  if (out.pairs < options.min_pairs) {
    out.status = AlignmentStatus::kTooFewPairs;
    out.detail = std::to_string(out.pairs) + " odometry samples have truth within " +
                 std::to_string(options.max_gap_s) + " s, need " + std::to_string(options.min_pairs);
    return out;
  }

  const auto n = static_cast<Eigen::Index>(out.pairs);
  Eigen::Matrix2Xd P(2, n), O(2, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    P.col(i) << pairs.truth_at[k].x_m, pairs.truth_at[k].y_m;
    O.col(i) << pairs.odom_at[k].x_m, pairs.odom_at[k].y_m;
  }
  if (std::string problem = MotionProblem(P, options.min_extent_m); !problem.empty()) {
    out.status = AlignmentStatus::kNotEnoughMotion;
    out.detail = std::move(problem);
    return out;
  }

  const Eigen::Matrix3d T_se2 = Eigen::umeyama(P, O, false);
  const Eigen::Matrix3d T_sim2 = Eigen::umeyama(P, O, true);
  if (!Finite(T_se2) || !Finite(T_sim2)) {
    out.status = AlignmentStatus::kNotEnoughMotion;
    out.detail = "not enough motion: the fit is not defined";
    return out;
  }
  out.status = AlignmentStatus::kOk;
  out.se2 = FromMatrix(T_se2);
  out.sim2 = FromMatrix(T_sim2);
  out.se2.scale = 1.0;
  out.scale_whole = out.sim2.scale;
  std::vector<double> t_s(out.pairs);
  for (size_t k = 0; k < out.pairs; ++k) t_s[k] = 1e-9 * static_cast<double>(pairs.odom_at[k].t_ns);
  // A trial too short (or too still) for one window is one window: the whole fit.
  out.scale = WindowedScale(P, O, t_s, options, out.scale_windows).value_or(out.sim2.scale);
  AddFitFigures(P, O, T_se2, T_sim2, t_s, options, out);
  AddStartAnchoredDrift(P, O, pairs.odom_at[0].yaw_rad - pairs.truth_at[0].yaw_rad, options, out);
  return out;
}

void AddHeadExtent(const std::vector<OdomPoint>& boundary_points_odom, double arena_width_m, double arena_height_m,
                   RobotAlignment* alignment) {
  alignment->head_points = boundary_points_odom.size();
  alignment->head_extent_ratio_x.reset();
  alignment->head_extent_ratio_y.reset();
  if (alignment->status != AlignmentStatus::kOk || boundary_points_odom.size() < 2) return;
  // odom ~= R truth + t: the arena's axes in the odom frame are R's columns,
  // so a point's arena-axis coordinates (up to t) are R^T p.
  const double c = std::cos(alignment->se2.rotation_rad), s = std::sin(alignment->se2.rotation_rad);
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const OdomPoint& p : boundary_points_odom) {
    const double ax = c * p.x_m + s * p.y_m;
    const double ay = -s * p.x_m + c * p.y_m;
    x_lo = std::min(x_lo, ax);
    x_hi = std::max(x_hi, ax);
    y_lo = std::min(y_lo, ay);
    y_hi = std::max(y_hi, ay);
  }
  if (arena_width_m > 0.0) alignment->head_extent_ratio_x = (x_hi - x_lo) / arena_width_m;
  if (arena_height_m > 0.0) alignment->head_extent_ratio_y = (y_hi - y_lo) / arena_height_m;
}

}  // namespace swarm::analysis
