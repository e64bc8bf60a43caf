# The ROS 1 layer: dronebee_msgs (generated with Debian's gencpp/genpy, no catkin), the mission
# recorder (tree observer + blackboard hook + service-call logger -> queue -> own thread -> rosbag
# and/or topics), and the bag reader behind `dronebee review`. See ../shared/ROS1_ON_DEBIAN.md.
find_package(roscpp QUIET)
find_package(rosbag QUIET)
find_package(std_msgs QUIET)
if(NOT roscpp_FOUND OR NOT rosbag_FOUND OR NOT std_msgs_FOUND)
  message(STATUS "dronebee_ros: ROS 1 (roscpp, rosbag, std_msgs) not found; skipping ros/")
  return()
endif()
# geometry_msgs / nav_msgs are header-only in /usr/include; their find_package (nav_msgs ->
# actionlib_msgs -> genmsg) would run catkin's whole top level inside this project, so it is not called.
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(BZip2 REQUIRED)  # bag_salvage.cpp reads bz2 chunks itself (rosbag links it privately)

add_library(dronebee_ros1 INTERFACE)  # the catkin variables of Debian's ROS configs, as one target
target_include_directories(dronebee_ros1 SYSTEM INTERFACE
  ${roscpp_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS})
target_link_libraries(dronebee_ros1 INTERFACE ${roscpp_LIBRARIES} ${rosbag_LIBRARIES})

# ---- dronebee_msgs: gencpp (C++) and genpy (python, for live `rostopic echo`) ----------------
set(MSG_PKG dronebee_msgs)
set(MSG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/${MSG_PKG}/msg)
# A catkin-like devel space so rospack/rostopic/roslaunch find the package (recipe section 5.2).
set(DRONEBEE_DEVEL ${CMAKE_BINARY_DIR}/ros_devel CACHE INTERNAL "ROS devel space of this build")
set(MSG_CPP_OUT ${DRONEBEE_DEVEL}/include/${MSG_PKG})
set(MSG_PY_OUT ${DRONEBEE_DEVEL}/lib/python3/dist-packages/${MSG_PKG}/msg)
file(WRITE ${DRONEBEE_DEVEL}/.catkin "${CMAKE_CURRENT_SOURCE_DIR}")
configure_file(${MSG_PKG}/package.xml ${DRONEBEE_DEVEL}/share/${MSG_PKG}/package.xml COPYONLY)
file(WRITE ${DRONEBEE_DEVEL}/lib/python3/dist-packages/${MSG_PKG}/__init__.py "")
file(WRITE ${DRONEBEE_DEVEL}/env.sh
"export ROS_PACKAGE_PATH=${DRONEBEE_DEVEL}/share\${ROS_PACKAGE_PATH:+:\$ROS_PACKAGE_PATH}
export CMAKE_PREFIX_PATH=${DRONEBEE_DEVEL}\${CMAKE_PREFIX_PATH:+:\$CMAKE_PREFIX_PATH}
export PYTHONPATH=${DRONEBEE_DEVEL}/lib/python3/dist-packages\${PYTHONPATH:+:\$PYTHONPATH}
")
file(GLOB MSG_FILES CONFIGURE_DEPENDS ${MSG_DIR}/*.msg)
set(MSG_INCLUDES -I${MSG_PKG}:${MSG_DIR} -Istd_msgs:${std_msgs_DIR}/../msg)
set(MSG_HEADERS "")
set(MSG_PYS "")
foreach(msg ${MSG_FILES})
  get_filename_component(name ${msg} NAME_WE)
  add_custom_command(OUTPUT ${MSG_CPP_OUT}/${name}.h
    COMMAND /usr/bin/python3 /usr/lib/gencpp/gen_cpp.py ${msg} ${MSG_INCLUDES}
            -p ${MSG_PKG} -o ${MSG_CPP_OUT} -e /usr/share/gencpp
    DEPENDS ${MSG_FILES} /usr/share/gencpp/msg.h.template
    COMMENT "gencpp ${MSG_PKG}/${name}")
  add_custom_command(OUTPUT ${MSG_PY_OUT}/_${name}.py
    COMMAND /usr/bin/python3 /usr/lib/genpy/genmsg_py.py ${msg} ${MSG_INCLUDES} -p ${MSG_PKG} -o ${MSG_PY_OUT}
    DEPENDS ${MSG_FILES}
    COMMENT "genpy ${MSG_PKG}/${name}")
  list(APPEND MSG_HEADERS ${MSG_CPP_OUT}/${name}.h)
  list(APPEND MSG_PYS ${MSG_PY_OUT}/_${name}.py)
endforeach()
add_custom_command(OUTPUT ${MSG_PY_OUT}/__init__.py
  COMMAND /usr/bin/python3 /usr/lib/genpy/genmsg_py.py --initpy -o ${MSG_PY_OUT}
  DEPENDS ${MSG_PYS} COMMENT "genpy ${MSG_PKG} __init__")
add_custom_target(dronebee_msgs_gen ALL DEPENDS ${MSG_HEADERS} ${MSG_PY_OUT}/__init__.py)
add_library(dronebee_msgs INTERFACE)
add_dependencies(dronebee_msgs dronebee_msgs_gen)
target_include_directories(dronebee_msgs SYSTEM INTERFACE ${DRONEBEE_DEVEL}/include)
target_link_libraries(dronebee_msgs INTERFACE dronebee_ros1)

# ---- the library: public headers are ROS-free (pimpl); ROS stays inside the .cpp files -------
dronebee_library(dronebee_ros
  SOURCES
    tree_xml.cpp
    mission_recorder.cpp
    mission_log.cpp
    review.cpp
    review_html.cpp
    msg_conversions.cpp
    progress_report.cpp
    bag_salvage.cpp
  PUBLIC_LIBS dronebee_bt dronebee_services
  PRIVATE_LIBS dronebee_msgs dronebee_runtime tinyxml2::tinyxml2 nlohmann_json::nlohmann_json BZip2::BZip2)
# What `dronebee run --bag` records of a SimMission (CLI and bench): apart, so that the onboard
# node, which links dronebee_ros, never links the simulator.
dronebee_library(dronebee_ros_sim_telemetry
  SOURCES telemetry_log.cpp
  PUBLIC_LIBS dronebee_ros dronebee_runtime_sim
  PRIVATE_LIBS dronebee_msgs)
# Lets apps/commands/*.cpp compile their ROS commands only when this library exists.
target_compile_definitions(dronebee_ros PUBLIC DRONEBEE_HAVE_ROS=1)

# ---- the nodes: package dronebee_ros (launch files + executables) in the devel space -----------
# roslaunch finds <node pkg="dronebee_ros" type="dronebee_sim"> in devel/lib/dronebee_ros (through
# CMAKE_PREFIX_PATH), the package in devel/share/dronebee_ros (ROS_PACKAGE_PATH), and
# `roslaunch dronebee_ros harvest.launch` in ros/launch through the devel space's .catkin marker
# (which names this source folder); no copies, or roslaunch sees each file twice.
set(NODE_PKG dronebee_ros)
configure_file(launch/package.xml ${DRONEBEE_DEVEL}/share/${NODE_PKG}/package.xml COPYONLY)
# Targets <node>_node (the library dronebee_sim has the plain name), executables <node>.
# dronebee_mission is the onboard binary: it links the runtime, never the simulator.
set(dronebee_mission_LIBS dronebee_runtime)
set(dronebee_sim_LIBS dronebee_runtime_sim)
foreach(node dronebee_sim dronebee_mission)
  add_executable(${node}_node nodes/${node}_node.cpp nodes/node_config.cpp nodes/truth_msg.cpp)
  target_link_libraries(${node}_node PRIVATE dronebee_ros dronebee_msgs ${${node}_LIBS} dronebee_warnings)
  target_include_directories(${node}_node PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${node}_node PRIVATE DRONEBEE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${node}_node PROPERTIES OUTPUT_NAME ${node}
                        RUNTIME_OUTPUT_DIRECTORY ${DRONEBEE_DEVEL}/lib/${NODE_PKG})
endforeach()
