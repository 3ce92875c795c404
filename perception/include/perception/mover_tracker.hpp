#pragma once
// The movers the overhead camera sees, tracked over its frames: one
// constant-velocity Kalman filter per track (position and velocity; white
// acceleration noise `accel_sigma`), each frame's blobs assigned nearest
// first within `gate` of a track's prediction, a blob left over starts a
// track. A track is reported once `confirm_frames` frames showed it (a blob
// of pixel noise or a passing flicker never is) and dropped `drop_after`
// without its blob. A walking track's heading orients the person's shape
// when its blob is turned into a disc (mover_detector.hpp, moverDisc).
// Everything is stamped with the frame's capture time: the collision
// monitor predicts a mover from there, so the camera's latency counts.
#include <Eigen/Core>

#include <optional>
#include <vector>

#include "core/moving_obstacles.hpp"
#include "perception/mover_detector.hpp"

namespace cp::perception {

class MoverTracker {
 public:
  explicit MoverTracker(const MoverVisionParams& params);

  /// The blobs of one frame captured at `stamp` (s, non-decreasing), seen
  /// from the camera centre `camera`.
  void update(const std::vector<MoverBlob>& blobs, double stamp, const Eigen::Vector3d& camera);

  /// The confirmed tracks: each at its last measurement (`stamp`), with its
  /// velocity and radius.
  std::vector<MovingObstacle> movers() const;
  /// Every track, confirmed or not (tests).
  std::size_t trackCount() const { return tracks_.size(); }

 private:
  struct Track {
    int id = 0;
    Eigen::Vector4d x = Eigen::Vector4d::Zero();  ///< x, y, vx, vy
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
    double stamp = 0.0;   ///< of the last measurement
    double radius = 0.25;
    int hits = 0;
    std::optional<Vec2> heading;  ///< the way it last walked
  };
  /// The track's state predicted to `t` (its covariance in `P`).
  Eigen::Vector4d predict(const Track& track, double t, Eigen::Matrix4d* P) const;

  MoverVisionParams params_;
  std::vector<Track> tracks_;
  int next_id_ = 0;
};

}  // namespace cp::perception
