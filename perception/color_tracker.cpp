#include "perception/color_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "perception/apple_color.hpp"
#include "perception/color_apple_detector.hpp"

namespace dronebee::perception {

using services::FruitDetection;
using services::TrackResult;
using services::TrackStatus;

namespace {

int histogramBin(int r, int g, int b) {
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const double c = mx - mn;
  double hue = 0;
  if (c > 0) {
    if (mx == r)
      hue = std::fmod((g - b) / c + 6.0, 6.0);
    else if (mx == g)
      hue = (b - r) / c + 2.0;
    else
      hue = (r - g) / c + 4.0;
  }
  const double sat = mx > 0 ? c / mx : 0.0;
  const int hb = std::min(35, static_cast<int>(hue * 6.0));  // 60 deg per unit, 10 deg per bin
  const int sb = std::min(3, static_cast<int>(sat * 4.0));
  return hb * 4 + sb;
}

FruitDetection shifted(const FruitDetection& d, double dx, double dy) {
  FruitDetection o = d;
  const int ix = static_cast<int>(std::lround(dx)), iy = static_cast<int>(std::lround(dy));
  o.x_min += ix;
  o.x_max += ix;
  o.y_min += iy;
  o.y_max += iy;
  o.center_x += dx;
  o.center_y += dy;
  return o;
}

double radiusOf(const FruitDetection& d) {
  return d.radius_px > 0 ? d.radius_px : 0.5 * std::max(d.width(), d.height());
}

}  // namespace

ColorHistogram appleHistogram(const services::Image& rgb, const FruitDetection& d) {
  requireRgb(rgb, "appleHistogram");
  ColorHistogram skin{}, all{};
  const AppleColorParams colour;
  const double r = radiusOf(d);
  const double cx = d.radius_px > 0 ? d.center_x : 0.5 * (d.x_min + d.x_max);
  const double cy = d.radius_px > 0 ? d.center_y : 0.5 * (d.y_min + d.y_max);
  float n_skin = 0, n_all = 0;
  for (int y = std::max(0, d.y_min); y <= std::min(rgb.height - 1, d.y_max); ++y) {
    for (int x = std::max(0, d.x_min); x <= std::min(rgb.width - 1, d.x_max); ++x) {
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > r * r) continue;
      const std::uint8_t* p = &rgb.data[static_cast<std::size_t>(3 * (y * rgb.width + x))];
      const int bin = histogramBin(p[0], p[1], p[2]);
      all[static_cast<std::size_t>(bin)] += 1;
      ++n_all;
      if (classifySkin(p[0], p[1], p[2], colour) != SkinClass::kNone) {
        skin[static_cast<std::size_t>(bin)] += 1;
        ++n_skin;
      }
    }
  }
  ColorHistogram& h = n_skin > 0 ? skin : all;
  const float n = n_skin > 0 ? n_skin : std::max(n_all, 1.0f);
  for (float& v : h) v /= n;
  return h;
}

double bhattacharyya(const ColorHistogram& a, const ColorHistogram& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::sqrt(static_cast<double>(a[i]) * b[i]);
  return std::min(1.0, s);
}

ColorTracker::ColorTracker(services::FruitDetector& detector, TrackerParams params)
    : detector_(detector), params_(params) {}

void ColorTracker::start(const services::Image& rgb, const FruitDetection& target) {
  model_ = appleHistogram(rgb, target);
  box_ = target;
  if (box_.radius_px <= 0) {
    box_.radius_px = radiusOf(target);
    box_.center_x = 0.5 * (target.x_min + target.x_max);
    box_.center_y = 0.5 * (target.y_min + target.y_max);
  }
  vx_ = vy_ = 0;
  frames_lost_ = 0;
  status_ = TrackStatus::kTracking;
}

void ColorTracker::reset() {
  status_ = TrackStatus::kIdle;
  frames_lost_ = 0;
  vx_ = vy_ = 0;
}

TrackResult ColorTracker::update(const services::Image& rgb) {
  TrackResult res;
  if (status_ == TrackStatus::kIdle) return res;
  const FruitDetection predicted = shifted(box_, vx_, vy_);
  const double r = radiusOf(box_);
  const double gate = params_.gate_radii * r + params_.gate_min_px + params_.gate_growth_px * frames_lost_;
  const double sigma = 0.5 * gate;
  double best_score = 0, best_sim = 0;
  const FruitDetection* best = nullptr;
  const std::vector<FruitDetection> candidates = detector_.detect(rgb);
  for (const FruitDetection& c : candidates) {
    const double dx = c.center_x - predicted.center_x, dy = c.center_y - predicted.center_y;
    const double dist = std::hypot(dx, dy);
    if (dist > gate) continue;
    const double scale = radiusOf(c) / r;
    if (scale > params_.max_scale_change || scale < 1.0 / params_.max_scale_change) continue;
    const double sim = bhattacharyya(model_, appleHistogram(rgb, c));
    if (sim < params_.min_similarity) continue;
    const double score = sim * std::exp(-0.5 * dist * dist / (sigma * sigma));
    if (score > best_score) {
      best_score = score;
      best_sim = sim;
      best = &c;
    }
  }
  if (!best) {
    ++frames_lost_;
    vx_ *= params_.velocity_decay;
    vy_ *= params_.velocity_decay;
    box_ = predicted;
    status_ = TrackStatus::kLost;
    res.status = status_;
    res.box = box_;
    res.frames_lost = frames_lost_;
    return res;
  }
  const bool was_lost = status_ == TrackStatus::kLost;
  // Velocity from the measured displacement (per frame; after a loss, spread over the gap).
  const double steps = static_cast<double>(frames_lost_ + 1);
  const double mvx = (best->center_x - box_.center_x + vx_ * frames_lost_) / steps;
  const double mvy = (best->center_y - box_.center_y + vy_ * frames_lost_) / steps;
  vx_ += params_.velocity_gain * (mvx - vx_);
  vy_ += params_.velocity_gain * (mvy - vy_);
  if (was_lost) vx_ = vy_ = 0;  // after a gap the old velocity means little
  if (best_sim > 0.8) {
    const ColorHistogram now = appleHistogram(rgb, *best);
    for (std::size_t i = 0; i < model_.size(); ++i) {
      model_[i] += static_cast<float>(params_.appearance_rate) * (now[i] - model_[i]);
    }
  }
  box_ = *best;
  frames_lost_ = 0;
  status_ = was_lost ? TrackStatus::kReacquired : TrackStatus::kTracking;
  res.status = status_;
  res.box = box_;
  res.similarity = best_sim;
  if (status_ == TrackStatus::kReacquired) status_ = TrackStatus::kTracking;
  return res;
}

}  // namespace dronebee::perception
