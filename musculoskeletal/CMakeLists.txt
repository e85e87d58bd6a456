# capkit::multibody (multibody/): the multibody model and its Simbody evaluator.
# capkit::musculoskeletal: musculoskeletal models on it (YAML; wrap surfaces and muscles): l, L, N
# and the muscle force and velocity bounds on top of the multibody evaluation (no Simbody here).
add_subdirectory(multibody)
find_package(yaml-cpp REQUIRED CONFIG)
file(GLOB CAPKIT_MSK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(capkit_musculoskeletal ${CAPKIT_MSK_SOURCES})
add_library(capkit::musculoskeletal ALIAS capkit_musculoskeletal)
set_target_properties(capkit_musculoskeletal PROPERTIES EXPORT_NAME musculoskeletal)
target_include_directories(capkit_musculoskeletal PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(capkit_musculoskeletal PUBLIC cxx_std_17)
target_link_libraries(capkit_musculoskeletal
  PUBLIC capkit_multibody capkit_capacity Eigen3::Eigen
  PRIVATE yaml-cpp $<BUILD_INTERFACE:capkit_warnings>)
install(TARGETS capkit_musculoskeletal EXPORT capkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
