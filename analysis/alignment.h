// Alignment of one robot's dead reckoning to its truth (docs/design.md section 9, "Analysis
// definitions", thesis Table 4-3).
//
// Association: for every odometry sample at trial time tau, the truth pose at
// tau is interpolated between the bracketing valid truth samples, unless they
// are more than `max_gap_s` apart (then that odometry sample is dropped).
// Fits, over the associated positions p_i (truth, mocap frame) and o_i (odom):
//   SE(2):  o_i ~ R p_i + t          (Eigen::umeyama without scaling)
//   Sim(2): o_i ~ s R p_i + t        (Eigen::umeyama with scaling)
// Results (README.md gives the formulas):
//   scale           median of the Sim(2) scales s fitted over consecutive
//                   windows of `scale_window_s` (each window held to the same
//                   motion test as the whole; s > 1: the robot believes
//                   distances longer); the whole fit's s when no window passed
//                   (scale_windows == 0: a trial shorter than one window)
//   scale_whole     s of the one Sim(2) fit over the whole trial: over a long
//                   trial a dead-reckoned heading drifts, the whole path is
//                   then no similarity of the truth, and this s shrinks
//                   towards 0 while the robot's self-scale is unchanged
//   extent_ratio_x  extent along arena x of the odometry path rotated into the
//                   arena frame with the SE(2) fit, R^T (o_i - t), over the
//                   truth path's extent along x; same for y
//   ate_rmse_m      sqrt(mean |o_i - (R p_i + t)|^2) for the SE(2) fit
//   drift_per_m     growth of the start-anchored dead-reckoning error per metre
//                   of true path: sum(e_i d_i) / sum(d_i^2), with e_i the
//                   distance between o_i and the truth replayed from the first
//                   associated pose in the odom frame, d_i the true path length
// A fit needs `min_pairs` pairs whose truth positions span at least
// `min_extent_m` along both principal axes; otherwise the status says why and
// no number is reported (never NaN).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/pose_track.h"

namespace swarm::analysis {

struct AlignmentOptions {
  double max_gap_s = 0.25;     // longest truth gap interpolated across
  size_t min_pairs = 20;       // fewer associated samples: kTooFewPairs
  double min_extent_m = 0.05;  // smaller 2-sigma spread on either principal axis: kNotEnoughMotion
  double scale_window_s = 60.0;  // windows of `scale`; 0: scale = scale_whole
  // Throws std::invalid_argument naming the field.
  void Validate() const;
};

enum class AlignmentStatus { kOk, kNoOdometry, kNoTruth, kTooFewPairs, kNotEnoughMotion };
const char* ToString(AlignmentStatus status);

// A 2D similarity: q = scale * R(rotation_rad) p + (tx_m, ty_m).
struct Transform2 {
  double scale = 1.0;
  double rotation_rad = 0.0;
  double tx_m = 0.0;
  double ty_m = 0.0;
};

// One associated sample. Positions: truth in the mocap frame, odom in the
// odom frame, and the odometry mapped into the mocap frame by each fit's inverse.
struct AlignedPair {
  double t_s = 0.0;
  double truth_x_m = 0.0, truth_y_m = 0.0;
  double odom_x_m = 0.0, odom_y_m = 0.0;
  double se2_x_m = 0.0, se2_y_m = 0.0;    // R^T (o - t)
  double sim2_x_m = 0.0, sim2_y_m = 0.0;  // R^T (o - t) / s
};

struct RobotAlignment {
  std::string robot_id;
  AlignmentStatus status = AlignmentStatus::kNoOdometry;
  std::string detail;  // why a fit was not made, human readable
  size_t odom_samples = 0;
  size_t truth_samples = 0;  // valid truth samples of the robot's subject
  size_t pairs = 0;
  Transform2 se2;   // valid when status == kOk
  Transform2 sim2;  // valid when status == kOk
  std::optional<double> scale;        // windowed median (see the file comment)
  std::optional<double> scale_whole;  // the one whole-trial Sim(2) fit's s
  size_t scale_windows = 0;           // windows behind scale; 0: scale = scale_whole
  std::optional<double> extent_ratio_x;  // nullopt also when the truth extent on that axis < min_extent_m
  std::optional<double> extent_ratio_y;
  std::optional<double> ate_rmse_m;
  std::optional<double> ate_rmse_sim2_m;
  std::optional<double> drift_per_m;
  std::optional<double> final_error_m;  // e_i of the last pair (start-anchored)
  double truth_extent_x_m = 0.0, truth_extent_y_m = 0.0;
  double odom_extent_x_m = 0.0, odom_extent_y_m = 0.0;  // after the SE(2) rotation
  // Table 4-3 as the thesis measures it ("the area size in robot's head /
  // actual size"): the extent of the robot's remembered boundary points (own
  // frame, rotated into the arena's axes by the SE(2) fit) over the arena's
  // width / height. Filled by AddHeadExtent; nullopt without a fit or with
  // fewer than 2 boundary points.
  size_t head_points = 0;
  std::optional<double> head_extent_ratio_x;
  std::optional<double> head_extent_ratio_y;
  double truth_path_m = 0.0;  // path length of the associated truth positions
  double odom_path_m = 0.0;   // path length of the associated odometry positions
  std::vector<AlignedPair> aligned;  // every pair (empty unless status == kOk)
};

// Associates and fits. `odom` and `truth` are time-sorted tracks on the trial
// time axis (PoseTrack::Sort()); truth holds only valid (non-occluded) poses.
RobotAlignment AlignRobot(const std::string& robot_id, const PoseTrack& odom, const PoseTrack& truth,
                          const AlignmentOptions& options);

// Sets alignment->head_* from the robot's remembered boundary points
// (odom frame) and the arena's size along the mocap axes, metres.
struct OdomPoint {
  double x_m = 0.0, y_m = 0.0;
};
void AddHeadExtent(const std::vector<OdomPoint>& boundary_points_odom, double arena_width_m, double arena_height_m,
                   RobotAlignment* alignment);

}  // namespace swarm::analysis
