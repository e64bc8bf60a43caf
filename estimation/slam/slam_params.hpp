#pragma once
// Parameters of the SLAM's front end and stereo matching, with defaults for the 432x240 stereo
// cameras (configs/sensors/default.yaml); YAML in configs/estimation/slam.yaml. Pixel sizes are
// level-0 pixels unless said otherwise.
#include <string>

namespace dronebee::estimation::slam {

struct PyramidParams {
  int levels = 4;      // level 0 is the image itself
  double scale = 1.2;  // size ratio of one level to the next (> 1)
};

/// FAST with bounded rectification: a pixel is a corner when the longest contiguous arc of its
/// 16-pixel circle that is brighter than centre + threshold (or darker than centre - threshold)
/// has a length in [arc_min, arc_max]. Arcs longer than arc_max belong to edges and blobs.
struct FastParams {
  int threshold = 20;  // grey levels
  int arc_min = 9;
  int arc_max = 14;
};

/// Pyramidal culling: each level is cut into tiles that cover tile_size level-0 pixels (so
/// tile_size / scale^level pixels of that level) and keeps the strongest corner of each tile; the
/// levels are then aggregated on the level-0 tile grid (one corner per level-0 tile, the level
/// with the highest score wins). At most max_features survive (the strongest).
struct CullingParams {
  int tile_size = 12;
  int max_features = 1000;
};

struct FrontEndParams {
  PyramidParams pyramid;
  FastParams fast;
  CullingParams culling;
};

/// Stereo matching on rectified pairs: right-image candidates within row_band rows of the left
/// feature (scaled by its level) and within [min_disparity, max_disparity]; the best Hamming
/// distance (at most max_hamming, and at most ratio times the second best on another
/// position) is refined by SAD over a (2 sad_half_window + 1)^2 window at the feature's level,
/// shifted by up to sad_search pixels, with a parabola through the three costs around the
/// minimum. Matches whose SAD cost is above median + mad_k * 1.4826 MAD are outliers.
struct StereoMatchParams {
  double row_band = 2.0;        // level-0 rows
  double min_disparity = 0.0;   // px
  double max_disparity = 96.0;  // px (0.27 m at f 258 px, B 0.10 m)
  int max_hamming = 80;         // of 256 bits
  double ratio = 0.9;           // best / second best; 1 disables
  int sad_half_window = 5;      // level pixels
  int sad_search = 4;           // level pixels either side of the descriptor match
  double mad_k = 3.0;
};

/// Frame-to-map tracking: the local map's points are projected with the predicted pose and
/// matched within search_radius (level-0 px, times the pyramid scale at the predicted level;
/// doubled up to twice when too few match), the pose is optimised, then the search is repeated
/// within refine_radius around the optimised projections and the pose optimised again.
struct TrackingParams {
  double search_radius = 15.0;   // px
  double refine_radius = 4.0;    // px
  int max_hamming = 70;          // of 256 bits
  double ratio = 0.9;            // best / second best; 1 disables
  int min_inliers = 20;          // fewer after the optimisation: the frame is not tracked
  double pixel_sigma = 1.0;      // px at level 0 (times the scale at higher levels)
  int local_keyframes = 10;      // the reference keyframe's most covisible, for the local map
  double recently_lost_s = 1.0;  // untracked this long: lost (the map starts again)
  // A new keyframe when the inliers fall under kf_ratio x the reference keyframe's points, or
  // under kf_min_inliers, or kf_max_interval_s after the last one.
  double kf_ratio = 0.8;
  int kf_min_inliers = 60;
  double kf_max_interval_s = 1.0;
  // Stereo points farther than this many baselines are not made: 80 (8 m) for the drone's rig
  // in a room (and the EuRoC rig); a car's (KITTI, 0.54 m) gets too many poor-depth points at
  // 80 and keeps 40 (configs/estimation/slam_kitti.yaml).
  double max_depth_baselines = 80.0;
};

/// Local mapping, run on each new keyframe: the window of its most covisible keyframes is
/// bundle-adjusted with the other keyframes that see the window's points held fixed; points
/// found in fewer than min_found_ratio of the frames they were visible in are culled, as are
/// keyframes whose points are nearly all (redundant_ratio) seen by redundant_observers others.
struct MappingParams {
  int ba_window = 12;
  int ba_iterations = 10;
  double min_found_ratio = 0.25;
  double redundant_ratio = 0.9;
  int redundant_observers = 3;
  // Points also triangulated between the new keyframe and this many of its most covisible, for
  // features without stereo depth (triangulation.hpp). Off: at 5 it made the ATE worse (KITTI clip
  // 9.6 -> 12.6 cm, simulator survey 7.0 -> 10.4 mm), likely from low-parallax points.
  int triangulation_neighbours = 0;
};

struct SlamParams {
  FrontEndParams front_end;
  StereoMatchParams stereo;
  TrackingParams tracking;
  MappingParams mapping;
};

/// Throws std::invalid_argument naming the first parameter out of its range.
void validate(const SlamParams& params);

/// Reads a YAML file (keys as in configs/estimation/slam.yaml); missing keys keep the defaults.
/// Throws config::ConfigError (file:line: key: what) for a bad value or an unknown key.
SlamParams loadSlamParams(const std::string& path);

}  // namespace dronebee::estimation::slam
