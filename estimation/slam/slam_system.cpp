#include "estimation/slam/slam_system.hpp"

#include <cmath>
#include <stdexcept>

#include "estimation/slam/front_end.hpp"
#include "estimation/slam/local_mapping.hpp"
#include "estimation/slam/stereo_matcher.hpp"

namespace dronebee::estimation::slam {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

struct FrameRecord {
  std::int64_t stamp = 0;
  TrackingState state = TrackingState::kNotInitialised;
  int reference_kf = -1;                                      // -1: `absolute` holds the pose
  Eigen::Isometry3d T_c_ref = Eigen::Isometry3d::Identity();  // camera <- reference keyframe camera
  Eigen::Isometry3d absolute_T_wc = Eigen::Isometry3d::Identity();
};

}  // namespace

struct SlamSystem::Impl {
  SlamParams params;
  std::unique_ptr<StereoRectifier> rectifier;
  RectifiedGeometry camera;
  std::optional<Eigen::Isometry3d> T_body_camera;  // rectified left camera -> body
  FrontEnd left_front, right_front;
  StereoMatcher matcher;
  Tracker tracker;
  LocalMapping mapping;
  Map map;
  std::vector<StereoMatch> matches;
  std::vector<FrameRecord> records;
  Eigen::Isometry3d T_world_first_camera = Eigen::Isometry3d::Identity();
  // Gyro integration since the last frame.
  Eigen::Matrix3d imu_rotation = Eigen::Matrix3d::Identity();  // R_{b_last b_now}
  std::int64_t last_imu_stamp = -1;
  bool imu_since_frame = false;
  std::int64_t last_stamp = 0;
  bool any_frame = false;

  Impl(const SlamParams& p, const RectifiedGeometry& cam, const std::optional<Eigen::Isometry3d>& body)
      : params(p),
        camera(cam),
        T_body_camera(body),
        left_front(p.front_end, cam.width, cam.height),
        right_front(p.front_end, cam.width, cam.height),
        matcher(p.stereo),
        tracker(p, cam),
        mapping(p, cam) {
    if (body) T_world_first_camera = *body;
  }

  Eigen::Isometry3d output(const Eigen::Isometry3d& T_wc) const {
    return T_body_camera ? T_wc * T_body_camera->inverse() : T_wc;
  }

  Frame makeFrame(std::int64_t stamp, const ImageView& left, const ImageView& right, SlamOutput& out) {
    const FeatureSet& lf = left_front.extract(left);
    const FeatureSet& rf = right_front.extract(right);
    matcher.match(lf, left_front.pyramid(), rf, right_front.pyramid(), matches);
    Frame frame;
    frame.stamp = stamp;
    frame.features = lf;
    frame.right_x.assign(lf.features.size(), -1.0f);
    frame.depth.assign(lf.features.size(), 0.0f);
    frame.points.assign(lf.features.size(), -1);
    for (const StereoMatch& m : matches) {
      if (m.disparity <= 0.0f) continue;  // at infinity: no depth
      const auto i = static_cast<std::size_t>(m.left);
      frame.right_x[i] = m.x_right;
      frame.depth[i] = static_cast<float>(depthFromDisparity(camera.fx, camera.baseline, m.disparity));
    }
    out.features = static_cast<int>(lf.features.size());
    out.stereo_matches = static_cast<int>(matches.size());
    return frame;
  }

  /// A new map whose first keyframe is `frame` at T_wc.
  void startMap(const Frame& frame, const Eigen::Isometry3d& T_wc) {
    // The frames of the map given up keep the poses they had.
    for (FrameRecord& r : records) {
      if (r.reference_kf < 0) continue;
      r.absolute_T_wc = (r.T_c_ref * map.keyFrame(r.reference_kf).T_cw).inverse();
      r.reference_kf = -1;
    }
    map.clear();
    mapping.reset();
    tracker.resetMotion();
    const int kf = mapping.insertKeyFrame(map, frame, T_wc.inverse());
    tracker.keyFrameInserted(map, kf);
  }

  /// Carries the covariance of T_world_camera to T_world_body: the rotation error is the same,
  /// the position error gains the lever arm's.
  Eigen::Matrix<double, 6, 6> outputCovariance(const Eigen::Matrix<double, 6, 6>& c,
                                               const Eigen::Isometry3d& T_wc) const {
    if (!T_body_camera) return c;
    const Eigen::Vector3d arm = T_wc.linear() * T_body_camera->inverse().translation();
    Eigen::Matrix<double, 6, 6> j = Eigen::Matrix<double, 6, 6>::Identity();
    j.block<3, 3>(0, 3) = -skew(arm);
    return j * c * j.transpose();
  }
};

SlamSystem::SlamSystem(const SlamParams& params, const RectifiedGeometry& camera,
                       const std::optional<Eigen::Isometry3d>& T_body_camera)
    : impl_(std::make_unique<Impl>(params, camera, T_body_camera)) {
  if (!(camera.fx > 0 && camera.fy > 0 && camera.baseline > 0 && camera.width > 0 && camera.height > 0))
    throw std::invalid_argument("slam: the rectified camera needs fx, fy, baseline, width and height > 0");
}

namespace {

RectifiedGeometry rectifiedOf(const StereoCalibration& c) {
  return StereoRectifier(c).geometry();
}

}  // namespace

SlamSystem::SlamSystem(const SlamParams& params, const StereoCalibration& calibration,
                       const std::optional<Eigen::Isometry3d>& T_body_cam0) {
  const RectifiedGeometry g = rectifiedOf(calibration);
  std::optional<Eigen::Isometry3d> body;
  if (T_body_cam0) {
    // x_rect = R1 x_raw: the rectified camera sits where the raw one does, turned by R1^T.
    Eigen::Isometry3d raw_rect = Eigen::Isometry3d::Identity();
    raw_rect.linear() =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(g.rectified_from_raw.data()).transpose();
    body = *T_body_cam0 * raw_rect;
  }
  impl_ = std::make_unique<Impl>(params, g, body);
  impl_->rectifier = std::make_unique<StereoRectifier>(calibration);
}

SlamSystem::~SlamSystem() = default;

void SlamSystem::addImu(const services::ImuSample& sample) {
  Impl& s = *impl_;
  if (!s.T_body_camera) return;
  if (s.last_imu_stamp >= 0 && sample.stamp > s.last_imu_stamp) {
    const Eigen::Vector3d angle = sample.gyro * (1e-9 * static_cast<double>(sample.stamp - s.last_imu_stamp));
    if (angle.norm() > 0) s.imu_rotation = s.imu_rotation * Eigen::AngleAxisd(angle.norm(), angle.normalized());
    s.imu_since_frame = true;
  }
  s.last_imu_stamp = sample.stamp;
}

SlamOutput SlamSystem::processFrame(std::int64_t stamp, const ImageView& left, const ImageView& right) {
  Impl& s = *impl_;
  if (s.any_frame && stamp <= s.last_stamp)
    throw std::invalid_argument("slam: frame stamp " + std::to_string(stamp) + " ns is not after the last (" +
                                std::to_string(s.last_stamp) + " ns)");
  SlamOutput out;
  out.stamp = stamp;
  Frame frame;
  if (s.rectifier) {
    s.rectifier->rectify(left, right);
    frame = s.makeFrame(stamp, s.rectifier->left(), s.rectifier->right(), out);
  } else {
    requireSize(left, s.camera.width, s.camera.height, "slam: left");
    requireSize(right, s.camera.width, s.camera.height, "slam: right");
    frame = s.makeFrame(stamp, left, right, out);
  }
  std::optional<Eigen::Matrix3d> rotation;
  if (s.imu_since_frame) {
    const Eigen::Matrix3d r_bc = s.T_body_camera->linear();
    rotation = (r_bc.transpose() * s.imu_rotation * r_bc).transpose();  // R_{c_now c_last}
  }
  s.imu_rotation.setIdentity();
  s.imu_since_frame = false;

  FrameRecord record;
  record.stamp = stamp;
  if (!s.any_frame) {
    s.startMap(frame, s.T_world_first_camera);
    out.state = TrackingState::kOk;
    out.T_world_camera = s.T_world_first_camera;
    out.new_map = out.keyframe = true;
    out.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-12;  // the world's definition
    out.covariance_ok = true;
    record.reference_kf = 0;
  } else {
    TrackingResult t = s.tracker.track(frame, s.map, rotation);
    out.state = t.state;
    out.inliers = t.inliers;
    out.T_world_camera = t.T_cw.inverse();
    out.covariance = t.covariance;
    out.covariance_ok = t.covariance_ok;
    if (t.state == TrackingState::kOk && t.needs_keyframe) {
      const int kf = s.mapping.insertKeyFrame(s.map, frame, t.T_cw);
      s.tracker.keyFrameInserted(s.map, kf);
      out.keyframe = true;
      t.reference_keyframe = kf;
    } else if (t.state == TrackingState::kLost) {
      s.startMap(frame, out.T_world_camera);
      out.new_map = out.keyframe = true;
      t.reference_keyframe = 0;
    }
    record.reference_kf = t.reference_keyframe;
    if (record.reference_kf >= 0)
      record.T_c_ref = out.T_world_camera.inverse() * s.map.keyFrame(record.reference_kf).T_cw.inverse();
  }
  record.state = out.state;
  record.absolute_T_wc = out.T_world_camera;
  if (out.state != TrackingState::kOk) record.reference_kf = -1;  // a coasted pose: not tied to the map
  s.records.push_back(record);
  out.T_world_output = s.output(out.T_world_camera);
  out.covariance = s.outputCovariance(out.covariance, out.T_world_camera);
  out.keyframes = s.map.goodKeyFrameCount();
  out.points = s.map.goodPointCount();
  s.last_stamp = stamp;
  s.any_frame = true;
  return out;
}

std::vector<TrajectoryEntry> SlamSystem::trajectory() const {
  std::vector<TrajectoryEntry> out;
  for (const FrameRecord& r : impl_->records) {
    const Eigen::Isometry3d T_wc =
        r.reference_kf >= 0 ? (r.T_c_ref * impl_->map.keyFrame(r.reference_kf).T_cw).inverse() : r.absolute_T_wc;
    out.push_back(TrajectoryEntry{r.stamp, r.state, impl_->output(T_wc)});
  }
  return out;
}

const Map& SlamSystem::map() const {
  return impl_->map;
}

const RectifiedGeometry& SlamSystem::camera() const {
  return impl_->camera;
}

}  // namespace dronebee::estimation::slam
