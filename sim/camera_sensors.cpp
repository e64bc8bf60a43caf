#include "sim/camera_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/camera_model.hpp"
#include "sim/depth_model.hpp"

namespace dronebee::sim {

namespace {

bool hasDistortion(const services::CameraIntrinsics& k) {
  return k.k1 != 0 || k.k2 != 0 || k.p1 != 0 || k.p2 != 0 || k.k3 != 0;
}

/// Inverse of distortNormalised by fixed-point iteration (as OpenCV's undistortPoints does).
Eigen::Vector2d undistortNormalised(const services::CameraIntrinsics& k, const Eigen::Vector2d& xd) {
  Eigen::Vector2d x = xd;
  for (int i = 0; i < 30; ++i) x += xd - distortNormalised(k, x);
  return x;
}

/// Display gamma (1/2.2) as a table: linear 0..1 in 4096 steps -> 0..255.
const std::vector<float>& gammaTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(4097);
    for (int i = 0; i <= 4096; ++i)
      t[static_cast<std::size_t>(i)] = static_cast<float>(255.0 * std::pow(i / 4096.0, 1.0 / 2.2));
    return t;
  }();
  return table;
}

/// Linear 0..1 -> display byte (gamma table) plus additive noise in DN, rounded to nearest.
inline std::uint8_t toByte(const float* gamma, float linear, float noise) {
  // min/max (not branches): NaN-free inputs, rounds half up like the table index.
  const float l = std::min(std::max(linear, 0.0f), 1.0f);
  // NOLINTNEXTLINE(bugprone-incorrect-roundings): l >= 0, where +0.5 and truncation round half up
  const float g = std::min(std::max(gamma[static_cast<int>(l * 4096.0f + 0.5f)] + noise, 0.0f), 255.0f);
  return static_cast<std::uint8_t>(static_cast<int>(g + 0.5f));  // NOLINT(bugprone-incorrect-roundings): g >= 0
}

}  // namespace

struct CameraSensors::Channel {
  description::CameraParams params;
  PinholeView canvas;
  bool distorted = false;
  std::vector<float> map_x, map_y;  // output pixel -> canvas pixel
  RenderBuffers buffers;
  PixelNoise noise;

  Channel(const description::CameraParams& p, std::uint64_t seed, const char* stream) : params(p), noise(seed, stream) {
    const services::CameraIntrinsics& k = p.intrinsics;
    distorted = hasDistortion(k);
    canvas = PinholeView{k.fx, k.fy, k.cx, k.cy, k.width, k.height};
    if (!distorted) return;
    const std::size_t n = static_cast<std::size_t>(k.width * k.height);
    map_x.resize(n);
    map_y.resize(n);
    double u0 = 1e18, u1 = -1e18, v0 = 1e18, v1 = -1e18;
    for (int y = 0; y < k.height; ++y) {
      for (int x = 0; x < k.width; ++x) {
        const Eigen::Vector2d xu = undistortNormalised(k, Eigen::Vector2d((x - k.cx) / k.fx, (y - k.cy) / k.fy));
        const double u = k.fx * xu.x() + k.cx, v = k.fy * xu.y() + k.cy;
        map_x[static_cast<std::size_t>(y * k.width + x)] = static_cast<float>(u);
        map_y[static_cast<std::size_t>(y * k.width + x)] = static_cast<float>(v);
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
    }
    // Canvas: same focal length, shifted so that it spans every ideal coordinate (+1 px margin).
    const double ox = std::floor(u0) - 1, oy = std::floor(v0) - 1;
    canvas.cx = k.cx - ox;
    canvas.cy = k.cy - oy;
    canvas.width = static_cast<int>(std::ceil(u1) - ox) + 2;
    canvas.height = static_cast<int>(std::ceil(v1) - oy) + 2;
    for (float& m : map_x) m -= static_cast<float>(ox);
    for (float& m : map_y) m -= static_cast<float>(oy);
    makeTaps();
  }

  /// Bilinear taps through the lens map, made once the canvas size is known: top-left canvas
  /// index (x clamped to [0, w - 2], y to [0, h - 2]) and the weights of the right/lower texels.
  struct Tap {
    std::int32_t index;
    float ax, ay;
  };
  std::vector<Tap> taps;
  std::vector<float> noise_buffer;  // per-frame pixel noise, DN
  std::vector<std::int32_t> nearest_index;
  void makeTaps() {
    const std::size_t n = map_x.size();
    taps.resize(n);
    nearest_index.resize(n);
    const int w = canvas.width, h = canvas.height;
    for (std::size_t i = 0; i < n; ++i) {
      const float fx = map_x[i], fy = map_y[i];
      int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
      float ax = fx - static_cast<float>(x), ay = fy - static_cast<float>(y);
      // Same as clamping each of the four texels to the canvas.
      if (x < 0) {
        x = 0;
        ax = 0;
      }
      if (x > w - 2) {
        ax = x >= w - 1 ? 1.0f : ax;
        x = w - 2;
      }
      if (y < 0) {
        y = 0;
        ay = 0;
      }
      if (y > h - 2) {
        ay = y >= h - 1 ? 1.0f : ay;
        y = h - 2;
      }
      taps[i] = Tap{y * w + x, ax, ay};
      const int nx = std::clamp(static_cast<int>(std::lround(fx)), 0, w - 1);
      const int ny = std::clamp(static_cast<int>(std::lround(fy)), 0, h - 1);
      nearest_index[i] = ny * w + nx;
    }
  }
  /// Colour at output pixel i (bilinear through the lens map).
  Eigen::Vector3f color(std::size_t i) const {
    if (!distorted) return buffers.color[i];
    const Tap& t = taps[i];
    const Eigen::Vector3f* c = buffers.color.data() + t.index;
    const int w = buffers.width;
    return (c[0] * (1 - t.ax) + c[1] * t.ax) * (1 - t.ay) + (c[w] * (1 - t.ax) + c[w + 1] * t.ax) * t.ay;
  }
  /// Luma at output pixel i (grey rendering).
  float luma(std::size_t i) const {
    if (!distorted) return buffers.luma[i];
    const Tap& t = taps[i];
    const float* c = buffers.luma.data() + t.index;
    const int w = buffers.width;
    return (c[0] * (1 - t.ax) + c[1] * t.ax) * (1 - t.ay) + (c[w] * (1 - t.ax) + c[w + 1] * t.ax) * t.ay;
  }
  /// Canvas index nearest to output pixel i (depth and labels are not blended).
  std::size_t nearest(std::size_t i) const { return distorted ? static_cast<std::size_t>(nearest_index[i]) : i; }
};

CameraSensors::CameraSensors(const description::SensorParams& params, const World& world, std::uint64_t seed)
    : renderer_(std::make_unique<Renderer>(world, seed)),
      params_(params),
      world_(world),
      depth_noise_(seed, "rgbd.depth") {
  channels_.push_back(std::make_unique<Channel>(params.stereo.cam0, seed, "cam0"));
  channels_.push_back(std::make_unique<Channel>(params.stereo.cam1, seed, "cam1"));
  channels_.push_back(std::make_unique<Channel>(params.rgbd.color, seed, "rgbd.color"));
}

CameraSensors::~CameraSensors() = default;

services::Image CameraSensors::renderGrey(int camera_index, const services::Pose& body, bt::Nanoseconds stamp) {
  Channel& ch = *channels_.at(static_cast<std::size_t>(camera_index));
  renderer().render(cameraPose(body, ch.params), ch.canvas, ch.buffers, RenderMode::kGrey,
                    partsAt(body, params_.stereo.draw_vehicle));
  services::Image img;
  img.stamp = stamp;
  img.width = ch.params.intrinsics.width;
  img.height = ch.params.intrinsics.height;
  img.channels = 1;
  img.data.resize(static_cast<std::size_t>(img.width * img.height));
  const std::size_t n = img.data.size();
  ch.noise_buffer.resize(n);
  ch.noise.gaussians(ch.noise_buffer.data(), n, static_cast<float>(ch.params.read_noise));
  // Local pointers only: the byte stores below may alias anything else.
  const float* noise = ch.noise_buffer.data();
  const float* gamma = gammaTable().data();
  const float* luma = ch.buffers.luma.data();
  std::uint8_t* out = img.data.data();
  if (!ch.distorted) {
    for (std::size_t i = 0; i < n; ++i) out[i] = toByte(gamma, luma[i], noise[i]);
  } else {
    const Channel::Tap* taps = ch.taps.data();
    const std::size_t w = static_cast<std::size_t>(ch.buffers.width);
    for (std::size_t i = 0; i < n; ++i) {
      const Channel::Tap t = taps[i];
      const float* c = luma + t.index;
      const float v = (c[0] * (1 - t.ax) + c[1] * t.ax) * (1 - t.ay) + (c[w] * (1 - t.ax) + c[w + 1] * t.ax) * t.ay;
      out[i] = toByte(gamma, v, noise[i]);
    }
  }
  return img;
}

LabelledRgbdFrame CameraSensors::renderRgbd(const services::Pose& body, bt::Nanoseconds stamp, bool labels) {
  Channel& ch = *channels_[2];
  const CameraPose pose = cameraPose(body, ch.params);
  renderer().render(pose, ch.canvas, ch.buffers, RenderMode::kColor, partsAt(body, params_.rgbd.draw_vehicle));
  const int w = ch.params.intrinsics.width, h = ch.params.intrinsics.height;
  const std::size_t n = static_cast<std::size_t>(w * h);
  LabelledRgbdFrame f;
  f.color.stamp = f.depth.stamp = f.labels.stamp = stamp;
  f.color.width = f.depth.width = w;
  f.color.height = f.depth.height = h;
  f.color.channels = 3;
  f.color.data.resize(3 * n);
  std::vector<float> truth(n);
  std::vector<std::uint16_t> mask(n);
  ch.noise_buffer.resize(3 * n);
  ch.noise.gaussians(ch.noise_buffer.data(), 3 * n, static_cast<float>(ch.params.read_noise));
  {
    const float* noise = ch.noise_buffer.data();
    const float* gamma = gammaTable().data();
    std::uint8_t* out = f.color.data.data();
    auto write = [&](std::size_t i, const Eigen::Vector3f& c) {
      out[3 * i] = toByte(gamma, c.x(), noise[3 * i]);
      out[3 * i + 1] = toByte(gamma, c.y(), noise[3 * i + 1]);
      out[3 * i + 2] = toByte(gamma, c.z(), noise[3 * i + 2]);
    };
    if (!ch.distorted) {
      const Eigen::Vector3f* color = ch.buffers.color.data();
      for (std::size_t i = 0; i < n; ++i) write(i, color[i]);
    } else {
      for (std::size_t i = 0; i < n; ++i) write(i, ch.color(i));
    }
    const float* depth = ch.buffers.depth.data();
    const std::uint16_t* label = ch.buffers.label.data();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = ch.nearest(i);
      truth[i] = depth[j];
      mask[i] = label[j];
    }
  }
  f.depth.data = applyDepthNoise(truth, w, h, params_.rgbd.depth, depth_noise_);
  if (!labels) return f;
  f.labels.width = w;
  f.labels.height = h;
  const std::size_t apples = world_.apples().size();
  std::vector<services::AppleBox> boxes(apples);
  for (std::size_t a = 0; a < apples; ++a) {
    boxes[a].id = static_cast<int>(a);
    boxes[a].x_min = w;
    boxes[a].y_min = h;
    boxes[a].x_max = boxes[a].y_max = -1;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint16_t id = mask[static_cast<std::size_t>(y * w + x)];
      if (id == 0 || id > apples) continue;
      services::AppleBox& b = boxes[id - 1u];
      b.x_min = std::min(b.x_min, x);
      b.x_max = std::max(b.x_max, x);
      b.y_min = std::min(b.y_min, y);
      b.y_max = std::max(b.y_max, y);
      ++b.visible_pixels;
    }
  }
  for (std::size_t a = 0; a < apples; ++a) {
    services::AppleBox& b = boxes[a];
    if (b.visible_pixels == 0) continue;
    const int covered = ch.buffers.apple_pixels[a];
    b.visible_fraction = covered > 0 ? std::min(1.0, static_cast<double>(b.visible_pixels) / covered) : 0.0;
    b.center_depth = pose.toCamera(world_.apples()[a].center).z();
    f.labels.boxes.push_back(b);
  }
  f.labels.instance_mask = std::move(mask);
  return f;
}

std::vector<float> CameraSensors::renderTrueDepth(const services::Pose& body) {
  Channel& ch = *channels_[2];
  renderer().render(cameraPose(body, ch.params), ch.canvas, ch.buffers, RenderMode::kColor,
                    partsAt(body, params_.rgbd.draw_vehicle));
  const std::size_t n = static_cast<std::size_t>(ch.params.intrinsics.width * ch.params.intrinsics.height);
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = ch.buffers.depth[ch.nearest(i)];
  return out;
}

void CameraSensors::setVehicleParts(std::vector<PaintedBox> body_frame_parts) {
  vehicle_parts_ = std::move(body_frame_parts);
}

const std::vector<PaintedBox>& CameraSensors::partsAt(const services::Pose& body, bool draw) {
  parts_world_.clear();
  if (!draw) return parts_world_;
  const Eigen::Matrix3d r = body.orientation.toRotationMatrix();
  for (const PaintedBox& b : vehicle_parts_) {
    PaintedBox w = b;
    w.box.center = body.position + r * b.box.center;
    w.box.axes = r * b.box.axes;
    parts_world_.push_back(w);
  }
  return parts_world_;
}

std::vector<PaintedBox> vehicleParts(const description::GripperParams& jaw, double jaw_radius) {
  std::vector<PaintedBox> parts;
  const Eigen::Vector3d c = jaw.jaw_center;
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  const double half_finger = 0.5 * jaw.finger_length;
  const double hub_len = 0.03, hub_size = 0.05, tube = 0.025, finger = 0.010;
  const double hub_x1 = c.x() - half_finger - 0.01, hub_x0 = hub_x1 - hub_len;
  const Eigen::Vector3f carbon(0.05f, 0.05f, 0.055f), hub(0.25f, 0.25f, 0.27f), tip(0.55f, 0.55f, 0.5f);
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double w, double d, const Eigen::Vector3d& dir,
                 const Eigen::Vector3f& color) {
    parts.push_back(PaintedBox{boxAlong(a, b, w, d, dir, BoxMaterial::kAluminium), color});
  };
  // Arm tube from the central frame (0.10 m ahead of the rotor centroid) to the hub.
  add(Eigen::Vector3d(0.10, c.y(), c.z()), Eigen::Vector3d(hub_x0, c.y(), c.z()), tube, tube, Eigen::Vector3d::UnitZ(),
      carbon);
  add(Eigen::Vector3d(hub_x0, c.y(), c.z()), Eigen::Vector3d(hub_x1, c.y(), c.z()), hub_size, hub_size,
      Eigen::Vector3d::UnitZ(), hub);
  for (int k = 0; k < 3; ++k) {
    const double angle = M_PI / 2 + k * 2 * M_PI / 3;  // one finger on top
    const Eigen::Vector3d radial(0, std::cos(angle), std::sin(angle));
    const Eigen::Vector3d off = c + (jaw_radius + 0.5 * finger) * radial;
    // Finger along the jaw axis over the grasp length, and its spoke from the hub.
    add(off - half_finger * ex, off + half_finger * ex, finger, finger, radial, tip);
    add(Eigen::Vector3d(hub_x1, c.y(), c.z()) + 0.5 * hub_size * 0.5 * radial, off - half_finger * ex, finger, finger,
        radial, hub);
  }
  return parts;
}

}  // namespace dronebee::sim
