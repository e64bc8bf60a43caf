# dronebee_slam: the stereo visual SLAM. So far its front end (image pyramid, bounded-arc FAST,
# tile culling over the pyramid, oriented BRIEF), stereo matching on rectified pairs and the
# rectification of raw pairs. OpenCV stays private: the public headers speak ImageView.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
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
  PUBLIC_LIBS dronebee_services
  PRIVATE_LIBS dronebee_config yaml-cpp ${OpenCV_LIBS})
