find_package(GTest REQUIRED)
# Tests mirror the source folders: tests/<component>/ holds the tests of <component>/.
# tests/ros is added even without the ROS layer: it then declares one test reported as skipped, so
# a build without ROS says so in the test list instead of silently having no ROS tests.
foreach(component bt_core services control estimation sim perception planning actions conditions ros runtime experiments apps fuzz integration training)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
