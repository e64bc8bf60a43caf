# dronebee_sim: the embedded simulator (see sim/simulator.hpp and docs/sim/README.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
dronebee_library(dronebee_sim
  SOURCES
    autopilot.cpp
    battery.cpp
    camera_model.cpp
    camera_sensors.cpp
    config_loader.cpp
    dataset_writer.cpp
    depth_model.cpp
    disturbances.cpp
    dryden.cpp
    gripper.cpp
    ground_contact.cpp
    imu_model.cpp
    mass_properties.cpp
    pose_sensor.cpp
    renderer.cpp
    rigid_body.cpp
    rotors.cpp
    simulator.cpp
    stick_motion.cpp
    textures.cpp
    waypoint_pilot.cpp
    world.cpp
  PUBLIC_LIBS dronebee_services dronebee_description Eigen3::Eigen
  PRIVATE_LIBS dronebee_config yaml-cpp ${OpenCV_LIBS})
