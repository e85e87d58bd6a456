# capkit::multibody — multibody models (bodies, joints, coordinates, couplers, frames, markers,
# postures) and their Simbody evaluator: J, J6, M, gravity and the body kinematics at a posture.
# Simbody stays inside src/*.cpp; public headers expose Eigen types only.
find_package(Simbody REQUIRED CONFIG)
file(GLOB CAPKIT_MULTIBODY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(capkit_multibody ${CAPKIT_MULTIBODY_SOURCES})
add_library(capkit::multibody ALIAS capkit_multibody)
# Simbody inline functions compiled here must not interpose on libSimTKcommon's own copies (they did,
# and crashed in realizeTopology): keep inline symbols local to this library.
set_target_properties(capkit_multibody PROPERTIES EXPORT_NAME multibody VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(capkit_multibody PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(capkit_multibody PUBLIC cxx_std_17)
# Simbody's imported targets carry no -std flag (its pkg-config file adds -std=c++11: not used).
target_link_libraries(capkit_multibody
  PUBLIC capkit_capacity Eigen3::Eigen
  PRIVATE SimTKsimbody SimTKmath SimTKcommon $<BUILD_INTERFACE:capkit_warnings>)
install(TARGETS capkit_multibody EXPORT capkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
