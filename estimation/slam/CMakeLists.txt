# dronebee_slam: the stereo visual SLAM: its front end (image pyramid, bounded-arc FAST, tile
# culling over the pyramid, oriented BRIEF), stereo matching on rectified pairs and the
# rectification of raw pairs; tracking (search by projection, motion-only optimisation), the
# map and local mapping (local bundle adjustment, culling), the per-frame facade, and the
# datasets and trajectory scoring `dronebee slam` runs on. OpenCV and Ceres stay private: the
# public headers speak ImageView and Eigen.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d imgcodecs)
find_package(Ceres REQUIRED)  # Debian: libceres-dev
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
dronebee_library(dronebee_slam
  SOURCES
    slam_params.cpp
    image_view.cpp
    image_pyramid.cpp
    fast_arc_table.cpp
    bounded_fast.cpp
    corner_culling.cpp
    orb_descriptor.cpp
    front_end.cpp
    stereo_matcher.cpp
    stereo_calibration.cpp
    stereo_rectifier.cpp
    map.cpp
    projection_search.cpp
    pose_optimizer.cpp
    tracking.cpp
    bundle_adjustment.cpp
    triangulation.cpp
    local_mapping.cpp
    slam_system.cpp
    stereo_dataset.cpp
    trajectory_io.cpp
    trajectory_eval.cpp
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS dronebee_config yaml-cpp ${OpenCV_LIBS} Ceres::ceres)
