#pragma once
// The SLAM's map: keyframes (a frame with its pose) and map points (a position, a
// representative descriptor, the keyframe features that observe it), with covisibility
// (keyframes weighted by the points they share) derived from the observations.
//
// Ids are indices and never reused: an erased keyframe or point is marked bad and stays in
// storage, so that ids held elsewhere (a frame's reference keyframe, the trajectory) stay valid.
// Every iteration runs in id order, so the same input gives the same map, bit for bit.
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "estimation/slam/frame.hpp"

namespace dronebee::estimation::slam {

struct KeyFrame {
  int id = -1;
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();  // world -> camera
  Frame frame;                                             // frame.points: the map point each feature observes
  bool bad = false;
  Eigen::Vector3d centre() const { return T_cw.inverse().translation(); }
};

struct MapPoint {
  int id = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, m
  Descriptor descriptor;
  std::map<int, int> observations;  // keyframe id -> feature index in it
  int first_keyframe = -1;          // the keyframe that made it
  int visible = 1, found = 1;       // frames it projected into / was matched in
  int level = 0;                    // pyramid level and distance where it was made (scale prediction)
  double distance = 1.0;
  bool bad = false;
  double foundRatio() const { return static_cast<double>(found) / visible; }
};

class Map {
 public:
  /// Adds a keyframe (its frame.points are taken as they are: call addObservation for each, or
  /// pass them -1) and returns its id.
  int addKeyFrame(const Eigen::Isometry3d& T_cw, Frame frame);
  /// A new point seen by feature `feature` of keyframe `kf`; returns its id.
  int addPoint(const Eigen::Vector3d& position, int kf, int feature);
  /// Feature `feature` of keyframe `kf` observes `point` (replaces what the feature observed).
  void addObservation(int point, int kf, int feature);
  /// Keyframe `kf` no longer observes `point`; a point left unobserved is bad.
  void eraseObservation(int point, int kf);
  void erasePoint(int point);
  void eraseKeyFrame(int kf);
  /// The descriptor of the point's observations nearest (median Hamming) to all the others.
  void updateDescriptor(int point);

  /// Good keyframes sharing at least `min_shared` good points with `kf`, most shared first (ties:
  /// lower id first), `kf` itself left out.
  std::vector<std::pair<int, int>> covisible(int kf, int min_shared = 1) const;
  /// Good points observed by `kf` (feature order) with at least `min_observations` observations.
  std::vector<int> pointsOf(int kf, int min_observations = 1) const;

  KeyFrame& keyFrame(int id) { return keyframes_[static_cast<std::size_t>(id)]; }
  const KeyFrame& keyFrame(int id) const { return keyframes_[static_cast<std::size_t>(id)]; }
  MapPoint& point(int id) { return points_[static_cast<std::size_t>(id)]; }
  const MapPoint& point(int id) const { return points_[static_cast<std::size_t>(id)]; }
  int keyFrameCount() const { return static_cast<int>(keyframes_.size()); }  // good and bad
  int pointCount() const { return static_cast<int>(points_.size()); }
  int goodKeyFrameCount() const;
  int goodPointCount() const;
  bool empty() const { return keyframes_.empty(); }
  void clear();

 private:
  std::vector<KeyFrame> keyframes_;
  std::vector<MapPoint> points_;
};

}  // namespace dronebee::estimation::slam
