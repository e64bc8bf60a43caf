# Tests of perception/: rendered frames from the simulator where apples must be known.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(Torch REQUIRED CONFIG PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Torch)
# The FFD tests write their TorchScript modules themselves; only this helper sees libtorch.
add_library(ffd_test_models STATIC ffd_test_models.cpp)
target_include_directories(ffd_test_models PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ffd_test_models PRIVATE ${TORCH_LIBRARIES} dronebee_warnings)

dronebee_gtest(test_perception
  SOURCES
    test_color_detector.cpp
    test_color_tracker.cpp
    test_depth_centroid.cpp
    test_ffd_detector.cpp
  LIBS dronebee_experiments dronebee_perception dronebee_perception_ffd dronebee_sim ffd_test_models
       ${OpenCV_LIBS} nlohmann_json::nlohmann_json
  LABELS unit)
