# capkit::robots — URDF robots (urdfdom) on capkit::multibody (never the muscles).
if(NOT TARGET capkit_multibody)
  return()
endif()
find_package(urdfdom REQUIRED CONFIG)
include(${PROJECT_SOURCE_DIR}/cmake/capkit_library.cmake)
capkit_library(robots)
target_link_libraries(capkit_robots PUBLIC capkit_multibody capkit_capacity Eigen3::Eigen
                      PRIVATE urdfdom::urdfdom_model)
