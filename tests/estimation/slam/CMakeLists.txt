# The SLAM's front end, stereo matching and rectification. Rendered pairs come from the simulator;
# the real KITTI and EuRoC clips in ../shared/data are used where present (skipped otherwise).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)
dronebee_gtest(test_slam
  SOURCES
    test_fast_arc_table.cpp
    test_bounded_fast.cpp
    test_corner_culling.cpp
    test_orb_descriptor.cpp
    test_front_end.cpp
    test_stereo_matcher.cpp
    test_stereo_rectifier.cpp
    test_slam_params.cpp
    test_pose_optimizer.cpp
    test_bundle_adjustment.cpp
    test_trajectory_eval.cpp
    test_triangulation.cpp
  LIBS dronebee_slam dronebee_sim ${OpenCV_LIBS}
  LABELS unit)

# Its own binary: it replaces the global operator new to count allocations.
dronebee_gtest(test_slam_allocations
  SOURCES test_slam_allocations.cpp
  LIBS dronebee_slam dronebee_sim ${OpenCV_LIBS}
  LABELS unit)

# The whole SLAM on simulated flights and the real clips: its own binary (it flies the simulator).
dronebee_gtest(test_slam_system
  SOURCES test_slam_system.cpp
  LIBS dronebee_slam dronebee_sim ${OpenCV_LIBS}
  LABELS unit)
