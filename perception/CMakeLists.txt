# dronebee_perception: the colour-and-shape apple detector, the servoing tracker, depth to 3-D,
# the pipeline (detector -> depth -> instance map) behind services::FruitPerception, and the
# factory that names the detectors.
# Depends on services and its image libraries only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(nlohmann_json 3 REQUIRED)
# Debian's libtorch-dev installs TorchConfig.cmake under the multiarch lib folder.
find_package(Torch REQUIRED CONFIG PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Torch)

# The learned FFD detector in a library of its own, so that libtorch's include paths and flags
# reach its sources only (PRIVATE): every other target compiles as if libtorch were not there, and
# only links it.
dronebee_library(dronebee_perception_ffd
  SOURCES
    ffd_detector.cpp
    ffd_geometry.cpp
  PUBLIC_LIBS dronebee_services
  PRIVATE_LIBS ${TORCH_LIBRARIES} ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

dronebee_library(dronebee_perception
  SOURCES
    color_apple_detector.cpp
    detector_factory.cpp
    color_tracker.cpp
    depth_centroid.cpp
    perception_pipeline.cpp
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS dronebee_perception_ffd ${OpenCV_LIBS})
