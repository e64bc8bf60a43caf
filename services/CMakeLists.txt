find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Header-only: the contracts the leaves call and their value types (the seam for mocks).
add_library(dronebee_services INTERFACE)
target_include_directories(dronebee_services INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dronebee_services INTERFACE dronebee_bt Eigen3::Eigen)
