# dronebee_perception: the colour-and-shape apple detector, the servoing tracker, depth to 3-D,
# and the pipeline (detector -> depth -> instance map) behind services::FruitPerception.
# Depends on services and its image libraries only.
# The learned FFD detector (libtorch) joins later behind services::FruitDetector.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
dronebee_library(dronebee_perception
  SOURCES
    color_apple_detector.cpp
    detector_factory.cpp
    color_tracker.cpp
    depth_centroid.cpp
    perception_pipeline.cpp
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS ${OpenCV_LIBS})
