find_package(GTest REQUIRED)
# Tests mirror the source folders: tests/<component>/ holds the tests of <component>/.
foreach(component bt_core services control estimation sim perception actions conditions ros runtime apps integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
