# capkit::robots — URDF robots (urdfdom) on capkit::multibody (never the muscles).
find_package(urdfdom REQUIRED CONFIG)
file(GLOB CAPKIT_ROBOTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT CAPKIT_ROBOTS_SOURCES OR NOT TARGET capkit_multibody)
  return()
endif()
add_library(capkit_robots ${CAPKIT_ROBOTS_SOURCES})
add_library(capkit::robots ALIAS capkit_robots)
set_target_properties(capkit_robots PROPERTIES EXPORT_NAME robots)
target_include_directories(capkit_robots PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(capkit_robots PUBLIC cxx_std_17)
target_link_libraries(capkit_robots
  PUBLIC capkit_multibody capkit_capacity Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model $<BUILD_INTERFACE:capkit_warnings>)
install(TARGETS capkit_robots EXPORT capkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
