#pragma once
// Follows one chosen apple during visual servoing: tracking by detection with an appearance and a
// motion model. Each frame the detector's candidates are scored by the similarity of their
// hue-saturation histogram to the target's (Bhattacharyya coefficient) and by their distance from
// where a constant-velocity model puts the target; the best inside the gate is the target. With
// none, the track is lost, the prediction coasts (velocity decaying) and the gate widens frame by
// frame until the apple is found again (re-acquired) anywhere in the image.
#include <array>

#include "services/fruit_detector.hpp"
#include "services/fruit_tracker.hpp"

namespace dronebee::perception {

struct TrackerParams {
  double min_similarity = 0.6;  // Bhattacharyya coefficient an apple must reach
  double gate_radii = 1.5;      // gate: this x the target's pixel radius + gate_min_px
  double gate_min_px = 12.0;
  double gate_growth_px = 8.0;    // the gate widens this much per lost frame
  double max_scale_change = 1.6;  // radius ratio between frames
  double velocity_gain = 0.5;     // alpha of the velocity filter
  double velocity_decay = 0.8;    // per lost frame
  double appearance_rate = 0.1;   // histogram update when matched confidently
};

/// Hue (36 bins of 10 deg) x saturation (4 bins), normalised to sum 1.
using ColorHistogram = std::array<float, 36 * 4>;

/// Histogram of the skin-coloured pixels inside the detection's disc (all disc pixels when none
/// is skin-coloured). Exposed for tests.
ColorHistogram appleHistogram(const services::Image& rgb, const services::FruitDetection& d);
double bhattacharyya(const ColorHistogram& a, const ColorHistogram& b);

class ColorTracker : public services::FruitTracker {
 public:
  /// `detector` gives the candidates each frame (the colour detector, later FFD); it must outlive
  /// the tracker.
  explicit ColorTracker(services::FruitDetector& detector, TrackerParams params = {});

  void start(const services::Image& rgb, const services::FruitDetection& target) override;
  services::TrackResult update(const services::Image& rgb) override;
  void reset() override;

 private:
  services::FruitDetector& detector_;
  TrackerParams params_;
  services::TrackStatus status_ = services::TrackStatus::kIdle;
  services::FruitDetection box_;
  double vx_ = 0, vy_ = 0;  // px per frame
  int frames_lost_ = 0;
  ColorHistogram model_{};
};

}  // namespace dronebee::perception
