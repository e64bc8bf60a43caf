#include "perception/perception_pipeline.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace dronebee::perception {

PerceptionPipeline::PerceptionPipeline(services::FruitDetector& detector, services::FruitTracker& tracker,
                                       perception::DepthCentroid centroid, services::FruitMap& map,
                                       PerceptionPipelineParams params)
    : detector_(detector), tracker_(tracker), centroid_(std::move(centroid)), map_(map), params_(std::move(params)) {}

void PerceptionPipeline::setMapping(bool on) {
  if (on && !mapping_) status_.frames = 0;
  mapping_ = on;
}

bool PerceptionPipeline::track(int id) {
  if (!map_.instance(id)) return false;
  tracked_id_ = id;
  track_started_ = false;
  seen_this_frame_ = false;
  frames_lost_ = 0;
  tracker_.reset();
  return true;
}

void PerceptionPipeline::stopTracking() {
  tracked_id_ = -1;
  track_started_ = false;
  tracker_.reset();
}

services::TargetEstimate PerceptionPipeline::target() const {
  services::TargetEstimate t;
  if (tracked_id_ < 0) return t;
  const auto inst = map_.instance(tracked_id_);
  if (!inst) return t;
  t.stamp = inst->last_seen;
  t.position = inst->position;
  t.radius = inst->radius;
  t.source = seen_this_frame_ ? services::TargetSource::kTrack : services::TargetSource::kMap;
  t.frames_lost = frames_lost_;
  return t;
}

bool PerceptionPipeline::projectTarget(const services::Pose& body, double& u, double& v) const {
  const auto inst = map_.instance(tracked_id_);
  if (!inst) return false;
  const services::Pose cam = centroid_.mount().cameraPose(body);
  const Eigen::Vector3d p = cam.orientation.conjugate() * (inst->position - cam.position);
  if (p.z() <= 0.05) return false;
  const auto& k = centroid_.mount().intrinsics;
  u = k.fx * p.x() / p.z() + k.cx;
  v = k.fy * p.y() / p.z() + k.cy;
  return u >= 0 && v >= 0 && u < k.width && v < k.height;
}

void PerceptionPipeline::startTrackIfVisible(const services::RgbdFrame& frame, const services::Pose& body,
                                             const std::vector<services::FruitDetection>& detections) {
  double u = 0, v = 0;
  if (!projectTarget(body, u, v)) return;
  const services::FruitDetection* best = nullptr;
  double best_d = params_.acquire_gate_px;
  for (const auto& d : detections) {
    const double cx = d.radius_px > 0 ? d.center_x : 0.5 * (d.x_min + d.x_max);
    const double cy = d.radius_px > 0 ? d.center_y : 0.5 * (d.y_min + d.y_max);
    const double dist = std::hypot(cx - u, cy - v);
    if (dist < best_d) {
      best_d = dist;
      best = &d;
    }
  }
  if (!best) return;
  tracker_.start(frame.color, *best);
  track_started_ = true;
  seen_this_frame_ = true;
}

void PerceptionPipeline::onFrame(const services::RgbdFrame& frame, const services::Pose& body,
                                 const Eigen::Matrix<double, 6, 6>& pose_covariance) {
  if (!active()) return;
  ++status_.frames;
  status_.last_frame = frame.color.stamp;
  std::vector<services::FruitDetection> detections;
  for (auto& d : detector_.detect(frame.color))
    if (d.confidence >= params_.min_confidence) detections.push_back(d);
  status_.detections_last_frame = static_cast<int>(detections.size());

  if (tracked_id_ >= 0) {
    seen_this_frame_ = false;
    if (!track_started_) {
      startTrackIfVisible(frame, body, detections);
    } else {
      const services::TrackResult r = tracker_.update(frame.color);
      seen_this_frame_ = r.status == services::TrackStatus::kTracking || r.status == services::TrackStatus::kReacquired;
      frames_lost_ = seen_this_frame_ ? 0 : r.frames_lost;
      // The tracked box is fused even when mapping is off, so the target keeps being refined.
      if (seen_this_frame_ && !mapping_)
        if (auto c = centroid_.compute(frame, r.box, body, &pose_covariance))
          map_.update({c->observation}, frame.color.stamp);
    }
    if (!seen_this_frame_ && !track_started_) ++frames_lost_;
  }
  if (mapping_) {
    const Eigen::Vector3d jaw = body.position + body.orientation * params_.jaw_center_body;
    std::vector<services::FruitObservation> obs;
    obs.reserve(detections.size());
    for (const auto& d : detections)
      if (auto c = centroid_.compute(frame, d, body, &pose_covariance))
        if ((c->observation.position - jaw).norm() > params_.jaw_exclusion_radius) obs.push_back(c->observation);
    map_.update(obs, frame.color.stamp);
    if (params_.occupancy_every > 0 && status_.frames % params_.occupancy_every == 1)
      map_.integrateDepth(frame.depth, centroid_.mount().intrinsics, centroid_.mount().cameraPose(body));
  }
}

}  // namespace dronebee::perception
