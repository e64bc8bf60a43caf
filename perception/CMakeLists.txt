# dronebee_perception: the colour-and-shape apple detector, the servoing tracker and depth to 3-D
# (issue 5). The learned FFD detector (libtorch) joins later behind services::FruitDetector.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
dronebee_library(dronebee_perception
  SOURCES
    color_apple_detector.cpp
    color_tracker.cpp
    depth_centroid.cpp
  PUBLIC_LIBS dronebee_services Eigen3::Eigen
  PRIVATE_LIBS ${OpenCV_LIBS})

# The perception experiment behind `dronebee experiment perception` (needs the simulator and the
# instance map). A library here rather than in bench/ so the CLI works without benchmarks.
if(TARGET dronebee_sim AND TARGET dronebee_estimation)
  dronebee_library(dronebee_perception_experiment
    SOURCES
      experiment/detection_metrics.cpp
      experiment/perception_experiment.cpp
      experiment/perception_report.cpp
    PUBLIC_LIBS dronebee_perception dronebee_estimation dronebee_sim)
  # apps/ is configured after this folder: link the CLI once every folder is in.
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL
    dronebee_link_perception_experiment)
  function(dronebee_link_perception_experiment)
    if(TARGET dronebee)
      target_link_libraries(dronebee PRIVATE dronebee_perception_experiment)
      target_compile_definitions(dronebee PRIVATE DRONEBEE_HAVE_PERCEPTION_EXPERIMENT=1)
    endif()
  endfunction()
endif()
