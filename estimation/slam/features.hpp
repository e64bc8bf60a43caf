#pragma once
// What the front end gives for one image: keypoints (level-0 pixel coordinates, the pyramid level
// they were found on, orientation, corner score) and their 256-bit descriptors, index for index.
#include <array>
#include <cstdint>
#include <vector>

namespace dronebee::estimation::slam {

struct Feature {
  float x = 0, y = 0;  // level-0 pixels (centre of the level pixel it was found at)
  int level = 0;
  int level_x = 0, level_y = 0;  // the pixel on its level
  float angle = 0;               // rad, intensity-centroid orientation in level pixels (x right, y down)
  int score = 0;                 // bounded-FAST score at its level
};

struct Descriptor {
  std::array<std::uint64_t, 4> bits{};
};

inline int hamming(const Descriptor& a, const Descriptor& b) {
  return __builtin_popcountll(a.bits[0] ^ b.bits[0]) + __builtin_popcountll(a.bits[1] ^ b.bits[1]) +
         __builtin_popcountll(a.bits[2] ^ b.bits[2]) + __builtin_popcountll(a.bits[3] ^ b.bits[3]);
}

struct FeatureSet {
  std::vector<Feature> features;
  std::vector<Descriptor> descriptors;  // descriptors[i] belongs to features[i]
  void clear() {
    features.clear();
    descriptors.clear();
  }
};

}  // namespace dronebee::estimation::slam
