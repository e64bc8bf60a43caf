#include "estimation/slam/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "estimation/slam/pose_optimizer.hpp"
#include "estimation/slam/projection_search.hpp"

namespace dronebee::estimation::slam {

const char* toString(TrackingState state) {
  switch (state) {
    case TrackingState::kNotInitialised:
      return "not_initialised";
    case TrackingState::kOk:
      return "ok";
    case TrackingState::kRecentlyLost:
      return "recently_lost";
    case TrackingState::kLost:
      return "lost";
  }
  return "?";
}

Tracker::Tracker(const SlamParams& params, const RectifiedGeometry& camera)
    : params_(params.tracking),
      camera_(camera),
      scale_(params.front_end.pyramid.scale),
      levels_(params.front_end.pyramid.levels) {
  validate(params);
}

void Tracker::keyFrameInserted(const Map& map, int kf) {
  last_kf_ = kf;
  reference_kf_ = kf;
  last_kf_stamp_ = map.keyFrame(kf).frame.stamp;
  if (state_ == TrackingState::kNotInitialised || state_ == TrackingState::kLost) {
    last_T_cw_ = map.keyFrame(kf).T_cw;
    last_ok_stamp_ = last_kf_stamp_;
    state_ = TrackingState::kOk;
  }
}

void Tracker::resetMotion() {
  has_velocity_ = false;
  velocity_ = Eigen::Isometry3d::Identity();
}

std::vector<int> Tracker::localPoints(const Map& map) const {
  std::vector<int> kfs;
  if (reference_kf_ >= 0 && !map.keyFrame(reference_kf_).bad) {
    kfs.push_back(reference_kf_);
    for (const auto& [kf, shared] : map.covisible(reference_kf_)) {
      if (static_cast<int>(kfs.size()) >= params_.local_keyframes) break;
      kfs.push_back(kf);
    }
  }
  if (last_kf_ >= 0 && !map.keyFrame(last_kf_).bad) kfs.push_back(last_kf_);
  if (kfs.empty()) {  // the reference keyframes were culled: the newest good one
    for (int kf = map.keyFrameCount() - 1; kf >= 0; --kf) {
      if (!map.keyFrame(kf).bad) {
        kfs.push_back(kf);
        break;
      }
    }
  }
  std::vector<int> points;
  for (const int kf : kfs)
    for (const int p : map.pointsOf(kf)) points.push_back(p);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

TrackingResult Tracker::track(Frame& frame, Map& map, const std::optional<Eigen::Matrix3d>& rotation_cur_prev) {
  TrackingResult result;
  Eigen::Isometry3d motion = has_velocity_ ? velocity_ : Eigen::Isometry3d::Identity();
  if (rotation_cur_prev) motion.linear() = *rotation_cur_prev;
  const Eigen::Isometry3d predicted = motion * last_T_cw_;

  const std::vector<int> local = localPoints(map);
  frame.points.assign(frame.size(), -1);
  const FeatureGrid grid(frame, camera_.width, camera_.height);
  ProjectionSearchParams search{params_.search_radius, params_.max_hamming, params_.ratio, scale_, levels_};
  // After a lost frame the prediction is worse: start wider.
  if (state_ == TrackingState::kRecentlyLost) search.radius *= 2.0;
  auto observations = [&](std::vector<PoseObservationInput>& obs, std::vector<std::size_t>& feature_of) {
    obs.clear();
    feature_of.clear();
    for (std::size_t i = 0; i < frame.size(); ++i) {
      if (frame.points[i] < 0) continue;
      const Feature& f = frame.features.features[i];
      PoseObservationInput o;
      o.point_world = map.point(frame.points[i]).position;
      o.u = f.x;
      o.v = f.y;
      o.u_right = frame.hasStereo(i) ? frame.right_x[i] : -1.0;
      o.sigma = params_.pixel_sigma * std::pow(scale_, f.level);
      obs.push_back(o);
      feature_of.push_back(i);
    }
  };
  std::vector<PoseObservationInput> obs;
  std::vector<std::size_t> feature_of;
  PoseOptimizerResult opt;
  opt.T_cw = predicted;
  auto optimiseFrom = [&](const Eigen::Isometry3d& start) {
    observations(obs, feature_of);
    result.matches = static_cast<int>(obs.size());
    if (obs.size() < 3) {
      opt = PoseOptimizerResult{};
      opt.T_cw = start;
      return;
    }
    opt = optimizePose(camera_, obs, start);
    for (std::size_t k = 0; k < obs.size(); ++k)
      if (!opt.inlier[k]) frame.points[feature_of[k]] = -1;
  };

  for (int attempt = 0; attempt < 3; ++attempt) {
    frame.points.assign(frame.size(), -1);
    searchByProjection(map, local, predicted, camera_, grid, frame, search);
    optimiseFrom(predicted);
    if (opt.inliers >= params_.min_inliers) break;
    search.radius *= 2.0;
  }
  if (opt.inliers >= params_.min_inliers) {
    ProjectionSearchParams fine = search;
    fine.radius = params_.refine_radius;
    searchByProjection(map, local, opt.T_cw, camera_, grid, frame, fine);
    optimiseFrom(opt.T_cw);
  }
  result.inliers = opt.inliers;

  if (opt.inliers >= params_.min_inliers) {
    result.state = TrackingState::kOk;
    result.T_cw = opt.T_cw;
    result.covariance = opt.covariance;
    result.covariance_ok = opt.covariance_ok;
    velocity_ = opt.T_cw * last_T_cw_.inverse();
    has_velocity_ = true;
    last_T_cw_ = opt.T_cw;
    last_ok_stamp_ = frame.stamp;
  } else {
    frame.points.assign(frame.size(), -1);
    result.inliers = 0;
    const double untracked_s = 1e-9 * static_cast<double>(frame.stamp - last_ok_stamp_);
    result.state = untracked_s < params_.recently_lost_s ? TrackingState::kRecentlyLost : TrackingState::kLost;
    result.T_cw = predicted;  // coasting on the motion model
    last_T_cw_ = predicted;
  }
  state_ = result.state;

  // What each local point did in this frame, for the culling of points rarely found.
  std::vector<bool> matched(static_cast<std::size_t>(map.pointCount()), false);
  for (const int p : frame.points)
    if (p >= 0) matched[static_cast<std::size_t>(p)] = true;
  if (result.state == TrackingState::kOk) {
    for (const int id : local) {
      MapPoint& p = map.point(id);
      double u, v, ur;
      if (!projectStereo(camera_, result.T_cw * p.position, u, v, ur)) continue;
      if (u < 0 || v < 0 || u > camera_.width - 1 || v > camera_.height - 1) continue;
      ++p.visible;
      if (matched[static_cast<std::size_t>(id)]) ++p.found;
    }
    // The reference keyframe: the one that sees most of the frame's matched points.
    std::map<int, int> shared;
    for (const int p : frame.points)
      if (p >= 0)
        for (const auto& [kf, feature] : map.point(p).observations) ++shared[kf];
    int best = -1;
    for (const auto& [kf, n] : shared)
      if (!map.keyFrame(kf).bad && (best < 0 || n > shared[best])) best = kf;
    if (best >= 0) reference_kf_ = best;
    const int min_obs = map.goodKeyFrameCount() > 2 ? 2 : 1;
    const double ref_points = static_cast<double>(map.pointsOf(reference_kf_, min_obs).size());
    const double since_kf_s = 1e-9 * static_cast<double>(frame.stamp - last_kf_stamp_);
    result.needs_keyframe = result.inliers < params_.kf_ratio * ref_points || result.inliers < params_.kf_min_inliers ||
                            since_kf_s >= params_.kf_max_interval_s;
  }
  result.reference_keyframe = reference_kf_;
  return result;
}

}  // namespace dronebee::estimation::slam
