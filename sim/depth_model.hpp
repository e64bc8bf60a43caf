#pragma once
// RealSense D435i-like depth errors applied to a perfect, registered depth map: Gaussian noise with
// sigma = coeff * z^2 (stereo depth error grows with the square of range), invalid pixels nearer
// than min_depth or farther than max_depth, and at depth discontinuities either dropped pixels or
// "flying pixels" mixing foreground and background, plus sparse random dropouts. 0 = invalid.
#include <vector>

#include "description/sensor_params.hpp"
#include "sim/random.hpp"

namespace dronebee::sim {

/// sigma_z (m) of the model at depth z (m).
inline double depthSigma(const description::DepthNoiseParams& p, double z) {
  return p.coeff * z * z;
}

/// `truth`: row-major optical-axis depth (m), +inf or <= 0 where nothing was hit.
std::vector<float> applyDepthNoise(const std::vector<float>& truth, int width, int height,
                                   const description::DepthNoiseParams& params, PixelNoise& noise);

}  // namespace dronebee::sim
