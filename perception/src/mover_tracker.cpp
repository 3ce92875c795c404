#include "perception/mover_tracker.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>

namespace cp::perception {

MoverTracker::MoverTracker(const MoverVisionParams& params) : params_(params) {}

Eigen::Vector4d MoverTracker::predict(const Track& track, double t, Eigen::Matrix4d* P) const {
  const double dt = std::max(0.0, t - track.stamp);
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  if (P) {
    // White acceleration noise, per axis: [dt^4/4, dt^3/2; dt^3/2, dt^2] q.
    const double q = params_.accel_sigma * params_.accel_sigma;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    for (int a = 0; a < 2; ++a) {
      Q(a, a) = 0.25 * dt * dt * dt * dt * q;
      Q(a, a + 2) = Q(a + 2, a) = 0.5 * dt * dt * dt * q;
      Q(a + 2, a + 2) = dt * dt * q;
    }
    *P = F * track.P * F.transpose() + Q;
  }
  return F * track.x;
}

void MoverTracker::update(const std::vector<MoverBlob>& blobs, double stamp, const Eigen::Vector3d& camera) {
  // Each blob's disc as the track it would join would see it (its heading
  // when it walks), so the assignment and the filter use the same centre.
  struct Candidate {
    std::size_t track, blob;
    double distance;
  };
  std::vector<Candidate> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const Eigen::Vector4d x = predict(tracks_[t], stamp, nullptr);
    for (std::size_t b = 0; b < blobs.size(); ++b) {
      const auto disc = moverDisc(blobs[b], camera, tracks_[t].heading, params_);
      if (!disc) continue;
      const double d = (disc->first - Vec2(x(0), x(1))).norm();
      if (d <= params_.gate) pairs.push_back({t, b, d});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  std::vector<bool> track_used(tracks_.size(), false), blob_used(blobs.size(), false);
  const double r = params_.position_sigma * params_.position_sigma;
  for (const Candidate& c : pairs) {
    if (track_used[c.track] || blob_used[c.blob]) continue;
    track_used[c.track] = blob_used[c.blob] = true;
    Track& tr = tracks_[c.track];
    const auto disc = moverDisc(blobs[c.blob], camera, tr.heading, params_);
    Eigen::Matrix4d P;
    const Eigen::Vector4d x = predict(tr, stamp, &P);
    const Eigen::Vector2d z(disc->first.x(), disc->first.y());
    const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + r * Eigen::Matrix2d::Identity();
    const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
    tr.x = x + K * (z - x.head<2>());
    tr.P = (Eigen::Matrix4d::Identity() - K * Eigen::Matrix<double, 2, 4>::Identity()) * P;
    tr.stamp = stamp;
    ++tr.hits;
    // The radius settles over frames (the blob's outline flickers).
    tr.radius = tr.hits == 1 ? disc->second : 0.8 * tr.radius + 0.2 * disc->second;
    const Vec2 v(tr.x(2), tr.x(3));
    if (tr.hits >= static_cast<int>(params_.confirm_frames) && v.norm() > params_.walking_speed) tr.heading = v.normalized();
  }
  // Unseen too long: dropped.
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp - t.stamp > params_.drop_after; }),
                tracks_.end());
  for (std::size_t b = 0; b < blobs.size(); ++b) {
    if (blob_used[b]) continue;
    Track t;
    t.id = next_id_++;
    t.x << blobs[b].position.x(), blobs[b].position.y(), 0.0, 0.0;
    // Position as measured; velocity unknown (a person walks at up to 1.4 m/s).
    t.P = Eigen::Vector4d(r, r, 1.0, 1.0).asDiagonal();
    t.stamp = stamp;
    t.radius = blobs[b].radius;
    t.hits = 1;
    tracks_.push_back(t);
  }
}

std::vector<MovingObstacle> MoverTracker::movers() const {
  std::vector<MovingObstacle> out;
  for (const Track& t : tracks_) {
    if (t.hits < static_cast<int>(params_.confirm_frames)) continue;
    MovingObstacle m;
    m.id = t.id;
    m.position = Vec2(t.x(0), t.x(1));
    m.velocity = Vec2(t.x(2), t.x(3));
    m.radius = t.radius;
    m.stamp = t.stamp;
    out.push_back(m);
  }
  return out;
}

}  // namespace cp::perception
