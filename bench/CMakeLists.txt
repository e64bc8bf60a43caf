find_package(benchmark REQUIRED)
# bench/<component>/ holds the Google Benchmark programs of <component>/.
foreach(component bt_core control estimation sim perception ros runtime)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
